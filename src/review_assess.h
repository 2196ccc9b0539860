/* review_assess.h: the assessment behind a design review: every number,
 * every decision and every verdict of the review as data, computed once
 * (review.h: what the review shows).
 *
 * The assessment is the only part of the review that runs models: the
 * exact and the approximate model on the design (capacity, critical
 * velocity, responses at and near it, the load cases), the lumped-mass
 * truth check, the design-point assessment of the design and of the
 * optimization job's start, and the Monte Carlo of a reliability section;
 * and it samples the curves the figures draw.  The tables of the jobs
 * behind the design (optimize_report.h, pareto_report.h) come in memory,
 * from the job that made them or read back from their files.
 *
 * Thresholds are named constants here (or, for the approximate model's
 * domain and accuracy, in plausibility.h, shared with the command line's
 * warning); the renderers (review.c, review_figures.c) only format the
 * record.  Nothing here prints or writes files. */
#ifndef TT_REVIEW_ASSESS_H
#define TT_REVIEW_ASSESS_H

#include <stddef.h>

#include "design.h"
#include "model.h"
#include "optimize.h"
#include "optimize_report.h"
#include "pareto_report.h"
#include "path.h"
#include "plausibility.h"
#include "problem.h"
#include "reliability.h"
#include "review_lumped.h"
#include "status.h"
#include "study.h"
#include "system_cost.h"

/* The velocities just below and above the critical one the review shows,
 * as factors of it. */
#define TT_REVIEW_NEAR_BELOW 0.98
#define TT_REVIEW_NEAR_ABOVE 1.02
/* The approximate model is trusted for a design inside its validated
 * domain when its critical velocity is within TT_REVIEW_CRITICAL_CLOSE of
 * the exact one and its response at the snap velocity within
 * the search model's stated accuracy (its record's, model.h). */
#define TT_REVIEW_CRITICAL_CLOSE 0.01
/* A relative difference below this is the same number ("agrees"). */
#define TT_REVIEW_SAME 1e-9
/* The massless answer holds when the lumped model's critical velocity and
 * peak force are within this of it, with the same outcome. */
#define TT_REVIEW_LUMPED_HOLDS 0.05
/* A tether heavier than this fraction of the airborne mass: its inertia
 * matters. */
#define TT_REVIEW_HEAVY_TETHER 0.1
/* Rows of the profile table: at most this many. */
#define TT_REVIEW_PROFILE_ROWS 10
/* Points of the empirical distributions of the reliability figures. */
#define TT_REVIEW_CURVE_POINTS 201
/* Rows of the comparison table of the two models: at most. */
#define TT_REVIEW_COMPARISON_MAX 10

/* The inputs of a review beside its problem (all may be NULL). */
typedef struct {
  const tt_pareto_table *pareto;       /* a Pareto front of this problem to show */
  const tt_profile_table *profile;     /* the profile of the job behind the design */
  const char *profile_name;            /* its file, for messages */
  const tt_optimize_summary *job;      /* that job's optimize.yaml */
  const char *job_name;                /* its file, for messages */
  const tt_design_spec *design;        /* the file's design: section */
  const tt_reliability_spec *reliability; /* the file's reliability: section */
} tt_review_inputs;

/* A sampled curve: time [s], elongation [m], force [kN]. */
typedef struct {
  double *t, *d, *p;
  size_t count, capacity;
  int failed; /* a response: it ended in complete failure */
} tt_review_trace;

/* One velocity of a snap figure: the exact and the approximate response. */
typedef struct {
  double velocity_mps;
  tt_review_trace exact, approx;
} tt_review_snap;

/* A row of the requirements table for a constraint of the design. */
typedef struct {
  tt_constraint_kind kind;
  double value, limit;
  double utilisation; /* NaN: none ("-") */
  int pass;           /* its excess is at most 0 */
  int violated;       /* its excess is above 0 (not NaN) */
} tt_review_constraint;

/* A load case by both models (no_equilibrium: a tensioned case whose
 * steady forces alone break the tether) and its verdict. */
typedef struct {
  int no_equilibrium;
  tt_snap_summary exact, approx;
  double critical_exact, critical_approx;
  double utilisation; /* snap velocity / critical velocity (infinite: none) */
  int arrested;       /* by the exact model */
} tt_review_case;

