/* pareto.c: epsilon-constraint Pareto sweeps, points in parallel, saved
 * and resumable (method in pareto.h). */
#define _POSIX_C_SOURCE 200809L
#include "pareto.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <yaml.h>

#include "atomic_file.h"
#include "design_point.h"
#include "problem_write.h"
#include "provenance.h"
#include "schema.h"
#include "yaml_out.h"

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void tt_pareto_point_design(const tt_study *study, double limit, tt_design_spec *out) {
  *out = study->design;
  const tt_constraint_kind swept = tt_sweep_constraint(study->pareto.minimize);
  out->objective = study->pareto.maximize;
  out->enabled[swept] = 1;
  out->limit[swept] = limit;
}

double tt_pareto_minimized(const tt_study *study, const tt_pareto_point *point) {
  return tt_design_constraint_value(tt_sweep_constraint(study->pareto.minimize),
                                    &point->optimum.exact);
}

double tt_pareto_maximized(const tt_study *study, const tt_pareto_point *point) {
  tt_design_spec spec = study->design;
  spec.objective = study->pareto.maximize;
  return tt_design_objective_value(&spec, &point->optimum.exact);
}

/* "point-07" for index 6 of a sweep of `count` points. */
static void point_stem(char *out, size_t size, size_t index, size_t count) {
  int width = 2;
  for (size_t c = count; c >= 100; c /= 10) ++width;
  snprintf(out, size, "point-%0*zu", width, index + 1);
}

char *tt_pareto_point_path(const char *folder, size_t index, size_t count, const char *suffix) {
  char stem[32];
  point_stem(stem, sizeof stem, index, count);
  const size_t size = strlen(folder) + strlen(stem) + strlen(suffix) + 16;
  char *path = malloc(size);
  if (path != NULL) snprintf(path, size, "%s/pareto/%s%s", folder, stem, suffix);
  return path;
}

/* ---- saving a finished point ---------------------------------------------- */

static tt_status save_point(const tt_problem *problem, const tt_study *study,
                            const tt_design_spec *point_design,
                            const tt_pareto_point *point, const char *folder, size_t count,
                            tt_diag *diag) {
  const tt_design_spec *spec = point_design;
  char *yaml_path = tt_pareto_point_path(folder, point->index, count, ".yaml");
  char *run_path = tt_pareto_point_path(folder, point->index, count, ".run.yaml");
  tt_status status = yaml_path && run_path ? TT_OK : TT_ERR_NOMEM;
  if (status == TT_ERR_NOMEM) tt_diag_set(diag, status, folder, 0, 0, "out of memory");
  tt_atomic_file out;
  if (status == TT_OK && (status = tt_atomic_file_open(&out, yaml_path, diag)) == TT_OK) {
    tt_tether_values values;
    values.chain = point->optimum.chain;
    tt_design_areas(problem, spec, point->optimum.x, values.area_m2);
    char line1[256], line2[128];
    snprintf(line1, sizeof line1, "point %zu of the %s sweep of %s: %s <= %.17g (status %s)",
             point->index + 1, tt_sweep_name(study->pareto.minimize), problem->path,
             tt_sweep_name(study->pareto.minimize), point->limit,
             tt_run_status_name(point->run.status));
    snprintf(line2, sizeof line2, "input sha256 %s", problem->sha256);
    const char *header[] = {line1, line2};
    status = tt_atomic_file_finish(
        &out, tt_problem_write(out.stream, problem, spec, &study->reliability, &values, header, 2),
        diag);
  }
  if (status == TT_OK && (status = tt_atomic_file_open(&out, run_path, diag)) == TT_OK) {
    tt_yaml_out y;
    tt_yaml_out_start(&y, out.stream);
    tt_yaml_out_string(&y, "input_sha256", problem->sha256);
    tt_yaml_out_uint(&y, "point", point->index + 1);
    tt_yaml_out_double(&y, "limit", point->limit);
    tt_yaml_out_string(&y, "status", tt_run_status_name(point->run.status));
    tt_yaml_out_bool(&y, "exact_polished", point->run.exact_polished);
    tt_provenance_write_run(&y, &point->run);
    tt_yaml_out_begin_map(&y, "variables");
    for (size_t k = 0; k < spec->variable_count; ++k) {
      tt_yaml_out_double(&y, tt_var_name(spec->variables[k].kind), point->optimum.x[k]);
    }
    tt_yaml_out_end_map(&y);
    status = tt_atomic_file_finish(&out, tt_yaml_out_finish(&y), diag);
  }
  free(yaml_path);
  free(run_path);
  return status;
}

