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
#include <yaml.h>

#include "atomic_file.h"
#include "problem_write.h"
#include "provenance.h"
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
             tt_sweep_name(study->pareto.minimize), point->limit, point->status);
    snprintf(line2, sizeof line2, "input sha256 %s", problem->sha256);
    const char *header[] = {line1, line2};
    tt_problem_write(out.stream, problem, spec, &values, header, 2);
    status = tt_atomic_file_commit(&out, diag);
  }
  if (status == TT_OK && (status = tt_atomic_file_open(&out, run_path, diag)) == TT_OK) {
    tt_yaml_out y;
    tt_yaml_out_start(&y, out.stream);
    tt_yaml_out_string(&y, "input_sha256", problem->sha256);
    tt_yaml_out_uint(&y, "point", point->index + 1);
    tt_yaml_out_double(&y, "limit", point->limit);
    tt_yaml_out_string(&y, "status", point->status);
    tt_yaml_out_bool(&y, "exact_polished", point->exact_polished);
    tt_provenance_write_run(&y, point->global_stop, point->local_stop, point->integer_stop,
                            point->exact_stop, point->evaluations, point->approx_evaluations,
                            point->exact_evaluations, point->failed_evaluations);
    tt_yaml_out_begin_map(&y, "variables");
    for (size_t k = 0; k < spec->variable_count; ++k) {
      tt_yaml_out_double(&y, tt_var_name(spec->variables[k].kind), point->optimum.x[k]);
    }
    tt_yaml_out_end_map(&y);
    if (tt_yaml_out_finish(&y) != TT_OK) {
      tt_atomic_file_abort(&out);
      status = tt_diag_set(diag, TT_ERR_IO, run_path, 0, 0, "error writing this file");
    } else {
      status = tt_atomic_file_commit(&out, diag);
    }
  }
  free(yaml_path);
  free(run_path);
  return status;
}

/* ---- reading a run record back (--resume) ---------------------------------- */

static yaml_node_t *find_key(yaml_document_t *doc, yaml_node_t *map, const char *key) {
  if (map == NULL || map->type != YAML_MAPPING_NODE) return NULL;
  for (yaml_node_pair_t *pair = map->data.mapping.pairs.start; pair < map->data.mapping.pairs.top;
       ++pair) {
    yaml_node_t *k = yaml_document_get_node(doc, pair->key);
    if (k->type == YAML_SCALAR_NODE && strcmp((const char *)k->data.scalar.value, key) == 0) {
      return yaml_document_get_node(doc, pair->value);
    }
  }
  return NULL;
}

static const char *scalar(yaml_document_t *doc, yaml_node_t *map, const char *key) {
  yaml_node_t *node = find_key(doc, map, key);
  return node != NULL && node->type == YAML_SCALAR_NODE ? (const char *)node->data.scalar.value
                                                        : NULL;
}

static int read_double(const char *text, double *out) {
  if (text == NULL) return 0;
  char *end = NULL;
  errno = 0;
  *out = strtod(text, &end);
  return end != text && *end == '\0' && errno == 0;
}

static int read_size(const char *text, size_t *out) {
  double v;
  if (!read_double(text, &v) || v < 0 || v != floor(v)) return 0;
  *out = (size_t)v;
  return 1;
}

static void copy_text(char *out, size_t size, const char *text) {
  snprintf(out, size, "%s", text != NULL ? text : "");
}

/* Reads point->index's run record; 1 when it is valid for this problem
 * and limit (the point's fields are then filled, except the metrics). */
static int read_run_record(const tt_problem *problem, const tt_design_spec *spec,
                           tt_pareto_point *point, const char *folder, size_t count) {
  char *path = tt_pareto_point_path(folder, point->index, count, ".run.yaml");
  if (path == NULL) return 0;
  FILE *file = fopen(path, "rb");
  free(path);
  if (file == NULL) return 0;
  yaml_parser_t parser;
  yaml_document_t doc;
  int ok = 0;
  if (yaml_parser_initialize(&parser)) {
    yaml_parser_set_input_file(&parser, file);
    if (yaml_parser_load(&parser, &doc)) {
      yaml_node_t *root = yaml_document_get_root_node(&doc);
      const char *sha = scalar(&doc, root, "input_sha256");
      double limit;
      size_t index;
      ok = sha != NULL && strcmp(sha, problem->sha256) == 0 &&
           read_double(scalar(&doc, root, "limit"), &limit) && limit == point->limit &&
           read_size(scalar(&doc, root, "point"), &index) && index == point->index + 1;
      const char *status = scalar(&doc, root, "status");
      ok = ok && status != NULL && strcmp(status, "interrupted") != 0;
      if (ok) {
        copy_text(point->status, sizeof point->status, status);
        const char *polished = scalar(&doc, root, "exact_polished");
        point->exact_polished = polished != NULL && strcmp(polished, "true") == 0;
        yaml_node_t *stops = find_key(&doc, root, "stop_reason");
        copy_text(point->global_stop, sizeof point->global_stop, scalar(&doc, stops, "global"));
        copy_text(point->local_stop, sizeof point->local_stop, scalar(&doc, stops, "local"));
        copy_text(point->integer_stop, sizeof point->integer_stop, scalar(&doc, stops, "integer"));
        copy_text(point->exact_stop, sizeof point->exact_stop, scalar(&doc, stops, "exact_polish"));
        yaml_node_t *evals = find_key(&doc, root, "evaluations");
        ok = read_size(scalar(&doc, evals, "total"), &point->evaluations) &&
             read_size(scalar(&doc, evals, "approx"), &point->approx_evaluations) &&
             read_size(scalar(&doc, evals, "exact"), &point->exact_evaluations) &&
             read_size(scalar(&doc, evals, "failed"), &point->failed_evaluations);
        yaml_node_t *variables = find_key(&doc, root, "variables");
        for (size_t k = 0; ok && k < spec->variable_count; ++k) {
          ok = read_double(scalar(&doc, variables, tt_var_name(spec->variables[k].kind)),
                           &point->optimum.x[k]);
        }
      }
      yaml_document_delete(&doc);
    }
    yaml_parser_delete(&parser);
  }
  fclose(file);
  return ok;
}

