/* exact.h: the exact snap response of the two-mass system on a tailored
 * tether, event by event in closed form (MODEL.md section 4).
 *
 * The relative elongation d obeys mu d'' = Feff - P(d), with P the stage
 * law of chain.h.  Every phase has a closed form: taut phases are harmonic
 * about b D + Feff / K_b with angular frequency sqrt(K_b / mu), slack
 * phases are parabolas with acceleration Feff / mu (arc.h).  Phases end at
 * events: a primary break, complete failure, arrest (d' = 0) and the
 * slack/taut edge.  Event times come from the closed forms (the chord rule
 * of arc.h: one atan, or a short series, per taut phase), never from time
 * stepping, so the whole response costs O(n).
 *
 * Because the tether is massless, the response follows the quasi-static
 * path (tt_path) for as long as d' > 0; the dynamics decide only how fast
 * it is traversed and whether it stops first.  From arrest on the motion
 * repeats itself without exceeding its peak, so the response ends there.
 *
 * Use: fill a tt_snap_setup with tt_snap_setup_init(), then either
 * tt_exact_summary() for the summary alone, or iterate the phases with
 * tt_exact_start() / tt_exact_next() for time histories.  Nothing here
 * allocates; inputs are const and outputs are caller-owned. */
#ifndef TT_EXACT_H
#define TT_EXACT_H

#include <stddef.h>

#include "chain.h"
#include "path.h"
#include "snap.h"
#include "status.h"

/* Iterator over the phases of an exact response. */
typedef struct {
  const tt_snap_setup *setup;
  tt_path path;
  tt_path_segment segment;
  int have_segment;      /* segment is loaded and its taut part pending */
  int done;
  tt_motion motion;
} tt_exact_sim;

void tt_exact_start(tt_exact_sim *sim, const tt_snap_setup *setup);

/* Writes the next phase and returns 1, or returns 0 after the phase that
 * ends with arrest or complete failure. */
int tt_exact_next(tt_exact_sim *sim, tt_phase *phase);

/* The summary of the exact response: O(n), no allocation.  Returns TT_OK,
 * or TT_ERR_NONFINITE if a result is not finite (out holds what was
 * computed). */
tt_status tt_exact_summary(const tt_snap_setup *setup, tt_snap_summary *out);

/* Critical snap velocity [m/s]: the infimum of the snap velocities at which
 * the tether fails completely (every larger one fails, every smaller one is
 * arrested).  From the energy balance along the quasi-static path: the
 * kinetic energy mu u0^2 / 2 must exceed max_k (W_k - Feff d_k) over the
 * break points k.  0 when the effective force alone breaks the chain.
 * `reduced_mass_kg` > 0.  Returns TT_OK or TT_ERR_NONFINITE. */
tt_status tt_exact_critical_velocity(const tt_chain *chain, const tt_strengths *strengths,
                                     double reduced_mass_kg, double effective_force_N,
                                     double *critical_mps);

/* The same for a snap that starts at elongation `initial_elongation_m` in
 * the first stage (a tensioned tether, MODEL.md section 12): the kinetic
 * energy must exceed max_k (W_k - Feff d_k) - (W(d0) - Feff d0).  With
 * d0 = 0 this is tt_exact_critical_velocity(). */
tt_status tt_exact_critical_velocity_from(const tt_chain *chain, const tt_strengths *strengths,
                                          double reduced_mass_kg, double effective_force_N,
                                          double initial_elongation_m, double *critical_mps);

#endif
