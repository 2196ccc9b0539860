/* optimize_job.c: the optimization job's stage driver: the common sample
 * of a sampled goal, the evaluation of a design (counted, recorded), the
 * NLopt callbacks, one NLopt stage and a local polish, the assessment of a
 * design point as job evaluations (optimize_job.h). */
#define _POSIX_C_SOURCE 200809L
#include "optimize_job.h"

#include <math.h>
#include <nlopt.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

double tt_opt_now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---- the common sample ------------------------------------------------------- */

int tt_opt_threads(const tt_opt_job *j) {
  return j->options != NULL && j->options->threads > 0 ? j->options->threads : 1;
}

/* The size of the sample in use at `cells` cells. */
size_t tt_opt_sample_size(const tt_opt_job *j, size_t cells) {
  const tt_reliability_spec *r = &j->spec->reliability;
  return j->samples.polishing ? tt_sample_polish_size(r, cells) : tt_sample_search_size(r, cells);
}

/* The sample in use at `cells` cells, from the cache or drawn, with the
 * scratch grown to its size. */
static const tt_sample_set *sample_set(tt_opt_job *j, size_t cells) {
  const size_t size = tt_opt_sample_size(j, cells);
  if (size > j->samples.scratch_size) {
    double *e = realloc(j->samples.energies, size * sizeof *e);
    if (e != NULL) j->samples.energies = e;
    double *v = realloc(j->samples.velocities, size * sizeof *v);
    if (v != NULL) j->samples.velocities = v;
    if (e == NULL || v == NULL) {
      j->out_of_memory = 1;
      return NULL;
    }
    j->samples.scratch_size = size;
  }
  size_t slot = 0;
  for (size_t k = 0; k < TT_SAMPLE_CACHE; ++k) {
    if (j->samples.sets[k].samples == size && j->samples.sets[k].cells == cells &&
        j->samples.sets[k].seed == j->samples.seed) {
      j->samples.used[k] = ++j->samples.clock;
      return &j->samples.sets[k];
    }
    if (j->samples.used[k] < j->samples.used[slot]) slot = k;
  }
  tt_sample_set_release(&j->samples.sets[slot]);
  const tt_reliability_spec *r = &j->spec->reliability;
  if (tt_sample_set_create(&j->samples.sets[slot], cells, size, r, j->samples.seed) != TT_OK) {
    j->out_of_memory = 1;
    return NULL;
  }
  j->samples.used[slot] = ++j->samples.clock;
  return &j->samples.sets[slot];
}

/* The sampled quantities of `chain` on the common sample of its count.
 * Returns 0 when they could not be computed. */
int tt_opt_sample_design(tt_opt_job *j, const tt_chain *chain, tt_design_metrics *m) {
  const tt_sample_set *set = sample_set(j, chain->cells);
  tt_sample_summary summary;
  if (set == NULL) return 0;
  const tt_status status =
      tt_sample_set_evaluate(set, chain, &j->problem->system, &j->spec->reliability,
                             tt_opt_threads(j), j->samples.energies, j->samples.velocities, &summary);
  if (status != TT_OK) {
    if (status == TT_ERR_NOMEM) j->out_of_memory = 1;
    return 0;
  }
  m->energy_quantile_J = summary.energy_quantile_J;
  m->critical_velocity_quantile_mps = summary.critical_velocity_quantile_mps;
  m->arrest_probability = summary.arrest_probability;
  return 1;
}

void tt_opt_samples_release(tt_opt_job *j) {
  for (size_t k = 0; k < TT_SAMPLE_CACHE; ++k) tt_sample_set_release(&j->samples.sets[k]);
  free(j->samples.energies);
  free(j->samples.velocities);
  j->samples.energies = j->samples.velocities = NULL;
}

/* ---- variables and evaluation ------------------------------------------------ */

static void to_physical(const tt_opt_job *j, const double *u, double *x) {
  memcpy(x, j->vars.base_x, sizeof j->vars.base_x);
  for (size_t i = 0; i < j->vars.free_count; ++i) {
    const size_t k = j->vars.map[i];
    double value = j->vars.lower[k] + u[i] * (j->vars.upper[k] - j->vars.lower[k]);
    if (value < j->vars.lower[k]) value = j->vars.lower[k];
    if (value > j->vars.upper[k]) value = j->vars.upper[k];
    x[k] = value;
  }
}

