/* optimize.c: the optimization job (method in optimize.h). */
#define _POSIX_C_SOURCE 200809L
#include "optimize.h"

#include <math.h>
#include <nlopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Number of slices of the multi-start polish (see tt_optimize_run). */
#define TT_SLICES 6

/* Everything the NLopt callbacks need. */
typedef struct {
  const tt_problem *problem;
  const tt_design_spec *spec;
  const tt_optimize_options *options;
  tt_optimize_result *result;
  nlopt_opt opt;            /* the running optimizer, for nlopt_force_stop */
  tt_model model;
  /* the optimizer's vector u maps onto the free variables: x[map[i]] */
  size_t free_count, map[TT_VAR_COUNT];
  double base_x[TT_VAR_COUNT]; /* values of the variables not being varied */
  int cells_fixed;          /* cells held at base_x during this stage */
  double objective_scale;   /* |objective| at the start */
  size_t constraint_count;
  tt_constraint_kind constraints[TT_CON_COUNT];
  /* the last evaluation, shared by the objective and constraint callbacks */
  double last_u[TT_VAR_COUNT];
  int have_last;
  double last_f, last_g[TT_CON_COUNT];
  /* bookkeeping */
  size_t capacity;
  int stopped, out_of_memory;
  double started_s, last_progress_s;
  const char *stage;
  double best_feasible, best_feasible_x[TT_VAR_COUNT];
  int have_feasible;
  double least_violation, least_violation_x[TT_VAR_COUNT];
  /* the global stage's best feasible point in each slice of one variable's
   * range (cells when free): the starts of the multi-start polish */
  int slicing;
  size_t slice_variable;
  int slice_have[TT_SLICES];
  double slice_value[TT_SLICES], slice_x[TT_SLICES][TT_VAR_COUNT];
} job;

static void to_physical(const job *j, const double *u, double *x) {
  memcpy(x, j->base_x, sizeof j->base_x);
  for (size_t i = 0; i < j->free_count; ++i) {
    const tt_variable *v = &j->spec->variables[j->map[i]];
    double value = v->min + u[i] * (v->max - v->min);
    if (value < v->min) value = v->min;
    if (value > v->max) value = v->max;
    x[j->map[i]] = value;
  }
}

static void to_normalised(const job *j, const double *x, double *u) {
  for (size_t i = 0; i < j->free_count; ++i) {
    const tt_variable *v = &j->spec->variables[j->map[i]];
    u[i] = v->max > v->min ? (x[j->map[i]] - v->min) / (v->max - v->min) : 0.0;
  }
}

static double worst_of(const job *j, const double *g) {
  double worst = -HUGE_VAL;
  for (size_t c = 0; c < j->constraint_count; ++c) worst = fmax(worst, g[c]);
  return worst;
}

/* Evaluates a design point by the job's model; fills metrics and scaled
 * constraint values; records it in the history.  Returns 0 when the model
 * failed (metrics unusable). */
