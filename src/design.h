/* design.h: a design space over a problem's tether: the variables a
 * `design:` section frees, the constraints it imposes, and the evaluation
 * of one design point by either model.
 *
 * A design point is a vector of variable values in their physical units
 * (cells possibly real during the search).  tt_design_apply() maps it onto
 * a copy of the problem's chain; tt_design_evaluate() computes the
 * quantities every objective and constraint is made of, by the
 * approximate model (closed form, real n, identical cells) or by the exact
 * one (integer n, the problem's strength scatter if any).  Constraints are
 * reported as values g <= 0 when satisfied, scaled by their limits so that
 * g = 0.01 means "1 % past the limit".  Pure functions of plain data. */
#ifndef TT_DESIGN_H
#define TT_DESIGN_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "algorithm.h"
#include "chain.h"
#include "model.h"
#include "problem.h"
#include "status.h"
#include "system_cost.h"


/* The objectives, written once: X(id, key, minimised). */
#define TT_OBJECTIVE_TABLE(X)                          \
  X(TT_OBJECTIVE_ENERGY, "energy_to_failure", 0)       \
  X(TT_OBJECTIVE_CRITICAL_VELOCITY, "critical_velocity", 0) \
  X(TT_OBJECTIVE_MASS, "mass", 1)                      \
  X(TT_OBJECTIVE_ENERGY_QUANTILE, "energy_quantile", 0) \
  X(TT_OBJECTIVE_CRITICAL_VELOCITY_QUANTILE, "critical_velocity_quantile", 0) \
  X(TT_OBJECTIVE_ARRESTED_SNAP_ENERGY, "arrested_snap_energy", 0) \
  X(TT_OBJECTIVE_POWER_LOSS, "power_loss", 1)

typedef enum {
#define TT_OBJECTIVE_ID(id, ...) id,
  TT_OBJECTIVE_TABLE(TT_OBJECTIVE_ID)
#undef TT_OBJECTIVE_ID
  TT_OBJECTIVE_COUNT
} tt_objective;

/* The key of an objective ("energy_to_failure", "critical_velocity",
 * "mass", "energy_quantile", "critical_velocity_quantile",
 * "arrested_snap_energy"), and whether it is minimised (mass) or
 * maximised.  The two quantile objectives are the reliability section's
 * lower quantile of the distribution under strength scatter
 * (reliability.h): a design for reliability.  arrested_snap_energy is the
 * energy of the lowest failing snap of the system's case, 1/2 mu v_c^2 +
 * Feff d_c (d_c the elongation at which that snap fails the tether):
 * the energy to failure by a massless model, what the tether takes
 * before the first break cascades under the inertia rule (MODEL.md
 * section 14).  power_loss (minimised) is the fraction of the kite's
 * zero-drag crosswind power the tether's drag takes (system_cost.h,
 * MODEL.md section 15; needs system.kite). */
const char *tt_objective_name(tt_objective objective);
int tt_objective_minimised(tt_objective objective);

/* The design variables, written once: X(id, key, unit). */
#define TT_VARIABLE_TABLE(X)                                  \
  X(TT_VAR_CELLS, "cells", "")                                \
  X(TT_VAR_PRIMARY_AREA, "primary.area", "m^2")               \
  X(TT_VAR_SECONDARY_AREA, "secondary.area", "m^2")           \
  X(TT_VAR_CONNECTOR_AREA, "connector.area", "m^2")           \
  X(TT_VAR_PRIMARY_LENGTH, "primary.length", "m")             \
  X(TT_VAR_SECONDARY_LENGTH, "secondary.length", "m")         \
  X(TT_VAR_CONNECTOR_LENGTH, "connector.length", "m")         \
  X(TT_VAR_SLACK_RATIO, "slack_ratio", "")                    \
  X(TT_VAR_PRIMARY_LOAD, "primary.breaking_load", "N")        \
  X(TT_VAR_PRIMARY_RIGIDITY, "primary.axial_rigidity", "N")   \
  X(TT_VAR_SECONDARY_LOAD, "secondary.breaking_load", "N")    \
  X(TT_VAR_SECONDARY_RIGIDITY, "secondary.axial_rigidity", "N") \
  X(TT_VAR_CONNECTOR_LOAD, "connector.breaking_load", "N")    \
  X(TT_VAR_CONNECTOR_RIGIDITY, "connector.axial_rigidity", "N")

