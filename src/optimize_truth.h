/* optimize_truth.h: step 3c of the optimization job, the truth check of
 * the optimum by the study's truth model (model.h's truth role: the
 * lumped-mass model, with the tether's inertia; the method in
 * optimize.h), and what the steered search asks of it. */
#ifndef TT_OPTIMIZE_TRUTH_H
#define TT_OPTIMIZE_TRUTH_H

#include <float.h>

#include "design.h"
#include "design_point.h"
#include "optimize.h"
#include "problem.h"

/* A load case at rest (snap velocity 0) under arrest_all_load_cases:
 * any positive critical velocity meets it, 0 (the steady forces alone
 * break a primary: no equilibrium) does not. */
#define TT_TRUTH_AT_REST DBL_MIN

/* What the design section asks of every case's critical velocity
 * (index 0 the system's case, k + 1 load case k): critical_velocity_min
 * where it is on, and for a load case under arrest_all_load_cases at
 * least its snap velocity (TT_TRUTH_AT_REST for one at rest); 0 where
 * nothing is asked. */
void tt_truth_requirements(const tt_problem *problem, const tt_design_spec *spec,
                           double *required);

/* 1 when the truth model's critical velocity `truth` of a case meets
 * `required`: nothing asked, or truth >= required (1 + the truth model's
 * critical_tolerance), so that no value within the truth model's own
 * resolution of the limit passes (a verdict its noise could flip). */
int tt_truth_case_met(const tt_design_spec *spec, double required, double truth);

/* The truth model's critical velocity of the optimum (its whole cells,
 * the problem's strength realisation, the system's masses and forces, a
 * just-taut start), with that case's first-break velocity and
 * discretisation, every load case's, and the least over them; with
 * design.truth_model naming it, its verdict on critical_velocity_min (and
 * steered, tt_design_steered, on every requirement of
 * tt_truth_requirements), and for the objective arrested_snap_energy its
 * value by the truth model.  A set stop flag (may be NULL) ends it between
 * cases with out->interrupted set (no verdict).  out->status says why the
 * truth model could not answer (TT_ERR_NOMEM: no verdict). */
void tt_optimize_truth_check(const tt_problem *problem, const tt_design_spec *spec,
                             const tt_design_point *optimum,
                             const volatile sig_atomic_t *stop, tt_truth_check *out);

#endif
