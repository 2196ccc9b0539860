/* snap.h: what every snap model shares: the setup of a snap (system and
 * initial state), the phases and events a response is made of, the motion
 * carried from phase to phase, and the response summary (MODEL.md
 * section 4).
 *
 * A snap starts at t = 0 with the tether just taut (d = 0), or tensioned
 * in the static equilibrium of the steady forces (d = Feff c_0), the
 * airborne mass moving away from the station at the snap velocity u0
 * relative to it.  The relative elongation d obeys mu d'' = Feff - P(d), P being the
 * model's force law; within a phase P is linear in d, so every phase is an
 * arc of arc.h.  Models (model.h) produce phases and summaries, and the
 * samples of a response from them; writers (history.h) and reports
 * consume those without knowing the model. */
#ifndef TT_SNAP_H
#define TT_SNAP_H

#include <stddef.h>

#include "chain.h"
#include "status.h"
#include "system.h"

/* How a snap starts (a load case's initial_state): just taut (d = 0,
 * today's seed case) or tensioned, in the static equilibrium of the steady
 * forces on the first stage (P = Feff, d = Feff c_0) with the snap
 * velocity a sudden relative velocity on top (a gust, a winch brake). */
typedef enum { TT_START_SLACK = 0, TT_START_TENSIONED = 1 } tt_start_state;

/* Everything a snap response depends on, derived once. */
typedef struct {
  const tt_chain *chain;
  const tt_strengths *strengths;  /* NULL: identical cells */
  double reduced_mass_kg;         /* mu */
  double inverse_reduced_mass;    /* 1 / mu [1/kg] */
  double effective_force_N;       /* Feff */
  double snap_velocity_mps;       /* u0 = d'(0): > 0 just taut, >= 0 tensioned */
  double initial_elongation_m;    /* d(0): 0 just taut, Feff c_0 tensioned */
  double initial_force_N;         /* P(0): 0 just taut, Feff tensioned (exactly: at rest d'' = 0) */
  /* absolute motion: x = xc + (1 - share) (d + L), X = xc - share (d + L) */
  double airborne_share;          /* m / (m + M), 0 for a fixed anchor */
  double length_m;                /* L */
  double centre_position_m;       /* xc(0), with X(0) = 0 and x(0) = L */
  double centre_velocity_mps;     /* xc'(0) */
  double centre_acceleration_mps2;/* (F1 - F2) / (m + M), 0 for a fixed anchor */
  tt_system system;               /* the masses and forces themselves (the lumped model) */
  tt_start_state start;
} tt_snap_setup;

/* Prepares a response of `chain` (with `strengths`, may be NULL) under
 * `system` at snap velocity `snap_velocity_mps`, the tether just taut.
 * Returns TT_OK, or TT_ERR_RANGE when the velocity is not finite and > 0
 * (`diag` says so).  The chain and strengths must outlive the setup. */
tt_status tt_snap_setup_init(tt_snap_setup *setup, const tt_chain *chain,
                             const tt_strengths *strengths, const tt_system *system,
                             double snap_velocity_mps, tt_diag *diag);

/* "slack" or "tensioned". */
const char *tt_start_state_str(tt_start_state state);

/* The elongation of the tensioned equilibrium, Feff c_0 [m]; *ok is 0 when
 * Feff reaches the first stage's threshold (the steady forces alone break
 * the weakest primary: there is no equilibrium). */
double tt_snap_equilibrium(const tt_chain *chain, const tt_strengths *strengths,
                           const tt_system *system, int *ok);

/* As tt_snap_setup_init() from `state`: tensioned allows u0 = 0 (the
 * tether then stays at rest).  Returns TT_OK, or TT_ERR_RANGE for a bad
 * velocity or a tensioned start without equilibrium (`diag` says so). */
tt_status tt_snap_setup_init_state(tt_snap_setup *setup, const tt_chain *chain,
                                   const tt_strengths *strengths, const tt_system *system,
                                   double snap_velocity_mps, tt_start_state state, tt_diag *diag);

typedef enum { TT_PHASE_SLACK = 0, TT_PHASE_TAUT = 1, TT_PHASE_YIELD = 2 } tt_phase_kind;

