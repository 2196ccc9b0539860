/* pareto_report.c: pareto.csv, pareto.md, pareto.yaml and
 * pareto-rejected.csv; and the reader of pareto.csv for a review, beside
 * its writer. */
#include "pareto_report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "csv.h"
#include "key_rows.h"
#include "numfmt.h"
#include "optimize.h"
#include "provenance.h"
#include "study_load.h"
#include "versions.h"
#include "yaml_out.h"

typedef struct {
  const tt_problem *problem;
  const tt_study *study;
  const tt_pareto_result *result;
  tt_design_spec point_design; /* the design as every point sees it (limit aside) */
  int columns[TT_CON_COUNT]; /* constrained quantities with a column of their own */
} report;

static const char *max_name(const report *r) {
  return tt_objective_name(r->study->pareto.maximize);
}

static const char *min_name(const report *r) {
  return tt_sweep_name(r->study->pareto.minimize);
}

/* The SI unit of a quantity the sweep names (a constrained quantity's, the
 * objective's): "kg", "J", "m/s", ...; "-" for a ratio or a probability. */
static const char *quantity_unit(const char *quantity) {
  for (int c = 0; c < TT_CON_COUNT; ++c) {
    if (strcmp(tt_constraint_quantity((tt_constraint_kind)c), quantity) == 0) {
      const char *unit = tt_constraint_unit((tt_constraint_kind)c);
      return unit[0] ? unit : "-";
    }
  }
  /* an objective no constraint limits: an energy */
  return strstr(quantity, "energy") != NULL ? "J" : "-";
}

/* A Markdown header cell: the name and its unit, "mass [kg]". */
static void header_cell(FILE *f, const char *name, const char *unit) {
  fprintf(f, " %s [%s] |", name, unit[0] ? unit : "-");
}

static void choose_columns(report *r) {
  const tt_design_spec *d = &r->point_design;
  for (int c = 0; c < TT_CON_COUNT; ++c) {
    const char *q = tt_constraint_quantity((tt_constraint_kind)c);
    int take = d->enabled[c] && strcmp(q, min_name(r)) != 0 && strcmp(q, max_name(r)) != 0;
    for (int k = 0; take && k < c; ++k) {
      if (r->columns[k] && strcmp(tt_constraint_quantity((tt_constraint_kind)k), q) == 0) take = 0;
    }
    r->columns[c] = take;
  }
}

static double approx_max(const report *r, const tt_pareto_point *p) {
  tt_design_spec spec = r->point_design;
  return tt_design_objective_value(&spec, &p->optimum.approx);
}

static double energy_gain(const report *r, const tt_pareto_point *p) {
  const tt_problem *pr = r->problem;
  const tt_material *m = tt_problem_element_material(pr, &pr->primary_spec);
  if (m == NULL) return NAN;
  return p->optimum.exact.energy_to_failure_J /
         tt_conventional_energy(m->modulus_Pa, m->strength_Pa, m->density_kgpm3,
                                p->optimum.exact.mass_kg);
}

static void number(FILE *f, double v) {
  char text[TT_NUMFMT_SIZE];
  if (isnan(v)) {
    fputc(',', f);
  } else {
    fprintf(f, ",%s", tt_numfmt_double(text, v));
  }
}

typedef tt_status (*writer_fn)(FILE *f, const report *r);

typedef struct {
  writer_fn writer;
  const report *r;
} one_file;

static tt_status fill(FILE *f, const void *context) {
  const one_file *c = context;
  return c->writer(f, c->r);
}

static tt_status write_one(const char *folder, const char *file, writer_fn writer, const report *r,
                           tt_diag *diag) {
  const one_file context = {writer, r};
  return tt_atomic_write(folder, file, fill, &context, diag);
}

/* The maximized quantity gained per unit of the minimized one between
 * exported point i of the front and the one before it (NaN for the
 * first). */