/* ---- reading a run record back (--resume) ---------------------------------- */

/* The run record's keys (what save_point writes), read by the strict
 * walker like every other file. */
#define RECORD_KEYS(X)                                                                       \
  X(REC_SHA, "input_sha256", TT_KIND_STRING, 1, TT_LOWER_NONE, 0, 0, 0, 0, "", "",  \
    TT_NOT_STORED) \
  X(REC_POINT, "point", TT_KIND_INTEGER, 1, TT_LOWER_AT_LEAST, 1, 1000, 0, 0, "", "",  \
    TT_NOT_STORED) \
  X(REC_LIMIT, "limit", TT_KIND_NUMBER, 1, TT_LOWER_POSITIVE, 0, INFINITY, 0, 0, "", "",  \
    TT_NOT_STORED) \
  X(REC_STATUS, "status", TT_KIND_STRING, 1, TT_LOWER_NONE, 0, 0, 0, 0, "", "",  \
    TT_NOT_STORED) \
  X(REC_POLISHED, "exact_polished", TT_KIND_STRING, 1, TT_LOWER_NONE, 0, 0, 0, 0, "", "",  \
    TT_NOT_STORED) \
  X(REC_STOPS, "stop_reason", TT_KIND_MAPPING, 1, TT_LOWER_NONE, 0, 0, 0, 0, "", "",  \
    TT_NOT_STORED) \
  X(REC_EVALUATIONS, "evaluations", TT_KIND_MAPPING, 1, TT_LOWER_NONE, 0, 0, 0, 0, "", "",  \
    TT_NOT_STORED) \
  X(REC_VARIABLES, "variables", TT_KIND_MAPPING, 1, TT_LOWER_NONE, 0, 0, 0, 0, "", "",  \
    TT_NOT_STORED)
enum { RECORD_KEYS(TT_KEY_ID) };
static const tt_key_spec record_keys[] = {RECORD_KEYS(TT_KEY_ROW)};

#define COUNT_KEYS(X)                                                                        \
  X(CNT_TOTAL, "total", TT_KIND_INTEGER, 1, TT_LOWER_AT_LEAST, 0, 1e15, 0, 0, "", "",  \
    TT_NOT_STORED) \
  X(CNT_APPROX, "approx", TT_KIND_INTEGER, 1, TT_LOWER_AT_LEAST, 0, 1e15, 0, 0, "", "",  \
    TT_NOT_STORED) \
  X(CNT_EXACT, "exact", TT_KIND_INTEGER, 1, TT_LOWER_AT_LEAST, 0, 1e15, 0, 0, "", "",  \
    TT_NOT_STORED) \
  X(CNT_FAILED, "failed", TT_KIND_INTEGER, 1, TT_LOWER_AT_LEAST, 0, 1e15, 0, 0, "", "",  \
    TT_NOT_STORED)
enum { COUNT_KEYS(TT_KEY_ID) };
static const tt_key_spec count_keys[] = {COUNT_KEYS(TT_KEY_ROW)};

static const tt_key_spec stop_keys[TT_STAGE_COUNT] = {
    {.key = "global", .kind = TT_KIND_STRING, .required = 1, .unit = ""},
    {.key = "local", .kind = TT_KIND_STRING, .required = 1, .unit = ""},
    {.key = "integer", .kind = TT_KIND_STRING, .required = 1, .unit = ""},
    {.key = "exact_polish", .kind = TT_KIND_STRING, .required = 1, .unit = ""},
};

/* The variables of a record: one key per design variable, each a number
 * within its bounds (cells a whole number). */