/* ---- one point ---------------------------------------------------------------- */

static tt_status run_point(const tt_problem *problem, const tt_study *study,
                           const tt_pareto_options *options,
                           tt_pareto_point *point, size_t count, tt_diag *diag) {
  tt_design_spec point_design;
  tt_pareto_point_design(study, point->limit, &point_design);
  if (options->resume &&
      read_run_record(problem, &point_design, point, options->folder, count)) {
    double x[TT_VAR_COUNT];
    memcpy(x, point->optimum.x, sizeof x);
    tt_design_point_assess(problem, &point_design, x, &point->optimum);
    point->done = 1;
    point->resumed = 1;
    return TT_OK;
  }
  tt_optimize_options opt = {options->stop, NULL, NULL, 1.0};
  tt_optimize_result r;
  tt_status status = tt_optimize_run(problem, &point_design, &opt, &r, diag);
  if (status == TT_OK) {
    copy_text(point->status, sizeof point->status, r.status);
    point->optimum = r.optimum;
    copy_text(point->global_stop, sizeof point->global_stop, r.global_stop);
    copy_text(point->local_stop, sizeof point->local_stop, r.local_stop);
    copy_text(point->integer_stop, sizeof point->integer_stop, r.integer_stop);
    copy_text(point->exact_stop, sizeof point->exact_stop, r.exact_stop);
    point->evaluations = r.evaluations;
    point->approx_evaluations = r.approx_evaluations;
    point->exact_evaluations = r.exact_evaluations;
    point->failed_evaluations = r.failed_evaluations;
    point->exact_polished = r.exact_polished;
    if (strcmp(r.status, "interrupted") != 0) {
      status = save_point(problem, study, &point_design, point, options->folder, count, diag);
      point->done = status == TT_OK;
    }
  }
  tt_optimize_result_release(&r);
  return status;
}

/* ---- the front ---------------------------------------------------------------- */

/* A point takes the better design of a point with a tighter limit (see
 * pareto.h).  Points are in ascending limit order. */
static void repair_points(const tt_problem *problem, const tt_study *study,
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
    tt_design_point_assess(problem, &point_design, result->points[best].optimum.x, &taken);
    if (!tt_design_point_feasible(&taken)) continue;
    p->optimum = taken;
    p->repaired_from = best + 1;
  }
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
      snprintf(p->rejection, sizeof p->rejection, "infeasible by the exact model (%s)", p->status);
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
      if (qmin == pmin && qmax == pmax && j < i) {
        snprintf(p->rejection, sizeof p->rejection, "same design as point %zu", j + 1);
        break;
      }
      if (qmin <= pmin && qmax >= pmax && (qmin < pmin || qmax > pmax)) {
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
    p->limit = spec->range_min + (spec->range_max - spec->range_min) * (double)i / (double)(n - 1);
    if (i == n - 1) p->limit = spec->range_max;
    snprintf(p->status, sizeof p->status, "not run");
  }
  char *dir = malloc(strlen(options->folder) + 16);
  if (dir == NULL) return tt_diag_set(diag, TT_ERR_NOMEM, problem->path, 0, 0, "out of memory");
  sprintf(dir, "%s/pareto", options->folder);
  tt_status status = tt_make_directories(dir, diag);
  free(dir);
  if (status != TT_OK) return status;

  tt_diag first_error;
  tt_diag_init(&first_error);
  size_t done = 0;
  const int threads = options->threads > 0 ? options->threads : 1;
  (void)threads; /* without OpenMP the loop below runs on this thread */
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (long i = 0; i < (long)n; ++i) {
    int skip;
#pragma omp atomic read
    skip = first_error.code;
    if (skip != TT_OK || (options->stop != NULL && *options->stop)) continue;
    tt_diag local;
    tt_diag_init(&local);
    const tt_status s = run_point(problem, study, options, &result->points[i], n, &local);
#pragma omp critical(tt_pareto_report)
    {
      if (s != TT_OK && first_error.code == TT_OK) first_error = local;
      if (result->points[i].done) done += 1;
      if (options->progress != NULL) {
        tt_pareto_progress progress = {done, n, now_s() - started};
        options->progress(&progress, options->progress_user);
      }
    }
  }
  if (first_error.code != TT_OK) {
    if (diag != NULL && diag->code == TT_OK) *diag = first_error;
    return first_error.code;
  }
  for (size_t i = 0; i < n; ++i) {
    result->finished += result->points[i].done ? 1u : 0u;
    result->resumed_count += result->points[i].resumed ? 1u : 0u;
  }
  result->interrupted = result->finished < n;
  repair_points(problem, study, result);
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