static double marginal(const report *r, size_t i) {
  if (i == 0) return NAN;
  const tt_pareto_point *p = &r->result->points[r->result->front[i]];
  const tt_pareto_point *q = &r->result->points[r->result->front[i - 1]];
  const double dmin = tt_pareto_minimized(r->study, p) - tt_pareto_minimized(r->study, q);
  const double dmax = tt_pareto_maximized(r->study, p) - tt_pareto_maximized(r->study, q);
  return dmin != 0 ? dmax / dmin : (double)NAN;
}

static tt_status write_csv(FILE *f, const report *r) {
  const tt_design_spec *d = &r->point_design;
  fprintf(f, "point,%s,%s,%s_approx,gap,marginal", min_name(r), max_name(r), max_name(r));
  for (size_t k = 0; k < d->variable_count; ++k) fprintf(f, ",%s", tt_var_name(d->variables[k].kind));
  for (int c = 0; c < TT_CON_COUNT; ++c) {
    if (r->columns[c]) fprintf(f, ",%s", tt_constraint_quantity((tt_constraint_kind)c));
  }
  fprintf(f, ",energy_gain,feasible\n");
  for (size_t i = 0; i < r->result->front_count; ++i) {
    const tt_pareto_point *p = &r->result->points[r->result->front[i]];
    fprintf(f, "%zu", p->index + 1);
    number(f, tt_pareto_minimized(r->study, p));
    number(f, tt_pareto_maximized(r->study, p));
    number(f, approx_max(r, p));
    number(f, p->optimum.gap);
    number(f, marginal(r, i));
    for (size_t k = 0; k < d->variable_count; ++k) number(f, p->optimum.x[k]);
    for (int c = 0; c < TT_CON_COUNT; ++c) {
      if (r->columns[c]) number(f, tt_design_constraint_value((tt_constraint_kind)c, &p->optimum.exact));
    }
    number(f, energy_gain(r, p));
    fprintf(f, ",%s\n", tt_design_point_feasible(&p->optimum) ? "true" : "false");
  }
  return TT_OK;
}

static tt_status write_rejected(FILE *f, const report *r) {
  fprintf(f, "point,sweep_limit,%s,%s,status,reason\n", min_name(r), max_name(r));
  for (size_t i = 0; i < r->result->count; ++i) {
    const tt_pareto_point *p = &r->result->points[i];
    if (p->exported) continue;
    fprintf(f, "%zu", p->index + 1);
    number(f, p->limit);
    number(f, p->done ? tt_pareto_minimized(r->study, p) : (double)NAN);
    number(f, p->done ? tt_pareto_maximized(r->study, p) : (double)NAN);
    fprintf(f, ",%s,\"%s\"\n", tt_run_status_name(p->run.status), p->rejection);
  }
  return TT_OK;
}