static tt_status read_record_variables(tt_schema *ctx, yaml_node_t *map, const tt_design_spec *spec,
                                       double *x) {
  tt_key_spec keys[TT_VAR_COUNT];
  for (size_t k = 0; k < spec->variable_count; ++k) {
    const tt_variable *v = &spec->variables[k];
    keys[k] = (tt_key_spec){.key = tt_var_name(v->kind), .kind = TT_KIND_NUMBER, .required = 1,
                            .lower = TT_LOWER_AT_LEAST, .min = v->min, .max = v->max,
                            .unit = tt_var_unit(v->kind)};
  }
  yaml_node_t *found[TT_VAR_COUNT];
  if (tt_schema_match(ctx, map, "variables", keys, spec->variable_count, found, NULL) != TT_OK) {
    return ctx->diag->code;
  }
  for (size_t k = 0; k < spec->variable_count; ++k) {
    if (tt_schema_read_number(ctx, found[k], "variables", &keys[k], &x[k]) != TT_OK) {
      return ctx->diag->code;
    }
    if (spec->variables[k].kind == TT_VAR_CELLS && x[k] != floor(x[k])) {
      return tt_schema_fail(ctx, found[k], TT_ERR_RANGE,
                            "'variables.cells' is %s: must be a whole number",
                            tt_schema_text(found[k]));
    }
  }
  return TT_OK;
}

/* Walks a loaded record; fills the point's run summary and variables.
 * Returns TT_OK, an error status (the record is bad: `ctx` says where), or
 * TT_ERR_INVALID without a message when the record is good but belongs to
 * another input, limit or point, or to an interrupted run. */
static tt_status walk_record(tt_schema *ctx, const tt_problem *problem, const tt_design_spec *spec,
                             tt_pareto_point *point) {
  yaml_node_t *root = yaml_document_get_root_node(ctx->doc);
  if (root == NULL || root->type != YAML_MAPPING_NODE) {
    return tt_schema_fail(ctx, root, TT_ERR_SCHEMA, "a run record must be a mapping of keys");
  }
  yaml_node_t *found[TT_SCHEMA_MAX_KEYS], *stops[TT_STAGE_COUNT], *counts[TT_SCHEMA_MAX_KEYS];
  uint64_t index = 0, total = 0, approx = 0, exact = 0, failed = 0;
  double limit = 0;
  if (tt_schema_match(ctx, root, "", record_keys, TT_KEY_COUNT(record_keys), found, NULL) != TT_OK ||
      tt_schema_integer(ctx, found[REC_POINT], "point", &record_keys[REC_POINT], &index) != TT_OK ||
      tt_schema_read_number(ctx, found[REC_LIMIT], "", &record_keys[REC_LIMIT], &limit) != TT_OK ||
      tt_schema_match(ctx, found[REC_STOPS], "stop_reason", stop_keys, TT_STAGE_COUNT, stops,
                      NULL) != TT_OK ||
      tt_schema_match(ctx, found[REC_EVALUATIONS], "evaluations", count_keys,
                      TT_KEY_COUNT(count_keys), counts, NULL) != TT_OK ||
      tt_schema_integer(ctx, counts[CNT_TOTAL], "evaluations.total", &count_keys[CNT_TOTAL],
                        &total) != TT_OK ||
      tt_schema_integer(ctx, counts[CNT_APPROX], "evaluations.approx", &count_keys[CNT_APPROX],
                        &approx) != TT_OK ||
      tt_schema_integer(ctx, counts[CNT_EXACT], "evaluations.exact", &count_keys[CNT_EXACT],
                        &exact) != TT_OK ||
      tt_schema_integer(ctx, counts[CNT_FAILED], "evaluations.failed", &count_keys[CNT_FAILED],
                        &failed) != TT_OK) {
    return ctx->diag->code;
  }
  tt_run_summary run;
  tt_run_summary_init(&run);
  const char *status = tt_schema_text(found[REC_STATUS]);
  if (!tt_run_status_from_name(status, &run.status)) {
    return tt_schema_fail(ctx, found[REC_STATUS], TT_ERR_SCHEMA, "unknown run status '%s'", status);
  }
  const char *polished = tt_schema_text(found[REC_POLISHED]);
  if (strcmp(polished, "true") != 0 && strcmp(polished, "false") != 0) {
    return tt_schema_fail(ctx, found[REC_POLISHED], TT_ERR_SCHEMA,
                          "'exact_polished' is '%s': must be true or false", polished);
  }
  run.exact_polished = strcmp(polished, "true") == 0;
  for (int stage = 0; stage < TT_STAGE_COUNT; ++stage) {
    const char *name = tt_schema_text(stops[stage]);
    if (!tt_stop_from_name(name, &run.stop[stage])) {
      return tt_schema_fail(ctx, stops[stage], TT_ERR_SCHEMA, "unknown stop reason '%s'", name);
    }
  }
  if (approx + exact != total || failed > total) {
    return tt_schema_fail(ctx, found[REC_EVALUATIONS], TT_ERR_RANGE,
                          "'evaluations': approx + exact must equal total, failed at most total");
  }
  run.evaluations = (size_t)total;
  run.approx_evaluations = (size_t)approx;
  run.exact_evaluations = (size_t)exact;
  run.failed_evaluations = (size_t)failed;
  double x[TT_VAR_COUNT] = {0};
  if (read_record_variables(ctx, found[REC_VARIABLES], spec, x) != TT_OK) return ctx->diag->code;
  /* a good record, but is it this point's? */
  if (strcmp(tt_schema_text(found[REC_SHA]), problem->sha256) != 0 || limit != point->limit ||
      index != point->index + 1 || run.status == TT_RUN_INTERRUPTED ||
      run.status == TT_RUN_NOT_RUN) {
    return TT_ERR_INVALID;
  }
  point->run = run;
  memcpy(point->optimum.x, x, sizeof x);
  return TT_OK;
}