/* The truth model's damping settings a review checks every case at: the
 * file's retardation times and the ends of the materials' bands
 * (MODEL.md section 13), the same settings once. */
#define TT_REVIEW_DAMPING_MAX 3
/* The cases of the truth check: index 0 the system's snap (when the
 * file gives a snap velocity), k + 1 load case k. */
#define TT_REVIEW_TRUTH_CASES (1 + TT_LOAD_CASES_MAX)

/* One case by the truth model at one damping setting. */
typedef struct {
  int present;          /* the case exists (index 0: the file has a snap velocity) */
  int answered;         /* the truth model answered: critical velocity and response */
  int no_equilibrium;   /* a tensioned case whose steady forces alone break it */
  double critical_mps;  /* its lowest failing snap (0 without equilibrium; NaN unanswered) */
  /* its response at the case's snap velocity, run when the critical
   * velocity does not already say the snap fails (a response to complete
   * failure of a long chain is the costliest run of the review) */
  int responded;
  tt_snap_summary at;
} tt_review_truth_case;

/* One damping setting of the truth check and every case at it. */
typedef struct {
  char label[96];        /* "the file's damping", "band low end", "band high end" */
  char taus[128];        /* "tau 1e-06 s (primary), 1e-06 s (secondary), ..." */
  double tau_s[3];       /* primary, secondary, connector */
  int is_file;           /* the file's own retardation times */
  char reason[TT_DIAG_MESSAGE_SIZE + 64]; /* why a case went unanswered ("" none) */
  tt_review_truth_case cases[TT_REVIEW_TRUTH_CASES];
} tt_review_damping;

/* The status of one check of the review's verdict (review_verdict.h),
 * in the order the verdict ranks them: a failed check fails the design,
 * one not established (a model that could not answer, a value within a
 * model's own resolution of its limit, a sampled probability whose
 * interval straddles its limit) leaves it unsigned, a warning (damage or
 * a probability beyond a named threshold where the file sets no limit)
 * is shown but passes. */
typedef enum {
  TT_CHECK_FAIL = 0,
  TT_CHECK_NOT_ESTABLISHED = 1,
  TT_CHECK_WARNING = 2,
  TT_CHECK_PASS = 3
} tt_check_status;

/* One row of the requirements table and item of the verdict. */
typedef struct {
  char requirement[112]; /* "mass_max", "load case gust (tensioned)", "system snap (slack)" */
  char model[112];       /* who judged: "exact model", "lumped-mass model, band high end" */
  char quantity[64];     /* "critical velocity [m/s]" */
  char value[48], limit[48], margin[24]; /* as shown ("-": none) */
  char broken[32], peak[32];             /* a case's damage at its snap ("" none) */
  tt_check_status status;
  char finding[256];     /* what failed or is not established, in words ("" passes) */
  char fix[256];         /* what would make it pass ("" none) */
} tt_review_check;

/* The verdict: every check, and the worst of them. */
typedef struct {
  tt_review_check *checks; /* [count], owned */
  size_t count;
  size_t counts[4];        /* by tt_check_status */
  tt_check_status overall; /* FAIL, NOT_ESTABLISHED or PASS (warnings pass) */
} tt_review_verdict;

/* The conventional tethers of other areas the system-cost figure draws. */
#define TT_REVIEW_COST_RODS 8

/* The system cost (review_cost.h): the tailored design beside the
 * conventional tether at equal working load (system_cost.h, MODEL.md
 * section 15), with what tailoring buys and costs. */
typedef struct {
  tt_cost_comparison comparison;   /* every registered model, in tt_model_types' order */
  double working_load_N, safety_factor; /* tt_design_working_load() */
  const char *working_load_from;   /* "design.constraints.working_load", "system.airborne_force" */
  /* the comparison's entry of the review's truth model (model_count: none),
   * and of the model the verdict sentence quotes (the truth model where it
   * answered for both tethers, else the reference model) */
  size_t truth, quoted;
  int truth_reused;                /* the design's truth critical velocity is the truth check's */
  int has_power;                   /* system.kite and both diameters: the power losses are known */
  double energy_ratio;             /* design / conventional energy to failure (NaN: no conventional) */
  double mass_ratio, diameter_ratio; /* NaN where unknown */
  double power_loss_added;         /* design - conventional, a fraction (NaN without has_power) */
  double critical_added[TT_COST_MODELS_MAX]; /* design - conventional, per model (NaN: either unanswered) */
  double arrested_added[TT_COST_MODELS_MAX];
  /* the line of conventional tethers the figure draws (with has_power):
   * rods of the conventional's material and length from its area up to
   * the area whose power loss reaches the figure's largest, each with its
   * power loss, energy to failure and (with `rod_velocities`) critical
   * velocity by the comparison's model `rod_model` */
  size_t rod_count;
  double rod_power_loss[TT_REVIEW_COST_RODS], rod_energy_J[TT_REVIEW_COST_RODS];
  double rod_critical_mps[TT_REVIEW_COST_RODS];
  int rod_velocities;
  size_t rod_model;
} tt_review_cost;

