/* exact.c: event-driven closed-form snap response (MODEL.md section 4). */
#include "exact.h"

#include <math.h>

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
  const double tau = t - phase->start_s;
  const double d0 = phase->start_elongation_m, v0 = phase->start_velocity_mps;
  double d, v, force;
  if (tau == 0.0) {
    d = d0;
    v = v0;
  } else if (t == phase->end_s) {
    d = phase->end_elongation_m;
    v = phase->end_velocity_mps;
  } else if (phase->kind == TT_PHASE_SLACK) {
    const double a = phase->acceleration_mps2;
    d = d0 + tau * (v0 + 0.5 * a * tau);
    v = v0 + a * tau;
  } else if (phase->kind == TT_PHASE_YIELD && phase->stiffness_Npm < 0) {
    const double g = phase->omega_rps, y0 = d0 - phase->centre_m;
    const double ch = cosh(g * tau), sh = sinh(g * tau);
    d = phase->centre_m + y0 * ch + (v0 / g) * sh;
    v = y0 * g * sh + v0 * ch;
  } else if (phase->omega_rps == 0.0) {
    d = d0 + v0 * tau;  /* zero stiffness line: uniform motion */
    v = v0;
  } else {
    const double w = phase->omega_rps, y0 = d0 - phase->centre_m;
    const double c = cos(w * tau), s = sin(w * tau);
    d = phase->centre_m + y0 * c + (v0 / w) * s;
    v = -y0 * w * s + v0 * c;
  }
  if (phase->kind == TT_PHASE_SLACK) {
    force = 0.0;
  } else if (phase->kind == TT_PHASE_YIELD) {
    force = phase->line_force_N + phase->stiffness_Npm * (d - d0);
  } else {
    force = phase->stiffness_Npm * (d - phase->force_offset_m);
    if (force < 0) force = 0;
  }
  if (t == phase->end_s) force = phase->end_force_N;
  if (tau == 0.0) force = phase->start_force_N;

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

/* atan2(y, x) for y >= 0: the angle a taut phase sweeps.  In long chains
 * every stage sweeps a small angle, where a short odd series is exact to
 * rounding and several times cheaper than the library's atan2: for
 * 0 <= y <= x / 16 the first neglected term, z^15 / 15 with z = y / x, is
 * below 2^-56 z, under half an ulp.  Everything else goes to atan2. */
static double swept_angle(double y, double x) {
  if (x > 0 && y <= 0.0625 * x) {
    const double z = y / x, z2 = z * z;
    const double p = 1.0 / 13.0;
    double sum = p;
    sum = sum * z2 - 1.0 / 11.0;
    sum = sum * z2 + 1.0 / 9.0;
    sum = sum * z2 - 1.0 / 7.0;
    sum = sum * z2 + 1.0 / 5.0;
    sum = sum * z2 - 1.0 / 3.0;
    return z + z * z2 * sum;
  }
  return atan2(y, x);
}

void tt_exact_start(tt_exact_sim *sim, const tt_snap_setup *setup) {
  sim->setup = setup;
  tt_path_init(&sim->path, setup->chain, setup->strengths);
  sim->have_segment = 0;
  sim->done = 0;
  sim->time_s = 0.0;
  sim->elongation_m = 0.0;
  sim->velocity_mps = setup->snap_velocity_mps;
  sim->velocity_squared = setup->snap_velocity_mps * setup->snap_velocity_mps;
  sim->dissipated_J = 0.0;
}

static inline void begin_phase(const tt_exact_sim *sim, tt_phase *p, tt_phase_kind kind) {
  p->kind = kind;
  p->stage = sim->segment.stage.broken;
  p->start_s = sim->time_s;
  p->start_elongation_m = sim->elongation_m;
  p->start_velocity_mps = sim->velocity_mps;
  p->stiffness_Npm = sim->segment.stage.stiffness_Npm;
  p->force_offset_m = sim->segment.stage.slack_offset_m;
  p->line_force_N = 0.0;
  p->centre_m = 0.0;
  p->omega_rps = 0.0;
  p->acceleration_mps2 = 0.0;
  p->dissipated_before_J = sim->dissipated_J;
  p->dissipated_at_end_J = 0.0;
}

/* The slack part of a segment: a parabola up to the taut edge.  With
 * Feff >= 0 and d' > 0 the edge is always reached. */
static inline void slack_phase(tt_exact_sim *sim, tt_phase *p) {
  const tt_snap_setup *setup = sim->setup;
  begin_phase(sim, p, TT_PHASE_SLACK);
  const double a = setup->effective_force_N / setup->reduced_mass_kg;
  const double gap = sim->segment.taut_elongation_m - sim->elongation_m;
  const double v0 = sim->velocity_mps;
  const double v1_squared = sim->velocity_squared + 2.0 * a * gap;
  const double v1 = sqrt(v1_squared);
  p->acceleration_mps2 = a;
  p->end_s = sim->time_s + 2.0 * gap / (v0 + v1);
  p->end_elongation_m = sim->segment.taut_elongation_m;
  p->end_velocity_mps = v1;
  p->start_force_N = 0.0;
  p->end_force_N = 0.0;
  p->ends_with = TT_EVENT_TAUT;
  sim->time_s = p->end_s;
  sim->elongation_m = p->end_elongation_m;
  sim->velocity_mps = v1;
  sim->velocity_squared = v1_squared;
}