/* Reads point->index's run record.  Returns 1 when it belongs to this
 * problem and limit (the point's run summary and variables are then
 * filled), 0 when there is none or it belongs elsewhere, -1 when it is bad
 * (`bad` then says where). */
static int read_run_record(const tt_problem *problem, const tt_design_spec *spec,
                           tt_pareto_point *point, const char *folder, size_t count,
                           tt_diag *bad) {
  char *path = tt_pareto_point_path(folder, point->index, count, ".run.yaml");
  if (path == NULL) return 0;
  unsigned char *data = NULL;
  size_t length = 0;
  int result = 0;
  if (access(path, F_OK) != 0) {
    free(path);
    return 0;
  }
  if (tt_schema_read_file(path, &data, &length, bad) != TT_OK) {
    free(path);
    return -1;
  }
  yaml_parser_t parser;
  yaml_document_t doc;
  tt_schema ctx = {path, NULL, bad};
  if (!yaml_parser_initialize(&parser)) {
    tt_diag_set(bad, TT_ERR_NOMEM, path, 0, 0, "out of memory");
    result = -1;
  } else {
    yaml_parser_set_input_string(&parser, data, length);
    if (tt_schema_check_depth(&ctx, data, length) != TT_OK) {
      result = -1;
    } else if (!yaml_parser_load(&parser, &doc)) {
      tt_schema_syntax_error(&ctx, &parser);
      result = -1;
    } else {
      ctx.doc = &doc;
      const tt_status status = walk_record(&ctx, problem, spec, point);
      result = status == TT_OK ? 1 : status == TT_ERR_INVALID && bad->code == TT_OK ? 0 : -1;
      yaml_document_delete(&doc);
    }
    yaml_parser_delete(&parser);
  }
  free(data);
  free(path);
  return result;
}

/* ---- one point: a unit ---------------------------------------------------------- */