static int evaluate(job *j, tt_model model, const double *x, tt_design_metrics *m, double *g) {
  tt_chain chain;
  double cells;
  const double t0 = now_s();
  tt_design_apply(j->problem, j->spec, x, &chain, &cells);
  tt_status status = model == TT_MODEL_APPROX
                         ? tt_design_evaluate_approx(j->problem, &chain, cells, m)
                         : tt_design_evaluate_exact(j->problem, &chain, m);
  const double spent = now_s() - t0;
  if (model == TT_MODEL_APPROX) j->result->approx_time_s += spent;
  else j->result->exact_time_s += spent;
  const int ok = status == TT_OK;
  /* a chain the model does not hold for still has meaningful constraints */
  const int informative = ok || status == TT_ERR_TAILORING;
  tt_optimize_result *r = j->result;
  r->evaluations += 1;
  if (model == TT_MODEL_APPROX) r->approx_evaluations += 1; else r->exact_evaluations += 1;
  if (!ok) r->failed_evaluations += 1;
  for (size_t c = 0; c < j->constraint_count; ++c) {
    const double value = informative ? tt_design_constraint(j->spec, j->constraints[c], m) : 1.0;
    g[c] = isfinite(value) ? value : 1.0;
  }
  if (r->history_count == j->capacity && !j->out_of_memory) {
    const size_t grown = j->capacity ? 2 * j->capacity : 1024;
    tt_evaluation_record *h = realloc(r->history, grown * sizeof *h);
    if (h == NULL) {
      j->out_of_memory = 1;
    } else {
      r->history = h;
      j->capacity = grown;
    }
  }
  if (r->history_count < j->capacity) {
    tt_evaluation_record *rec = &r->history[r->history_count++];
    rec->evaluation = r->evaluations;
    rec->model = model;
    memcpy(rec->x, x, sizeof rec->x);
    /* cells as evaluated: real in the approximate search, whole in the exact */
    for (size_t k = 0; k < j->spec->variable_count; ++k) {
      if (j->spec->variables[k].kind == TT_VAR_CELLS && model == TT_MODEL_EXACT) {
        rec->x[k] = (double)chain.cells;
      }
    }
    rec->objective = ok ? tt_design_objective_value(j->spec, m) : (double)NAN;
    for (int c = 0; c < TT_CON_COUNT; ++c) {
      rec->quantity[c] = ok ? tt_design_constraint_value((tt_constraint_kind)c, m) : (double)NAN;
    }
    rec->worst_violation = worst_of(j, g);
    rec->feasible = ok && rec->worst_violation <= 0;
    rec->failed = !ok;
  }
  return ok;
}

static void report_progress(job *j, double violation) {
  const tt_optimize_options *o = j->options;
  if (o == NULL || o->progress == NULL) return;
  const double t = now_s();
  if (t - j->last_progress_s < o->progress_interval_s) return;
  j->last_progress_s = t;
  tt_optimize_progress p;
  p.evaluations = j->result->evaluations;
  p.approx_evaluations = j->result->approx_evaluations;
  p.exact_evaluations = j->result->exact_evaluations;
  p.failed_evaluations = j->result->failed_evaluations;
  p.best_objective = j->have_feasible ? j->best_feasible : (double)NAN;
  p.worst_violation = violation;
  p.elapsed_s = t - j->started_s;
  p.stage = j->stage;
  o->progress(&p, o->progress_user);
}

/* The shared evaluation behind the NLopt callbacks, cached by u. */
static void evaluate_cached(job *j, const double *u) {
  if (j->have_last && memcmp(u, j->last_u, j->free_count * sizeof *u) == 0) return;
  double x[TT_VAR_COUNT];
  tt_design_metrics m;
  to_physical(j, u, x);
  const int ok = evaluate(j, j->model, x, &m, j->last_g);
  const double value = ok ? tt_design_objective_value(j->spec, &m) : (double)NAN;
  if (ok && isfinite(value)) {
    const double scaled = value / j->objective_scale;
    j->last_f = j->spec->objective == TT_OBJECTIVE_MASS ? scaled : -scaled;
  } else {
    j->last_f = 1e3;  /* penalty: far worse than any real design */
  }
  const double violation = worst_of(j, j->last_g);
  if (ok && violation <= 0 &&
      (!j->have_feasible || tt_design_better(j->spec, value, j->best_feasible))) {
    j->best_feasible = value;
    memcpy(j->best_feasible_x, x, sizeof x);
    j->have_feasible = 1;
  }
  if (ok && violation <= 0 && j->slicing) {
    const tt_variable *v = &j->spec->variables[j->slice_variable];
    const double span = v->max - v->min;
    double where = span > 0 ? (x[j->slice_variable] - v->min) / span : 0.0;
    int slice = (int)(where * TT_SLICES);
    if (slice >= TT_SLICES) slice = TT_SLICES - 1;
    if (slice < 0) slice = 0;
    if (!j->slice_have[slice] || tt_design_better(j->spec, value, j->slice_value[slice])) {
      j->slice_have[slice] = 1;
      j->slice_value[slice] = value;
      memcpy(j->slice_x[slice], x, sizeof x);
    }
  }
  if (ok && violation < j->least_violation) {
    j->least_violation = violation;
    memcpy(j->least_violation_x, x, sizeof x);
  }
  memcpy(j->last_u, u, j->free_count * sizeof *u);
  j->have_last = 1;
  report_progress(j, violation);
  if ((j->options && j->options->stop && *j->options->stop) || j->out_of_memory) {
    j->stopped = 1;
    nlopt_force_stop(j->opt);
  }
}