/* A row of a table comparing two models: its label, the values, the
 * relative difference (tt_review_relative: may be infinite). */
typedef struct {
  const char *label;   /* "critical velocity [m/s]" */
  const char *quantity; /* in the verdict's words, "the critical velocity"; NULL: not there */
  double exact, other, gap;
  int beyond;          /* a quantity of the verdict beyond the search model's accuracy */
} tt_review_comparison;

typedef struct {
  const tt_problem *problem;
  const tt_review_inputs *inputs;
  tt_strengths *strengths;
  tt_capacity capacity;
  tt_model_capacity approx_capacity; /* the approximate model's view of the capacity */
  int models_prepared;
  /* the study's models by role (model.h): the reference (exact), the
   * search model (approx) and the truth model (lumped) */
  const tt_model_type *reference, *search, *truth;
  tt_model exact_model, approx_model; /* the reference and search models, prepared for the chain */
  double critical_exact, critical_approx;
  double conventional;      /* NaN without a primary material */
  double conventional_stretch_m;
  double mu, feff;
  double slack_ratio;       /* D / l_p */
  double critical_over_snap; /* critical velocity / snap velocity */
  double tailoring_margin_m;
  double tether_mass_ratio; /* tether mass / airborne mass */
  int heavy_tether;         /* above TT_REVIEW_HEAVY_TETHER */
  int has_snap;
  double u0, u_below, u_above;
  tt_snap_summary at_exact, at_approx, below_exact, below_approx, above_exact, above_approx;
  int arrests;              /* at the snap velocity, by the exact model */

  /* the approximate model against the exact one */
  double gap_critical;      /* relative */
  double gap_response;      /* the larger of elongation and end time at the snap velocity */
  int domain_outside;       /* outside the search model's validated domain */
  tt_model_domain domain;   /* its domain: the measured ratios and the limits, in words */
  int approx_off;           /* critical velocity beyond TT_DOMAIN_WARNING_GAP */
  int approx_same;          /* critical velocity within TT_REVIEW_SAME */
  int approx_trusted;       /* inside: within TT_REVIEW_CRITICAL_CLOSE and its accuracy */
  tt_review_comparison comparison[TT_REVIEW_COMPARISON_MAX]; /* exact against approximate */
  size_t comparison_count;
  size_t beyond_count;      /* rows beyond the stated accuracy */

  /* the design section: its constraints by the exact model */
  int has_design;
  const tt_design_spec *design;
  tt_design_metrics design_exact, design_approx;
  tt_review_constraint constraints[TT_CON_COUNT];
  size_t constraint_count;
  int design_feasible;      /* no constraint violated */

  /* the load cases */
  size_t case_count;
  tt_review_case cases[TT_LOAD_CASES_MAX];
  size_t cases_arrested;
  size_t case_closest;      /* case_count: none */
  double case_closest_utilisation;
  size_t case_damaged;      /* the survived case with most primaries broken; case_count: none */

  /* the optimization job behind it */
  int has_job;
  const tt_optimize_summary *job;
  int job_optimized;
  int has_start;
  tt_design_point start;
  int start_feasible;

  /* the lumped-mass truth check (lumped.h) */
  double transit_s;
  double response_s;        /* the massless response time it is measured against */
  double crossings;         /* response_s / transit_s (0 without a transit time) */
  int has_lumped;
  char lumped_reason[TT_DIAG_MESSAGE_SIZE + 64];
  double critical_lumped;
  tt_snap_summary at_lumped;
  tt_model_stats lumped_stats;
  char truth_settings[256]; /* the truth model's settings in words ("" without any) */
  char truth_method[256];   /* how it finds the critical velocity ("" for a closed form) */
  double lumped_gap_critical, lumped_gap_peak, lumped_gap_elongation, lumped_worst;
  int lumped_same_outcome, lumped_holds;
  /* every load case by the truth model: its critical velocity (its own
   * forces and start; 0 without equilibrium, NaN where the truth model
   * could not answer) */
  double lumped_case_critical[TT_LOAD_CASES_MAX];
  size_t lumped_cases_arrested;   /* snap velocity below it */
  /* every case by the truth model at every damping setting
   * (review_truth.h; damping_count 0 without a tether mass or a truth
   * model that runs) */
  size_t damping_count;
  tt_review_damping damping[TT_REVIEW_DAMPING_MAX];
  /* the one verdict over every check (review_verdict.h) */
  tt_review_verdict verdict;

  /* the Monte Carlo of the reliability section */
  int has_reliability;
  const tt_reliability_spec *reliability;
  tt_reliability_result mc;
  double median_energy_percent;   /* of the nominal energy to failure */
  double quantile_energy_percent;
  /* empirical distributions: energy to failure [J] and critical velocity
   * [m/s] at TT_REVIEW_CURVE_POINTS evenly spaced probabilities */
  double energy_curve[TT_REVIEW_CURVE_POINTS], critical_curve[TT_REVIEW_CURVE_POINTS];
  double curve_probability[TT_REVIEW_CURVE_POINTS];

  /* the system cost (review_cost.h) */
  tt_review_cost cost;

  /* a Pareto front beside it */
  const tt_pareto_table *pareto; /* NULL: none */
  double pareto_limit;           /* the file's own limit on the swept quantity, or NaN */
  double pareto_reviewed_x, pareto_reviewed_y; /* the reviewed design's values, or NaN */

  /* the profile of the job behind it */
  const tt_profile_table *profile; /* NULL: none */
  double profile_reviewed;         /* the reviewed design's objective (NaN: unknown) */
  int profile_quantile;            /* the objective is a quantile under scatter */
  size_t profile_rows[TT_REVIEW_PROFILE_ROWS]; /* the table's rows, ascending cells */
  double profile_percent[TT_REVIEW_PROFILE_ROWS]; /* exact against the reviewed design */
  int profile_percent_shown[TT_REVIEW_PROFILE_ROWS]; /* evaluated exactly, a non-zero reviewed value */
  size_t profile_row_count;

  /* the figures' curves */
  tt_review_trace quasi_exact, quasi_approx, quasi_conventional;
  size_t snap_count;                /* 1 with a snap velocity, else 0 */
  tt_review_snap snap[1];           /* at the snap velocity */
  tt_review_snap near[2];           /* just below and above the critical velocity */

  /* the lumped response figure (review_lumped.h): at the snap velocity,
   * by the truth model, when it has an envelope and the check completed */
  tt_review_lumped_response lumped_response;
} tt_review;

