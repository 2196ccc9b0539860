/* exact.c: event-driven closed-form snap response (MODEL.md section 4). */
#include "exact.h"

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

tt_status tt_snap_setup_init(tt_snap_setup *setup, const tt_chain *chain,
                             const tt_strengths *strengths, const tt_system *system,
                             double snap_velocity_mps, tt_diag *diag) {
  if (!(isfinite(snap_velocity_mps) && snap_velocity_mps > 0)) {
    return tt_diag_set(diag, TT_ERR_RANGE, NULL, 0, 0,
                       "snap velocity %.17g m/s: must be a finite number > 0",
                       snap_velocity_mps);
  }
  const double share = tt_system_airborne_fraction(system);
  setup->chain = chain;
  setup->strengths = strengths;
  setup->reduced_mass_kg = tt_system_reduced_mass(system);
  setup->inverse_reduced_mass = 1.0 / setup->reduced_mass_kg;
  setup->effective_force_N = tt_system_effective_force(system);
  setup->snap_velocity_mps = snap_velocity_mps;
  setup->airborne_share = share;
  setup->length_m = tt_chain_length(chain);
  /* X(0) = 0, x(0) = L, V(0) = V0, v(0) = V0 + u0. */
  setup->centre_position_m = share * setup->length_m;
  setup->centre_velocity_mps = system->station_velocity_mps + share * snap_velocity_mps;
  setup->centre_acceleration_mps2 =
      isinf(system->station_mass_kg)
          ? 0.0
          : (system->airborne_force_N - system->station_force_N) /
                (system->airborne_mass_kg + system->station_mass_kg);
  return TT_OK;
}

void tt_phase_state(const tt_snap_setup *setup, const tt_phase *phase, double time_s,
                    tt_snap_state *state) {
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
  motion->elongation_m = 0.0;
  motion->velocity_mps = setup->snap_velocity_mps;
  motion->velocity_squared = setup->snap_velocity_mps * setup->snap_velocity_mps;
  motion->dissipated_J = 0.0;
}

void tt_exact_start(tt_exact_sim *sim, const tt_snap_setup *setup) {
  sim->setup = setup;
  tt_path_init(&sim->path, setup->chain, setup->strengths);
  sim->have_segment = 0;
  sim->done = 0;
  tt_motion_start(&sim->motion, setup);
}

/* Inline here (the exact model's inner loop); exported below for the
 * approximate model. */
static inline int follow(const tt_snap_setup *setup, tt_motion *m, tt_phase *p,
                         tt_phase_kind kind, size_t stage, double force0, double stiffness,
                         double distance) {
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

int tt_phase_follow(const tt_snap_setup *setup, tt_motion *motion, tt_phase *phase,
                    tt_phase_kind kind, size_t stage, double force0, double stiffness,
                    double distance) {
  return follow(setup, motion, phase, kind, stage, force0, stiffness, distance);
}

tt_status tt_snap_summary_check(const tt_snap_summary *s) {
  const double sum = s->peak_force_N + s->max_elongation_m + s->end_time_s +
                     s->dissipated_energy_J + s->release_velocity_mps;
  return isfinite(sum) ? TT_OK : TT_ERR_NONFINITE;
}

/* One phase; inlined into the summary loop, where the phase record is a
 * local the compiler can keep in registers. */
static inline int exact_step(tt_exact_sim *sim, tt_phase *p) {
  if (sim->done) return 0;
  if (!sim->have_segment) {
    tt_path_next(&sim->path, &sim->segment);
    sim->have_segment = 1;
  }
  const tt_path_segment *s = &sim->segment;
  tt_motion *m = &sim->motion;
  const size_t stage = s->stage.broken;
  if (m->elongation_m < s->taut_elongation_m) {
    /* Slack: a parabola up to the taut edge, always reached since
     * Feff >= 0 and d' > 0 here. */
    follow(sim->setup, m, p, TT_PHASE_SLACK, stage, 0.0, 0.0,
           s->taut_elongation_m - m->elongation_m);
    p->end_elongation_m = s->taut_elongation_m;
    p->end_force_N = 0.0;
    p->ends_with = TT_EVENT_TAUT;
    m->elongation_m = s->taut_elongation_m;
    return 1;
  }
  const double d0 = m->elongation_m;
  /* A cascade (the start force already meets the threshold) is an arc of
   * length zero. */
  const double distance = s->end_elongation_m > d0 ? s->end_elongation_m - d0 : 0.0;
  if (follow(sim->setup, m, p, TT_PHASE_TAUT, stage, s->start_force_N, s->stage.stiffness_Npm,
             distance) &&
      distance > 0) {
    /* Arrest: the swing's top lies below the threshold. */
    p->ends_with = TT_EVENT_ARREST;
    sim->done = 1;
    return 1;
  }
  /* The stage's element breaks: reaching the threshold counts. */
  p->end_elongation_m = s->end_elongation_m;
  p->end_force_N = s->end_force_N;
  p->dissipated_at_end_J = s->dissipated_J;
  p->ends_with = s->is_final ? TT_EVENT_FAILURE : TT_EVENT_BREAK;
  m->dissipated_J += s->dissipated_J;
  m->elongation_m = s->end_elongation_m;
  sim->have_segment = 0;
  if (s->is_final) sim->done = 1;
  return 1;
}

int tt_exact_next(tt_exact_sim *sim, tt_phase *phase) { return exact_step(sim, phase); }

tt_status tt_exact_summary(const tt_snap_setup *setup, tt_snap_summary *out) {
  tt_exact_sim sim;
  tt_phase phase;
  tt_exact_start(&sim, setup);
  out->peak_force_N = 0.0;
  out->phases = 0;
  out->release_velocity_mps = 0.0;
  out->outcome = TT_OUTCOME_ARRESTED;
  while (exact_step(&sim, &phase)) {
    out->phases += 1;
    if (phase.end_force_N > out->peak_force_N) out->peak_force_N = phase.end_force_N;
    if (phase.ends_with == TT_EVENT_FAILURE) {
      out->outcome = TT_OUTCOME_FAILED;
      out->release_velocity_mps = phase.end_velocity_mps;
    }
    out->broken_primaries = phase.ends_with == TT_EVENT_BREAK ? phase.stage + 1 : phase.stage;
  }
  out->max_elongation_m = sim.motion.elongation_m;
  out->end_time_s = sim.motion.time_s;
  out->dissipated_energy_J = sim.motion.dissipated_J;
  return tt_snap_summary_check(out);
}

tt_status tt_exact_critical_velocity(const tt_chain *chain, const tt_strengths *strengths,
                                     double reduced_mass_kg, double effective_force_N,
                                     double *critical_mps) {
  tt_path path;
  tt_path_segment s;
  tt_path_init(&path, chain, strengths);
  double barrier = 0.0; /* largest W_k - Feff d_k seen */
  while (tt_path_next(&path, &s)) {
    const double u = s.work_before_J + s.work_J - effective_force_N * s.end_elongation_m;
    if (u > barrier) barrier = u;
  }
  *critical_mps = sqrt(2.0 * barrier / reduced_mass_kg);
  return isfinite(*critical_mps) ? TT_OK : TT_ERR_NONFINITE;
}