static double objective_callback(unsigned n, const double *u, double *gradient, void *data) {
  (void)n;
  (void)gradient;
  job *j = data;
  evaluate_cached(j, u);
  return j->last_f;
}

static void constraints_callback(unsigned m, double *result, unsigned n, const double *u,
                                 double *gradient, void *data) {
  (void)n;
  (void)gradient;
  job *j = data;
  evaluate_cached(j, u);
  for (unsigned c = 0; c < m; ++c) result[c] = j->last_g[c];
}

/* Sets which variables move in the next stage: all, or all but cells. */
static void choose_free(job *j, const double *x, int fix_cells) {
  j->free_count = 0;
  j->cells_fixed = fix_cells;
  memcpy(j->base_x, x, sizeof j->base_x);
  for (size_t k = 0; k < j->spec->variable_count; ++k) {
    const tt_variable *v = &j->spec->variables[k];
    if (v->max <= v->min) continue;
    if (fix_cells && v->kind == TT_VAR_CELLS) continue;
    j->map[j->free_count++] = k;
  }
  j->have_last = 0;
}

/* Runs one NLopt stage from x (physical) with `budget` evaluations; x is
 * replaced by the best point NLopt returns.  Writes NLopt's stop reason. */
static void run_stage(job *j, const char *algorithm_name, size_t budget, double *x,
                      char *stop_reason, size_t stop_size, const char *stage) {
  j->stage = stage;
  if (j->stopped) {
    snprintf(stop_reason, stop_size, "skipped (interrupted)");
    return;
  }
  if (j->free_count == 0 || budget == 0) {
    double g[TT_CON_COUNT];
    tt_design_metrics m;
    evaluate(j, j->model, x, &m, g);
    snprintf(stop_reason, stop_size, "nothing to vary");
    return;
  }
  const nlopt_algorithm algorithm = nlopt_algorithm_from_string(algorithm_name);
  nlopt_opt opt = nlopt_create(algorithm, (unsigned)j->free_count);
  if (opt == NULL) {
    snprintf(stop_reason, stop_size, "could not create %s", algorithm_name);
    return;
  }
  double lower[TT_VAR_COUNT], upper[TT_VAR_COUNT], u[TT_VAR_COUNT], tolerances[TT_CON_COUNT];
  for (size_t i = 0; i < j->free_count; ++i) {
    lower[i] = 0.0;
    upper[i] = 1.0;
  }
  for (size_t c = 0; c < j->constraint_count; ++c) tolerances[c] = 1e-9;
  nlopt_set_lower_bounds(opt, lower);
  nlopt_set_upper_bounds(opt, upper);
  nlopt_set_min_objective(opt, objective_callback, j);
  nlopt_add_inequality_mconstraint(opt, (unsigned)j->constraint_count, constraints_callback, j,
                                   tolerances);
  nlopt_set_maxeval(opt, (int)(budget > 2000000000u ? 2000000000u : budget));
  nlopt_set_xtol_rel(opt, j->spec->relative_tolerance);
  nlopt_set_ftol_rel(opt, j->spec->relative_tolerance * 1e-2);
  to_normalised(j, x, u);
  j->opt = opt;
  j->have_last = 0;
  nlopt_srand((unsigned long)j->spec->seed);
  double best = 0;
  const nlopt_result status = nlopt_optimize(opt, u, &best);
  snprintf(stop_reason, stop_size, "%s", j->stopped ? "FORCED_STOP (interrupted)"
                                                     : nlopt_result_to_string(status));
  /* NLopt returns its best point; a feasible best seen in the callbacks wins. */
  to_physical(j, u, x);
  j->opt = NULL;
  nlopt_destroy(opt);
}

