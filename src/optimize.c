/* optimize.c: the optimization job (method in optimize.h). */
#define _POSIX_C_SOURCE 200809L
#include "optimize.h"

#include <math.h>
#include <nlopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "lumped.h"
#include "sampling.h"

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* What a job optimizes: the design section's objective, or (to find what
 * would make an infeasible problem feasible) one constraint's quantity. */
typedef struct {
  tt_constraint_kind quantity; /* TT_CON_COUNT: the spec's objective */
  int minimize;
} goal;

/* Everything the NLopt callbacks need. */
typedef struct {
  const tt_problem *problem;
  const tt_design_spec *spec;
  const tt_optimize_options *options;
  tt_optimize_result *result;
  goal goal;
  nlopt_opt opt;            /* the running optimizer, for nlopt_force_stop */
  const tt_model_type *model; /* the model of the running stage */
  /* the optimizer's vector u in [0, 1] maps onto the free variables:
   * x[map[i]] = lower + u (upper - lower) */
  size_t free_count, map[TT_VAR_COUNT];
  double lower[TT_VAR_COUNT], upper[TT_VAR_COUNT];
  double base_x[TT_VAR_COUNT]; /* values of the variables not being varied */
  size_t cells_index;       /* index of cells in x; variable_count when not a variable */
  double objective_scale;   /* |goal| at the centre of the box */
  size_t constraint_count;
  tt_constraint_kind constraints[TT_CON_COUNT];
  /* the last evaluation, shared by the objective and constraint callbacks */
  double last_u[TT_VAR_COUNT];
  int have_last;
  double last_f, last_g[TT_CON_COUNT];
  /* bookkeeping */
  size_t capacity;
  int recording;            /* 0 during the profile scan: not in the history */
  int stopped, out_of_memory;
  double started_s, last_progress_s;
  const char *stage;
  size_t counts_done, counts_total;
  double overall_best;      /* best feasible goal value of the whole job */
  int have_overall;
  /* the best of the current stage */
  int have_feasible;
  double best_value, best_x[TT_VAR_COUNT];
  tt_design_metrics best_m;
  double least_violation, least_x[TT_VAR_COUNT];
  tt_design_metrics least_m;
  /* a sampled goal: the common sample of every count visited (a small
   * cache: a set is a pure function of its count, so what the cache holds
   * changes the time, never the answer) */
  int sampling;
  int polishing;            /* the polish sample is in use, else the search's */
  uint64_t sample_seed;     /* the stream seed of both */
  tt_sample_set sets[TT_SAMPLE_CACHE];
  size_t set_used[TT_SAMPLE_CACHE], set_clock;
  double *energies, *velocities; /* [scratch_size] scratch */
  size_t scratch_size;
} job;

/* ---- the common sample -------------------------------------------------------- */

static int threads_of(const job *j) {
  return j->options != NULL && j->options->threads > 0 ? j->options->threads : 1;
}

/* The size of the sample in use at `cells` cells. */
static size_t sample_size(const job *j, size_t cells) {
  const tt_reliability_spec *r = &j->spec->reliability;
  return j->polishing ? tt_sample_polish_size(r, cells) : tt_sample_search_size(r, cells);
}

/* The sample in use at `cells` cells, from the cache or drawn, with the
 * scratch grown to its size. */
static const tt_sample_set *sample_set(job *j, size_t cells) {
  const size_t size = sample_size(j, cells);
  if (size > j->scratch_size) {
    double *e = realloc(j->energies, size * sizeof *e);
    if (e != NULL) j->energies = e;
    double *v = realloc(j->velocities, size * sizeof *v);
    if (v != NULL) j->velocities = v;
    if (e == NULL || v == NULL) {
      j->out_of_memory = 1;
      return NULL;
    }
    j->scratch_size = size;
  }
  size_t slot = 0;
  for (size_t k = 0; k < TT_SAMPLE_CACHE; ++k) {
    if (j->sets[k].samples == size && j->sets[k].cells == cells &&
        j->sets[k].seed == j->sample_seed) {
      j->set_used[k] = ++j->set_clock;
      return &j->sets[k];
    }
    if (j->set_used[k] < j->set_used[slot]) slot = k;
  }
  tt_sample_set_release(&j->sets[slot]);
  const tt_reliability_spec *r = &j->spec->reliability;
  if (tt_sample_set_create(&j->sets[slot], cells, size, r, j->sample_seed) != TT_OK) {
    j->out_of_memory = 1;
    return NULL;
  }
  j->set_used[slot] = ++j->set_clock;
  return &j->sets[slot];
}

/* The sampled quantities of `chain` on the common sample of its count.
 * Returns 0 when they could not be computed. */
static int sample_design(job *j, const tt_chain *chain, tt_design_metrics *m) {
  const tt_sample_set *set = sample_set(j, chain->cells);
  tt_sample_summary summary;
  if (set == NULL) return 0;
  const tt_status status = tt_sample_set_evaluate(set, chain, &j->problem->system, &j->spec->reliability,
                                                  threads_of(j), j->energies, j->velocities, &summary);
  if (status != TT_OK) {
    if (status == TT_ERR_NOMEM) j->out_of_memory = 1;
    return 0;
  }
  m->energy_quantile_J = summary.energy_quantile_J;
  m->critical_velocity_quantile_mps = summary.critical_velocity_quantile_mps;
  m->arrest_probability = summary.arrest_probability;
  return 1;
}

static void sampling_release(job *j) {
  for (size_t k = 0; k < TT_SAMPLE_CACHE; ++k) tt_sample_set_release(&j->sets[k]);
  free(j->energies);
  free(j->velocities);
  j->energies = j->velocities = NULL;
}

/* ---- variables and evaluation ---------------------------------------------- */

static void to_physical(const job *j, const double *u, double *x) {
  memcpy(x, j->base_x, sizeof j->base_x);
  for (size_t i = 0; i < j->free_count; ++i) {
    const size_t k = j->map[i];
    double value = j->lower[k] + u[i] * (j->upper[k] - j->lower[k]);
    if (value < j->lower[k]) value = j->lower[k];
    if (value > j->upper[k]) value = j->upper[k];
    x[k] = value;
  }
}

static void to_normalised(const job *j, const double *x, double *u) {
  for (size_t i = 0; i < j->free_count; ++i) {
    const size_t k = j->map[i];
    const double span = j->upper[k] - j->lower[k];
    double value = span > 0 ? (x[k] - j->lower[k]) / span : 0.0;
    u[i] = value < 0 ? 0 : value > 1 ? 1 : value;
  }
}

static void reset_bounds(job *j) {
  for (size_t k = 0; k < j->spec->variable_count; ++k) {
    j->lower[k] = j->spec->variables[k].min;
    j->upper[k] = j->spec->variables[k].max;
  }
}

/* The worst constraint value less its allowance: <= 0 when feasible. */
static double violation_of(const job *j, const double *g) {
  double worst = -HUGE_VAL;
  for (size_t c = 0; c < j->constraint_count; ++c) {
    worst = fmax(worst, tt_design_excess(j->spec, j->constraints[c], g[c]));
  }
  return worst;
}

static double goal_value(const job *j, const tt_design_metrics *m) {
  return j->goal.quantity == TT_CON_COUNT ? tt_design_objective_value(j->spec, m)
                                          : tt_design_constraint_value(j->goal.quantity, m);
}

static int goal_better(const job *j, double a, double b) {
  return j->goal.minimize ? a < b : a > b;
}