typedef enum {
#define TT_VARIABLE_ID(id, ...) id,
  TT_VARIABLE_TABLE(TT_VARIABLE_ID)
#undef TT_VARIABLE_ID
  TT_VAR_COUNT
} tt_var_kind;

/* The key of a variable ("cells", "primary.area", "slack_ratio", ...) and
 * its unit ("", "m^2", "m", "N"). */
const char *tt_var_name(tt_var_kind kind);
const char *tt_var_unit(tt_var_kind kind);

/* The variable of a key, or TT_VAR_COUNT when there is none. */
tt_var_kind tt_var_from_name(const char *name);

typedef struct {
  tt_var_kind kind;
  double min, max;   /* bounds, min <= max (cells: whole numbers) */
  double start;      /* starting value, within the bounds */
  int has_start;     /* 0: start from the tether's own value, clamped */
} tt_variable;

/* The constraints a design: section can set, written once, in the order of
 * their keys: X(id, key, the quantity it limits, its unit, sense, the
 * smallest limit the key takes, whether that one is allowed (1) or only
 * limits above it (0), the largest limit, the default limit (NAN: off
 * unless given)).  TT_UPPER: quantity <= limit; TT_LOWER: >= limit.  The
 * working load's limit is working_load x safety_factor. */
#define TT_CONSTRAINT_TABLE(X)                                                                 \
  X(TT_CON_MASS_MAX, "mass_max", "mass", "kg", TT_UPPER, 0, 0, INFINITY, NAN)                  \
  X(TT_CON_LENGTH_MIN, "length_min", "length", "m", TT_LOWER, 0, 0, INFINITY, NAN)             \
  X(TT_CON_LENGTH_MAX, "length_max", "length", "m", TT_UPPER, 0, 0, INFINITY, NAN)             \
  X(TT_CON_ELONGATION_MAX, "elongation_max", "elongation_at_failure", "m", TT_UPPER, 0, 0,     \
    INFINITY, NAN)                                                                             \
  X(TT_CON_ELONGATION_RATIO_MAX, "elongation_max_ratio", "elongation_ratio", "", TT_UPPER, 0,  \
    0, INFINITY, NAN)                                                                          \
  X(TT_CON_WORKING_LOAD, "working_load", "first_break_force", "N", TT_LOWER, 0, 0, INFINITY,   \
    NAN)                                                                                       \
  X(TT_CON_STRENGTH_RATIO_MIN, "strength_ratio_min", "strength_ratio", "", TT_LOWER, 1, 1, 100, \
    1.1)                                                                                       \
  X(TT_CON_PEAK_FORCE_MAX, "peak_force_max", "ultimate_force", "N", TT_UPPER, 0, 0, INFINITY,  \
    NAN)                                                                                       \
  X(TT_CON_ENERGY_MIN, "energy_min", "energy_to_failure", "J", TT_LOWER, 0, 0, INFINITY, NAN)  \
  X(TT_CON_CRITICAL_VELOCITY_MIN, "critical_velocity_min", "critical_velocity", "m/s",         \
    TT_LOWER, 0, 0, INFINITY, NAN)                                                             \
  X(TT_CON_FIRST_BREAK_PROBABILITY_MAX, "first_break_probability_max",                        \
    "first_break_probability", "", TT_UPPER, 0, 0, 1, NAN)                                     \
  X(TT_CON_ARREST_PROBABILITY_MIN, "arrest_probability_min", "arrest_probability", "",         \
    TT_LOWER, 0, 0, 1, NAN)                                                                    \
  X(TT_CON_ENERGY_QUANTILE_MIN, "energy_quantile_min", "energy_quantile", "J", TT_LOWER, 0, 0, \
    INFINITY, NAN)                                                                             \
  X(TT_CON_CRITICAL_VELOCITY_QUANTILE_MIN, "critical_velocity_quantile_min",                  \
    "critical_velocity_quantile", "m/s", TT_LOWER, 0, 0, INFINITY, NAN)                        \
  X(TT_CON_POWER_LOSS_MAX, "power_loss_max", "power_loss", "", TT_UPPER, 0, 0, 1, NAN)         \
  X(TT_CON_DIAMETER_MAX, "diameter_max", "diameter", "m", TT_UPPER, 0, 0, INFINITY, NAN)