static void to_normalised(const tt_opt_job *j, const double *x, double *u) {
  for (size_t i = 0; i < j->vars.free_count; ++i) {
    const size_t k = j->vars.map[i];
    const double span = j->vars.upper[k] - j->vars.lower[k];
    double value = span > 0 ? (x[k] - j->vars.lower[k]) / span : 0.0;
    u[i] = value < 0 ? 0 : value > 1 ? 1 : value;
  }
}

void tt_opt_reset_bounds(tt_opt_job *j) {
  for (size_t k = 0; k < j->spec->variable_count; ++k) {
    j->vars.lower[k] = j->spec->variables[k].min;
    j->vars.upper[k] = j->spec->variables[k].max;
  }
}

/* The worst constraint value less its allowance: <= 0 when feasible. */
double tt_opt_violation(const tt_opt_job *j, const double *g) {
  double worst = -HUGE_VAL;
  for (size_t c = 0; c < j->constraint_count; ++c) {
    worst = fmax(worst, tt_design_excess(j->spec, j->constraints[c], g[c]));
  }
  return worst;
}

double tt_opt_goal_value(const tt_opt_job *j, const tt_design_metrics *m) {
  return j->goal.quantity == TT_CON_COUNT ? tt_design_objective_value(j->spec, m)
                                          : tt_design_constraint_value(j->goal.quantity, m);
}

int tt_opt_goal_better(const tt_opt_job *j, double a, double b) {
  return j->goal.minimize ? a < b : a > b;
}

static void record(tt_opt_job *j, const tt_model_type *model, const double *x, const tt_chain *chain, int ok,
                   const tt_design_metrics *m, const double *g) {
  tt_optimize_result *r = j->result;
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
  if (r->history_count >= j->capacity) return;
  tt_evaluation_record *rec = &r->history[r->history_count++];
  rec->evaluation = r->run.evaluations;
  rec->model = model;
  memcpy(rec->x, x, sizeof rec->x);
  /* cells as evaluated: real in a relaxation, whole in the exact model */
  if (j->vars.cells_index < j->spec->variable_count && !model->real_cells) {
    rec->x[j->vars.cells_index] = (double)chain->cells;
  }
  rec->objective = ok ? tt_design_objective_value(j->spec, m) : (double)NAN;
  for (int c = 0; c < TT_CON_COUNT; ++c) {
    rec->quantity[c] = ok ? tt_design_constraint_value((tt_constraint_kind)c, m) : (double)NAN;
  }
  rec->worst_violation = tt_opt_violation(j, g);
  rec->feasible = ok && rec->worst_violation <= 0;
  rec->failed = !ok;
}

/* Evaluates a design point by `model`; fills metrics and the scaled
 * constraint values g (in the order of j->constraints); counts it and, out
 * of the profile scan, records it.  Returns 0 when the model failed
 * (metrics unusable). */
int tt_opt_evaluate(tt_opt_job *j, const tt_model_type *model, const double *x, tt_design_metrics *m,
                    double *g) {
  tt_chain chain;
  double cells;
  const double t0 = tt_opt_now_s();
  tt_design_apply(j->problem, j->spec, x, &chain, &cells);
  tt_status status = tt_design_evaluate_for(j->problem, j->spec, model, &chain, cells, m);
  if ((status == TT_OK || status == TT_ERR_TAILORING) && j->sampling && !tt_opt_sample_design(j, &chain, m)) {
    status = j->out_of_memory ? TT_ERR_NOMEM : TT_ERR_NONFINITE;
  }
  /* memory running out is no property of the design: it stops the job
   * (stop_requested), which then fails, instead of counting as a design
   * the model failed on */
  if (status == TT_ERR_NOMEM) j->out_of_memory = 1;
  const double spent = tt_opt_now_s() - t0;
  tt_optimize_result *r = j->result;
  const int search = model->real_cells;
  if (search) r->approx_time_s += spent;
  else r->exact_time_s += spent;
  const int ok = status == TT_OK;
  /* a chain the model does not hold for still has meaningful constraints */
  const int informative = ok || status == TT_ERR_TAILORING;
  r->run.evaluations += 1;
  if (search) r->run.approx_evaluations += 1; else r->run.exact_evaluations += 1;
  if (!ok) r->run.failed_evaluations += 1;
  if (!j->recording) {
    r->profile_evaluations += 1;
    if (!ok) r->profile_failed += 1;
  }
  for (size_t c = 0; c < j->constraint_count; ++c) {
    const double value = informative ? tt_design_constraint(j->spec, j->constraints[c], m) : 1.0;
    g[c] = isfinite(value) ? value : 1.0;
  }
  if (j->recording) record(j, model, x, &chain, ok, m, g);
  return ok;
}

