/* optimize_truth.c: the truth check of an optimum by the study's truth
 * model (optimize_truth.h). */
#include "optimize_truth.h"

#include <math.h>
#include <string.h>

#include "model.h"
#include "snap.h"
#include "strength.h"

void tt_truth_requirements(const tt_problem *problem, const tt_design_spec *spec,
                           double *required) {
  const double floor_mps =
      spec->enabled[TT_CON_CRITICAL_VELOCITY_MIN] ? spec->limit[TT_CON_CRITICAL_VELOCITY_MIN] : 0.0;
  required[0] = floor_mps;
  for (size_t k = 0; k < problem->load_case_count; ++k) {
    const double snap = problem->load_cases[k].snap_velocity_mps;
    const double arrest = snap > 0 ? snap : TT_TRUTH_AT_REST;
    required[k + 1] = spec->enabled[TT_CON_LOAD_CASES] ? fmax(floor_mps, arrest) : floor_mps;
  }
}

int tt_truth_case_met(const tt_design_spec *spec, double required, double truth) {
  if (!(required > 0)) return 1;
  if (required <= TT_TRUTH_AT_REST) return truth > 0;
  const double noise = tt_design_model(spec, TT_ROLE_TRUTH)->critical_tolerance;
  return truth >= required * (1.0 + noise);
}

/* 1/2 mu v_c^2 + Feff d_c by the truth model: d_c the largest elongation
 * of the response at v_c, the lowest failing snap (0 when the steady
 * force alone fails the tether: no snap is arrested; NaN when it cannot
 * be run). */
static double arrested_snap_energy(const tt_model *truth, const tt_design_point *optimum,
                                   const tt_strengths *strengths, const tt_system *system,
                                   double critical_mps) {
  if (!(critical_mps > 0)) return 0.0;
  tt_snap_setup setup;
  if (tt_snap_setup_init(&setup, &optimum->chain, strengths, system, critical_mps, NULL) != TT_OK) {
    return NAN;
  }
  tt_snap_summary summary;
  if (tt_model_summary(truth, &setup, &summary) != TT_OK) return NAN;
  return 0.5 * tt_system_reduced_mass(system) * critical_mps * critical_mps +
         tt_system_effective_force(system) * summary.max_elongation_m;
}

/* 1 when a just-taut case under `a` is the system's case `b`: the same
 * masses, forces, station velocity and rise time. */
static int same_forces(const tt_system *a, const tt_system *b) {
  return a->airborne_mass_kg == b->airborne_mass_kg && a->station_mass_kg == b->station_mass_kg &&
         a->airborne_force_N == b->airborne_force_N && a->station_force_N == b->station_force_N &&
         a->station_velocity_mps == b->station_velocity_mps &&
         a->force_rise_time_s == b->force_rise_time_s;
}

void tt_optimize_truth_check(const tt_problem *problem, const tt_design_spec *spec,
                             const tt_design_point *optimum,
                             const volatile sig_atomic_t *stop, tt_truth_check *out) {
  memset(out, 0, sizeof *out);
  out->run = 1;
  out->model = tt_design_model(spec, TT_ROLE_TRUTH);
  out->exact_critical_velocity_mps = optimum->exact.critical_velocity_mps;
  out->critical_velocity_mps = out->first_break_velocity_mps = NAN;
  out->arrested_snap_energy_J = NAN;
  out->segments_converged = -1;
  out->case_count = 1 + problem->load_case_count;
  tt_truth_requirements(problem, spec, out->required_mps);
  for (size_t k = 0; k < out->case_count; ++k) out->case_critical_mps[k] = NAN;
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
    out->searches++;
    out->critical_velocity_mps = found.critical_mps;
    out->first_break_velocity_mps = found.first_break_mps;
    out->segments_per_element = found.segments_per_element;
    out->segments_converged = found.segments_converged;
    out->case_critical_mps[0] = found.critical_mps;
  }
  /* critical_velocity_min holds for every load case too (its own forces
   * and start), as the exact model judges it */
  out->critical_velocity_min_mps = out->critical_velocity_mps;
  for (size_t k = 0; status == TT_OK && k < problem->load_case_count; ++k) {
    if (stop != NULL && *stop) {
      out->interrupted = 1;
      break;
    }
    const tt_load_case *c = &problem->load_cases[k];
    tt_system system;
    tt_load_case_system(problem, c, &system);
    double critical = 0.0;
    if (!c->tensioned && same_forces(&system, &problem->system) && isfinite(out->critical_velocity_mps)) {
      /* the system's own case again (its velocity does not enter) */
      critical = out->critical_velocity_mps;
    } else if (tt_snap_setup_init_state(&setup, &optimum->chain, strengths, &system, 1.0,
                                 c->tensioned ? TT_START_TENSIONED : TT_START_SLACK,
                                 NULL) == TT_OK) {
      status = tt_model_critical_velocity_for(&truth, &setup, &critical);
      out->searches++;
    }
    out->case_critical_mps[k + 1] = critical;
    if (critical < out->critical_velocity_min_mps) out->critical_velocity_min_mps = critical;
  }
  if (status == TT_OK && !out->interrupted && spec->objective == TT_OBJECTIVE_ARRESTED_SNAP_ENERGY) {
    out->arrested_snap_energy_J = arrested_snap_energy(&truth, optimum, strengths,
                                                       &problem->system, out->critical_velocity_mps);
  }
  tt_model_release(&truth);
  tt_strengths_destroy(strengths);
  out->status = status;
  if (tt_design_steered(spec)) {
    /* every case against what the constraints ask of it */
    out->judges = 1;
    out->met = status == TT_OK && !out->interrupted;
    for (size_t k = 0; out->met && k < out->case_count; ++k) {
      if (!tt_truth_case_met(spec, out->required_mps[k], out->case_critical_mps[k])) out->met = 0;
    }
    return;
  }
  out->judges = spec->truth_model != NULL && spec->enabled[TT_CON_CRITICAL_VELOCITY_MIN];
  if (out->judges) {
    const double limit = spec->limit[TT_CON_CRITICAL_VELOCITY_MIN];
    out->met = status == TT_OK &&
               1.0 - out->critical_velocity_min_mps / limit <= spec->feasibility_tolerance;
  }
}