typedef enum {
  TT_EVENT_TAUT = 0,    /* slack ends: the chain becomes taut again */
  TT_EVENT_BREAK = 1,   /* a primary breaks, the chain carries on */
  TT_EVENT_FAILURE = 2, /* complete failure */
  TT_EVENT_ARREST = 3,  /* d' = 0 */
  TT_EVENT_YIELD = 4    /* approximate model: the yield line starts or ends */
} tt_event_kind;

/* Text of an event kind, as written in event files ("taut", "break",
 * "failure", "arrest", "yield"). */
const char *tt_event_kind_str(tt_event_kind kind);

/* One phase of a response, with its closed form.  Within a phase the
 * force is linear in the elongation, P = P0 + K (d - d0) (K = 0 and P = 0
 * when slack), so with tau = t - start_s the elongation follows the arc of
 * arc.h: x'' = a0 - kappa x, x = d - d0, a0 = (Feff - P0) / mu and
 * kappa = K / mu.  Taut phases have K = K_b > 0; the approximate model's
 * yield phase has the yield line's K, often negative. */
typedef struct {
  tt_phase_kind kind;
  size_t stage;              /* exact: b, primaries broken; approximate: 0, 1, 2 for I-III */
  double start_s, end_s;     /* time interval */
  double start_elongation_m, start_velocity_mps;
  double end_elongation_m, end_velocity_mps;
  double stiffness_Npm;      /* K of the force law in this phase */
  double kappa_per_s2;       /* K / mu */
  double start_acceleration_mps2; /* a0 = (Feff - P0) / mu */
  double start_force_N, end_force_N;
  double dissipated_before_J;/* energy dissipated before the phase began */
  double dissipated_at_end_J;/* released by the event that ends it */
  tt_event_kind ends_with;
} tt_phase;

/* State of the two masses at one instant. */
typedef struct {
  double time_s;
  double airborne_position_m, station_position_m;   /* x, X */
  double airborne_velocity_mps, station_velocity_mps; /* v, V */
  double elongation_m;                               /* d */
  double elongation_rate_mps;                        /* d' */
  double force_N;                                    /* P */
  size_t stage;                                      /* b */
} tt_snap_state;

/* Evaluates `phase` of a response prepared by `setup` at time t in
 * [phase->start_s, phase->end_s] (clamped). */
void tt_phase_state(const tt_snap_setup *setup, const tt_phase *phase, double time_s,
                    tt_snap_state *state);

typedef enum { TT_OUTCOME_ARRESTED = 0, TT_OUTCOME_FAILED = 1 } tt_outcome;

/* "arrested" or "failed". */
const char *tt_outcome_str(tt_outcome outcome);

/* Summary outputs with the meanings of MODEL.md section 4. */
typedef struct {
  tt_outcome outcome;
  size_t broken_primaries;
  double peak_force_N;
  double max_elongation_m;
  double end_time_s;
  double dissipated_energy_J;
  double release_velocity_mps; /* 0 when arrested */
  size_t phases;
} tt_snap_summary;

/* The motion carried from phase to phase by every model's iterator. */
typedef struct {
  double time_s, elongation_m, velocity_mps;
  double velocity_squared;  /* d'^2, carried from the energy balance */
  double dissipated_J;      /* released so far */
} tt_motion;

/* The motion at t = 0: d = the setup's initial elongation, d' = the snap
 * velocity. */
void tt_motion_start(tt_motion *motion, const tt_snap_setup *setup);

/* Fills `phase` with the arc that starts from `motion` under the linear law
 * P = force0 + stiffness (d - d_now) and runs for at most `distance` >= 0
 * (arc.h), and advances `motion` to its end.  The caller sets the phase's
 * end event and, where the law ends at a known point, its end elongation
 * and force.  Returns 1 when the motion stops (d' = 0) first. */
int tt_phase_follow(const tt_snap_setup *setup, tt_motion *motion, tt_phase *phase,
                    tt_phase_kind kind, size_t stage, double force0, double stiffness,
                    double distance);

/* TT_OK when every number of a summary is finite, else TT_ERR_NONFINITE. */
tt_status tt_snap_summary_check(const tt_snap_summary *summary);

#endif