static void report_progress(tt_opt_job *j, double violation) {
  const tt_optimize_options *o = j->options;
  if (o == NULL || o->progress == NULL) return;
  const double t = tt_opt_now_s();
  if (t - j->progress.last_s < o->progress_interval_s) return;
  j->progress.last_s = t;
  tt_optimize_progress p;
  p.evaluations = j->result->run.evaluations;
  p.approx_evaluations = j->result->run.approx_evaluations;
  p.exact_evaluations = j->result->run.exact_evaluations;
  p.failed_evaluations = j->result->run.failed_evaluations;
  p.best_objective = j->progress.have_overall ? j->progress.overall_best : (double)NAN;
  p.worst_violation = violation;
  p.elapsed_s = t - j->progress.started_s;
  p.stage = j->progress.stage;
  p.counts_done = j->progress.counts_done;
  p.counts_total = j->progress.counts_total;
  o->progress(&p, o->progress_user);
}

int tt_opt_stop_requested(const tt_opt_job *j) {
  return (j->options != NULL && j->options->stop != NULL && *j->options->stop) ||
         j->out_of_memory;
}

/* The shared evaluation behind the NLopt callbacks, cached by u. */
static void evaluate_cached(tt_opt_job *j, const double *u) {
  if (j->last.have && memcmp(u, j->last.u, j->vars.free_count * sizeof *u) == 0) return;
  double x[TT_VAR_COUNT];
  tt_design_metrics m;
  to_physical(j, u, x);
  const int ok = tt_opt_evaluate(j, j->model, x, &m, j->last.g);
  const double value = ok ? tt_opt_goal_value(j, &m) : (double)NAN;
  if (ok && isfinite(value)) {
    const double scaled = value / j->objective_scale;
    j->last.f = j->goal.minimize ? scaled : -scaled;
  } else {
    j->last.f = 1e3;  /* penalty: far worse than any real design */
  }
  const double violation = tt_opt_violation(j, j->last.g);
  if (ok && violation <= 0 && (!j->best.have_feasible || tt_opt_goal_better(j, value, j->best.value))) {
    j->best.value = value;
    memcpy(j->best.x, x, sizeof x);
    j->best.m = m;
    j->best.have_feasible = 1;
    if (!j->progress.have_overall || tt_opt_goal_better(j, value, j->progress.overall_best)) {
      j->progress.overall_best = value;
      j->progress.have_overall = 1;
    }
  }
  if (ok && violation < j->best.least_violation) {
    j->best.least_violation = violation;
    memcpy(j->best.least_x, x, sizeof x);
    j->best.least_m = m;
  }
  memcpy(j->last.u, u, j->vars.free_count * sizeof *u);
  j->last.have = 1;
  report_progress(j, violation);
  if (tt_opt_stop_requested(j)) {
    j->stopped = 1;
    nlopt_force_stop(j->opt);
  }
}

static double objective_callback(unsigned n, const double *u, double *gradient, void *data) {
  (void)n;
  (void)gradient;
  tt_opt_job *j = data;
  evaluate_cached(j, u);
  return j->last.f;
}

static void constraints_callback(unsigned m, double *result, unsigned n, const double *u,
                                 double *gradient, void *data) {
  (void)n;
  (void)gradient;
  tt_opt_job *j = data;
  evaluate_cached(j, u);
  for (unsigned c = 0; c < m; ++c) result[c] = j->last.g[c];
}