enum { TT_LOWER = 0, TT_UPPER = 1 };

typedef enum {
#define TT_CONSTRAINT_ID(id, ...) id,
  TT_CONSTRAINT_TABLE(TT_CONSTRAINT_ID)
#undef TT_CONSTRAINT_ID
  TT_CON_LOAD_CASES, /* arrest_all_load_cases: true: every load case arrested */
  TT_CON_TAILORING, /* built in, always on, no key: D > Pp / kp */
  TT_CON_COUNT
} tt_constraint_kind;

/* The constraints with a number key come first, then the one set by a
 * true/false key (arrest_all_load_cases: load_case_margin >= 1), then the
 * built-in one. */
#define TT_CON_KEYED TT_CON_LOAD_CASES

/* Defaults of the design section (src/MODEL.md section 6). */
#define TT_DEFAULT_SAFETY_FACTOR 1.0
#define TT_DEFAULT_ALGORITHM TT_ALGORITHM_GN_ISRES
#define TT_DEFAULT_LOCAL_ALGORITHM TT_ALGORITHM_LN_COBYLA
#define TT_DEFAULT_MAX_EVALUATIONS 20000
#define TT_DEFAULT_RELATIVE_TOLERANCE 1e-6
#define TT_DEFAULT_SEED 1
#define TT_DEFAULT_RECHECK_TOLERANCE 0.01
#define TT_DEFAULT_FEASIBILITY_TOLERANCE 1e-9

/* 1 when constraint `kind` bounds its quantity from above (mass_max, ...),
 * 0 from below (length_min, working_load, ..., the tailoring margin). */
int tt_constraint_upper(tt_constraint_kind kind);

/* The constraint's key ("mass_max", ..., "tailoring" for the built-in
 * one), the quantity it limits ("mass", ..., "tailoring_margin") and that
 * quantity's unit. */
const char *tt_constraint_name(tt_constraint_kind kind);
const char *tt_constraint_quantity(tt_constraint_kind kind);
const char *tt_constraint_unit(tt_constraint_kind kind);

/* The reliability: section: strength scatter as the design criterion
 * (reliability.h).  The design section keeps a copy, so that every
 * evaluation of a design can state its reliability. */
typedef struct {
  int present;
  double modulus[3];           /* Weibull moduli of primary, secondary, connector */
  double reference_length_m;   /* 0: no size effect */
  uint64_t samples;            /* realisations of a run and of every re-check */
  uint64_t seed;
  double quantile;             /* the lower quantile quoted and optimized */
  /* reliability.model: a model with the truth role (model.h) that finds
   * each realisation's critical velocity and every load case's arrest;
   * NULL: the reference model's quasi-static walk (sampling.h), the
   * default.  Energy to failure, elongation, first break force and
   * progression stay the walk's in either case. */
  const tt_model_type *model;
  tt_mark mark;
} tt_reliability_spec;

typedef struct {
  int present;                    /* the file has a design: section */
  tt_objective objective;
  tt_mark objective_mark;         /* where the file names it */
  tt_variable variables[TT_VAR_COUNT];
  size_t variable_count;
  int enabled[TT_CON_COUNT];      /* which constraints apply */
  double limit[TT_CON_COUNT];     /* their limits (working load: sf * load) */
  double working_load_N, safety_factor;
  /* optimizer settings */
  tt_algorithm algorithm;         /* of the global stage (algorithm.h) */
  tt_algorithm local_algorithm;   /* of the local polish, or TT_ALGORITHM_NONE */
  uint64_t max_evaluations;
  double relative_tolerance;
  uint64_t seed;
  double recheck_tolerance;
  double feasibility_tolerance;   /* a constraint is met when g <= this */
  tt_mark constraint_mark[TT_CON_COUNT]; /* where the file sets each one (0: not given) */
  tt_reliability_spec reliability; /* a copy of the study's (present: the file has one) */
  /* design.truth_model: a model with the truth role (model.h) that
   * judges critical_velocity_min; NULL: the reference model judges every
   * constraint (truth_model: exact, the default) */
  const tt_model_type *truth_model;
  tt_mark truth_mark;
  /* the truth-steered search's corrections (MODEL.md section 14): the
   * massless models' inertia-aware critical velocity of the system's case
   * (index 0) and of load case k (index k + 1) is divided by this factor
   * (>= 1; 0 reads as 1) before a constraint or objective sees it */
  double truth_correction[1 + TT_LOAD_CASES_MAX];
  /* the overshoot factor of the steady force's step in a just-taut case
   * (the same indices; 0 reads as 2, the massless value) */
  double truth_overshoot[1 + TT_LOAD_CASES_MAX];
} tt_design_spec;