/* Assesses the review of `problem` with `inputs` (which must outlive the
 * record).  Returns TT_OK, or TT_ERR_NOMEM / TT_ERR_NONFINITE /
 * TT_ERR_INVALID (a profile of other cell counts) / a model's status with
 * `diag` set or not; release the record in every case. */
tt_status tt_review_assess(const tt_problem *problem, const tt_review_inputs *inputs,
                           tt_review *out, tt_diag *diag);
void tt_review_release(tt_review *review);

/* The label with its unit and the display scale of a Pareto or profile
 * quantity ("mass" -> "mass [kg]", 1; "energy_to_failure" -> "energy to
 * failure [MJ]", 1e-6). */
double tt_review_quantity_unit(const char *quantity, const char **label);

/* The relative difference of a from e ((a - e) / |e|; infinite for e = 0
 * unless a = e). */
double tt_review_relative(double a, double e);

/* 1 when a load case with snap velocity snap_mps is arrested by a model
 * whose critical velocity for it is critical_mps (a case at rest: when
 * it has an equilibrium, critical > 0; NaN: not arrested). */
int tt_review_case_arrested(double snap_mps, double critical_mps);

/* The system cost's entry (r->cost.comparison) whose critical velocities
 * the system-cost figure draws beside a sweep (review_cost.c): a
 * truth-steered design's truth model, any other's reference model (as the
 * sweep's own points are), else the quoted one (model_count: none). */
size_t tt_review_cost_velocity_model(const tt_review *r);

#endif
