/* optimize_truth.h: step 3c of the optimization job, the truth check of
 * the optimum by the study's truth model (model.h's truth role: the
 * lumped-mass model, with the tether's inertia; the method in
 * optimize.h). */
#ifndef TT_OPTIMIZE_TRUTH_H
#define TT_OPTIMIZE_TRUTH_H

#include "design.h"
#include "design_point.h"
#include "optimize.h"
#include "problem.h"

/* The truth model's critical velocity of the optimum (its whole cells,
 * the problem's strength realisation, the system's masses and forces, a
 * just-taut start), with that case's first-break velocity and
 * discretisation, and the least over it and every load case; with
 * design.truth_model naming it, its verdict on critical_velocity_min.
 * out->status says why the truth model could not answer (TT_ERR_NOMEM:
 * no verdict). */
void tt_optimize_truth_check(const tt_problem *problem, const tt_design_spec *spec,
                             const tt_design_point *optimum, tt_truth_check *out);

#endif
