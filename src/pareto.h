/* pareto.h: Pareto sweeps: the trade-off between what a tether weighs (or
 * how long it is, or how far it stretches) and what it can absorb.
 *
 * Epsilon-constraint method: the pareto: section sweeps the limit of one
 * quantity (mass -> mass_max, length -> length_max, elongation_at_failure
 * -> elongation_max) over `points` values evenly spaced on `range`, and at
 * each limit runs the optimization job of optimize.h with the maximised
 * quantity as objective and every other design: variable, constraint and
 * optimizer setting as given.  Each point is therefore optimized and
 * re-checked with the exact model.  Points whose exact re-check is
 * infeasible, that another point dominates (no more of the minimised
 * quantity and no less of the maximised one, one of them strictly, by the
 * exact model), or that repeat an earlier point's design, are rejected
 * with the reason, never dropped.
 *
 * A point whose optimum is worse by the exact model than that of a point
 * with a tighter limit (whose design therefore also meets this point's
 * limits) missed a valley: after the sweep it takes that better design
 * (repaired_from) and is then rejected as repeating it, so no point of the
 * front is dominated by a neighbour's missed valley.  The saved files keep
 * each point's own optimum; the repair is redone, in index order, on every
 * run, so resumed sweeps give the same front.
 *
 * Points are units (units.h): locally they run in parallel (OpenMP,
 * `threads`), on a runner (MPI) one per process; every point is computed
 * from the same seed regardless of where it runs, so the results do not
 * depend on the thread or process count.  Each finished point is saved at once in
 * FOLDER/pareto/ (point-NN.yaml, a loadable problem file, and
 * point-NN.run.yaml, its run record); with `resume` the points whose run
 * record matches this file and limit are read back instead of recomputed.
 * Run records are read back by the strict walker (schema.h): a record that
 * does not read (a malformed file, a wrong type, a number out of range or
 * not finite) is counted, its first error kept (bad_records,
 * first_bad_record) and the point recomputed.  A stop request lets the
 * running points end as interrupted (they are not saved) and starts no new
 * ones. */
#ifndef TT_PARETO_H
#define TT_PARETO_H

#include <signal.h>
#include <stddef.h>

#include "optimize.h"
#include "problem.h"
#include "study.h"
#include "status.h"
#include "units.h"

typedef struct {
  size_t index;               /* 0-based position in the sweep */
  double limit;               /* the swept limit */
  int done;                   /* computed or resumed */
  int resumed;                /* read back from a run record */
  tt_diag bad_record;         /* its run record did not read back (recomputed) */
  tt_run_summary run;         /* how its optimization went (run.h) */
  tt_design_point optimum;    /* both models' view of the point's optimum */
  /* after the sweep */
  size_t repaired_from;       /* 0, or the 1-based point whose better design this point took */
  int exported;               /* on the front */
  char rejection[192];        /* why not, when not */
} tt_pareto_point;

typedef struct {
  tt_pareto_point *points;    /* points[count], in sweep order (owned) */
  size_t count;
  size_t *front;              /* indices of exported points, by the minimised quantity */
  size_t front_count;
  size_t finished, resumed_count;
  size_t bad_records;         /* run records that did not read back (recomputed) */
  tt_diag first_bad_record;   /* where the first one went wrong */
  int interrupted;
  double run_time_s;
  tt_units_stats units;       /* how the points' units went (timings: not in any file) */
} tt_pareto_result;

typedef struct {
  size_t points_done, points_total;
  double elapsed_s;
} tt_pareto_progress;

typedef struct {
  const volatile sig_atomic_t *stop;            /* may be NULL */
  void (*progress)(const tt_pareto_progress *, void *user); /* may be NULL */
  void *progress_user;
  int threads;                                  /* >= 1 */
  int resume;                                   /* read finished points back */
  const char *folder;                           /* where points are saved */
  const tt_unit_runner *runner;                 /* NULL: points on this process */
} tt_pareto_options;

/* The sweep's points as units of work (units.h): what any process
 * computes.  Point i optimizes at tt_pareto_limit(i) (or reads its run
 * record back, with `resume`); the owner saves it. */
typedef struct {
  const tt_problem *problem;
  const tt_study *study;
  const char *folder;          /* the sweep's results folder (records read from FOLDER/pareto) */
  int resume;
  const volatile sig_atomic_t *stop; /* may be NULL */
  int threads;                 /* inside one point (its Monte Carlo) */
} tt_pareto_job;

/* One point's result, as it travels. */
typedef struct {
  int resumed;                 /* read back from its run record */
  int interrupted;             /* the optimization was stopped: not saved */
  tt_diag bad;                 /* its run record did not read back */
  tt_run_summary run;
  tt_design_point optimum;
} tt_pareto_point_result;

void tt_pareto_work(tt_pareto_job *job, tt_unit_work *work);

/* The swept limit of point `index` (0-based): evenly spaced on the range,
 * the last exactly its end. */
double tt_pareto_limit(const tt_pareto_spec *spec, size_t index);

/* The design space a sweep point optimizes: the study's design with the
 * swept limit set and the objective replaced by the maximised quantity. */
void tt_pareto_point_design(const tt_study *study, double limit, tt_design_spec *out);

/* The minimised and maximised quantities of a point by the exact model. */
double tt_pareto_minimized(const tt_study *study, const tt_pareto_point *point);
double tt_pareto_maximized(const tt_study *study, const tt_pareto_point *point);

/* Runs the sweep of `study` (which must have design: and pareto:) on
 * `problem`.
 * Returns TT_OK with `result` filled (result->interrupted when stopped),
 * or TT_ERR_IO / TT_ERR_NOMEM / TT_ERR_INVALID with `diag` set; release
 * the result in every case. */
tt_status tt_pareto_run(const tt_problem *problem, const tt_study *study,
                        const tt_pareto_options *options,
                        tt_pareto_result *result, tt_diag *diag);

void tt_pareto_result_release(tt_pareto_result *result);

/* "FOLDER/pareto/point-NN<suffix>" of point `index` of a `count`-point
 * sweep (malloc'ed; NULL when out of memory). */
char *tt_pareto_point_path(const char *folder, size_t index, size_t count, const char *suffix);

/* The exported point a review of the sweep shows: the best one within the
 * file's own limit on the swept quantity (its design: section's
 * mass_max, length_max or elongation_max), or the best of the front when
 * the file sets none.  Returns result->count when no exported point meets
 * the file's limit. */
size_t tt_pareto_choose(const tt_study *study, const tt_pareto_result *result);

#endif
