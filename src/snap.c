/* snap.c: the snap setup, phase states and the arc that carries the
 * motion through a phase, shared by every model (snap.h). */
#include "snap.h"

#include <assert.h>
#include <math.h>

#include "arc.h"

const char *tt_event_kind_str(tt_event_kind kind) {
  switch (kind) {
    case TT_EVENT_TAUT: return "taut";
    case TT_EVENT_BREAK: return "break";
    case TT_EVENT_FAILURE: return "failure";
    case TT_EVENT_ARREST: return "arrest";
    case TT_EVENT_YIELD: return "yield";
  }
  return "unknown";
}

const char *tt_outcome_str(tt_outcome outcome) {
  return outcome == TT_OUTCOME_FAILED ? "failed" : "arrested";
}

const char *tt_start_state_str(tt_start_state state) {
  return state == TT_START_TENSIONED ? "tensioned" : "slack";
}

double tt_snap_equilibrium(const tt_chain *chain, const tt_strengths *strengths,
                           const tt_system *system, int *ok) {
  tt_stage first;
  tt_chain_stage(chain, strengths, 0, &first);
  const double force = tt_system_effective_force(system);
  *ok = force < first.threshold_N;
  return force * first.compliance_mpN;
}

tt_status tt_snap_setup_init_state(tt_snap_setup *setup, const tt_chain *chain,
                                   const tt_strengths *strengths, const tt_system *system,
                                   double snap_velocity_mps, tt_start_state state, tt_diag *diag) {
  assert(setup != NULL && chain != NULL && system != NULL);
  const int tensioned = state == TT_START_TENSIONED;
  if (!(isfinite(snap_velocity_mps) && (tensioned ? snap_velocity_mps >= 0 : snap_velocity_mps > 0))) {
    return tt_diag_set(diag, TT_ERR_RANGE, NULL, 0, 0,
                       "snap velocity %.17g m/s: must be a finite number %s", snap_velocity_mps,
                       tensioned ? ">= 0" : "> 0");
  }
  double d0 = 0.0;
  if (tensioned) {
    int ok;
    d0 = tt_snap_equilibrium(chain, strengths, system, &ok);
    if (!ok) {
      tt_stage first;
      tt_chain_stage(chain, strengths, 0, &first);
      return tt_diag_set(diag, TT_ERR_RANGE, NULL, 0, 0,
                         "a tensioned start needs the steady forces' effective force (%.6g N) "
                         "below the first break (%.6g N): the forces alone break the tether",
                         tt_system_effective_force(system), first.threshold_N);
    }
  }
  const double share = tt_system_airborne_fraction(system);
  setup->chain = chain;
  setup->strengths = strengths;
  setup->reduced_mass_kg = tt_system_reduced_mass(system);
  setup->inverse_reduced_mass = 1.0 / setup->reduced_mass_kg;
  setup->effective_force_N = tt_system_effective_force(system);
  setup->snap_velocity_mps = snap_velocity_mps;
  setup->initial_elongation_m = d0;
  setup->initial_force_N = tensioned ? tt_system_effective_force(system) : 0.0;
  setup->airborne_share = share;
  setup->length_m = tt_chain_length(chain);
  /* X(0) = 0, x(0) = L + d0, V(0) = V0, v(0) = V0 + u0. */
  setup->centre_position_m = share * (setup->length_m + d0);
  setup->centre_velocity_mps = system->station_velocity_mps + share * snap_velocity_mps;
  setup->centre_acceleration_mps2 =
      isinf(system->station_mass_kg)
          ? 0.0
          : (system->airborne_force_N - system->station_force_N) /
                (system->airborne_mass_kg + system->station_mass_kg);
  setup->system = *system;
  setup->system.snap_velocity_mps = snap_velocity_mps;
  setup->start = state;
  return TT_OK;
}