/* 1 when the study's truth model has the tether's inertia
 * (design.truth_model: lumped): the massless models then judge
 * critical_velocity_min, arrest_all_load_cases and the velocity
 * objectives by the inertia rule, and the optimization job steers by the
 * truth model (optimize.h, step 3c). */
int tt_design_steered(const tt_design_spec *spec);

/* Who judges constraint `kind` of a design, for reports: a steered job's
 * velocity constraints the truth model's title where it answered
 * (`truth_answered`; else "inertia rule", MODEL.md section 14), the
 * first-break probability its closed form, a sampled quantity the Monte
 * Carlo re-check, every other the reference model's title. */
const char *tt_design_constraint_judge(const tt_design_spec *spec, tt_constraint_kind kind,
                                       int truth_answered);

/* The working load the conventional tether at equal working load is
 * sized for (system_cost.h): design.constraints.working_load with its
 * safety factor where the design section sets it, else the system's
 * steady traction (airborne_force) with a safety factor of 1; `source`
 * names which ("design.constraints.working_load",
 * "system.airborne_force").  *load_N is 0 when neither is set. */
void tt_design_working_load(const tt_design_spec *spec, const tt_problem *problem,
                            double *load_N, double *safety_factor, const char **source);

/* The margin >= 1 by which the conventional tether at equal working load
 * (system_cost.h) exceeds working_load x safety_factor so that it meets
 * the design's first-break probability too: where the design section
 * sets first_break_probability_max (with its reliability section), the
 * least factor at which the weakest of the chain's cell count of rod
 * pieces (the same Weibull modulus and size effect as the primaries,
 * tt_reliability_means) breaks below working_load x safety_factor with at
 * most that probability (MODEL.md section 15); 1 otherwise. */
double tt_design_conventional_margin(const tt_design_spec *spec, const tt_problem *problem,
                                     const tt_chain *chain, double cells);

/* The strongest a rival rod may be (tt_cost_compare_sized): the design
 * section's peak_force_max where it sets one (a rod arrests a snap only up
 * to its breaking load), else INFINITY. */
double tt_design_rod_cap(const tt_design_spec *spec);

/* tt_cost_compare_sized() for `chain` of `problem` at `cells` against the
 * conventional tether the design section sizes: its working load and
 * safety factor (tt_design_working_load), margin
 * (tt_design_conventional_margin) and cap (tt_design_rod_cap); *source as
 * tt_design_working_load's.  Returns as tt_cost_compare_sized(). */
tt_status tt_design_cost_compare(const tt_design_spec *spec, const tt_problem *problem,
                                 const tt_chain *chain, const tt_strengths *strengths,
                                 double cells, const tt_model_type *only,
                                 tt_cost_comparison *out, const char **source);

/* The correction of case `index` (0: the system's case, k + 1: load case
 * k), at least 1. */
double tt_design_truth_correction(const tt_design_spec *spec, size_t index);

/* 1 for a constraint whose quantity comes from the Monte Carlo over
 * strength scatter (arrest_probability_min, energy_quantile_min,
 * critical_velocity_quantile_min); 1 for a quantile objective. */
int tt_constraint_sampled(tt_constraint_kind kind);
int tt_objective_sampled(tt_objective objective);

/* The limit of enabled constraint `kind` as reports print it (0 for the
 * tailoring margin). */
double tt_design_constraint_limit(const tt_design_spec *spec, tt_constraint_kind kind);

/* 1 when the objective or an enabled constraint is a quantity of the
 * Monte Carlo over strength scatter (energy_quantile,
 * critical_velocity_quantile, arrest_probability); first_break_probability
 * is in closed form and needs no sampling. */
int tt_design_needs_sampling(const tt_design_spec *spec);