static void record(job *j, const tt_model_type *model, const double *x, const tt_chain *chain, int ok,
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
  if (j->cells_index < j->spec->variable_count && !model->real_cells) {
    rec->x[j->cells_index] = (double)chain->cells;
  }
  rec->objective = ok ? tt_design_objective_value(j->spec, m) : (double)NAN;
  for (int c = 0; c < TT_CON_COUNT; ++c) {
    rec->quantity[c] = ok ? tt_design_constraint_value((tt_constraint_kind)c, m) : (double)NAN;
  }
  rec->worst_violation = violation_of(j, g);
  rec->feasible = ok && rec->worst_violation <= 0;
  rec->failed = !ok;
}

/* Evaluates a design point by `model`; fills metrics and the scaled
 * constraint values g (in the order of j->constraints); counts it and, out
 * of the profile scan, records it.  Returns 0 when the model failed
 * (metrics unusable). */
static int evaluate(job *j, const tt_model_type *model, const double *x, tt_design_metrics *m, double *g) {
  tt_chain chain;
  double cells;
  const double t0 = now_s();
  tt_design_apply(j->problem, j->spec, x, &chain, &cells);
  tt_status status = tt_design_evaluate_for(j->problem, j->spec, model, &chain, cells, m);
  if ((status == TT_OK || status == TT_ERR_TAILORING) && j->sampling && !sample_design(j, &chain, m)) {
    status = j->out_of_memory ? TT_ERR_NOMEM : TT_ERR_NONFINITE;
  }
  /* memory running out is no property of the design: it stops the job
   * (stop_requested), which then fails, instead of counting as a design
   * the model failed on */
  if (status == TT_ERR_NOMEM) j->out_of_memory = 1;
  const double spent = now_s() - t0;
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

static void report_progress(job *j, double violation) {
  const tt_optimize_options *o = j->options;
  if (o == NULL || o->progress == NULL) return;
  const double t = now_s();
  if (t - j->last_progress_s < o->progress_interval_s) return;
  j->last_progress_s = t;
  tt_optimize_progress p;
  p.evaluations = j->result->run.evaluations;
  p.approx_evaluations = j->result->run.approx_evaluations;
  p.exact_evaluations = j->result->run.exact_evaluations;
  p.failed_evaluations = j->result->run.failed_evaluations;
  p.best_objective = j->have_overall ? j->overall_best : (double)NAN;
  p.worst_violation = violation;
  p.elapsed_s = t - j->started_s;
  p.stage = j->stage;
  p.counts_done = j->counts_done;
  p.counts_total = j->counts_total;
  o->progress(&p, o->progress_user);
}

static int stop_requested(const job *j) {
  return (j->options != NULL && j->options->stop != NULL && *j->options->stop) ||
         j->out_of_memory;
}

/* The shared evaluation behind the NLopt callbacks, cached by u. */
static void evaluate_cached(job *j, const double *u) {
  if (j->have_last && memcmp(u, j->last_u, j->free_count * sizeof *u) == 0) return;
  double x[TT_VAR_COUNT];
  tt_design_metrics m;
  to_physical(j, u, x);
  const int ok = evaluate(j, j->model, x, &m, j->last_g);
  const double value = ok ? goal_value(j, &m) : (double)NAN;
  if (ok && isfinite(value)) {
    const double scaled = value / j->objective_scale;
    j->last_f = j->goal.minimize ? scaled : -scaled;
  } else {
    j->last_f = 1e3;  /* penalty: far worse than any real design */
  }
  const double violation = violation_of(j, j->last_g);
  if (ok && violation <= 0 && (!j->have_feasible || goal_better(j, value, j->best_value))) {
    j->best_value = value;
    memcpy(j->best_x, x, sizeof x);
    j->best_m = m;
    j->have_feasible = 1;
    if (!j->have_overall || goal_better(j, value, j->overall_best)) {
      j->overall_best = value;
      j->have_overall = 1;
    }
  }
  if (ok && violation < j->least_violation) {
    j->least_violation = violation;
    memcpy(j->least_x, x, sizeof x);
    j->least_m = m;
  }
  memcpy(j->last_u, u, j->free_count * sizeof *u);
  j->have_last = 1;
  report_progress(j, violation);
  if (stop_requested(j)) {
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

/* Sets which variables move in the next stage (all, or all but cells) and
 * the values of the others. */
static void choose_free(job *j, const double *x, int fix_cells) {
  j->free_count = 0;
  memcpy(j->base_x, x, sizeof j->base_x);
  for (size_t k = 0; k < j->spec->variable_count; ++k) {
    if (j->upper[k] <= j->lower[k]) continue;
    if (fix_cells && k == j->cells_index) continue;
    j->map[j->free_count++] = k;
  }
  j->have_last = 0;
}

static void stage_reset(job *j) {
  j->have_feasible = 0;
  j->least_violation = HUGE_VAL;
}

/* The stage's best point: the best feasible one, else the least violating
 * one.  Returns 0 when no evaluation succeeded. */
static int stage_best(const job *j, double *x, tt_design_metrics *m) {
  if (j->have_feasible) {
    memcpy(x, j->best_x, sizeof j->best_x);
    if (m != NULL) *m = j->best_m;
    return 1;
  }
  if (isfinite(j->least_violation)) {
    memcpy(x, j->least_x, sizeof j->least_x);
    if (m != NULL) *m = j->least_m;
    return 1;
  }
  return 0;
}

/* Runs one NLopt stage from x (physical) with `budget` evaluations and
 * initial step `step` in normalised units (0: NLopt's default); x is
 * replaced by the point NLopt returns.  Writes NLopt's stop reason. */
static void run_stage(job *j, tt_algorithm algorithm_id, size_t budget, double *x, double step,
                      tt_stop *stop) {
  if (j->stopped) {
    *stop = TT_STOP_SKIPPED;
    return;
  }
  if (j->free_count == 0 || budget == 0) {
    double u[TT_VAR_COUNT] = {0};
    evaluate_cached(j, u);
    *stop = TT_STOP_NOTHING_TO_VARY;
    return;
  }
  const int algorithm = tt_algorithm_nlopt(algorithm_id); /* -1: none */
  nlopt_opt opt = algorithm < 0 ? NULL : nlopt_create((nlopt_algorithm)algorithm, (unsigned)j->free_count);
  if (opt == NULL) {
    /* a known algorithm that cannot be created: NLopt ran out of memory */
    if (algorithm >= 0) j->out_of_memory = j->stopped = 1;
    *stop = algorithm < 0 ? TT_STOP_NO_ALGORITHM : TT_STOP_SKIPPED;
    return;
  }
  double lower[TT_VAR_COUNT], upper[TT_VAR_COUNT], u[TT_VAR_COUNT], tolerances[TT_CON_COUNT];
  for (size_t i = 0; i < j->free_count; ++i) {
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
  j->have_last = 0;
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
static tt_algorithm polish_algorithm(const tt_design_spec *spec) {
  return spec->local_algorithm != TT_ALGORITHM_NONE ? spec->local_algorithm
                                                    : TT_ALGORITHM_LN_COBYLA;
}

/* A local polish from x: the local algorithm restarted from its own best
 * point (a fresh trust region) while that still improves the stage's best
 * feasible value by more than the relative tolerance, at most four runs
 * within `budget`.  The stage's best is left in the job. */
static void polish(job *j, tt_algorithm algorithm, size_t budget, const double *x0,
                   tt_stop *stop) {
  const size_t before_total = j->result->run.evaluations;
  double x[TT_VAR_COUNT];
  memcpy(x, x0, sizeof x);
  double previous = NAN;
  for (int run = 0; run < 4 && !j->stopped; ++run) {
    const size_t used = j->result->run.evaluations - before_total;
    if (used >= budget) break;
    choose_free(j, x, 1);
    run_stage(j, algorithm, budget - used, x, 0.0, stop);
    if (!j->have_feasible) break;
    memcpy(x, j->best_x, sizeof x);
    const double best = j->best_value;
    if (!isnan(previous) && fabs(best - previous) <= j->spec->relative_tolerance * fabs(previous)) {
      break;
    }
    previous = best;
  }
}

/* ---- design points ------------------------------------------------------------ */

static int evaluate_counted(void *user, const tt_model_type *model, const double *x,
                            tt_design_metrics *m, double *violation) {
  job *j = user;
  double g[TT_CON_COUNT];
  if (!evaluate(j, model, x, m, g)) return 0;
  *violation = violation_of(j, g);
  return 1;
}

/* Both models' view of a point, counted and recorded as job evaluations. */
static void assess(job *j, const double *x, tt_design_point *p) {
  tt_design_point_assess_with(j->problem, j->spec, x, evaluate_counted, j, p);
}

/* 1 when a is better than b: feasible before infeasible, then the goal,
 * then the smaller violation. */
static int better_by(const job *j, int a_ok, double a_violation, double a_value, int b_ok,
                     double b_violation, double b_value) {
  if (a_ok != b_ok) return a_ok;
  if (!a_ok) return 0;
  const int fa = a_violation <= 0, fb = b_violation <= 0;
  if (fa != fb) return fa;
  if (!fa) return a_violation < b_violation;
  return goal_better(j, a_value, b_value);
}

static int exact_better(const job *j, const tt_design_point *a, const tt_design_point *b) {
  return better_by(j, a->exact_ok, a->exact_violation, goal_value(j, &a->exact), b->exact_ok,
                   b->exact_violation, goal_value(j, &b->exact));
}

/* ---- the profile ---------------------------------------------------------------- */

typedef struct {
  tt_profile_entry *entries;
  size_t count, capacity;
} profile;

static double entry_approx_value(const job *j, const tt_profile_entry *e) {
  return goal_value(j, &e->approx);
}

/* Whether candidate c improves on entry e by the approximate model (by
 * more than a relative 1e-12 when both are feasible). */
static int approx_improves(const job *j, const tt_profile_entry *c, const tt_profile_entry *e) {
  if (!better_by(j, c->approx_ok, c->approx_violation, entry_approx_value(j, c), e->approx_ok,
                 e->approx_violation, entry_approx_value(j, e))) {
    return 0;
  }
  if (c->approx_violation <= 0 && e->approx_violation <= 0) {
    const double a = entry_approx_value(j, c), b = entry_approx_value(j, e);
    return fabs(a - b) > 1e-12 * fabs(b);
  }
  return 1;
}

/* The ranking of the candidates: by the exact model where both were
 * evaluated by it, else by the approximate model. */
static int entry_better(const job *j, const tt_profile_entry *a, const tt_profile_entry *b) {
  if (a->exact_evaluated && b->exact_evaluated) {
    if (better_by(j, a->exact_ok, a->exact_violation, goal_value(j, &a->exact), b->exact_ok,
                  b->exact_violation, goal_value(j, &b->exact))) {
      return 1;
    }
    if (better_by(j, b->exact_ok, b->exact_violation, goal_value(j, &b->exact), a->exact_ok,
                  a->exact_violation, goal_value(j, &a->exact))) {
      return 0;
    }
  }
  return better_by(j, a->approx_ok, a->approx_violation, entry_approx_value(j, a), b->approx_ok,
                   b->approx_violation, entry_approx_value(j, b));
}

/* The local optimization at one whole cell count from x0 (physical), by
 * the approximate model; the best point found goes into `out`.  Returns 0
 * when no evaluation succeeded. */
static int solve_count(job *j, size_t cells, const double *x0, double step, tt_profile_entry *out) {
  double x[TT_VAR_COUNT];
  memcpy(x, x0, sizeof x);
  if (j->cells_index < j->spec->variable_count) x[j->cells_index] = (double)cells;
  choose_free(j, x, 1);
  stage_reset(j);
  tt_stop stop;
  const size_t budget = 60 * (j->free_count + 2);
  run_stage(j, polish_algorithm(j->spec), budget, x, step, &stop);
  memset(out, 0, sizeof *out);
  out->cells = cells;
  if (!stage_best(j, out->x, &out->approx)) return 0;
  if (j->cells_index < j->spec->variable_count) out->x[j->cells_index] = (double)cells;
  out->approx_ok = 1;
  out->approx_violation = j->have_feasible ? tt_design_violation(j->spec, &out->approx)
                                           : j->least_violation;
  if (j->have_feasible && out->approx_violation > 0) out->approx_violation = 0;
  return 1;
}

/* Solves count `cells` from x0 and keeps the result in *e when it
 * improves on it (or *e is empty).  Returns 1 when it improved a filled
 * entry. */
static int solve_into(job *j, size_t cells, const double *x0, double step, tt_profile_entry *e) {
  tt_profile_entry c;
  if (!solve_count(j, cells, x0, step, &c)) return 0;
  const int was_filled = e->approx_ok;
  if (!was_filled || approx_improves(j, &c, e)) {
    *e = c;
    return was_filled;
  }
  return 0;
}

/* The k-th fixed start (k = 0: the centre of the box; then Halton points
 * in bases 2, 3, 5, ...), physical, cells left to the caller. */
static void fixed_start(const job *j, int k, double *x) {
  static const unsigned primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43};
  memcpy(x, j->base_x, sizeof j->base_x);
  size_t dim = 0;
  for (size_t v = 0; v < j->spec->variable_count; ++v) {
    if (v == j->cells_index || j->upper[v] <= j->lower[v]) continue;
    double u = 0.5;
    if (k > 0) {
      /* the radical inverse of k in the base of this dimension */
      const unsigned base = primes[dim % (sizeof primes / sizeof *primes)];
      double f = 1.0, r = 0.0;
      for (unsigned i = (unsigned)k; i > 0; i /= base) {
        f /= base;
        r += f * (double)(i % base);
      }
      u = r;
    }
    x[v] = j->lower[v] + u * (j->upper[v] - j->lower[v]);
    ++dim;
  }
}

static int profile_reserve(profile *p, size_t count) {
  if (count <= p->capacity) return 1;
  size_t grown = p->capacity ? p->capacity : 64;
  while (grown < count) grown *= 2;
  tt_profile_entry *e = realloc(p->entries, grown * sizeof *e);
  if (e == NULL) return 0;
  memset(e + p->capacity, 0, (grown - p->capacity) * sizeof *e);
  p->entries = e;
  p->capacity = grown;
  return 1;
}

/* Profiles the counts of p->entries[first .. first + n) (their cells set,
 * ascending): anchors from the fixed starts, then sweeps up and down with
 * warm starts until a sweep improves nothing.  Returns the sweeps run. */
static size_t profile_counts(job *j, profile *p, size_t first, size_t n) {
  tt_profile_entry *e = p->entries + first;
  const size_t anchors = n < TT_PROFILE_ANCHORS ? n : TT_PROFILE_ANCHORS;
  for (size_t a = 0; a < anchors && !j->stopped; ++a) {
    const size_t i = anchors > 1 ? (size_t)llround((double)a * (double)(n - 1) / (double)(anchors - 1)) : 0;
    for (int k = 0; k < TT_PROFILE_STARTS && !j->stopped; ++k) {
      double x[TT_VAR_COUNT];
      fixed_start(j, k, x);
      solve_into(j, e[i].cells, x, 0.0, &e[i]);
    }
    j->counts_done += 1;
  }
  size_t sweeps = 0;
  int improved = 1;
  for (int pass = 0; pass < 8 && !j->stopped && (pass < 2 || improved); ++pass) {
    improved = 0;
    ++sweeps;
    if (pass % 2 == 0) {
      for (size_t i = 1; i < n && !j->stopped; ++i) {
        if (!e[i - 1].approx_ok) continue;
        const int was = e[i].approx_ok;
        improved |= solve_into(j, e[i].cells, e[i - 1].x, 0.02, &e[i]);
        if (!was && e[i].approx_ok) j->counts_done += 1;
      }
    } else {
      for (size_t i = n - 1; i-- > 0 && !j->stopped;) {
        if (!e[i + 1].approx_ok) continue;
        const int was = e[i].approx_ok;
        improved |= solve_into(j, e[i].cells, e[i + 1].x, 0.02, &e[i]);
        if (!was && e[i].approx_ok) j->counts_done += 1;
      }
    }
  }
  return sweeps;
}

/* The relaxation of the grid interval [a, b] (cells real within it),
 * warm-started from both ends; its best point by the approximate model. */
static int relax_interval(job *j, const tt_profile_entry *a, const tt_profile_entry *b,
                          tt_profile_entry *out) {
  const size_t k = j->cells_index;
  j->lower[k] = (double)a->cells;
  j->upper[k] = (double)b->cells;
  int have = 0;
  const tt_profile_entry *ends[2] = {a, b};
  for (int s = 0; s < 2 && !j->stopped; ++s) {
    if (!ends[s]->approx_ok) continue;
    choose_free(j, ends[s]->x, 0);
    stage_reset(j);
    double x[TT_VAR_COUNT];
    memcpy(x, ends[s]->x, sizeof x);
    tt_stop stop;
    run_stage(j, TT_ALGORITHM_LN_COBYLA, 60 * (j->free_count + 2), x, 0.02, &stop);
    tt_profile_entry c;
    memset(&c, 0, sizeof c);
    if (!stage_best(j, c.x, &c.approx)) continue;
    c.approx_ok = 1;
    c.approx_violation = j->have_feasible ? fmin(0.0, tt_design_violation(j->spec, &c.approx))
                                          : j->least_violation;
    if (!have || approx_improves(j, &c, out)) *out = c;
    have = 1;
  }
  reset_bounds(j);
  return have;
}

static int compare_cells(const void *a, const void *b) {
  const tt_profile_entry *x = a, *y = b;
  return x->cells < y->cells ? -1 : x->cells > y->cells;
}

/* The whole profile over [nmin, nmax] (see optimize.h). */
static int build_profile(job *j, size_t nmin, size_t nmax, profile *p) {
  const size_t total = nmax - nmin + 1;
  j->result->profile_total = total;
  j->stage = "profile";
  if (total <= TT_PROFILE_FULL) {
    if (!profile_reserve(p, total)) return 0;
    for (size_t i = 0; i < total; ++i) p->entries[i].cells = nmin + i;
    p->count = total;
    j->counts_total = total;
    j->result->profile_sweeps = profile_counts(j, p, 0, total);
    return 1;
  }
  /* an even grid, then the intervals whose relaxation beats the best count */
  j->result->profile_bracketed = 1;
  const size_t grid = TT_PROFILE_FULL;
  if (!profile_reserve(p, grid)) return 0;
  for (size_t i = 0; i < grid; ++i) {
    p->entries[i].cells = nmin + (size_t)llround((double)i * (double)(total - 1) / (double)(grid - 1));
  }
  p->count = grid;
  j->counts_total = grid;
  j->result->profile_sweeps = profile_counts(j, p, 0, grid);
  size_t best = 0;
  for (size_t i = 1; i < grid; ++i) {
    if (approx_improves(j, &p->entries[i], &p->entries[best])) best = i;
  }
  /* the relaxed optimum of every interval */
  tt_profile_entry *relaxed = calloc(grid - 1, sizeof *relaxed);
  if (relaxed == NULL) return 0;
  for (size_t i = 0; i + 1 < grid && !j->stopped; ++i) {
    relax_interval(j, &p->entries[i], &p->entries[i + 1], &relaxed[i]);
  }
  /* scan the intervals that could hold a better count, best first */
  for (;;) {
    size_t pick = grid;
    for (size_t i = 0; i + 1 < grid; ++i) {
      if (!relaxed[i].approx_ok || p->entries[i + 1].cells - p->entries[i].cells < 2) continue;
      if (!approx_improves(j, &relaxed[i], &p->entries[best])) continue;
      if (pick == grid || approx_improves(j, &relaxed[i], &relaxed[pick])) pick = i;
    }
    if (pick == grid || j->stopped) break;
    relaxed[pick].approx_ok = 0; /* scanned */
    const size_t a = p->entries[pick].cells, b = p->entries[pick + 1].cells;
    const size_t inner = b - a - 1, at = p->count;
    if (!profile_reserve(p, at + inner)) {
      free(relaxed);
      return 0;
    }
    /* the scan of (a, b): warm starts from both ends */
    tt_profile_entry left = p->entries[pick], right = p->entries[pick + 1];
    for (size_t i = 0; i < inner; ++i) {
      memset(&p->entries[at + i], 0, sizeof p->entries[at + i]);
      p->entries[at + i].cells = a + 1 + i;
    }
    p->count = at + inner;
    j->counts_total += inner;
    for (size_t i = 0; i < inner && !j->stopped; ++i) {
      solve_into(j, a + 1 + i, i == 0 ? left.x : p->entries[at + i - 1].x, 0.02,
                 &p->entries[at + i]);
      j->counts_done += 1;
    }
    for (size_t i = inner; i-- > 0 && !j->stopped;) {
      solve_into(j, a + 1 + i, i + 1 == inner ? right.x : p->entries[at + i + 1].x, 0.02,
                 &p->entries[at + i]);
    }
    for (size_t i = at; i < p->count; ++i) {
      if (approx_improves(j, &p->entries[i], &p->entries[best])) best = i;
    }
  }
  free(relaxed);
  qsort(p->entries, p->count, sizeof *p->entries, compare_cells);
  return 1;
}

/* The profile of a sampled goal (see optimize.h): at most TT_SAMPLED_GRID
 * counts on an even grid, profiled as above, then the gaps either side of
 * the best count halved, warm-started from both ends, until the best
 * count's neighbours are the next whole counts. */
static int build_profile_sampled(job *j, size_t nmin, size_t nmax, profile *p) {
  const size_t total = nmax - nmin + 1;
  const size_t grid = total < TT_SAMPLED_GRID ? total : TT_SAMPLED_GRID;
  j->result->profile_total = total;
  j->result->profile_sampled = 1;
  j->stage = "profile";
  if (!profile_reserve(p, grid)) return 0;
  for (size_t i = 0; i < grid; ++i) {
    p->entries[i].cells =
        grid > 1 ? nmin + (size_t)llround((double)i * (double)(total - 1) / (double)(grid - 1))
                 : nmin;
  }
  p->count = grid;
  j->counts_total = grid;
  j->result->profile_sweeps = profile_counts(j, p, 0, grid);
  while (!j->stopped) {
    size_t best = 0;
    for (size_t i = 1; i < p->count; ++i) {
      if (approx_improves(j, &p->entries[i], &p->entries[best])) best = i;
    }
    if (!p->entries[best].approx_ok) break;
    /* the counts halfway to either neighbour, with the ends to start from */
    size_t mids[2], added = 0;
    double from[2][2][TT_VAR_COUNT];
    for (int side = 0; side < 2; ++side) {
      if ((side == 0 && best == 0) || (side == 1 && best + 1 == p->count)) continue;
      const tt_profile_entry *a = &p->entries[best], *b = &p->entries[side ? best + 1 : best - 1];
      const size_t gap = a->cells > b->cells ? a->cells - b->cells : b->cells - a->cells;
      if (gap < 2) continue;
      mids[added] = (a->cells + b->cells) / 2;
      memcpy(from[added][0], a->x, sizeof from[0][0]);
      memcpy(from[added][1], b->approx_ok ? b->x : a->x, sizeof from[0][0]);
      ++added;
    }
    if (added == 0) break;
    if (!profile_reserve(p, p->count + added)) return 0;
    for (size_t k = 0; k < added && !j->stopped; ++k) {
      tt_profile_entry *e = &p->entries[p->count++];
      memset(e, 0, sizeof *e);
      e->cells = mids[k];
      j->counts_total += 1;
      solve_into(j, mids[k], from[k][0], 0.02, e);
      solve_into(j, mids[k], from[k][1], 0.02, e);
      j->counts_done += 1;
    }
    qsort(p->entries, p->count, sizeof *p->entries, compare_cells);
  }
  return 1;
}

/* The exact model's view of the profile points (see optimize.h). */
static void profile_exact(job *j, profile *p) {
  double cost = 0;
  for (size_t i = 0; i < p->count; ++i) cost += (double)p->entries[i].cells;
  size_t *order = NULL;
  size_t chosen = p->count;
  if (cost > TT_PROFILE_EXACT_CELLS) {
    /* only the best TT_PROFILE_EXACT_TOP by the approximate model */
    order = malloc(p->count * sizeof *order);
    if (order == NULL) return;
    for (size_t i = 0; i < p->count; ++i) order[i] = i;
    chosen = p->count < TT_PROFILE_EXACT_TOP ? p->count : TT_PROFILE_EXACT_TOP;
    for (size_t a = 0; a < chosen; ++a) {
      size_t best = a;
      for (size_t b = a + 1; b < p->count; ++b) {
        if (approx_improves(j, &p->entries[order[b]], &p->entries[order[best]])) best = b;
      }
      const size_t t = order[a];
      order[a] = order[best];
      order[best] = t;
    }
  }
  for (size_t k = 0; k < chosen && !j->stopped; ++k) {
    tt_profile_entry *e = &p->entries[order != NULL ? order[k] : k];
    if (!e->approx_ok) continue;
    double g[TT_CON_COUNT];
    e->exact_evaluated = 1;
    e->exact_ok = evaluate(j, &tt_model_exact, e->x, &e->exact, g);
    e->exact_violation = e->exact_ok ? violation_of(j, g) : 1.0;
    if (stop_requested(j)) j->stopped = 1;
  }
  free(order);
}

/* The counts to refine: the best entry, then the best other local optima
 * of the profile (an entry no worse than either neighbour). */
static size_t pick_candidates(const job *j, const profile *p, size_t *out) {
  size_t n = 0;
  while (n < TT_CANDIDATES) {
    size_t pick = p->count;
    for (size_t i = 0; i < p->count; ++i) {
      const tt_profile_entry *e = &p->entries[i];
      if (!e->approx_ok) continue;
      int taken = 0;
      for (size_t k = 0; k < n; ++k) taken |= out[k] == i;
      if (taken) continue;
      if (n > 0) {
        const int left_better = i > 0 && p->entries[i - 1].approx_ok &&
                                entry_better(j, &p->entries[i - 1], e);
        const int right_better = i + 1 < p->count && p->entries[i + 1].approx_ok &&
                                 entry_better(j, &p->entries[i + 1], e);
        if (left_better || right_better) continue;
      }
      if (pick == p->count || entry_better(j, e, &p->entries[pick])) pick = i;
    }
    if (pick == p->count) break;
    out[n++] = pick;
  }
  return n;
}

/* ---- the job ---------------------------------------------------------------------- */

static size_t share(size_t total, double fraction) {
  const double v = floor((double)total * fraction);
  return v < 1 ? 1 : (size_t)v;
}

/* Refines the design of profile entry e at its count (global stage, then
 * the local polish from its result and from the entry); returns the best
 * design by the exact model in *point. */
static void refine(job *j, const tt_profile_entry *e, size_t global_budget, size_t local_budget,
                   tt_design_point *point) {
  const tt_design_spec *spec = j->spec;
  tt_optimize_result *r = j->result;
  const int has_local = spec->local_algorithm != TT_ALGORITHM_NONE;
  const int has_global = spec->algorithm != TT_ALGORITHM_LN_COBYLA || !has_local;
  double starts[2][TT_VAR_COUNT];
  int count = 0;
  memcpy(starts[count++], e->x, sizeof starts[0]);
  if (has_global) {
    j->stage = "global";
    double x[TT_VAR_COUNT];
    memcpy(x, e->x, sizeof x);
    choose_free(j, x, 1);
    stage_reset(j);
    run_stage(j, spec->algorithm, global_budget, x, 0.0, &r->run.stop[TT_STAGE_GLOBAL]);
    if (stage_best(j, x, NULL) && memcmp(x, e->x, sizeof x) != 0) memcpy(starts[count++], x, sizeof x);
  } else {
    r->run.stop[TT_STAGE_GLOBAL] = TT_STOP_NONE;
  }
  int have = 0;
  tt_design_point best;
  memset(&best, 0, sizeof best);
  for (int s = 0; s < count; ++s) {
    double x[TT_VAR_COUNT];
    memcpy(x, starts[s], sizeof x);
    if (has_local) {
      j->stage = "local";
      choose_free(j, x, 1);
      stage_reset(j);
      polish(j, spec->local_algorithm, local_budget / (size_t)count, x,
             &r->run.stop[TT_STAGE_LOCAL]);
      stage_best(j, x, NULL);
    } else {
      r->run.stop[TT_STAGE_LOCAL] = TT_STOP_NONE;
    }
    tt_design_point p;
    assess(j, x, &p);
    if (!have || exact_better(j, &p, &best)) best = p;
    have = 1;
  }
  *point = best;
}

/* The centre of the box (cells rounded), for the objective's scale. */
static void centre(const job *j, double *x) {
  for (size_t k = 0; k < j->spec->variable_count; ++k) {
    x[k] = 0.5 * (j->spec->variables[k].min + j->spec->variables[k].max);
    if (k == j->cells_index) x[k] = floor(x[k] + 0.5);
  }
}

static tt_status run_job(const tt_problem *problem, const tt_design_spec *spec, goal g,
                         const tt_optimize_options *options, int diagnose,
                         tt_optimize_result *result, tt_diag *diag);

/* For every violated constraint of the reported optimum: the job without
 * it, optimizing its quantity (the limit that would make the problem
 * feasible), and the constraints active there (what it conflicts with). */
static void diagnose_infeasible(job *j) {
  tt_optimize_result *r = j->result;
  const tt_design_spec *spec = j->spec;
  for (int c = 0; c < TT_CON_COUNT && !j->stopped; ++c) {
    if (!r->violated[c] || c == TT_CON_TAILORING) continue;
    const tt_constraint_kind kind = (tt_constraint_kind)c;
    tt_design_spec relaxed = *spec;
    relaxed.enabled[c] = 0;
    const goal sub = {kind, tt_constraint_upper(kind)};
    tt_optimize_options quiet = {j->options != NULL ? j->options->stop : NULL, NULL, NULL, 1.0,
                                 threads_of(j), 1, NULL};
    tt_optimize_result s;
    j->stage = "diagnosis";
    const tt_status status = run_job(j->problem, &relaxed, sub, &quiet, 0, &s, NULL);
    if (status == TT_ERR_NOMEM) j->out_of_memory = j->stopped = 1;
    r->run.evaluations += s.run.evaluations;
    r->diagnosis_evaluations += s.run.evaluations;
    r->run.approx_evaluations += s.run.approx_evaluations;
    r->run.exact_evaluations += s.run.exact_evaluations;
    r->run.failed_evaluations += s.run.failed_evaluations;
    r->approx_time_s += s.approx_time_s;
    r->exact_time_s += s.exact_time_s;
    if (status == TT_OK && s.run.status != TT_RUN_INTERRUPTED && s.optimum.exact_ok) {
      tt_relaxation *x = &r->relaxations[r->relaxation_count++];
      memset(x, 0, sizeof *x);
      x->constraint = kind;
      x->feasible = tt_design_point_feasible(&s.optimum);
      x->best_value = tt_design_constraint_value(kind, &s.optimum.exact);
      memcpy(x->x, s.optimum.x, sizeof x->x);
      x->cells = s.optimum.chain.cells;
      for (int k = 0; k < TT_CON_COUNT; ++k) {
        if (!relaxed.enabled[k]) continue;
        const double margin = -tt_design_constraint(&relaxed, (tt_constraint_kind)k,
                                                    &s.optimum.exact);
        x->conflicts[k] = margin <= TT_ACTIVE_MARGIN;
      }
    } else if (s.run.status == TT_RUN_INTERRUPTED) {
      j->stopped = 1;
    }
    tt_optimize_result_release(&s);
  }
}

/* ---- the re-check of a design for reliability --------------------------------------- */

/* The Monte Carlo of the section's samples on point p (what `tether
 * reliability` gives for it); its quantities replace the exact view's
 * sampled ones.  Returns 0 when it did not run to the end. */
static int recheck_point(job *j, tt_design_point *p, tt_reliability_result *out) {
  memset(out, 0, sizeof *out);
  if (!p->exact_ok) return 0;
  tt_problem copy = *j->problem;
  copy.chain = p->chain;
  tt_study study;
  tt_study_init(&study);
  study.design = *j->spec;
  study.reliability = j->spec->reliability;
  /* after a stop request the re-check still runs when it is short (at
   * most TT_RECHECK_AFTER_STOP cell-walks), so that even an interrupted
   * job reports its design by the re-check, never by the search's sample */
  const double work = (double)j->spec->reliability.samples * (double)p->chain.cells;
  if (j->stopped && work > TT_RECHECK_AFTER_STOP) return 0;
  const tt_reliability_options o = {j->stopped || j->options == NULL ? NULL : j->options->stop,
                                    threads_of(j), 0, j->options != NULL ? j->options->runner : NULL,
                                    NULL, 0, NULL, NULL};
  tt_diag diag;
  tt_diag_init(&diag);
  tt_status status = tt_reliability_run(&copy, &study, &o, out, &diag);
  if (status != TT_OK && o.runner != NULL) {
    /* the ranks could not (a file they cannot read, memory): the
     * re-check runs here alone, and the caller hears why */
    tt_sampling_check *c = &j->result->sampling;
    if (c->ranks_failed.code == TT_OK) c->ranks_failed = diag;
    tt_reliability_result_release(out);
    tt_reliability_options alone = o;
    alone.runner = NULL;
    tt_diag_init(&diag);
    status = tt_reliability_run(&copy, &study, &alone, out, &diag);
  }
  free(out->realisations);
  out->realisations = NULL;
  if (status != TT_OK || out->interrupted) {
    if (out->interrupted) j->stopped = 1;
    if (status == TT_ERR_NOMEM) j->out_of_memory = j->stopped = 1;
    return 0;
  }
  p->exact.energy_quantile_J = out->energy_to_failure.quantile;
  p->exact.critical_velocity_quantile_mps = out->critical_velocity.quantile;
  p->exact.arrest_probability = out->arrest.value;
  p->exact_violation = tt_design_violation(j->spec, &p->exact);
  p->gap = tt_design_point_gap(j->spec, p);
  return 1;
}

/* How far a sampled constraint's search value must move for its re-check
 * value to meet the limit: the ratio of the two (at least 1 + the
 * re-check's relative shortfall, at most 2 per round). */
static double backoff_factor(const job *j, tt_constraint_kind kind, const tt_design_metrics *search,
                             const tt_design_metrics *full) {
  const double s = tt_design_constraint_value(kind, search);
  const double f = tt_design_constraint_value(kind, full);
  const double shortfall = tt_design_constraint(j->spec, kind, full);
  double factor = f > 0 && s > 0 ? s / f : 2.0;
  if (factor < 1.0 + shortfall) factor = 1.0 + shortfall;
  if (!(factor <= 2.0)) factor = 2.0;
  return factor;
}

/* Step 3a (see optimize.h): the local polish of the optimum at its count on
 * the larger polish sample, whose estimate the re-check then tests. */
static void sampled_polish(job *j) {
  tt_optimize_result *r = j->result;
  tt_sampling_check *c = &r->sampling;
  const size_t cells = r->optimum.chain.cells;
  c->search_samples = tt_sample_search_size(&j->spec->reliability, cells);
  c->polish_samples = tt_sample_polish_size(&j->spec->reliability, cells);
  j->polishing = 1;
  tt_design_point start;
  assess(j, r->optimum.x, &start);
  r->optimum = start;
  if (c->polish_samples == c->search_samples || j->stopped) return;
  j->model = &tt_model_approx;
  j->stage = "sample polish";
  choose_free(j, start.x, 1);
  stage_reset(j);
  tt_stop stop;
  polish(j, polish_algorithm(j->spec), 60 * (j->free_count + 2), start.x,
         &stop);
  double x[TT_VAR_COUNT];
  if (!stage_best(j, x, NULL)) return;
  tt_design_point polished;
  assess(j, x, &polished);
  if (exact_better(j, &polished, &r->optimum)) r->optimum = polished;
}

/* Step 3b (see optimize.h): the optimum re-checked on the full sample and,
 * while that violates a sampled constraint, polished on the common sample
 * with that constraint's limit backed off. */
static void sampled_recheck(job *j) {
  tt_optimize_result *r = j->result;
  tt_sampling_check *c = &r->sampling;
  const tt_design_spec *spec = j->spec;
  for (int k = 0; k < TT_CON_COUNT; ++k) c->backoff[k] = 1.0;
  tt_design_point best = r->optimum;
  tt_reliability_result full;
  c->search = best.exact;
  if (c->search_samples == 0) {
    c->search_samples = tt_sample_search_size(&spec->reliability, best.chain.cells);
  }
  if (!recheck_point(j, &best, &full)) {
    /* no re-check: the sampled quantities are unknown, the design not
     * shown feasible */
    r->optimum.exact.energy_quantile_J = NAN;
    r->optimum.exact.critical_velocity_quantile_mps = NAN;
    r->optimum.exact.arrest_probability = NAN;
    if (r->optimum.exact_ok) r->optimum.exact_violation = fmax(r->optimum.exact_violation, 1.0);
    return;
  }
  r->optimum = best;
  c->recheck = full;
  c->recheck_ok = 1;
  tt_design_spec backed = *spec;
  for (size_t round = 0; round < TT_BACKOFF_ROUNDS && !j->stopped; ++round) {
    int violated = 0;
    for (int k = 0; k < TT_CON_COUNT; ++k) {
      const tt_constraint_kind kind = (tt_constraint_kind)k;
      if (!spec->enabled[k] || !tt_constraint_sampled(kind)) continue;
      if (tt_design_excess(spec, kind, tt_design_constraint(spec, kind, &r->optimum.exact)) <= 0) {
        continue;
      }
      violated = 1;
      c->backoff[k] *= backoff_factor(j, kind, &c->search, &r->optimum.exact);
      backed.limit[k] = spec->limit[k] * c->backoff[k];
      if (kind == TT_CON_ARREST_PROBABILITY_MIN && backed.limit[k] > 1.0) backed.limit[k] = 1.0;
    }
    if (!violated) break;
    j->spec = &backed;
    j->model = &tt_model_approx;
    j->stage = "reliability polish";
    choose_free(j, r->optimum.x, 1);
    stage_reset(j);
    size_t budget = share((size_t)spec->max_evaluations, 0.1);
    if (budget < 200) budget = 200;
    tt_stop stop;
    polish(j, polish_algorithm(spec), budget, r->optimum.x, &stop);
    double x[TT_VAR_COUNT];
    const int have = stage_best(j, x, NULL);
    j->spec = spec;
    c->polish_rounds += 1;
    if (!have) break;
    tt_design_point polished;
    assess(j, x, &polished);
    const tt_design_metrics search = polished.exact;
    if (!recheck_point(j, &polished, &full)) break;
    if (exact_better(j, &polished, &r->optimum)) {
      r->optimum = polished;
      c->search = search;
      c->recheck = full;
    }
  }
  c->passed = 1;
  for (int k = 0; k < TT_CON_COUNT; ++k) {
    const tt_constraint_kind kind = (tt_constraint_kind)k;
    if (spec->enabled[k] && tt_constraint_sampled(kind) &&
        tt_design_excess(spec, kind, tt_design_constraint(spec, kind, &r->optimum.exact)) > 0) {
      c->passed = 0;
    }
  }
  const tt_distribution *d = spec->objective == TT_OBJECTIVE_ENERGY_QUANTILE ? &c->recheck.energy_to_failure
                             : spec->objective == TT_OBJECTIVE_CRITICAL_VELOCITY_QUANTILE
                                 ? &c->recheck.critical_velocity
                                 : NULL;
  c->objective_agrees = 1;
  if (d != NULL) {
    /* the search's own interval, from the polish sample at the optimum */
    tt_design_metrics m;
    if (!sample_design(j, &r->optimum.chain, &m)) return;
    const double *sorted = spec->objective == TT_OBJECTIVE_ENERGY_QUANTILE ? j->energies
                                                                           : j->velocities;
    tt_quantile_interval(sorted, sample_size(j, r->optimum.chain.cells), spec->reliability.quantile,
                         &c->search_low,
                         &c->search_high);
    const double v = tt_design_objective_value(spec, &c->search);
    const double hs = 0.5 * (c->search_high - c->search_low);
    const double hr = 0.5 * (d->quantile_high - d->quantile_low);
    c->objective_agrees = fabs(v - d->quantile) <= sqrt(hs * hs + hr * hr);
  }
}

/* The lumped model's critical velocity of the optimum (its whole cells,
 * the problem's strength realisation, the system's masses and forces, a
 * just-taut start) and, with truth_model: lumped, its verdict on
 * critical_velocity_min. */
static void lumped_recheck(const tt_problem *problem, const tt_design_spec *spec,
                           const tt_design_point *optimum, tt_lumped_check *out) {
  memset(out, 0, sizeof *out);
  out->run = 1;
  out->exact_critical_velocity_mps = optimum->exact.critical_velocity_mps;
  out->critical_velocity_mps = NAN;
  tt_strengths *strengths = NULL;
  tt_status status = TT_OK;
  if (problem->scatter.enabled) {
    status = tt_strengths_draw(&optimum->chain, &problem->scatter, &strengths, NULL);
  }
  tt_lumped *lumped = NULL;
  if (status == TT_OK) {
    status = tt_lumped_create(&optimum->chain, strengths, &problem->lumped, &lumped, NULL);
  }
  tt_snap_setup setup;
  if (status == TT_OK) {
    status = tt_snap_setup_init(&setup, &optimum->chain, strengths, &problem->system, 1.0, NULL);
  }
  if (status == TT_OK) {
    status = tt_lumped_critical_velocity(lumped, &setup, &out->critical_velocity_mps);
  }
  /* critical_velocity_min holds for every load case too (its own forces
   * and start), as the exact model judges it */
  out->critical_velocity_min_mps = out->critical_velocity_mps;
  for (size_t k = 0; status == TT_OK && k < problem->load_case_count; ++k) {
    const tt_load_case *c = &problem->load_cases[k];
    tt_system system;
    tt_load_case_system(problem, c, &system);
    double critical = 0.0;
    if (tt_snap_setup_init_state(&setup, &optimum->chain, strengths, &system, 1.0,
                                 c->tensioned ? TT_START_TENSIONED : TT_START_SLACK,
                                 NULL) == TT_OK) {
      status = tt_lumped_critical_velocity(lumped, &setup, &critical);
    }
    if (critical < out->critical_velocity_min_mps) out->critical_velocity_min_mps = critical;
  }
  tt_lumped_destroy(lumped);
  tt_strengths_destroy(strengths);
  out->status = status;
  out->judges = spec->truth_lumped && spec->enabled[TT_CON_CRITICAL_VELOCITY_MIN];
  if (out->judges) {
    const double limit = spec->limit[TT_CON_CRITICAL_VELOCITY_MIN];
    out->met = status == TT_OK &&
               1.0 - out->critical_velocity_min_mps / limit <= spec->feasibility_tolerance;
  }
}

static tt_status run_job(const tt_problem *problem, const tt_design_spec *spec, goal g,
                         const tt_optimize_options *options, int diagnose,
                         tt_optimize_result *result, tt_diag *diag) {
  memset(result, 0, sizeof *result);
  tt_run_summary_init(&result->run);
  result->spec = spec;
  job j;
  memset(&j, 0, sizeof j);
  j.problem = problem;
  j.spec = spec;
  j.options = options;
  j.result = result;
  j.goal = g;
  j.model = &tt_model_approx;
  j.recording = 1;
  j.started_s = now_s();
  j.last_progress_s = j.started_s;
  j.least_violation = HUGE_VAL;
  j.cells_index = spec->variable_count;
  for (size_t k = 0; k < spec->variable_count; ++k) {
    if (spec->variables[k].kind == TT_VAR_CELLS) j.cells_index = k;
  }
  reset_bounds(&j);
  for (int c = 0; c < TT_CON_COUNT; ++c) {
    if (!spec->enabled[c]) continue;
    j.constraints[j.constraint_count++] = (tt_constraint_kind)c;
  }
  j.sampling = tt_design_needs_sampling(spec) ||
               (g.quantity < TT_CON_COUNT && tt_constraint_sampled(g.quantity));
  if (j.sampling) {
    j.sample_seed = tt_sample_search_seed(&spec->reliability);
    result->sampling.run = 1;
    result->sampling.search_seed = j.sample_seed;
  }

  /* the start: evaluated for the report, never used by the search */
  double x[TT_VAR_COUNT] = {0};
  tt_design_start(problem, spec, x);
  j.stage = "start";
  assess(&j, x, &result->start);
  /* the objective's scale, from the centre of the box */
  j.objective_scale = 1.0;
  {
    double xc[TT_VAR_COUNT] = {0}, gc[TT_CON_COUNT];
    tt_design_metrics m;
    centre(&j, xc);
    if (evaluate(&j, &tt_model_approx, xc, &m, gc)) {
      const double v = fabs(goal_value(&j, &m));
      if (v > 0 && isfinite(v)) j.objective_scale = v;
    }
    memcpy(j.base_x, xc, sizeof xc);
  }

  /* 1: the profile over the whole cell counts (one count when cells is
   * not free) */
  size_t nmin, nmax;
  if (j.cells_index < spec->variable_count) {
    nmin = (size_t)ceil(spec->variables[j.cells_index].min);
    nmax = (size_t)floor(spec->variables[j.cells_index].max);
  } else {
    nmin = nmax = problem->chain.cells;
  }
  if (nmin < 1) nmin = 1;
  if (nmax < nmin) nmax = nmin;
  profile p = {NULL, 0, 0};
  j.recording = 0;
  const double profile_started = now_s();
  const int built = j.sampling ? build_profile_sampled(&j, nmin, nmax, &p)
                               : build_profile(&j, nmin, nmax, &p);
  if (built) profile_exact(&j, &p);
  result->profile_time_s = now_s() - profile_started;
  j.recording = 1;
  j.counts_total = 0;
  if (!built) {
    free(p.entries);
    sampling_release(&j);
    return tt_diag_set(diag, TT_ERR_NOMEM, problem->path, 0, 0, "out of memory for the profile");
  }
  result->profile = p.entries;
  result->profile_count = p.count;
  result->run.stop[TT_STAGE_INTEGER] =
      j.stopped ? TT_STOP_INTERRUPTED
                : result->profile_bracketed ? TT_STOP_BRACKETED : TT_STOP_PROFILED;

  /* 2: refinement of the best counts */
  size_t picks[TT_CANDIDATES];
  const size_t picked = pick_candidates(&j, &p, picks);
  tt_design_point best;
  memset(&best, 0, sizeof best);
  int have_best = 0;
  const size_t total = (size_t)spec->max_evaluations;
  for (size_t k = 0; k < picked && !j.stopped; ++k) {
    tt_design_point point;
    refine(&j, &p.entries[picks[k]], share(total, 0.5) / picked, share(total, 0.2) / picked,
           &point);
    if (!have_best || exact_better(&j, &point, &best)) {
      best = point;
      have_best = 1;
    }
  }
  if (!have_best) {
    /* nothing was refined (interrupted early): the best profile point, or the start */
    if (picked > 0) assess(&j, p.entries[picks[0]].x, &best);
    else best = result->start;
  }
  for (int stage = TT_STAGE_GLOBAL; stage <= TT_STAGE_LOCAL; ++stage) {
    if (result->run.stop[stage] == TT_STOP_NOT_RUN) {
      result->run.stop[stage] = j.stopped ? TT_STOP_SKIPPED : TT_STOP_NONE;
    }
  }
  result->approx_optimum = best;
  result->optimum = best;

  /* 3: the exact re-check, and an exact polish when it fails */
  const int recheck_failed = !tt_design_point_feasible(&best) ||
                             !(fabs(best.gap) <= spec->recheck_tolerance);
  if (recheck_failed && !j.stopped) {
    j.model = &tt_model_exact;
    j.stage = "exact polish";
    choose_free(&j, best.x, 1);
    stage_reset(&j);
    size_t budget = share(total, 0.1);
    if (budget < 200) budget = 200;
    polish(&j, polish_algorithm(spec), budget, best.x,
           &result->run.stop[TT_STAGE_EXACT_POLISH]);
    double xe[TT_VAR_COUNT];
    const int have = stage_best(&j, xe, NULL);
    j.model = &tt_model_approx;
    if (have) {
      tt_design_point polished;
      assess(&j, xe, &polished);
      if (exact_better(&j, &polished, &best)) result->optimum = polished;
    }
    result->run.exact_polished = 1;
  } else {
    result->run.stop[TT_STAGE_EXACT_POLISH] = j.stopped ? TT_STOP_SKIPPED : TT_STOP_NOT_NEEDED;
  }

  /* 3a, 3b: the polish of a design for reliability on a larger sample,
   * and its re-check on the section's own */
  if (j.sampling && !j.stopped) sampled_polish(&j);
  if (j.sampling) sampled_recheck(&j);

  /* 3c: the truth check with the tether's inertia */
  if (((diagnose && !(options != NULL && options->skip_lumped_recheck)) || spec->truth_lumped) &&
      result->optimum.exact_ok && !j.stopped) {
    lumped_recheck(problem, spec, &result->optimum, &result->lumped);
    /* a truth check that could not run for want of memory is no verdict
     * on the design: the job fails rather than report it */
    if (result->lumped.status == TT_ERR_NOMEM) j.out_of_memory = 1;
  }
  const int feasible = tt_design_point_feasible(&result->optimum) &&
                       !(result->lumped.judges && !result->lumped.met);
  result->run.status = j.stopped ? TT_RUN_INTERRUPTED : feasible ? TT_RUN_OPTIMIZED : TT_RUN_INFEASIBLE;
  if (result->optimum.exact_ok) {
    for (size_t c = 0; c < j.constraint_count; ++c) {
      const tt_constraint_kind kind = j.constraints[c];
      result->violated[kind] =
          tt_design_excess(spec, kind, tt_design_constraint(spec, kind, &result->optimum.exact)) > 0;
    }
    if (result->lumped.judges && !result->lumped.met) {
      result->violated[TT_CON_CRITICAL_VELOCITY_MIN] = 1;
    }
  }
  /* 4: what would make an infeasible problem feasible */
  if (!feasible && !j.stopped && diagnose) {
    diagnose_infeasible(&j);
    if (j.stopped) result->run.status = TT_RUN_INTERRUPTED;
  }
  result->run_time_s = now_s() - j.started_s;
  sampling_release(&j);
  if (j.out_of_memory) {
    return tt_diag_set(diag, TT_ERR_NOMEM, problem->path, 0, 0, "out of memory optimizing");
  }
  return TT_OK;
}

tt_status tt_optimize_run(const tt_problem *problem, const tt_design_spec *spec,
                          const tt_optimize_options *options, tt_optimize_result *result,
                          tt_diag *diag) {
  if (!spec->present || spec->variable_count == 0) {
    memset(result, 0, sizeof *result);
    return tt_diag_set(diag, TT_ERR_INVALID, problem->path, 0, 0,
                       "the problem has no design: section to optimize");
  }
  const goal g = {TT_CON_COUNT, tt_objective_minimised(spec->objective)};
  return run_job(problem, spec, g, options, 1, result, diag);
}

void tt_optimize_result_release(tt_optimize_result *result) {
  free(result->history);
  free(result->profile);
  result->history = NULL;
  result->history_count = 0;
  result->profile = NULL;
  result->profile_count = 0;
}