tt_status tt_snap_setup_init(tt_snap_setup *setup, const tt_chain *chain,
                             const tt_strengths *strengths, const tt_system *system,
                             double snap_velocity_mps, tt_diag *diag) {
  return tt_snap_setup_init_state(setup, chain, strengths, system, snap_velocity_mps,
                                  TT_START_SLACK, diag);
}

void tt_phase_state(const tt_snap_setup *setup, const tt_phase *phase, double time_s,
                    tt_snap_state *state) {
  assert(setup != NULL && phase != NULL && state != NULL);
  double t = time_s;
  if (t < phase->start_s) t = phase->start_s;
  if (t > phase->end_s) t = phase->end_s;
  double d, v, force;
  if (t == phase->end_s) {
    d = phase->end_elongation_m;
    v = phase->end_velocity_mps;
    force = phase->end_force_N;
  } else {
    double x;
    tt_arc_state(t - phase->start_s, phase->start_velocity_mps, phase->start_acceleration_mps2,
                 phase->kappa_per_s2, &x, &v);
    d = phase->start_elongation_m + x;
    force = phase->kind == TT_PHASE_SLACK ? 0.0 : phase->start_force_N + phase->stiffness_Npm * x;
  }
  const double share = setup->airborne_share;
  const double a = setup->centre_acceleration_mps2;
  const double xc = setup->centre_position_m + t * (setup->centre_velocity_mps + 0.5 * a * t);
  const double vc = setup->centre_velocity_mps + a * t;
  const double r = d + setup->length_m;
  state->time_s = t;
  state->elongation_m = d;
  state->elongation_rate_mps = v;
  state->force_N = force;
  state->stage = phase->stage;
  state->station_position_m = xc - share * r;
  state->airborne_position_m = state->station_position_m + r;
  state->station_velocity_mps = vc - share * v;
  state->airborne_velocity_mps = state->station_velocity_mps + v;
}

void tt_motion_start(tt_motion *motion, const tt_snap_setup *setup) {
  motion->time_s = 0.0;
  motion->elongation_m = setup->initial_elongation_m;
  motion->velocity_mps = setup->snap_velocity_mps;
  motion->velocity_squared = setup->snap_velocity_mps * setup->snap_velocity_mps;
  motion->dissipated_J = 0.0;
}

int tt_phase_follow(const tt_snap_setup *setup, tt_motion *m, tt_phase *p, tt_phase_kind kind,
                    size_t stage, double force0, double stiffness, double distance) {
  const double inv_mu = setup->inverse_reduced_mass;
  tt_arc_result arc;
  p->kind = kind;
  p->stage = stage;
  p->start_s = m->time_s;
  p->start_elongation_m = m->elongation_m;
  p->start_velocity_mps = m->velocity_mps;
  p->stiffness_Npm = stiffness;
  p->kappa_per_s2 = stiffness * inv_mu;
  p->start_acceleration_mps2 = (setup->effective_force_N - force0) * inv_mu;
  p->start_force_N = force0;
  p->dissipated_before_J = m->dissipated_J;
  p->dissipated_at_end_J = 0.0;
  tt_arc_follow(distance, m->velocity_mps, m->velocity_squared, p->start_acceleration_mps2,
                p->kappa_per_s2, &arc);
  p->end_s = m->time_s + arc.duration;
  p->end_elongation_m = m->elongation_m + arc.distance;
  p->end_velocity_mps = arc.end_speed;
  p->end_force_N = force0 + stiffness * arc.distance;
  m->time_s = p->end_s;
  m->elongation_m = p->end_elongation_m;
  m->velocity_mps = arc.end_speed;
  m->velocity_squared = arc.end_speed_sq;
  return arc.stopped;
}

tt_status tt_snap_summary_check(const tt_snap_summary *s) {
  assert(s != NULL);
  const double sum = s->peak_force_N + s->max_elongation_m + s->end_time_s +
                     s->dissipated_energy_J + s->release_velocity_mps;
  return isfinite(sum) ? TT_OK : TT_ERR_NONFINITE;
}