/* 1 when the objective or an enabled constraint needs a reliability:
 * section (the quantile objectives and the four probability and quantile
 * constraints). */
int tt_design_needs_reliability(const tt_design_spec *spec);

/* The pareto: section: an epsilon-constraint sweep of one quantity's limit
 * (the swept quantity is minimised across the front) while another is
 * maximised at every point. */
typedef enum {
  TT_SWEEP_MASS = 0,               /* replaces mass_max */
  TT_SWEEP_LENGTH = 1,             /* replaces length_max */
  TT_SWEEP_ELONGATION = 2,         /* replaces elongation_max */
  TT_SWEEP_POWER_LOSS = 3          /* replaces power_loss_max */
} tt_sweep_quantity;

typedef struct {
  int present;
  tt_sweep_quantity minimize;
  tt_objective maximize;           /* energy_to_failure or critical_velocity */
  size_t points;                   /* >= 2 */
  double range_min, range_max;     /* 0 < min < max */
} tt_pareto_spec;

/* "mass", "length", "elongation_at_failure", "power_loss". */
const char *tt_sweep_name(tt_sweep_quantity quantity);

/* The constraint a swept quantity's limit replaces. */
tt_constraint_kind tt_sweep_constraint(tt_sweep_quantity quantity);

/* 1 when at least one enabled constraint bounds the objective (for a
 * maximised one: mass_max, elongation_max, length_max, peak_force_max or
 * power_loss_max;
 * for mass: energy_min, critical_velocity_min, working_load, length_min
 * or one of the four reliability constraints). */
int tt_design_objective_bounded(const tt_design_spec *spec);

/* The variable values of a problem's own tether, unclamped (what a point
 * file's tether says). */
void tt_design_values(const tt_problem *problem, const tt_design_spec *spec, double *x);

/* Fills the defaults of an absent design section: the constraints with a
 * default limit in TT_CONSTRAINT_TABLE (strength_ratio_min 1.1) and the
 * tailoring condition enabled, the TT_DEFAULT_ settings. */
void tt_design_spec_defaults(tt_design_spec *spec);

/* Quantities of one design point. */
typedef struct {
  double cells;
  double energy_to_failure_J;
  double critical_velocity_mps;
  double mass_kg;
  double length_m;
  double elongation_at_failure_m;
  double first_break_force_N;
  double ultimate_force_N;
  double strength_ratio;
  double tailoring_margin_m;     /* D - Pp/kp (strongest primary with scatter) */
  double slack_m;
  /* under strength scatter (reliability section): the probability that the
   * weakest primary breaks below safety_factor x working_load, in closed
   * form (NaN without a reliability section or a working load); the
   * Monte Carlo's quantiles and arrest probability (NaN when not sampled) */
  double first_break_probability;
  /* the load cases (problem.h): the least critical velocity / snap
   * velocity over the cases (+inf without cases or when every case starts
   * at rest; 0 when a tensioned case has no equilibrium) */
  double load_case_margin;
  double load_case_critical_min; /* the least critical velocity over the cases (+inf without) */
  double energy_quantile_J;
  double critical_velocity_quantile_mps;
  double arrest_probability;
  /* steered (tt_design_steered): the system case's critical velocity by
   * the inertia rule (MODEL.md section 14: the first break cascades, so
   * the lowest snap that breaks a primary, with the tether's Rayleigh
   * mass), divided by its correction; the truth model's own value once
   * the truth check has judged the design.  NaN when not steered: the
   * model's critical_velocity_mps judges.  load_case_margin and
   * load_case_critical_min then hold the same rule's values. */
  double inertia_critical_mps;
  /* 1/2 mu v_c^2 + Feff d_c of the system's case by the judging rule
   * (tt_objective_name) [J] */
  double arrested_snap_energy_J;
  /* what the tether costs the system (system_cost.h): the tailored
   * cross-section's diameter (NaN when an element is given directly) and
   * the power loss of its drag (NaN also without system.kite) */
  double diameter_m;
  double power_loss;
} tt_design_metrics;

/* The mean breaking loads of the chain's primary, secondary and connector
 * under the reliability section's size effect: nominal x (reference_length
 * / l)^(1/m) for an element of length l > 0 when reference_length > 0,
 * the nominal load otherwise. */