/* Sets which variables move in the next stage (all, or all but cells) and
 * the values of the others. */
void tt_opt_choose_free(tt_opt_job *j, const double *x, int fix_cells) {
  j->vars.free_count = 0;
  memcpy(j->vars.base_x, x, sizeof j->vars.base_x);
  for (size_t k = 0; k < j->spec->variable_count; ++k) {
    if (j->vars.upper[k] <= j->vars.lower[k]) continue;
    if (fix_cells && k == j->vars.cells_index) continue;
    j->vars.map[j->vars.free_count++] = k;
  }
  j->last.have = 0;
}

void tt_opt_stage_reset(tt_opt_job *j) {
  j->best.have_feasible = 0;
  j->best.least_violation = HUGE_VAL;
}

/* The stage's best point: the best feasible one, else the least violating
 * one.  Returns 0 when no evaluation succeeded. */
int tt_opt_stage_best(const tt_opt_job *j, double *x, tt_design_metrics *m) {
  if (j->best.have_feasible) {
    memcpy(x, j->best.x, sizeof j->best.x);
    if (m != NULL) *m = j->best.m;
    return 1;
  }
  if (isfinite(j->best.least_violation)) {
    memcpy(x, j->best.least_x, sizeof j->best.least_x);
    if (m != NULL) *m = j->best.least_m;
    return 1;
  }
  return 0;
}

/* Runs one NLopt stage from x (physical) with `budget` evaluations and
 * initial step `step` in normalised units (0: NLopt's default); x is
 * replaced by the point NLopt returns.  Writes NLopt's stop reason. */
void tt_opt_run_stage(tt_opt_job *j, tt_algorithm algorithm_id, size_t budget, double *x,
                      double step, tt_stop *stop) {
  if (j->stopped) {
    *stop = TT_STOP_SKIPPED;
    return;
  }
  if (j->vars.free_count == 0 || budget == 0) {
    double u[TT_VAR_COUNT] = {0};
    evaluate_cached(j, u);
    *stop = TT_STOP_NOTHING_TO_VARY;
    return;
  }
  const int algorithm = tt_algorithm_nlopt(algorithm_id); /* -1: none */
  nlopt_opt opt =
      algorithm < 0 ? NULL : nlopt_create((nlopt_algorithm)algorithm, (unsigned)j->vars.free_count);
  if (opt == NULL) {
    /* a known algorithm that cannot be created: NLopt ran out of memory */
    if (algorithm >= 0) j->out_of_memory = j->stopped = 1;
    *stop = algorithm < 0 ? TT_STOP_NO_ALGORITHM : TT_STOP_SKIPPED;
    return;
  }
  double lower[TT_VAR_COUNT], upper[TT_VAR_COUNT], u[TT_VAR_COUNT], tolerances[TT_CON_COUNT];
  for (size_t i = 0; i < j->vars.free_count; ++i) {
    lower[i] = 0.0;
    upper[i] = 1.0;
  }
  for (size_t c = 0; c < j->constraint_count; ++c) tolerances[c] = 1e-9;
  /* every setting is checked: one that NLopt could not store (out of
   * memory) would leave a different problem, such as one without its
   * constraints, to be solved without a word */
  nlopt_result set = nlopt_set_lower_bounds(opt, lower);
  if (set == NLOPT_SUCCESS) set = nlopt_set_upper_bounds(opt, upper);
  if (set == NLOPT_SUCCESS) set = nlopt_set_min_objective(opt, objective_callback, j);
  if (set == NLOPT_SUCCESS) {
    set = nlopt_add_inequality_mconstraint(opt, (unsigned)j->constraint_count, constraints_callback,
                                           j, tolerances);
  }
  if (set == NLOPT_SUCCESS) set = nlopt_set_maxeval(opt, (int)(budget > 2000000000u ? 2000000000u : budget));
  if (set == NLOPT_SUCCESS) set = nlopt_set_xtol_rel(opt, j->spec->relative_tolerance);
  if (set == NLOPT_SUCCESS) set = nlopt_set_ftol_rel(opt, j->spec->relative_tolerance * 1e-2);
  if (set == NLOPT_SUCCESS && step > 0) set = nlopt_set_initial_step1(opt, step);
  if (set != NLOPT_SUCCESS) {
    /* out of memory stops the job; anything else is this stage's failure,
     * recorded as NLopt's reason */
    if (set == NLOPT_OUT_OF_MEMORY) j->out_of_memory = j->stopped = 1;
    *stop = set == NLOPT_OUT_OF_MEMORY ? TT_STOP_SKIPPED : (tt_stop)set;
    nlopt_destroy(opt);
    return;
  }
  to_normalised(j, x, u);
  j->opt = opt;
  j->last.have = 0;
  nlopt_srand((unsigned long)j->spec->seed);
  double best = 0;
  const nlopt_result status = nlopt_optimize(opt, u, &best);
  if (status == NLOPT_OUT_OF_MEMORY) j->out_of_memory = j->stopped = 1;
  *stop = j->stopped ? TT_STOP_INTERRUPTED : (tt_stop)status;
  to_physical(j, u, x);
  j->opt = NULL;
  nlopt_destroy(opt);
}

