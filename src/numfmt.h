/* numfmt.h: deterministic, lossless text for numbers.
 *
 * Every number the tool writes goes through here, so that results are
 * reproducible byte for byte and parse back to the same double. */
#ifndef TT_NUMFMT_H
#define TT_NUMFMT_H

#include <stddef.h>

/* Buffer size that always suffices for tt_numfmt_double(). */
#define TT_NUMFMT_SIZE 32

/* Writes the shortest decimal text (at most 17 significant digits, %g
 * style) that reads back as exactly `value`; infinities as ".inf" and
 * "-.inf", NaN as ".nan" (YAML 1.1 spelling).  Returns `buffer`. */
char *tt_numfmt_double(char buffer[TT_NUMFMT_SIZE], double value);

/* Buffer size that always suffices for tt_numfmt_percent(). */
#define TT_NUMFMT_PERCENT_SIZE 48

/* A relative difference or share `fraction` (0.01 is 1 %) as a percentage
 * that never rounds to a misleading 0: "%.<digits>g %" (with a sign when
 * `sign`) from 0.01 % up; below, "< 0.01 % (3e-14 relative)"; exactly 0,
 * "0 % (equal)"; not finite, "not finite".  Returns `buffer`. */
char *tt_numfmt_percent(char buffer[TT_NUMFMT_PERCENT_SIZE], double fraction, int digits,
                        int sign);

#endif