/* A local polish: COBYLA restarted from its own result (a fresh trust
 * region) while that still improves the best feasible objective by more
 * than the relative tolerance, at most four runs within `budget`. */
static void polish(job *j, const char *algorithm_name, size_t budget, double *x, char *stop_reason,
                   size_t stop_size, const char *stage) {
  const size_t before_total = j->result->evaluations;
  double previous = NAN;
  for (int run = 0; run < 4 && !j->stopped; ++run) {
    const size_t used = j->result->evaluations - before_total;
    if (used >= budget) break;
    run_stage(j, algorithm_name, budget - used, x, stop_reason, stop_size, stage);
    if (j->have_feasible) memcpy(x, j->best_feasible_x, TT_VAR_COUNT * sizeof *x);
    if (!j->have_feasible) break;
    const double best = j->best_feasible;
    if (!isnan(previous) && fabs(best - previous) <= j->spec->relative_tolerance * fabs(previous)) {
      break;
    }
    previous = best;
    choose_free(j, x, j->cells_fixed);
  }
}

/* Both models' view of a point. */
static void assess(job *j, const double *x, tt_design_point *p) {
  double g[TT_CON_COUNT];
  memcpy(p->x, x, sizeof p->x);
  double cells;
  tt_design_apply(j->problem, j->spec, x, &p->chain, &cells);
  /* evaluate the approximate model at the whole cell count */
  double xi[TT_VAR_COUNT];
  memcpy(xi, x, sizeof xi);
  for (size_t k = 0; k < j->spec->variable_count; ++k) {
    if (j->spec->variables[k].kind == TT_VAR_CELLS) xi[k] = (double)p->chain.cells;
  }
  memcpy(p->x, xi, sizeof p->x);
  p->approx_ok = evaluate(j, TT_MODEL_APPROX, xi, &p->approx, g);
  p->approx_violation = p->approx_ok ? worst_of(j, g) : 1.0;
  p->exact_ok = evaluate(j, TT_MODEL_EXACT, xi, &p->exact, g);
  p->exact_violation = p->exact_ok ? worst_of(j, g) : 1.0;
  if (p->approx_ok && p->exact_ok) {
    const double a = tt_design_objective_value(j->spec, &p->approx);
    const double e = tt_design_objective_value(j->spec, &p->exact);
    p->gap = e != 0 ? (a - e) / fabs(e) : (a == 0 ? 0 : HUGE_VAL);
  } else {
    p->gap = HUGE_VAL;
  }
}

int tt_design_point_feasible(const tt_design_point *point) {
  return point->exact_ok && point->exact_violation <= 0;
}

/* 1 when a is a better final design than b by the exact model. */
static int exact_better(const job *j, const tt_design_point *a, const tt_design_point *b) {
  const int fa = tt_design_point_feasible(a), fb = tt_design_point_feasible(b);
  if (fa != fb) return fa;
  if (!fa) return a->exact_violation < b->exact_violation;
  return tt_design_better(j->spec, tt_design_objective_value(j->spec, &a->exact),
                          tt_design_objective_value(j->spec, &b->exact));
}

static size_t share(size_t total, double fraction) {
  const double v = floor((double)total * fraction);
  return v < 1 ? 1 : (size_t)v;
}

