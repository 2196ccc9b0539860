/* optimize.h: the optimization job: NLopt over the design variables with
 * the approximate model as objective, every optimum re-checked by the
 * exact model (MODEL.md section 6).
 *
 * The energy to failure has several valleys along the cell count, so the
 * job does not search a real-valued n mixed with the other variables: it
 * knows the whole profile instead.  Budget shares of
 * design.optimizer.max_evaluations in brackets.
 *  1. Profile.  For every whole cell count in the bounds the continuous
 *     variables are optimized at that count by the local algorithm
 *     (LN_COBYLA), approximate model: from TT_PROFILE_STARTS fixed starts
 *     (the centre of the box and Halton points) at TT_PROFILE_ANCHORS
 *     anchor counts, then in sweeps up and down the counts, each count
 *     warm-started from its neighbour's optimum, until a sweep improves
 *     no count.  Beyond TT_PROFILE_FULL counts the profile is taken on an
 *     even grid and every grid interval whose relaxed optimum (cells real
 *     within the interval, warm-started from both ends) beats the best
 *     count found is scanned count by count (a bracket that contains the
 *     best count of the approximate profile, provided each interval's
 *     relaxed optimum is found).  Every profile point is then evaluated by
 *     the exact model (all of them while that costs less than
 *     TT_PROFILE_EXACT_CELLS cell-evaluations; else the best
 *     TT_PROFILE_EXACT_TOP by the approximate model).  These evaluations
 *     are summarised in profile.csv, not in the history.
 *  2. Refinement of the TT_CANDIDATES best counts by the exact model (the
 *     best one and the best other local optima of the profile): the
 *     global algorithm over the continuous variables at that count [50 %
 *     shared], then the local polish from its result and from the profile
 *     point [20 % shared]; the approximate optimum of each is re-checked by
 *     the exact model and the best feasible one wins.
 *  3. Exact re-check: if the winner is infeasible by the exact model, or
 *     the relative gap between the two models' objective exceeds
 *     recheck_tolerance, a local polish with the exact model as objective
 *     follows [10 %, at least 200 evaluations], and both optima are
 *     reported.
 *  4. When no design is feasible: for every violated constraint the job
 *     is run again without it, optimizing its own quantity (least mass
 *     for mass_max, most first-break force for working_load, ...), which
 *     gives the limit that would make the problem feasible and the
 *     constraints that conflict with it (those active there).
 *  5. A design for reliability (tt_design_needs_sampling: a quantile
 *     objective or a sampled constraint, MODEL.md section 11): every
 *     evaluation adds the sampled quantities on the common sample of its
 *     cell count (sampling.h: max(100, 10/quantile) realisations of a
 *     stream independent of the re-check's); the profile is a grid of at
 *     most TT_SAMPLED_GRID counts bisected around the best count instead of
 *     every count; after step 3 the optimum is polished at its count on
 *     the polish sample (the section's samples of the same stream, at most
 *     TT_POLISH_SAMPLE_CELLS factors) [60 x (free + 2)], then re-checked on
 *     the section's own samples (the realisations `tether reliability`
 *     draws); a sampled constraint the re-check violates is backed off and
 *     the design polished again on the polish sample, at most
 *     TT_BACKOFF_ROUNDS times [10 %, at least 200, each].  The optimum's
 *     exact view then holds the re-check's values; `sampling` the rest.
 * Nothing depends on the tether's own values or on `start` keys: starts
 * come from the bounds, so the answer is the same from any start (the
 * start is evaluated and reported for comparison only).  A constraint is
 * met when its scaled value g is at most design.optimizer.
 * feasibility_tolerance (the tailoring condition: strictly).
 * The objective and constraints never hand NLopt a NaN or an infinity: an
 * evaluation that fails is counted and given a penalty (objective 1e3
 * times the reference scale, every constraint violated by 1).  NLopt's
 * random numbers are seeded from design.optimizer.seed before every stage
 * (nlopt_srand, the one process-wide call), so a file and seed give the
 * same optimum bit for bit.
 *
 * The caller may pass a stop flag (set from a signal handler): the job
 * then stops at the next evaluation and returns the best design found so
 * far with status TT_RUN_INTERRUPTED.  Progress is reported through an
 * optional callback; the library itself never prints. */
#ifndef TT_OPTIMIZE_H
#define TT_OPTIMIZE_H

#include <signal.h>
#include <stddef.h>

#include "design.h"
#include "design_point.h"
#include "problem.h"
#include "reliability.h"
#include "units.h"
#include "run.h"
#include "status.h"

/* One evaluation, as history.csv holds it. */
typedef struct {
  size_t evaluation;           /* 1-based, in order */
  const tt_model_type *model;  /* the search model (approx) or the reference (exact re-check) */
  double x[TT_VAR_COUNT];      /* variable values (physical units) */
  double objective;            /* in its own units */
  double quantity[TT_CON_COUNT]; /* each constrained quantity */
  double worst_violation;      /* largest scaled g, <= 0 when feasible */
  int feasible;
  int failed;                  /* the model could not evaluate it */
} tt_evaluation_record;

