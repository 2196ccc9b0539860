/* optimize_lumped.c: the lumped-mass truth check of an optimum
 * (optimize_lumped.h). */
#include "optimize_lumped.h"

#include <math.h>
#include <string.h>

#include "lumped.h"
#include "snap.h"
#include "strength.h"

/* The lumped model's critical velocity of the optimum (its whole cells,
 * the problem's strength realisation, the system's masses and forces, a
 * just-taut start) and, with truth_model: lumped, its verdict on
 * critical_velocity_min. */
void tt_optimize_lumped_check(const tt_problem *problem, const tt_design_spec *spec,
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