static tt_status compute_point(void *user, size_t index, void *out, tt_diag *diag) {
  const tt_pareto_job *job = user;
  tt_pareto_point_result *r = out;
  const tt_pareto_spec *spec = &job->study->pareto;
  tt_pareto_point point;
  memset(&point, 0, sizeof point);
  point.index = index;
  point.limit = tt_pareto_limit(spec, index);
  tt_run_summary_init(&point.run);
  tt_design_spec point_design;
  tt_pareto_point_design(job->study, point.limit, &point_design);
  tt_diag_init(&r->bad);
  /* a point steered by the truth model is recomputed: its run record
   * does not hold the truth model's verdict, and a re-assessment by the
   * massless models alone would not give it back */
  const int record = job->resume && !tt_design_steered(&point_design)
                         ? read_run_record(job->problem, &point_design, &point, job->folder,
                                           spec->points, &r->bad)
                         : 0;
  if (record > 0) {
    const tt_status assessed =
        tt_design_point_assess(job->problem, &point_design, point.optimum.x, &r->optimum);
    if (assessed != TT_OK) {
      return tt_diag_set(diag, assessed, job->problem->path, 0, 0, "out of memory assessing point %zu",
                         index + 1);
    }
    r->run = point.run;
    r->resumed = 1;
    return TT_OK;
  }
  if (record == 0) tt_diag_init(&r->bad);
  /* a point's design is re-checked by the lumped model in its review, not
   * in the sweep (unless truth_model: lumped judges it) */
  tt_optimize_options opt = {job->stop, NULL, NULL, 1.0, job->threads, 1, NULL};
  tt_optimize_result o;
  tt_status status = tt_optimize_run(job->problem, &point_design, &opt, &o, diag);
  if (status == TT_OK) {
    r->run = o.run;
    r->optimum = o.optimum;
    r->interrupted = o.run.status == TT_RUN_INTERRUPTED;
  }
  tt_optimize_result_release(&o);
  return status;
}

void tt_pareto_work(tt_pareto_job *job, tt_unit_work *work) {
  work->count = job->study->pareto.points;
  work->result_size = sizeof(tt_pareto_point_result);
  work->compute = compute_point;
  work->user = job;
}

double tt_pareto_limit(const tt_pareto_spec *spec, size_t index) {
  const size_t n = spec->points;
  if (index == n - 1) return spec->range_max;
  return spec->range_min + (spec->range_max - spec->range_min) * (double)index / (double)(n - 1);
}

/* What the owner does with a finished point. */
typedef struct {
  const tt_pareto_job *job;
  tt_pareto_result *result;
  size_t done;
  double started;
  const tt_pareto_options *options;
} point_sink;

static tt_status accept_point(void *user, size_t index, const void *data, tt_diag *diag) {
  point_sink *s = user;
  const tt_pareto_point_result *r = data;
  tt_pareto_point *p = &s->result->points[index];
  p->run = r->run;
  p->optimum = r->optimum;
  p->bad_record = r->bad;
  tt_status status = TT_OK;
  if (r->resumed) {
    p->done = 1;
    p->resumed = 1;
  } else if (!r->interrupted) {
    tt_design_spec point_design;
    tt_pareto_point_design(s->job->study, p->limit, &point_design);
    status = save_point(s->job->problem, s->job->study, &point_design, p, s->job->folder,
                        s->result->count, diag);
    p->done = status == TT_OK;
  }
  if (p->done) s->done += 1;
  if (s->options->progress != NULL) {
    tt_pareto_progress progress = {s->done, s->result->count, now_s() - s->started};
    s->options->progress(&progress, s->options->progress_user);
  }
  return status;
}

/* ---- the front ---------------------------------------------------------------- */

/* A point takes the better design of a point with a tighter limit (see
 * pareto.h).  Points are in ascending limit order.  Returns TT_OK or
 * TT_ERR_NOMEM. */
static tt_status repair_points(const tt_problem *problem, const tt_study *study,
                               tt_pareto_result *result) {
  tt_design_spec spec = study->design;
  spec.objective = study->pareto.maximize;
  for (size_t i = 0; i < result->count; ++i) {
    tt_pareto_point *p = &result->points[i];
    p->repaired_from = 0;
    if (!p->done) continue;
    size_t best = result->count;
    double best_value = tt_design_point_feasible(&p->optimum)
                            ? tt_design_objective_value(&spec, &p->optimum.exact)
                            : (double)NAN;
    for (size_t j = 0; j < i; ++j) {
      const tt_pareto_point *q = &result->points[j];
      if (!q->done || !tt_design_point_feasible(&q->optimum) || q->limit > p->limit) continue;
      const double v = tt_design_objective_value(&spec, &q->optimum.exact);
      if (isnan(best_value) || (tt_design_better(&spec, v, best_value) &&
                                fabs(v - best_value) > 1e-9 * fabs(best_value))) {
        best = j;
        best_value = v;
      }
    }
    if (best == result->count) continue;
    tt_design_spec point_design;
    tt_pareto_point_design(study, p->limit, &point_design);
    tt_design_point taken;
    if (tt_design_point_assess(problem, &point_design, result->points[best].optimum.x, &taken) != TT_OK) {
      return TT_ERR_NOMEM;
    }
    if (!tt_design_point_feasible(&taken)) continue;
    p->optimum = taken;
    p->repaired_from = best + 1;
  }
  return TT_OK;
}