typedef struct {
  size_t evaluations;
  size_t approx_evaluations, exact_evaluations, failed_evaluations;
  double best_objective;       /* best feasible so far (NaN: none yet) */
  double worst_violation;      /* of the current evaluation */
  double elapsed_s;
  const char *stage;           /* "profile", "global", "local", "exact polish", "diagnosis" */
  size_t counts_done, counts_total; /* profile: cell counts solved, of (0: not profiling) */
} tt_optimize_progress;

/* The profile scan's parameters (optimize_profile.c documents their use). */
#define TT_PROFILE_FULL 4096
#define TT_PROFILE_ANCHORS 8
#define TT_PROFILE_STARTS 5
#define TT_PROFILE_EXACT_CELLS 20000000.0
#define TT_PROFILE_EXACT_TOP 32
#define TT_CANDIDATES 3
#define TT_SAMPLED_GRID 16
#define TT_SAMPLE_CACHE 8
#define TT_BACKOFF_ROUNDS 3
#define TT_RECHECK_AFTER_STOP 2.0e8

/* One whole cell count of the profile: the best design the scan found at
 * that count by the approximate model, and the exact model's view of it. */
typedef struct {
  size_t cells;
  double x[TT_VAR_COUNT];      /* variable values (cells = this count) */
  int approx_ok;
  tt_design_metrics approx;
  double approx_violation;     /* tt_design_violation by the approximate model */
  int exact_evaluated, exact_ok;
  tt_design_metrics exact;
  double exact_violation;
} tt_profile_entry;

/* What would make an infeasible problem feasible: the job run without one
 * violated constraint, optimizing that constraint's own quantity. */
typedef struct {
  tt_constraint_kind constraint;
  int feasible;                /* some design meets every other constraint */
  double best_value;           /* the best value of its quantity then (exact) */
  double x[TT_VAR_COUNT];      /* that design */
  size_t cells;
  int conflicts[TT_CON_COUNT]; /* the constraints active (or violated) there */
} tt_relaxation;

typedef void (*tt_progress_fn)(const tt_optimize_progress *progress, void *user);

typedef struct {
  const volatile sig_atomic_t *stop; /* may be NULL */
  tt_progress_fn progress;           /* may be NULL */
  void *progress_user;
  double progress_interval_s;        /* e.g. 0.2 */
  int threads;                       /* for the Monte Carlo of a sampled design (0: 1) */
  int skip_lumped_recheck;           /* 1: no lumped_recheck unless truth_model: lumped
                                      * (a Pareto point; the review re-checks its design) */
  const tt_unit_runner *runner;      /* the reliability re-check's blocks (NULL: here) */
} tt_optimize_options;

/* The re-check of a design for reliability (a sampled objective or
 * constraint): the optimum's sampled quantities on the search's common
 * sample against a Monte Carlo of the section's `samples` realisations,
 * the ones `tether reliability` draws (an independent sample). */
typedef struct {
  int run;                     /* the design space needs sampling */
  size_t search_samples;       /* realisations of the search's common sample at the optimum's count */
  size_t polish_samples;       /* of the polish sample there (the same stream, more realisations) */
  uint64_t search_seed;
  tt_design_metrics search;    /* the optimum's quantities on the polish sample */
  tt_reliability_result recheck; /* the full Monte Carlo (realisations released) */
  int recheck_ok;              /* the Monte Carlo ran to the end */
  int passed;                  /* every sampled constraint met by the re-check's estimate */
  double search_low, search_high; /* the 95 % interval of the search's objective (its sample) */
  int objective_agrees;        /* search - re-check within the 95 % interval of a difference of
                                * two independent estimates: sqrt(h_search^2 + h_recheck^2),
                                * h the half-widths */
  size_t polish_rounds;        /* back-off polishes run (see optimize.h) */
  double backoff[TT_CON_COUNT]; /* the limit factor each sampled constraint was polished at */
  tt_diag ranks_failed;        /* the MPI ranks could not run a re-check (why): it then ran
                                * on this process alone, with the same result */
} tt_sampling_check;

/* The truth check of the optimum by the truth model (model.h: the
 * lumped-mass model, with the tether's inertia): its critical velocity
 * beside the reference model's; with design.truth_model naming it, it
 * judges critical_velocity_min. */
typedef struct {
  int run;                     /* computed (the top-level job, or truth_model: lumped) */
  const tt_model_type *model;  /* the truth model that ran */
  tt_status status;            /* TT_OK, or why the truth model could not answer */
  double critical_velocity_mps;      /* the system's case, just taut */
  double first_break_velocity_mps;   /* the same case's lowest that breaks a primary */
  size_t segments_per_element;       /* the same case's discretisation (0: none) */
  int segments_converged;            /* as tt_model_critical's (model.h) */
  double critical_velocity_min_mps;  /* the least over it and every load case */
  double exact_critical_velocity_mps;
  int judges;                  /* truth_model: lumped with critical_velocity_min, or steered */
  int met;                     /* critical_velocity_min met by the truth value (when judges;
                                * steered: every requirement of `required_mps`) */
  /* every case: [0] the system's (just taut), [k + 1] load case k */
  size_t case_count;           /* 1 + the load cases */
  double case_critical_mps[1 + TT_LOAD_CASES_MAX];
  double required_mps[1 + TT_LOAD_CASES_MAX]; /* what the constraints ask (0: nothing) */
  double arrested_snap_energy_J; /* 1/2 mu v_c^2 + Feff d_c of the system's case (NaN: not run) */
  int interrupted;             /* a stop request ended it: no verdict */
  size_t searches;             /* critical-velocity searches it ran (a load case that is
                                * the system's own case reuses that one) */
} tt_truth_check;