static tt_status write_markdown(FILE *f, const report *r) {
  const tt_problem *pr = r->problem;
  const tt_pareto_spec *s = &r->study->pareto;
  const tt_design_spec *d = &r->point_design;
  fprintf(f, "# Pareto front of %s: %s against %s\n\n", pr->name, max_name(r), min_name(r));
  const int sampled = tt_design_needs_sampling(d);
  char full_profile[192];
  snprintf(full_profile, sizeof full_profile,
           "every whole cell count within the bounds profiled (up to %d of them; beyond, a grid "
           "and the intervals that could hold a better count)",
           TT_PROFILE_FULL);
  /* a truth-steered sweep: its velocities are the truth model's */
  const tt_model_type *truth = tt_design_model(d, TT_ROLE_TRUTH);
  char steered_text[160] = "", truth_text[160] = "";
  const int truth_judged = tt_design_steered(d) &&
                           (s->maximize == TT_OBJECTIVE_CRITICAL_VELOCITY ||
                            s->maximize == TT_OBJECTIVE_ARRESTED_SNAP_ENERGY);
  if (tt_design_steered(d)) {
    snprintf(steered_text, sizeof steered_text,
             ", the velocity limits and objectives steered by and checked with the %s",
             truth->title);
  }
  snprintf(truth_text, sizeof truth_text, ", except %s: the %s's", max_name(r), truth->title);
  fprintf(f,
          "Epsilon-constraint sweep: %zu limits on %s from %.6g to %.6g; at each, %s is "
          "maximized over the design variables (the optimization job: %s, %s and %s "
          "refinement at the best counts on the approximate model, the optimum re-checked "
          "with the exact model%s%s), every other "
          "constraint of the design kept.  Values are the exact model's%s%s; `gap` is the "
          "approximate model's relative difference in %s%s.  %zu of %zu points are on the "
          "front; the others are in pareto-rejected.csv.\n\n",
          s->points, min_name(r), s->range_min, s->range_max, max_name(r),
          sampled ? "a grid of cell counts bisected around the best, every design on a common "
                    "sample of Weibull realisations"
                  : full_profile,
          tt_algorithm_name(d->algorithm), tt_algorithm_name(d->local_algorithm),
          sampled ? " and polished on a larger sample, then re-checked on the reliability "
                    "section's own samples"
                  : "",
          steered_text, sampled ? " (quantities under strength scatter: the re-check's)" : "",
          truth_judged ? truth_text : "", max_name(r),
          sampled ? " (for a quantity under scatter: the polish sample's estimate against the "
                    "re-check's)"
                  : "",
          r->result->front_count, r->result->count);
  /* every numeric column names its unit ("-": a ratio) */
  const char *min_unit = quantity_unit(min_name(r)), *max_unit = quantity_unit(max_name(r));
  char marginal_unit[32];
  snprintf(marginal_unit, sizeof marginal_unit, "%s/%s", max_unit, min_unit);
  fprintf(f, "| point |");
  header_cell(f, min_name(r), min_unit);
  header_cell(f, max_name(r), max_unit);
  fprintf(f, " gap [-] |");
  header_cell(f, "marginal", marginal_unit);
  for (size_t k = 0; k < d->variable_count; ++k) {
    const tt_var_kind kind = d->variables[k].kind;
    if (kind == TT_VAR_CELLS) {
      fprintf(f, " %s |", tt_var_name(kind)); /* a count */
    } else {
      header_cell(f, tt_var_name(kind), tt_var_unit(kind));
    }
  }
  fprintf(f, " energy gain [-] |\n|---:|---:|---:|---:|---:|");
  for (size_t k = 0; k < d->variable_count; ++k) fprintf(f, "---:|");
  fprintf(f, "---:|\n");
  for (size_t i = 0; i < r->result->front_count; ++i) {
    const tt_pareto_point *p = &r->result->points[r->result->front[i]];
    fprintf(f, "| %zu | %.6g | %.6g | %+.2e |", p->index + 1, tt_pareto_minimized(r->study, p),
            tt_pareto_maximized(r->study, p), p->optimum.gap);
    const double m = marginal(r, i);
    if (isnan(m)) fprintf(f, " |"); else fprintf(f, " %.6g |", m);
    for (size_t k = 0; k < d->variable_count; ++k) fprintf(f, " %.6g |", p->optimum.x[k]);
    const double gain = energy_gain(r, p);
    if (isnan(gain)) fprintf(f, " |\n"); else fprintf(f, " %.4g |\n", gain);
  }
  int rejected = 0;
  for (size_t i = 0; i < r->result->count; ++i) {
    const tt_pareto_point *p = &r->result->points[i];
    if (p->exported) continue;
    if (!rejected) {
      fprintf(f, "\n## Rejected points\n\n| point | limit [%s] | reason |\n|---:|---:|---|\n",
              min_unit);
    }
    rejected = 1;
    fprintf(f, "| %zu | %.6g | %s |\n", p->index + 1, p->limit, p->rejection);
  }
  fprintf(f, "\n`marginal` is the %s gained per unit of %s from the point before on the front; "
             "`gap` is relative, `energy gain` the energy to failure over the conventional "
             "tether's of the same mass (\"-\": no unit).\n",
          max_name(r), min_name(r));
  fprintf(f, "\nSeed %llu; tether %s; input SHA-256 `%s`.\n", (unsigned long long)d->seed,
          TT_VERSION, pr->sha256);
  return TT_OK;
}

