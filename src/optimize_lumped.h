/* optimize_lumped.h: step 3c of the optimization job, the truth check of
 * the optimum with the tether's inertia (lumped.h; the method in
 * optimize.h). */
#ifndef TT_OPTIMIZE_LUMPED_H
#define TT_OPTIMIZE_LUMPED_H

#include "design.h"
#include "design_point.h"
#include "optimize.h"
#include "problem.h"

/* The lumped model's critical velocity of the optimum (its whole cells,
 * the problem's strength realisation, the system's masses and forces, a
 * just-taut start) and the least over it and every load case; with
 * truth_model: lumped, its verdict on critical_velocity_min.  out->status
 * says why the lumped model could not answer (TT_ERR_NOMEM: no verdict). */
void tt_optimize_lumped_check(const tt_problem *problem, const tt_design_spec *spec,
                              const tt_design_point *optimum, tt_lumped_check *out);

#endif
