/* approx.h: the approximate three-stage model of equal mechanical work
 * (MODEL.md section 5; the seed's section 3.3, re-derived).
 *
 * The n-stage zig-zag is replaced by three straight stages:
 *   I   elastic at K0 = 1/c0 from (0, 0) to the first break (d1, F1);
 *   II  one straight "yield" line from (d1, F1) to (d2, F2), standing for
 *       the whole progressive failure;
 *   III the exact last stage's elastic law P = (d - o) / c_f, o = b_f D,
 *       from (d2, F2) to complete failure at (d3, F3).
 * d1, F1, c0, c_f, o, F3 and d3 are the exact path's; the one free point
 * (d2, F2) on the stage III line is fixed by equal work: the area under
 * I-II-III equals the exact energy to failure W.  With y = d2 - o that
 * condition is linear in y:
 *     W = F1 d1/2 + (F1 + F2)(d2 - d1)/2 + (F3^2 - F2^2) c_f/2,  F2 = y/c_f
 *  => y = (2W - F1 o - F3^2 c_f) / (F1 + (o - d1)/c_f),
 * whose denominator is F1 + (o - d1)/c_f = n g / c_f > 0 (g below).  When
 * y < 0 the yield line ends on the slack part of stage III's law: F2 = 0
 * and d2 = (2W - F3^2 c_f) / F1 <= o.  So the energy to failure and the
 * elongation at failure equal the exact ones by construction, and for one
 * cell (no zig-zag to replace) the model is the exact one: the yield line
 * is the vertical drop at the single break.
 *
 * The law's numbers come either from a walk of the exact path (any
 * strengths: strength scatter enters through F1 = the weakest primary, W,
 * b_f, F3 and d3 of the realisation, i.e. through where stage II starts
 * and ends) or, for identical cells, in closed form for a real number of
 * cells n >= 1, at O(1) cost: with c_b = (n - b) c_p + b c_s + (n+1) c_c,
 * delta = c_s - c_p and g = D + P_p delta, stage b (1 <= b < n) starts at
 * the force P_p - g / c_b (or slack), so its work is g P_p - g^2 / (2 c_b)
 * when taut and P_p^2 c_b / 2 when slack; the sum of 1 / c_b over the taut
 * stages is a difference of digamma values (special.h).  The two agree at
 * integer n to rounding, and the closed form is continuous in n and in
 * every element property, which the optimizer relies on.
 *
 * Dynamics: in every stage the force is linear in d, so each stage is one
 * arc of arc.h (harmonic, exponential for a falling yield line, parabolic
 * when slack): O(1) per response whatever n is.  Inside stage II the
 * motion may stop: the response is then arrested, and unloading would
 * follow an elastic line of compliance interpolated between c0 and c_f by
 * the fraction of the yield line traversed (the exact chain's unloading
 * compliance when that fraction of primaries has broken); this fixes the
 * stored energy, so dissipated = work done - stored. */
#ifndef TT_APPROX_H
#define TT_APPROX_H

#include <stddef.h>

#include "chain.h"
#include "snap.h"
#include "status.h"

/* The approximate model's validated domain (its record's domain
 * operation): chains whose slack ratio D / l_p is at most
 * TT_APPROX_SLACK_RATIO_MAX under a steady traction of at most
 * TT_APPROX_TRACTION_MAX x P_p. */
#define TT_APPROX_SLACK_RATIO_MAX 0.10
#define TT_APPROX_TRACTION_MAX (1.0 / 1.5)
/* Its stated accuracy against the exact model inside that domain
 * (src/MODEL.md section 5): its record's accuracy. */
#define TT_APPROX_ACCURACY 0.05

typedef struct {
  double cells;                    /* n, possibly real */
  int has_yield;                   /* 0: the first break is complete failure */
  double first_compliance_mpN;     /* c0 = 1 / K0 */
  double first_break_force_N;      /* F1 */
  double first_break_elongation_m; /* d1 = F1 c0 */
  double yield_end_elongation_m;   /* d2, d1 <= d2 <= d3 */
  double yield_end_force_N;        /* F2 >= 0 */
  double yield_stiffness_Npm;      /* (F2 - F1) / (d2 - d1); 0 when d2 = d1 */
  double final_compliance_mpN;     /* c_f = 1 / K_f */
  double final_offset_m;           /* o = b_f D: stage III is slack below it */
  double failure_force_N;          /* F3 */
  double failure_elongation_m;     /* d3 */
  double energy_to_failure_J;      /* W */
  double broken_at_failure;        /* b_f, primaries broken at complete failure */
  double break_spacing_m;          /* mean elongation between primary breaks */
} tt_approx_law;

/* The law from a walk of the exact quasi-static path of `chain` with
 * `strengths` (NULL: identical cells): O(n).  Returns TT_OK or
 * TT_ERR_NONFINITE. */
tt_status tt_approx_law_from_path(const tt_chain *chain, const tt_strengths *strengths,
                                  tt_approx_law *law);

/* The law in closed form for identical cells of `chain` and a real number
 * of cells `cells` >= 1 (chain->cells is ignored): O(1).  Returns TT_OK,
 * TT_ERR_RANGE (cells < 1 or not finite), or TT_ERR_NONFINITE. */
tt_status tt_approx_law_uniform(const tt_chain *chain, double cells, tt_approx_law *law);

/* Force of the three-stage law at elongation d under monotonic loading. */
double tt_approx_force(const tt_approx_law *law, double elongation_m);

/* Work done on the tether along the law from 0 to d <= d3. */
double tt_approx_work(const tt_approx_law *law, double elongation_m);

/* Iterator over the phases of an approximate response (at most four:
 * stage I, stage II, the slack part of stage III, stage III). */
typedef struct {
  const tt_snap_setup *setup;
  const tt_approx_law *law;
  int next;   /* 0: stage I, 1: stage II, 2: stage III, 3: done */
  tt_motion motion;
} tt_approx_sim;

void tt_approx_start(tt_approx_sim *sim, const tt_snap_setup *setup, const tt_approx_law *law);

/* Writes the next phase and returns 1, or returns 0 after the phase that
 * ends with arrest or complete failure.  Phase stages are 0, 1, 2 for
 * stages I, II, III. */
int tt_approx_next(tt_approx_sim *sim, tt_phase *phase);

/* Summary of the approximate response at setup's snap velocity, with the
 * keys of the exact model.  broken_primaries is estimated from the
 * elongation reached along the yield line (break_spacing_m).  O(1).
 * Returns TT_OK or TT_ERR_NONFINITE. */
tt_status tt_approx_summary(const tt_snap_setup *setup, const tt_approx_law *law,
                            tt_snap_summary *out);

/* Critical snap velocity of the approximate model: sqrt(2 U / mu) with U
 * the largest of work - Feff d over the law (at d1, d2, d3, and where a
 * falling yield line crosses Feff).  Returns TT_OK or TT_ERR_NONFINITE. */
tt_status tt_approx_critical_velocity(const tt_approx_law *law, double reduced_mass_kg,
                                      double effective_force_N, double *critical_mps);

/* The same for a snap that starts at elongation `initial_elongation_m` on
 * stage I (a tensioned tether): sqrt(2 (U - U(d0)) / mu).  With d0 = 0
 * this is tt_approx_critical_velocity(). */
tt_status tt_approx_critical_velocity_from(const tt_approx_law *law, double reduced_mass_kg,
                                           double effective_force_N, double initial_elongation_m,
                                           double *critical_mps);

#endif
