/* problem_write.h: writing a problem back as a loadable YAML problem file.
 *
 * Used for results that are themselves problems (optimum.yaml): the
 * problem's own materials and system, a given tether (in the user's
 * element forms: material + area where the file had them), its scatter,
 * and optionally its design section.  Written with libyaml's emitter, so
 * the output parses back to the same numbers. */
#ifndef TT_PROBLEM_WRITE_H
#define TT_PROBLEM_WRITE_H

#include <stdio.h>

#include "design.h"
#include "problem.h"
#include "study.h"

/* The tether to write: the chain and, for elements given by material, their
 * areas [m^2] (primary, secondary, connector). */
typedef struct {
  tt_chain chain;
  double area_m2[3];
} tt_tether_values;

/* The problem's own tether values. */
void tt_tether_values_of(const tt_problem *problem, tt_tether_values *values);

/* Writes `problem` with `tether` to `stream`, preceded by the comment lines
 * in `header` (each line without its "# "; may be NULL), `design` as its
 * design: section and `reliability` as its reliability: section (NULL or
 * not present: none).  Returns TT_OK or TT_ERR_IO. */
tt_status tt_problem_write(FILE *stream, const tt_problem *problem, const tt_design_spec *design,
                           const tt_reliability_spec *reliability,
                           const tt_tether_values *tether, const char *const *header,
                           size_t header_lines);

#endif
