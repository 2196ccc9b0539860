/* optimize_job.h: the state of one optimization job and its stage driver,
 * shared by the files of the job (internal to optimize*.c; the method is
 * in optimize.h).
 *
 * The job is made of parts with one concern each: the map from NLopt's
 * vector onto the design variables, the last evaluation the objective and
 * constraint callbacks share, the best point of the running stage, the
 * progress reported, and the cache of common samples of a sampled goal.
 * The stage driver (optimize_job.c) evaluates a design by a model, counts
 * and records it, and runs one NLopt stage or a local polish; the profile
 * (optimize_profile.c), the re-check of a design for reliability
 * (optimize_recheck.c) and the job's steps (optimize.c) are built on it. */
#ifndef TT_OPTIMIZE_JOB_H
#define TT_OPTIMIZE_JOB_H

#include <nlopt.h>
#include <stddef.h>
#include <stdint.h>

#include "algorithm.h"
#include "design.h"
#include "design_point.h"
#include "model.h"
#include "optimize.h"
#include "problem.h"
#include "sampling.h"

/* What a job optimizes: the design section's objective, or (to find what
 * would make an infeasible problem feasible) one constraint's quantity. */
typedef struct {
  tt_constraint_kind quantity; /* TT_CON_COUNT: the spec's objective */
  int minimize;
} tt_opt_goal;

/* The optimizer's vector u in [0, 1] maps onto the free variables:
 * x[map[i]] = lower + u (upper - lower). */
typedef struct {
  size_t free_count, map[TT_VAR_COUNT];
  double lower[TT_VAR_COUNT], upper[TT_VAR_COUNT];
  double base_x[TT_VAR_COUNT]; /* values of the variables not being varied */
  size_t cells_index;       /* index of cells in x; variable_count when not a variable */
} tt_opt_variables;

/* The last evaluation, shared by the objective and constraint callbacks. */
typedef struct {
  double u[TT_VAR_COUNT];
  int have;
  double f, g[TT_CON_COUNT];
} tt_opt_last;

/* The best point of the current stage: the best feasible one, and the
 * least violating one. */
typedef struct {
  int have_feasible;
  double value, x[TT_VAR_COUNT];
  tt_design_metrics m;
  double least_violation, least_x[TT_VAR_COUNT];
  tt_design_metrics least_m;
} tt_opt_best;

/* What the progress callback is told. */
typedef struct {
  double started_s, last_s;
  const char *stage;
  size_t counts_done, counts_total;
  double overall_best;      /* best feasible goal value of the whole job */
  int have_overall;
} tt_opt_progress;

/* A sampled goal: the common sample of every count visited (a small
 * cache: a set is a pure function of its count, so what the cache holds
 * changes the time, never the answer). */
typedef struct {
  int polishing;            /* the polish sample is in use, else the search's */
  uint64_t seed;            /* the stream seed of both */
  tt_sample_set sets[TT_SAMPLE_CACHE];
  size_t used[TT_SAMPLE_CACHE], clock;
  double *energies, *velocities; /* [scratch_size] scratch */
  size_t scratch_size;
} tt_opt_samples;

/* Everything the NLopt callbacks need. */
typedef struct {
  const tt_problem *problem;
  const tt_design_spec *spec;
  const tt_optimize_options *options;
  tt_optimize_result *result;
  tt_opt_goal goal;
  nlopt_opt opt;            /* the running optimizer, for nlopt_force_stop */
  const tt_model_type *model; /* the model of the running stage */
  tt_opt_variables vars;
  double objective_scale;   /* |goal| at the centre of the box */
  size_t constraint_count;
  tt_constraint_kind constraints[TT_CON_COUNT];
  tt_opt_last last;
  size_t capacity;          /* of result->history */
  int recording;            /* 0 during the profile scan: not in the history */
  int stopped, out_of_memory;
  tt_opt_progress progress;
  tt_opt_best best;
  int sampling;             /* the goal or a constraint is sampled */
  tt_opt_samples samples;
} tt_opt_job;

/* Seconds on the monotonic clock. */
double tt_opt_now_s(void);

/* The threads of a Monte Carlo (at least 1). */
int tt_opt_threads(const tt_opt_job *j);

/* The size of the common sample in use at `cells` cells. */
size_t tt_opt_sample_size(const tt_opt_job *j, size_t cells);

/* The sampled quantities of `chain` on the common sample of its count
 * (the scratch then holds its sorted energies and velocities).  Returns 0
 * when they could not be computed. */
int tt_opt_sample_design(tt_opt_job *j, const tt_chain *chain, tt_design_metrics *m);

void tt_opt_samples_release(tt_opt_job *j);

/* The variables' bounds back to the design section's. */
void tt_opt_reset_bounds(tt_opt_job *j);

/* The worst constraint value less its allowance: <= 0 when feasible. */
double tt_opt_violation(const tt_opt_job *j, const double *g);

/* The goal's value of metrics m, and whether value a is better than b. */
double tt_opt_goal_value(const tt_opt_job *j, const tt_design_metrics *m);
int tt_opt_goal_better(const tt_opt_job *j, double a, double b);

/* Evaluates a design point by `model`; fills metrics and the scaled
 * constraint values g (in the order of j->constraints); counts it and, out
 * of the profile scan, records it.  Returns 0 when the model failed
 * (metrics unusable). */
int tt_opt_evaluate(tt_opt_job *j, const tt_model_type *model, const double *x, tt_design_metrics *m,
                    double *g);

/* A stop was asked for, or memory ran out. */
int tt_opt_stop_requested(const tt_opt_job *j);

/* Sets which variables move in the next stage (all, or all but cells) and
 * the values of the others. */
void tt_opt_choose_free(tt_opt_job *j, const double *x, int fix_cells);

/* Forgets the stage's best point. */
void tt_opt_stage_reset(tt_opt_job *j);

/* The stage's best point: the best feasible one, else the least violating
 * one.  Returns 0 when no evaluation succeeded. */
int tt_opt_stage_best(const tt_opt_job *j, double *x, tt_design_metrics *m);

/* Runs one NLopt stage from x (physical) with `budget` evaluations and
 * initial step `step` in normalised units (0: NLopt's default); x is
 * replaced by the point NLopt returns.  Writes NLopt's stop reason. */
void tt_opt_run_stage(tt_opt_job *j, tt_algorithm algorithm, size_t budget, double *x, double step,
                      tt_stop *stop);

/* The algorithm of a local polish: the section's local one, LN_COBYLA
 * when it names none. */
tt_algorithm tt_opt_polish_algorithm(const tt_design_spec *spec);

/* A local polish from x: the local algorithm restarted from its own best
 * point (a fresh trust region) while that still improves the stage's best
 * feasible value by more than the relative tolerance, at most four runs
 * within `budget`.  The stage's best is left in the job. */
void tt_opt_polish(tt_opt_job *j, tt_algorithm algorithm, size_t budget, const double *x0,
                   tt_stop *stop);

/* Both models' view of a point, counted and recorded as job evaluations. */
void tt_opt_assess(tt_opt_job *j, const double *x, tt_design_point *p);

/* 1 when a is better than b: feasible before infeasible, then the goal,
 * then the smaller violation. */
int tt_opt_better_by(const tt_opt_job *j, int a_ok, double a_violation, double a_value, int b_ok,
                     double b_violation, double b_value);

/* The same for two design points by the exact model. */
int tt_opt_exact_better(const tt_opt_job *j, const tt_design_point *a, const tt_design_point *b);

/* `fraction` of an evaluation budget, at least 1. */
size_t tt_opt_share(size_t total, double fraction);

#endif