/* The algorithm of a local polish: the section's local one, LN_COBYLA
 * when it names none. */
tt_algorithm tt_opt_polish_algorithm(const tt_design_spec *spec) {
  return spec->local_algorithm != TT_ALGORITHM_NONE ? spec->local_algorithm
                                                    : TT_ALGORITHM_LN_COBYLA;
}

/* A local polish from x: the local algorithm restarted from its own best
 * point (a fresh trust region) while that still improves the stage's best
 * feasible value by more than the relative tolerance, at most four runs
 * within `budget`.  The stage's best is left in the job. */
void tt_opt_polish(tt_opt_job *j, tt_algorithm algorithm, size_t budget, const double *x0,
                   tt_stop *stop) {
  const size_t before_total = j->result->run.evaluations;
  double x[TT_VAR_COUNT];
  memcpy(x, x0, sizeof x);
  double previous = NAN;
  for (int run = 0; run < 4 && !j->stopped; ++run) {
    const size_t used = j->result->run.evaluations - before_total;
    if (used >= budget) break;
    tt_opt_choose_free(j, x, 1);
    tt_opt_run_stage(j, algorithm, budget - used, x, 0.0, stop);
    if (!j->best.have_feasible) break;
    memcpy(x, j->best.x, sizeof x);
    const double best = j->best.value;
    if (!isnan(previous) && fabs(best - previous) <= j->spec->relative_tolerance * fabs(previous)) {
      break;
    }
    previous = best;
  }
}

/* ---- design points ----------------------------------------------------------- */

static int evaluate_counted(void *user, const tt_model_type *model, const double *x,
                            tt_design_metrics *m, double *violation) {
  tt_opt_job *j = user;
  double g[TT_CON_COUNT];
  if (!tt_opt_evaluate(j, model, x, m, g)) return 0;
  *violation = tt_opt_violation(j, g);
  return 1;
}

/* Both models' view of a point, counted and recorded as job evaluations. */
void tt_opt_assess(tt_opt_job *j, const double *x, tt_design_point *p) {
  tt_design_point_assess_with(j->problem, j->spec, x, evaluate_counted, j, p);
}

/* 1 when a is better than b: feasible before infeasible, then the goal,
 * then the smaller violation. */
int tt_opt_better_by(const tt_opt_job *j, int a_ok, double a_violation, double a_value,
                     int b_ok, double b_violation, double b_value) {
  if (a_ok != b_ok) return a_ok;
  if (!a_ok) return 0;
  const int fa = a_violation <= 0, fb = b_violation <= 0;
  if (fa != fb) return fa;
  if (!fa) return a_violation < b_violation;
  return tt_opt_goal_better(j, a_value, b_value);
}

int tt_opt_exact_better(const tt_opt_job *j, const tt_design_point *a, const tt_design_point *b) {
  return tt_opt_better_by(j, a->exact_ok, a->exact_violation, tt_opt_goal_value(j, &a->exact),
                          b->exact_ok, b->exact_violation, tt_opt_goal_value(j, &b->exact));
}

size_t tt_opt_share(size_t total, double fraction) {
  const double v = floor((double)total * fraction);
  return v < 1 ? 1 : (size_t)v;
}
