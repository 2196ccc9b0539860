/* optimize.h: the optimization job: NLopt over the design variables with
 * the approximate model as objective, every optimum re-checked by the
 * exact model.
 *
 * Method (budget shares of design.optimizer.max_evaluations in brackets):
 *  1. global search over the variables, normalised to [0, 1], with the
 *     approximate model and cells as a real number [50 %];
 *  2. local polish (LN_COBYLA) from the best point found [20 %];
 *  3. integer settling: the two whole cell counts either side of the
 *     continuous optimum, each with the other variables polished by the
 *     local algorithm at that count [10 % each]; the exact model then
 *     picks the better feasible one (cells is never rounded inside the
 *     objective);
 *  4. exact re-check: objective and every constraint by the exact model.
 *     If the design is infeasible by it, or the relative gap between the
 *     two models' objective exceeds recheck_tolerance, a local polish with
 *     the exact model as objective follows [10 %, at least 200
 *     evaluations], and both optima are reported.
 * The objective and constraints never hand NLopt a NaN or an infinity: an
 * evaluation that fails is counted and given a penalty (objective 1e3
 * times the start's, every constraint violated by 1).  NLopt's random
 * numbers are seeded from design.optimizer.seed before every stage that
 * uses them (nlopt_srand, the one process-wide call), so a file and seed
 * give the same optimum bit for bit.
 *
 * The caller may pass a stop flag (set from a signal handler): the job
 * then stops at the next evaluation and returns the best design found so
 * far with status "interrupted".  Progress is reported through an
 * optional callback; the library itself never prints. */
#ifndef TT_OPTIMIZE_H
#define TT_OPTIMIZE_H

#include <signal.h>
#include <stddef.h>

#include "design.h"
#include "problem.h"
#include "status.h"

typedef enum { TT_MODEL_APPROX = 0, TT_MODEL_EXACT = 1 } tt_model;

/* One evaluation, as history.csv holds it. */
typedef struct {
  size_t evaluation;           /* 1-based, in order */
  tt_model model;
  double x[TT_VAR_COUNT];      /* variable values (physical units) */
  double objective;            /* in its own units */
  double quantity[TT_CON_COUNT]; /* each constrained quantity */
  double worst_violation;      /* largest scaled g, <= 0 when feasible */
  int feasible;
  int failed;                  /* the model could not evaluate it */
} tt_evaluation_record;

/* A design point with both models' view of it. */
typedef struct {
  double x[TT_VAR_COUNT];
  tt_chain chain;              /* cells = the whole number evaluated exactly */
  tt_design_metrics approx;
  tt_design_metrics exact;
  int approx_ok, exact_ok;     /* the model could evaluate it */
  double approx_violation, exact_violation; /* worst scaled g */
  double gap;                  /* (approx - exact) / |exact| of the objective */
} tt_design_point;

typedef struct {
  size_t evaluations;
  size_t approx_evaluations, exact_evaluations, failed_evaluations;
  double best_objective;       /* best feasible so far (NaN: none yet) */
  double worst_violation;      /* of the current evaluation */
  double elapsed_s;
  const char *stage;           /* "global", "local", "integer", "exact polish" */
} tt_optimize_progress;

typedef void (*tt_progress_fn)(const tt_optimize_progress *progress, void *user);

typedef struct {
  const volatile sig_atomic_t *stop; /* may be NULL */
  tt_progress_fn progress;           /* may be NULL */
  void *progress_user;
  double progress_interval_s;        /* e.g. 0.2 */
} tt_optimize_options;

typedef struct {
  const char *status;          /* "optimized", "infeasible" or "interrupted" */
  tt_design_point start;       /* the problem's own tether (clamped to the bounds) */
  tt_design_point approx_optimum; /* after integer settling, re-checked exactly */
  tt_design_point optimum;     /* the reported design (= approx_optimum unless polished) */
  int exact_polished;          /* 1: step 4's exact polish ran */
  char global_stop[48], local_stop[48], integer_stop[48], exact_stop[48];
  size_t evaluations, approx_evaluations, exact_evaluations, failed_evaluations;
  double run_time_s;
  double approx_time_s, exact_time_s; /* spent inside each model's evaluations */
  tt_evaluation_record *history;  /* every evaluation, in order (owned) */
  size_t history_count;
} tt_optimize_result;

/* Runs the optimization of `problem` (which must have a design section).
 * Returns TT_OK with `result` filled (its status says how it ended), or
 * TT_ERR_NOMEM / TT_ERR_INVALID with `diag` set; release the result with
 * tt_optimize_result_release() in every case. */
tt_status tt_optimize_run(const tt_problem *problem, const tt_optimize_options *options,
                          tt_optimize_result *result, tt_diag *diag);

void tt_optimize_result_release(tt_optimize_result *result);

/* Whether the point is feasible by the exact model. */
int tt_design_point_feasible(const tt_design_point *point);

#endif