/* One round of the truth-steered search (optimize.h, step 3c): the
 * corrections it searched with, the inertia rule's uncorrected estimate at
 * its optimum by the reference model and the truth model's value there,
 * per case as in tt_truth_check. */
typedef enum { TT_TRUTH_SEARCH = 0, TT_TRUTH_BACKOFF = 1, TT_TRUTH_BISECTION = 2 } tt_truth_round_kind;

typedef struct {
  tt_truth_round_kind kind;
  tt_run_status status;        /* of the round's search */
  size_t cells;
  double x[TT_VAR_COUNT];      /* its optimum's variables (the design section's order) */
  double objective;            /* the round's optimum: by the truth model where it judges */
  double correction[1 + TT_LOAD_CASES_MAX];
  double overshoot[1 + TT_LOAD_CASES_MAX]; /* of a just-taut case's steady force (2 massless) */
  double fast_mps[1 + TT_LOAD_CASES_MAX]; /* the rule's estimate, overshoot included */
  double truth_mps[1 + TT_LOAD_CASES_MAX];
  int truth_ok;                /* the truth model answered */
  int passed;                  /* every requirement met by the truth model */
  double time_s;
} tt_truth_round;

/* Back-off rounds after the first search, and bisection rounds between
 * the last failing and the first passing corrections (the polish). */
#define TT_TRUTH_BACKOFFS 4
#define TT_TRUTH_BISECTIONS 2
#define TT_TRUTH_ROUNDS_MAX (1 + TT_TRUTH_BACKOFFS + TT_TRUTH_BISECTIONS)

/* The steered search's record. */
typedef struct {
  int run;                     /* tt_design_steered(spec) */
  size_t round_count;
  tt_truth_round rounds[TT_TRUTH_ROUNDS_MAX];
  int adopted;                 /* the round whose optimum is the optimum of record (-1: none passed) */
  size_t truth_evaluations;    /* critical-velocity searches by the truth model */
  size_t evaluations_all_rounds; /* the searches' evaluations over every round (the
                                  * result's run counts are the adopted round's) */
  double truth_time_s;
} tt_truth_steering;

typedef struct {
  const tt_design_spec *spec;  /* the design space optimized (not owned: must outlive the result) */
  tt_run_summary run;          /* status, stop reasons, evaluations (run.h) */
  tt_design_point start;       /* the problem's own tether (clamped to the bounds) */
  tt_design_point approx_optimum; /* after integer settling, re-checked exactly */
  tt_design_point optimum;     /* the reported design (= approx_optimum unless polished) */
  double run_time_s;
  double approx_time_s, exact_time_s; /* spent inside each model's evaluations */
  double profile_time_s;       /* the profile scan, its exact evaluations included */
  tt_evaluation_record *history;  /* every evaluation outside the profile scan (owned) */
  size_t history_count;
  tt_profile_entry *profile;   /* by ascending cells (owned) */
  size_t profile_count;
  size_t profile_total;        /* whole counts in the bounds */
  int profile_bracketed;       /* 1: grid and bracket (more counts than TT_PROFILE_FULL) */
  size_t profile_evaluations;  /* evaluations of the scan (in run.evaluations too) */
  size_t profile_failed;       /* of which failed */
  size_t profile_sweeps;
  size_t diagnosis_evaluations; /* of the infeasibility diagnosis (in `evaluations` too) */
  int violated[TT_CON_COUNT];  /* at the reported optimum, by the exact model */
  tt_relaxation relaxations[TT_CON_COUNT];
  size_t relaxation_count;
  tt_sampling_check sampling;  /* designs for reliability only (sampling.run) */
  int profile_sampled;         /* 1: the grid and bisection of a sampled goal */
  tt_truth_check lumped;       /* the truth check with the tether's inertia */
  tt_truth_steering steering;  /* the truth-steered rounds (steering.run) */
} tt_optimize_result;

/* Runs the optimization of `problem` over the design space `spec` (a
 * study's design section, spec->present).  Returns TT_OK with `result`
 * filled (its status says how it ended), or TT_ERR_NOMEM / TT_ERR_INVALID
 * with `diag` set; release the result with tt_optimize_result_release() in
 * every case. */
tt_status tt_optimize_run(const tt_problem *problem, const tt_design_spec *spec,
                          const tt_optimize_options *options, tt_optimize_result *result,
                          tt_diag *diag);

void tt_optimize_result_release(tt_optimize_result *result);

#endif