static void write_point_yaml(tt_yaml_out *y, const report *r, const tt_pareto_point *p,
                             double marginal_value) {
  const tt_design_spec *d = &r->point_design;
  tt_yaml_out_uint(y, "point", p->index + 1);
  tt_yaml_out_double(y, "sweep_limit", p->limit);
  tt_yaml_out_string(y, "status", tt_run_status_name(p->run.status));
  if (p->done) {
    tt_yaml_out_double(y, min_name(r), tt_pareto_minimized(r->study, p));
    tt_yaml_out_double(y, max_name(r), tt_pareto_maximized(r->study, p));
    char key[64];
    snprintf(key, sizeof key, "%s_approx", max_name(r));
    tt_yaml_out_double(y, key, approx_max(r, p));
    tt_yaml_out_double(y, "gap", p->optimum.gap);
    if (!isnan(marginal_value)) tt_yaml_out_double(y, "marginal", marginal_value);
    tt_yaml_out_bool(y, "feasible", tt_design_point_feasible(&p->optimum));
    if (p->repaired_from) tt_yaml_out_uint(y, "design_of_point", p->repaired_from);
    const double gain = energy_gain(r, p);
    if (!isnan(gain)) tt_yaml_out_double(y, "energy_gain", gain);
    tt_yaml_out_begin_map(y, "variables");
    for (size_t k = 0; k < d->variable_count; ++k) {
      tt_yaml_out_double(y, tt_var_name(d->variables[k].kind), p->optimum.x[k]);
    }
    tt_yaml_out_end_map(y);
    tt_yaml_out_begin_map(y, "constraints");
    for (int c = 0; c < TT_CON_COUNT; ++c) {
      if (!d->enabled[c]) continue;
      /* one key per quantity (length_min and length_max share one) */
      int repeated = 0;
      for (int k = 0; k < c; ++k) {
        repeated |= d->enabled[k] && strcmp(tt_constraint_quantity((tt_constraint_kind)k),
                                            tt_constraint_quantity((tt_constraint_kind)c)) == 0;
      }
      if (repeated) continue;
      tt_yaml_out_double(y, tt_constraint_quantity((tt_constraint_kind)c),
                         tt_design_constraint_value((tt_constraint_kind)c, &p->optimum.exact));
    }
    tt_yaml_out_end_map(y);
    tt_provenance_write_run(y, &p->run);
  }
  if (!p->exported) tt_yaml_out_string(y, "rejected", p->rejection);
}

static tt_status write_yaml(FILE *f, const report *r) {
  const tt_problem *pr = r->problem;
  const tt_pareto_spec *s = &r->study->pareto;
  tt_yaml_out y;
  tt_yaml_out_start(&y, f);
  tt_yaml_out_string(&y, "name", pr->name);
  tt_yaml_out_string(&y, "status", r->result->interrupted ? "interrupted" : "complete");
  tt_yaml_out_begin_map(&y, "sweep");
  /* the pareto: section as the file gave it, by its rows (minimize,
   * maximize, points), then its range (a list, written here) */
  tt_key_rows_write(&y, tt_pareto_keys.rows, tt_pareto_keys.count, s);
  tt_yaml_out_begin_list(&y, "range");
  tt_yaml_out_list_double(&y, s->range_min);
  tt_yaml_out_list_double(&y, s->range_max);
  tt_yaml_out_end_list(&y);
  tt_yaml_out_string(&y, "replaces", tt_constraint_name(tt_sweep_constraint(s->minimize)));
  tt_yaml_out_end_map(&y);
  tt_yaml_out_uint(&y, "finished", r->result->finished);
  tt_yaml_out_uint(&y, "exported", r->result->front_count);
  tt_yaml_out_begin_map(&y, "front");
  for (size_t i = 0; i < r->result->front_count; ++i) {
    const tt_pareto_point *p = &r->result->points[r->result->front[i]];
    char key[32];
    snprintf(key, sizeof key, "%zu", i + 1);
    tt_yaml_out_begin_map(&y, key);
    write_point_yaml(&y, r, p, marginal(r, i));
    tt_yaml_out_end_map(&y);
  }
  tt_yaml_out_end_map(&y);
  tt_yaml_out_begin_map(&y, "rejected");
  for (size_t i = 0; i < r->result->count; ++i) {
    const tt_pareto_point *p = &r->result->points[i];
    if (p->exported) continue;
    char key[32];
    snprintf(key, sizeof key, "%zu", p->index + 1);
    tt_yaml_out_begin_map(&y, key);
    write_point_yaml(&y, r, p, (double)NAN);
    tt_yaml_out_end_map(&y);
  }
  tt_yaml_out_end_map(&y);
  tt_provenance_write(&y, &r->point_design, pr);
  return tt_yaml_out_finish(&y);
}

