/* plausibility.h: values that are valid but implausible for a tether, the
 * usual sign of a unit slip.
 *
 * The loader accepts every finite value in range; these checks look at
 * the loaded problem for what a tether engineer would query in a review,
 * each with the unit slip it probably was:
 *   - a material modulus below 1 GPa or above 1 TPa;
 *   - a material strength below 1 MPa or above 10 GPa;
 *   - a material density outside 500 - 10,000 kg/m^3;
 *   - an element area above 0.01 m^2 (a rope of 113 mm diameter);
 *   - a tether heavier than 10 x the airborne mass.
 * Warnings never stop a command: the CLI prints them on stderr with
 * file:line:column and `tether check` lists them under `warnings:`.
 * Pure: nothing is printed or kept. */
#ifndef TT_PLAUSIBILITY_H
#define TT_PLAUSIBILITY_H

#include <stddef.h>

#include "problem.h"
#include "status.h"

#define TT_WARNINGS_MAX 32

typedef struct {
  tt_mark mark;       /* the node the warning is about */
  char message[320];
} tt_warning;

/* Fills out[0 .. max) with the problem's warnings, in file order of the
 * checks above; returns how many there are (at most max). */
size_t tt_problem_warnings(const tt_problem *problem, tt_warning *out, size_t max);

/* The approximate model's validated domain (README: The approximate
 * model; tests/test_approx.c): chains whose slack ratio D / l_p is at
 * most TT_APPROX_SLACK_RATIO_MAX under a steady traction of at most
 * TT_APPROX_TRACTION_MAX x P_p.  Outside it the model has been measured
 * far off (45 % on the critical velocity at D / l_p = 20 % and 0.6 P_p,
 * results/compare/large-slack.md, and more beyond).  Returns 1 when the
 * problem's tether lies outside, with its two ratios filled; 0 inside. */
#define TT_APPROX_SLACK_RATIO_MAX 0.10
#define TT_APPROX_TRACTION_MAX (1.0 / 1.5)
/* The approximate model's stated accuracy: the relative difference from
 * the exact model beyond which a review names a quantity (README: The
 * approximate model). */
#define TT_APPROX_ACCURACY 0.05
/* Outside the validated domain, the relative difference of the critical
 * velocity from the exact model's beyond which the model is "off": the
 * command line's --model approx warns, and a review says to trust the
 * exact model. */
#define TT_APPROX_WARN_GAP 0.02
int tt_approx_outside_validated(const tt_problem *problem, double *slack_ratio,
                                double *traction_ratio);

#endif