tt_status tt_optimize_run(const tt_problem *problem, const tt_optimize_options *options,
                          tt_optimize_result *result, tt_diag *diag) {
  memset(result, 0, sizeof *result);
  const tt_design_spec *spec = &problem->design;
  if (!spec->present || spec->variable_count == 0) {
    return tt_diag_set(diag, TT_ERR_INVALID, problem->path, 0, 0,
                       "the problem has no design: section to optimize");
  }
  job j;
  memset(&j, 0, sizeof j);
  j.problem = problem;
  j.spec = spec;
  j.options = options;
  j.result = result;
  j.model = TT_MODEL_APPROX;
  j.started_s = now_s();
  j.last_progress_s = j.started_s;
  j.least_violation = HUGE_VAL;
  for (int c = 0; c < TT_CON_COUNT; ++c) {
    if (spec->enabled[c]) j.constraints[j.constraint_count++] = (tt_constraint_kind)c;
  }

  /* the start */
  double x[TT_VAR_COUNT] = {0};
  tt_design_start(problem, spec, x);
  j.objective_scale = 1.0;
  j.stage = "start";
  assess(&j, x, &result->start);
  if (result->start.approx_ok) {
    const double v = fabs(tt_design_objective_value(spec, &result->start.approx));
    if (v > 0 && isfinite(v)) j.objective_scale = v;
  }

  const size_t total = (size_t)spec->max_evaluations;
  const int has_local = strcmp(spec->local_algorithm, "none") != 0;
  const char *local = has_local ? spec->local_algorithm : spec->algorithm;
  int cells_free = 0;
  for (size_t k = 0; k < spec->variable_count; ++k) {
    if (spec->variables[k].kind == TT_VAR_CELLS && spec->variables[k].max > spec->variables[k].min) {
      cells_free = 1;
    }
  }

  /* 1-2: continuous search with the approximate model.  The global stage
   * also keeps its best feasible point in each of TT_SLICES slices of the
   * cells range (or of the first variable's): long chains have several
   * valleys along the cell count, so the polish starts from each of those
   * as well as from the overall best, and keeps the best result. */
  choose_free(&j, x, 0);
  j.slicing = 1;
  j.slice_variable = 0;
  for (size_t k = 0; k < spec->variable_count; ++k) {
    if (spec->variables[k].kind == TT_VAR_CELLS) j.slice_variable = k;
  }
  run_stage(&j, spec->algorithm, share(total, has_local ? 0.5 : 0.7), x, result->global_stop,
            sizeof result->global_stop, "global");
  j.slicing = 0;
  if (j.have_feasible) memcpy(x, j.best_feasible_x, sizeof x);
  else if (isfinite(j.least_violation)) memcpy(x, j.least_violation_x, sizeof x);
  if (has_local) {
    double starts[TT_SLICES + 1][TT_VAR_COUNT];
    int count = 0;
    memcpy(starts[count++], x, sizeof x);
    for (int sl = 0; sl < TT_SLICES; ++sl) {
      if (j.slice_have[sl] && memcmp(j.slice_x[sl], x, sizeof x) != 0) {
        memcpy(starts[count++], j.slice_x[sl], sizeof x);
      }
    }
    const size_t budget = share(total, 0.2) / (size_t)count;
    int have = 0;
    double best_value = 0, best_x[TT_VAR_COUNT];
    memcpy(best_x, x, sizeof x);
    for (int k = 0; k < count && !j.stopped; ++k) {
      double xs[TT_VAR_COUNT];
      memcpy(xs, starts[k], sizeof xs);
      choose_free(&j, xs, 0);
      j.have_feasible = 0;
      j.least_violation = HUGE_VAL;
      polish(&j, local, budget > 0 ? budget : 1, xs, result->local_stop,
             sizeof result->local_stop, "local");
      if (j.have_feasible && (!have || tt_design_better(spec, j.best_feasible, best_value))) {
        have = 1;
        best_value = j.best_feasible;
        memcpy(best_x, j.best_feasible_x, sizeof best_x);
      }
    }
    memcpy(x, best_x, sizeof x);
  } else {
    snprintf(result->local_stop, sizeof result->local_stop, "none");
  }

  /* 3: integer settling, decided by the exact model */
  size_t cells_index = spec->variable_count;
  for (size_t k = 0; k < spec->variable_count; ++k) {
    if (spec->variables[k].kind == TT_VAR_CELLS) cells_index = k;
  }
  tt_design_point best;
  memset(&best, 0, sizeof best);
  int have_best = 0;
  if (cells_free) {
    const tt_variable *v = &spec->variables[cells_index];
    const double n_star = x[cells_index];
    double candidates[2] = {floor(n_star), ceil(n_star)};
    for (int c = 0; c < 2; ++c) {
      if (candidates[c] < v->min) candidates[c] = v->min;
      if (candidates[c] > v->max) candidates[c] = v->max;
    }
    const int count = candidates[0] == candidates[1] ? 1 : 2;
    for (int c = 0; c < count; ++c) {
      double xc[TT_VAR_COUNT];
      memcpy(xc, x, sizeof xc);
      xc[cells_index] = candidates[c];
      choose_free(&j, xc, 1);
      j.have_feasible = 0;
      j.least_violation = HUGE_VAL;
      polish(&j, local, has_local ? share(total, 0.1) : 0, xc, result->integer_stop,
             sizeof result->integer_stop, "integer");
      if (j.have_feasible) memcpy(xc, j.best_feasible_x, sizeof xc);
      xc[cells_index] = candidates[c];
      tt_design_point p;
      assess(&j, xc, &p);
      if (!have_best || exact_better(&j, &p, &best)) {
        best = p;
        have_best = 1;
      }
    }
  } else {
    snprintf(result->integer_stop, sizeof result->integer_stop, "cells fixed");
    assess(&j, x, &best);
  }
  result->approx_optimum = best;
  result->optimum = best;

  /* 4: the exact re-check, and an exact polish when it fails */
  const int recheck_failed = !tt_design_point_feasible(&best) ||
                             !(fabs(best.gap) <= spec->recheck_tolerance);
  if (recheck_failed && !j.stopped) {
    double xe[TT_VAR_COUNT];
    memcpy(xe, best.x, sizeof xe);
    choose_free(&j, xe, 1);
    j.model = TT_MODEL_EXACT;
    j.have_feasible = 0;
    j.least_violation = HUGE_VAL;
    size_t budget = share(total, 0.1);
    if (budget < 200) budget = 200;
    polish(&j, has_local ? local : "LN_COBYLA", budget, xe, result->exact_stop,
           sizeof result->exact_stop, "exact polish");
    if (j.have_feasible) memcpy(xe, j.best_feasible_x, sizeof xe);
    else if (isfinite(j.least_violation)) memcpy(xe, j.least_violation_x, sizeof xe);
    j.model = TT_MODEL_APPROX;
    tt_design_point polished;
    assess(&j, xe, &polished);
    result->exact_polished = 1;
    if (exact_better(&j, &polished, &best)) result->optimum = polished;
  } else {
    snprintf(result->exact_stop, sizeof result->exact_stop,
             j.stopped ? "skipped (interrupted)" : "not needed");
  }

  result->status = j.stopped ? "interrupted"
                   : tt_design_point_feasible(&result->optimum) ? "optimized"
                                                                 : "infeasible";
  result->run_time_s = now_s() - j.started_s;
  if (j.out_of_memory) {
    return tt_diag_set(diag, TT_ERR_NOMEM, problem->path, 0, 0,
                       "out of memory recording the evaluation history");
  }
  return TT_OK;
}

void tt_optimize_result_release(tt_optimize_result *result) {
  free(result->history);
  result->history = NULL;
  result->history_count = 0;
}