void tt_reliability_means(const tt_chain *chain, const tt_reliability_spec *spec,
                          double means[3]);

/* Fills m's first_break_probability for `chain` at (real) cell count
 * `cells`, in closed form, and marks the sampled quantities NaN (not
 * sampled). */
void tt_design_reliability_closed_form(const tt_design_spec *spec, const tt_chain *chain,
                                       double cells, tt_design_metrics *m);

/* A constraint is "active" when its relative margin is at most this (and
 * not below minus its allowance). */
#define TT_ACTIVE_MARGIN 1e-4

/* The value of a metric a constraint limits (tailoring: the margin). */
double tt_design_constraint_value(tt_constraint_kind kind, const tt_design_metrics *m);

/* Scaled constraint value g (<= 0 when satisfied) of an enabled
 * constraint. */
double tt_design_constraint(const tt_design_spec *spec, tt_constraint_kind kind,
                            const tt_design_metrics *m);

/* The state of enabled constraint `kind` at metrics m: "violated" (past
 * its allowance), "active" (margin at most TT_ACTIVE_MARGIN) or
 * "inactive"; *margin gets the relative margin -g. */
const char *tt_design_constraint_state(const tt_design_spec *spec, tt_constraint_kind kind,
                                       const tt_design_metrics *m, double *margin);

/* The allowance of constraint `kind` in scaled units: the spec's
 * feasibility tolerance, except for the tailoring condition, which the
 * models need strictly (0). */
double tt_design_allowance(const tt_design_spec *spec, tt_constraint_kind kind);

/* How far constraint `kind`'s scaled value g lies past its allowance (<= 0
 * when met); a violated tailoring condition counts 1 more, so that any
 * untailored design ranks below every tailored one.  A non-finite g
 * counts as 1. */
double tt_design_excess(const tt_design_spec *spec, tt_constraint_kind kind, double g);

/* The worst scaled violation of the enabled constraints, each less its
 * allowance: <= 0 exactly when every constraint is met within the
 * feasibility tolerance.  A non-finite constraint value counts as 1; a
 * violated tailoring condition counts 1 more than its value, so that any
 * untailored design ranks below every tailored one. */
double tt_design_violation(const tt_design_spec *spec, const tt_design_metrics *m);

/* The objective's value in its own units (J, m/s or kg). */
double tt_design_objective_value(const tt_design_spec *spec, const tt_design_metrics *m);

/* 1 when `a` is a better objective value than `b`. */
int tt_design_better(const tt_design_spec *spec, double a, double b);

/* Maps variable values x[k] (in the order of spec->variables) onto a copy
 * of `base` (the problem's chain) given the problem's element specs: an
 * area gives every value of the element's material x area (its damping
 * too, tt_material_element), a rigidity of an element given directly
 * scales its dynamic axial rigidity with it (when it has one).
 * *cells_out is the real cell count (x of cells, or base->cells). */
void tt_design_apply(const tt_problem *problem, const tt_design_spec *spec,
                     const double *x, tt_chain *chain, double *cells_out);

/* Areas [m^2] of the primary, secondary and connector at a design point:
 * the variable's value where an area is free, the problem's own otherwise
 * (0 for an element not given by material). */
void tt_design_areas(const tt_problem *problem, const tt_design_spec *spec,
                     const double *x, double areas[3]);

/* The variable values of the problem's own tether, each clamped into its
 * bounds (or the variable's start when given). */
void tt_design_start(const tt_problem *problem, const tt_design_spec *spec, double *x);

/* The study's model of `role` (model.h): the search model the optimizer
 * steers by, the reference model that re-checks every optimum, the truth
 * model (design.truth_model, else the table's default truth model).
 * `spec` may be NULL (the table's defaults). */
const tt_model_type *tt_design_model(const tt_design_spec *spec, tt_model_role role);

/* Evaluates a design point by model `type` (model.h): a model with
 * real_cells (the search model) at the real cell count `cells` with
 * identical cells, any other at whole cells = chain->cells with the
 * problem's strength scatter when it has one.  Returns TT_OK,
 * TT_ERR_NONFINITE, TT_ERR_NOMEM or TT_ERR_TAILORING (a drawn primary too
 * strong for the slack: the model does not hold, but every metric is
 * filled, the margin negative, so a caller can still tell how far off the
 * design is). */
