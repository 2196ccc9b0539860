/* optimize_truth.c: the truth check of an optimum by the study's truth
 * model (optimize_truth.h). */
#include "optimize_truth.h"

#include <math.h>
#include <string.h>

#include "model.h"
#include "snap.h"
#include "strength.h"

void tt_optimize_truth_check(const tt_problem *problem, const tt_design_spec *spec,
                             const tt_design_point *optimum, tt_truth_check *out) {
  memset(out, 0, sizeof *out);
  out->run = 1;
  out->model = tt_design_model(spec, TT_ROLE_TRUTH);
  out->exact_critical_velocity_mps = optimum->exact.critical_velocity_mps;
  out->critical_velocity_mps = out->first_break_velocity_mps = NAN;
  out->segments_converged = -1;
  tt_strengths *strengths = NULL;
  tt_status status = TT_OK;
  if (problem->scatter.enabled) {
    status = tt_strengths_draw(&optimum->chain, &problem->scatter, &strengths, NULL);
  }
  tt_model truth;
  truth.type = NULL;
  if (status == TT_OK) {
    status = tt_model_prepare(&truth, out->model, &optimum->chain, strengths,
                              (double)optimum->chain.cells, &problem->models, NULL);
  }
  tt_snap_setup setup;
  if (status == TT_OK) {
    status = tt_snap_setup_init(&setup, &optimum->chain, strengths, &problem->system, 1.0, NULL);
  }
  if (status == TT_OK) {
    tt_model_critical found;
    status = tt_model_critical_of(&truth, &setup, &found);
    out->critical_velocity_mps = found.critical_mps;
    out->first_break_velocity_mps = found.first_break_mps;
    out->segments_per_element = found.segments_per_element;
    out->segments_converged = found.segments_converged;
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
      status = tt_model_critical_velocity_for(&truth, &setup, &critical);
    }
    if (critical < out->critical_velocity_min_mps) out->critical_velocity_min_mps = critical;
  }
  tt_model_release(&truth);
  tt_strengths_destroy(strengths);
  out->status = status;
  out->judges = spec->truth_model != NULL && spec->enabled[TT_CON_CRITICAL_VELOCITY_MIN];
  if (out->judges) {
    const double limit = spec->limit[TT_CON_CRITICAL_VELOCITY_MIN];
    out->met = status == TT_OK &&
               1.0 - out->critical_velocity_min_mps / limit <= spec->feasibility_tolerance;
  }
}