/* The taut part of a segment: harmonic until the break or the stop. */
static inline void taut_phase(tt_exact_sim *sim, tt_phase *p) {
  const tt_snap_setup *setup = sim->setup;
  const tt_path_segment *s = &sim->segment;
  const double mu = setup->reduced_mass_kg;
  const double k = s->stage.stiffness_Npm;
  const double c = s->stage.compliance_mpN;
  const double w_inv = sqrt(c * mu);  /* 1 / w without a division */
  const double w = w_inv * k * setup->inverse_reduced_mass;
  const double centre = s->stage.slack_offset_m + setup->effective_force_N * c;
  const double d0 = sim->elongation_m, v0 = sim->velocity_mps;
  const double y0 = d0 - centre;
  begin_phase(sim, p, TT_PHASE_TAUT);
  p->centre_m = centre;
  p->omega_rps = w;
  p->start_force_N = d0 > s->stage.slack_offset_m ? k * (d0 - s->stage.slack_offset_m) : 0.0;

  const double d1 = s->end_elongation_m;
  const double yb = d1 - centre;
  /* Energy: v1^2 = v0^2 - w^2 (yb^2 - y0^2), with yb - y0 = d1 - d0. */
  /* v^2 is carried from phase to phase, so the square root is off the
   * chain of dependent operations from one stage to the next. */
  const double v1_squared = sim->velocity_squared - (w * w) * (d1 - d0) * (yb + y0);
  const int cascade = s->end_force_N > s->stage.threshold_N || d1 == d0;
  if (cascade || v1_squared >= 0.0) {
    /* The stage's element breaks (reaching the threshold with zero speed
     * counts as reaching it). */
    const double v1 = cascade ? v0 : sqrt(v1_squared);
    double duration = 0.0;
    if (!cascade) {
      /* Clockwise angle in the phase plane (y, y'/w) from (y0, v0/w) to
       * (yb, v1/w), scaled by w to avoid divisions. */
      duration = swept_angle(w * (v0 * yb - y0 * v1), w * w * y0 * yb + v0 * v1) * w_inv;
      if (duration < 0) duration = 0;
    }
    p->end_s = sim->time_s + duration;
    p->end_elongation_m = d1;
    p->end_velocity_mps = v1;
    p->end_force_N = s->end_force_N;
    p->dissipated_at_end_J = s->dissipated_J;
    p->ends_with = s->is_final ? TT_EVENT_FAILURE : TT_EVENT_BREAK;
    sim->dissipated_J += s->dissipated_J;
    sim->time_s = p->end_s;
    sim->elongation_m = d1;
    sim->velocity_mps = v1;
    sim->velocity_squared = cascade ? sim->velocity_squared : v1_squared;
    sim->have_segment = 0;
    if (s->is_final) sim->done = 1;
    return;
  }
  /* Arrest: the swing's top lies below the threshold. */
  const double amplitude = hypot(y0, v0 / w);
  double peak = centre + amplitude;
  if (peak < d0) peak = d0;
  if (peak > d1) peak = d1;
  p->end_s = sim->time_s + atan2(v0, w * y0) * w_inv;
  p->end_elongation_m = peak;
  p->end_velocity_mps = 0.0;
  p->end_force_N = k * (peak - s->stage.slack_offset_m);
  p->ends_with = TT_EVENT_ARREST;
  sim->time_s = p->end_s;
  sim->elongation_m = peak;
  sim->velocity_mps = 0.0;
  sim->velocity_squared = 0.0;
  sim->done = 1;
}

/* One phase; inlined into the summary loop, where the phase record is a
 * local the compiler can keep in registers. */
static inline int exact_step(tt_exact_sim *sim, tt_phase *phase) {
  if (sim->done) return 0;
  if (!sim->have_segment) {
    tt_path_next(&sim->path, &sim->segment);
    sim->have_segment = 1;
  }
  if (sim->elongation_m < sim->segment.taut_elongation_m) {
    slack_phase(sim, phase);
  } else {
    taut_phase(sim, phase);
  }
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
  out->max_elongation_m = sim.elongation_m;
  out->end_time_s = sim.time_s;
  out->dissipated_energy_J = sim.dissipated_J;
  if (!isfinite(out->peak_force_N) || !isfinite(out->max_elongation_m) ||
      !isfinite(out->end_time_s) || !isfinite(out->dissipated_energy_J) ||
      !isfinite(out->release_velocity_mps)) {
    return TT_ERR_NONFINITE;
  }
  return TT_OK;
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
