/* plausibility.h: values that are valid but implausible for a tether, the
 * usual sign of a unit slip.
 *
 * The loader accepts every finite value in range; these checks look at
 * the loaded problem for what a tether engineer would query in a review,
 * each with the unit slip it probably was:
 *   - a material modulus below 1 GPa or above 1 TPa;
 *   - a material strength below 1 MPa or above 10 GPa;
 *   - a material density outside 500 - 10,000 kg/m^3;
 *   - a breaking strain (strength / modulus of a material, breaking load /
 *     EA of an element given directly) below 1 % or above 10 %;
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

/* The breaking strains (strength / modulus, breaking load / EA) a tether
 * element plausibly has: its fibres break at 2-6 % (src/MODEL.md section
 * 2, "Plausible breaking strains"). */
#define TT_PLAUSIBLE_BREAKING_STRAIN_MIN 0.01
#define TT_PLAUSIBLE_BREAKING_STRAIN_MAX 0.10

typedef struct {
  tt_mark mark;       /* the node the warning is about */
  char message[320];
} tt_warning;

/* Fills out[0 .. max) with the problem's warnings, in file order of the
 * checks above; returns how many there are (at most max). */
size_t tt_problem_warnings(const tt_problem *problem, tt_warning *out, size_t max);

/* The parts of a problem the checks read: a file that failed to load has
 * only those read whole before its error (problem_load.h). */
enum {
  TT_WARN_MATERIALS = 1u, /* the materials */
  TT_WARN_SYSTEM = 2u,    /* the system (the mass ratio needs it and the tether) */
  TT_WARN_TETHER = 4u,    /* the tether's elements */
  TT_WARN_ALL = 7u
};

/* The same for the parts given (TT_WARN_* ored): the checks of the other
 * parts are skipped. */
size_t tt_problem_warnings_of(const tt_problem *problem, unsigned parts, tt_warning *out,
                              size_t max);

#endif