tt_status tt_design_evaluate(const tt_problem *problem, const tt_model_type *type,
                             const tt_chain *chain, double cells, tt_design_metrics *m);

/* 1 when the spec needs the load cases' critical velocities
 * (arrest_all_load_cases, or critical_velocity_min, which holds for every
 * case) and the problem has load cases. */
int tt_design_needs_load_cases(const tt_design_spec *spec, const tt_problem *problem);

/* Fills m's load_case_margin and load_case_critical_min by model `type`
 * at `cells` (as tt_design_evaluate: real for the search model); without
 * it they stay +inf (no case can fail).  Returns TT_OK, TT_ERR_NOMEM or
 * TT_ERR_NONFINITE. */
tt_status tt_design_evaluate_load_cases(const tt_problem *problem, const tt_model_type *type,
                                        const tt_chain *chain, double cells,
                                        tt_design_metrics *m);

/* Evaluates a design point as tt_design_evaluate() and adds what the design
 * section asks beyond the model: the load cases' critical velocities when
 * a constraint needs them and the closed-form first-break probability (the
 * sampled quantities stay NaN: the caller samples).  Same returns. */
tt_status tt_design_evaluate_for(const tt_problem *problem, const tt_design_spec *spec,
                                 const tt_model_type *type, const tt_chain *chain, double cells,
                                 tt_design_metrics *m);

/* One case of the inertia rule (MODEL.md section 14): the first stage's
 * threshold F1 and compliance c_0, the case's effective steady force, its
 * reduced mass with the tether's Rayleigh share, its start d0 and
 * whether it starts just taut (slack), the overshoot factor of the
 * steady force's step the rule takes for it (2 massless) and the rule's
 * lowest snap velocity that breaks a primary. */
typedef struct {
  double f1_N, c0_mpn, force_N, mu_kg, d0_m;
  int slack;
  double overshoot;
  double velocity_mps;
} tt_inertia_case;

/* The rule's cases by massless model `type` (a model with needs_system
 * refuses: TT_ERR_RANGE): out[0] the system's case (just taut), out[k + 1]
 * load case k; the overshoot of a just-taut case from
 * spec->truth_overshoot (spec may be NULL: 2).  Uncorrected by
 * truth_correction.  Returns TT_OK, TT_ERR_NOMEM or TT_ERR_NONFINITE. */
tt_status tt_design_inertia_cases(const tt_problem *problem, const tt_design_spec *spec,
                                  const tt_model_type *type, const tt_chain *chain, double cells,
                                  tt_inertia_case *out);

/* The rule's velocity of case c with overshoot factor `overshoot`:
 * 1/2 mu v^2 = d1^2/(2 c_0) - overshoot/2 Feff d1 just taut,
 * (d1 - d0)^2 / (2 c_0) tensioned (d1 = F1 c_0); 0 where not positive. */
double tt_inertia_velocity(const tt_inertia_case *c, double overshoot);

/* The overshoot factor with which the rule gives `velocity` for
 * just-taut case c: (F1 - mu v^2 / d1) / Feff (NaN for a tensioned case
 * or no steady force). */
double tt_inertia_overshoot_for(const tt_inertia_case *c, double velocity);

/* The steered velocities of metrics m from one critical velocity per
 * case (critical[0] the system's, critical[k + 1] load case k's):
 * inertia_critical_mps, load_case_critical_min and load_case_margin. */
void tt_design_set_case_velocities(const tt_problem *problem, const double *critical,
                                   tt_design_metrics *m);

/* The overshoot factor of case `index` (> 0; 0 reads as 2). */
double tt_design_truth_overshoot(const tt_design_spec *spec, size_t index);

/* The same by the approximate model (real n, identical cells).  Returns
 * TT_OK, or TT_ERR_NONFINITE (metrics then unusable). */
tt_status tt_design_evaluate_approx(const tt_problem *problem, const tt_chain *chain,
                                    double cells, tt_design_metrics *m);

/* The same by the exact model at whole cells = chain->cells, with the
 * problem's strength scatter when it has one. */
tt_status tt_design_evaluate_exact(const tt_problem *problem, const tt_chain *chain,
                                   tt_design_metrics *m);

#endif