static void select_front(const tt_study *study, tt_pareto_result *result) {
  const size_t n = result->count;
  for (size_t i = 0; i < n; ++i) {
    tt_pareto_point *p = &result->points[i];
    p->exported = 0;
    p->rejection[0] = '\0';
    if (!p->done) {
      snprintf(p->rejection, sizeof p->rejection, "not computed (interrupted)");
    } else if (!tt_design_point_feasible(&p->optimum)) {
      /* name what it violates */
      tt_design_spec spec;
      tt_pareto_point_design(study, p->limit, &spec);
      char names[128] = "";
      size_t used = 0;
      for (int c = 0; c < TT_CON_COUNT && p->optimum.exact_ok; ++c) {
        const tt_constraint_kind kind = (tt_constraint_kind)c;
        if (!spec.enabled[c] ||
            !(tt_design_excess(&spec, kind, tt_design_constraint(&spec, kind, &p->optimum.exact)) > 0)) {
          continue;
        }
        const int w = snprintf(names + used, sizeof names - used, "%s%s", used ? ", " : "",
                               tt_constraint_name(kind));
        if (w > 0 && (size_t)w < sizeof names - used) used += (size_t)w;
      }
      const int steered = tt_design_steered(&spec);
      snprintf(p->rejection, sizeof p->rejection, "infeasible by the %s: %s",
               steered ? "truth-steered job" : "exact model",
               !p->optimum.exact_ok ? "the exact model cannot evaluate it"
               : used ? names
               : steered ? "it could not judge the design"
                         : "no design meets its limits");
    }
  }
  for (size_t i = 0; i < n; ++i) {
    tt_pareto_point *p = &result->points[i];
    if (p->rejection[0] != '\0') continue;
    const double pmin = tt_pareto_minimized(study, p), pmax = tt_pareto_maximized(study, p);
    for (size_t j = 0; j < n; ++j) {
      const tt_pareto_point *q = &result->points[j];
      if (j == i || !q->done || !tt_design_point_feasible(&q->optimum)) continue;
      const double qmin = tt_pareto_minimized(study, q), qmax = tt_pareto_maximized(study, q);
      /* values within 1e-9 of each other are the same (rounding noise of
       * the same design reached at two limits) */
      const double tol = 1e-9;
      const int same_min = fabs(qmin - pmin) <= tol * fmax(fabs(qmin), fabs(pmin));
      const int same_max = fabs(qmax - pmax) <= tol * fmax(fabs(qmax), fabs(pmax));
      if (same_min && same_max) {
        if (j < i) {
          snprintf(p->rejection, sizeof p->rejection, "same design as point %zu", j + 1);
          break;
        }
        continue;
      }
      if ((qmin <= pmin || same_min) && (qmax >= pmax || same_max)) {
        snprintf(p->rejection, sizeof p->rejection, "dominated by point %zu", j + 1);
        break;
      }
    }
  }
  result->front_count = 0;
  for (size_t i = 0; i < n; ++i) {
    if (result->points[i].rejection[0] == '\0') {
      result->points[i].exported = 1;
      result->front[result->front_count++] = i;
    }
  }
  /* sort the front by the minimised quantity (insertion sort: a few points) */
  for (size_t a = 1; a < result->front_count; ++a) {
    const size_t key = result->front[a];
    const double v = tt_pareto_minimized(study, &result->points[key]);
    size_t b = a;
    while (b > 0 && (tt_pareto_minimized(study, &result->points[result->front[b - 1]]) > v ||
                     (tt_pareto_minimized(study, &result->points[result->front[b - 1]]) == v &&
                      result->front[b - 1] > key))) {
      result->front[b] = result->front[b - 1];
      --b;
    }
    result->front[b] = key;
  }
}