tt_status tt_pareto_write(const tt_problem *problem, const tt_study *study,
                          const tt_pareto_result *result,
                          const char *folder, tt_diag *diag) {
  report r;
  memset(&r, 0, sizeof r);
  r.problem = problem;
  r.study = study;
  r.result = result;
  tt_pareto_point_design(study, study->pareto.range_max, &r.point_design);
  choose_columns(&r);
  tt_status status = tt_make_directories(folder, diag);
  if (status != TT_OK ||
      (status = write_one(folder, "pareto.csv", write_csv, &r, diag)) != TT_OK ||
      (status = write_one(folder, "pareto-rejected.csv", write_rejected, &r, diag)) != TT_OK ||
      (status = write_one(folder, "pareto.md", write_markdown, &r, diag)) != TT_OK ||
      (status = write_one(folder, "pareto.yaml", write_yaml, &r, diag)) != TT_OK) {
    return status;
  }
  return TT_OK;
}

/* ---- what a review reads of a sweep: pareto.csv ---------------------------- */

/* Appends a row; 0 when memory runs out (the table is left as it was). */
static int pareto_append(tt_pareto_table *t, size_t *capacity, const tt_pareto_row *row) {
  if (t->row_count == *capacity) {
    const size_t grown = *capacity ? 2 * *capacity : 64;
    tt_pareto_row *bigger = realloc(t->rows, grown * sizeof *bigger);
    if (bigger == NULL) return 0;
    t->rows = bigger;
    *capacity = grown;
  }
  t->rows[t->row_count++] = *row;
  return 1;
}

/* Notes a point not on the front, swept at `limit`: the lowest such
 * limit, and the highest infeasible one below the table's lightest point
 * (the rows must be in). */
static void note_rejected(tt_pareto_table *t, double limit, int infeasible) {
  if (!isfinite(limit)) return;
  if (!(limit >= t->lowest_rejected_limit)) t->lowest_rejected_limit = limit;
  const double lightest = t->row_count > 0 ? t->rows[0].minimized : HUGE_VAL;
  if (infeasible && limit < lightest && !(limit <= t->infeasible_limit)) {
    t->infeasible_limit = limit;
  }
}

tt_status tt_pareto_table_of(const tt_study *study, const tt_pareto_result *result,
                             tt_pareto_table *out) {
  memset(out, 0, sizeof *out);
  report r;
  memset(&r, 0, sizeof r);
  r.study = study;
  r.result = result;
  tt_pareto_point_design(study, study->pareto.range_max, &r.point_design);
  snprintf(out->minimized, sizeof out->minimized, "%s", min_name(&r));
  snprintf(out->maximized, sizeof out->maximized, "%s", max_name(&r));
  size_t capacity = 0;
  for (size_t i = 0; i < result->front_count; ++i) {
    const tt_pareto_point *p = &result->points[result->front[i]];
    /* write_csv's columns; a point whose three values do not read back as
     * numbers (empty or infinite) is not in the table */
    const double m = marginal(&r, i);
    const tt_pareto_row row = {(double)(p->index + 1), tt_pareto_minimized(study, p),
                               tt_pareto_maximized(study, p), approx_max(&r, p),
                               isfinite(m) ? m : (double)NAN};
    if (!isfinite(row.minimized) || !isfinite(row.maximized) || !isfinite(row.maximized_approx)) {
      continue;
    }
    if (!pareto_append(out, &capacity, &row)) return TT_ERR_NOMEM;
  }
  const tt_constraint_kind swept = tt_sweep_constraint(study->pareto.minimize);
  out->file_limit = study->design.enabled[swept] ? study->design.limit[swept] : (double)NAN;
  out->infeasible_limit = out->lowest_rejected_limit = NAN;
  for (size_t i = 0; i < result->count; ++i) {
    const tt_pareto_point *p = &result->points[i];
    if (!p->exported) note_rejected(out, p->limit, p->run.status == TT_RUN_INFEASIBLE);
  }
  return TT_OK;
}