size_t tt_pareto_choose(const tt_study *study, const tt_pareto_result *result) {
  if (result->front_count == 0) return result->count;
  const tt_constraint_kind swept = tt_sweep_constraint(study->pareto.minimize);
  if (!study->design.enabled[swept]) return result->front[result->front_count - 1];
  const double limit = study->design.limit[swept];
  const double slack = study->design.feasibility_tolerance * fabs(limit);
  size_t chosen = result->count;
  for (size_t k = 0; k < result->front_count; ++k) {
    const tt_pareto_point *p = &result->points[result->front[k]];
    if (tt_pareto_minimized(study, p) <= limit + slack) chosen = result->front[k];
  }
  return chosen;
}

tt_status tt_pareto_run(const tt_problem *problem, const tt_study *study,
                        const tt_pareto_options *options,
                        tt_pareto_result *result, tt_diag *diag) {
  memset(result, 0, sizeof *result);
  const tt_pareto_spec *spec = &study->pareto;
  if (!spec->present || !study->design.present) {
    return tt_diag_set(diag, TT_ERR_INVALID, problem->path, 0, 0,
                       "the problem has no pareto: section (and design: section) to sweep");
  }
  const double started = now_s();
  const size_t n = spec->points;
  result->points = calloc(n, sizeof *result->points);
  result->front = calloc(n, sizeof *result->front);
  if (result->points == NULL || result->front == NULL) {
    return tt_diag_set(diag, TT_ERR_NOMEM, problem->path, 0, 0, "out of memory");
  }
  result->count = n;
  for (size_t i = 0; i < n; ++i) {
    tt_pareto_point *p = &result->points[i];
    p->index = i;
    p->limit = tt_pareto_limit(spec, i);
    tt_run_summary_init(&p->run);
  }
  char *dir = malloc(strlen(options->folder) + 16);
  if (dir == NULL) return tt_diag_set(diag, TT_ERR_NOMEM, problem->path, 0, 0, "out of memory");
  sprintf(dir, "%s/pareto", options->folder);
  tt_status status = tt_make_directories(dir, diag);
  free(dir);
  if (status != TT_OK) return status;

  /* locally, points run side by side, one thread each; on a runner, one
   * point at a time per process, on all of its threads */
  const int threads = options->threads > 0 ? options->threads : 1;
  tt_pareto_job job = {problem, study, options->folder, options->resume, options->stop,
                       options->runner != NULL ? threads : 1};
  tt_unit_work work;
  tt_pareto_work(&job, &work);
  point_sink sink_state = {&job, result, 0, started, options};
  const tt_unit_sink sink = {accept_point, &sink_state, NULL, options->stop, threads, NULL, NULL,
                             &result->units};
  tt_units_header header;
  if (options->runner != NULL) {
    tt_units_header_init(&header, TT_UNITS_PARETO_POINTS, problem->path, problem->sha256, threads,
                         options->resume, options->folder);
  }
  tt_diag first_error;
  tt_diag_init(&first_error);
  status = tt_units_run(options->runner, options->runner != NULL ? &header : NULL, &work, &sink,
                        &first_error);
  if (status != TT_OK) {
    if (diag != NULL && diag->code == TT_OK) *diag = first_error;
    return status;
  }
  for (size_t i = 0; i < n; ++i) {
    result->finished += result->points[i].done ? 1u : 0u;
    result->resumed_count += result->points[i].resumed ? 1u : 0u;
    if (result->points[i].bad_record.code != TT_OK) {
      if (result->bad_records == 0) result->first_bad_record = result->points[i].bad_record;
      result->bad_records += 1;
    }
  }
  result->interrupted = result->finished < n;
  if (repair_points(problem, study, result) != TT_OK) {
    return tt_diag_set(diag, TT_ERR_NOMEM, problem->path, 0, 0, "out of memory repairing the front");
  }
  select_front(study, result);
  result->run_time_s = now_s() - started;
  return TT_OK;
}

void tt_pareto_result_release(tt_pareto_result *result) {
  free(result->points);
  free(result->front);
  result->points = NULL;
  result->front = NULL;
  result->count = result->front_count = 0;
}