/* pareto-rejected.csv beside the pareto.csv at `path`, when there is
 * one: point, sweep_limit, <minimized>, <maximized>, status, reason. */
static tt_status read_rejected(const char *path, tt_pareto_table *out, tt_diag *diag) {
  const char *slash = strrchr(path, '/');
  const size_t dir = slash != NULL ? (size_t)(slash - path) + 1 : 0;
  char *rejected = malloc(dir + sizeof "pareto-rejected.csv");
  if (rejected == NULL) return tt_diag_set(diag, TT_ERR_NOMEM, path, 0, 0, "out of memory");
  memcpy(rejected, path, dir);
  memcpy(rejected + dir, "pareto-rejected.csv", sizeof "pareto-rejected.csv");
  FILE *f = fopen(rejected, "r");
  free(rejected);
  if (f == NULL) return TT_OK; /* nothing known below the front */
  char line[8192];
  int header = 1;
  while (fgets(line, sizeof line, f) != NULL) {
    char *fields[8];
    const size_t n = tt_csv_fields(line, fields, 8);
    double limit;
    if (header || n < 5 || sscanf(fields[1], "%lf", &limit) != 1) {
      header = 0;
      continue;
    }
    note_rejected(out, limit, strcmp(fields[4], tt_run_status_name(TT_RUN_INFEASIBLE)) == 0);
  }
  fclose(f);
  return TT_OK;
}

/* pareto.csv: point, <minimized>, <maximized>, <maximized>_approx, gap,
 * marginal, ...: the first four and the marginal (NaN where empty, the
 * first point). */
tt_status tt_pareto_table_read(const char *path, tt_pareto_table *out, tt_diag *diag) {
  memset(out, 0, sizeof *out);
  FILE *f = fopen(path, "r");
  if (f == NULL) return tt_diag_set(diag, TT_ERR_IO, path, 0, 0, "cannot read this Pareto table");
  char line[8192];
  size_t capacity = 0;
  int header = 1;
  tt_status status = TT_OK;
  while (fgets(line, sizeof line, f) != NULL) {
    char *fields[8];
    const size_t n = tt_csv_fields(line, fields, 8);
    if (header) {
      if (n < 6) {
        status = tt_diag_set(diag, TT_ERR_INVALID, path, 1, 1, "not a pareto.csv header");
        break;
      }
      snprintf(out->minimized, sizeof out->minimized, "%s", fields[1]);
      snprintf(out->maximized, sizeof out->maximized, "%s", fields[2]);
      header = 0;
      continue;
    }
    if (n < 6) continue;
    tt_pareto_row row;
    if (sscanf(fields[0], "%lf", &row.point) != 1 || sscanf(fields[1], "%lf", &row.minimized) != 1 ||
        sscanf(fields[2], "%lf", &row.maximized) != 1 ||
        sscanf(fields[3], "%lf", &row.maximized_approx) != 1) {
      continue;
    }
    if (sscanf(fields[5], "%lf", &row.marginal) != 1) row.marginal = NAN;
    if (!pareto_append(out, &capacity, &row)) {
      status = tt_diag_set(diag, TT_ERR_NOMEM, path, 0, 0, "out of memory");
      break;
    }
  }
  fclose(f);
  out->file_limit = out->infeasible_limit = out->lowest_rejected_limit = NAN;
  if (status == TT_OK) status = read_rejected(path, out, diag);
  return status;
}

void tt_pareto_table_release(tt_pareto_table *table) {
  free(table->rows);
  memset(table, 0, sizeof *table);
}
