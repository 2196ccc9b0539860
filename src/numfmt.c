/* numfmt.c: shortest round-trip formatting of doubles. */
#include "numfmt.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

char *tt_numfmt_double(char buffer[TT_NUMFMT_SIZE], double value) {
  if (isnan(value)) {
    snprintf(buffer, TT_NUMFMT_SIZE, ".nan");
    return buffer;
  }
  if (isinf(value)) {
    snprintf(buffer, TT_NUMFMT_SIZE, value > 0 ? ".inf" : "-.inf");
    return buffer;
  }
  /* a normal double's shortest text has 15 digits when it has at most
   * 15 (%g drops the zeros); a subnormal has fewer bits, so fewer
   * digits may name it ("5e-324") */
  const int fewest = fabs(value) < DBL_MIN && value != 0 ? 1 : 15;
  for (int digits = fewest; digits <= 17; ++digits) {
    snprintf(buffer, TT_NUMFMT_SIZE, "%.*g", digits, value);
    if (digits == 17 || strtod(buffer, NULL) == value) break;
  }
  return buffer;
}

char *tt_numfmt_percent(char buffer[TT_NUMFMT_PERCENT_SIZE], double fraction, int digits,
                        int sign) {
  if (!isfinite(fraction)) {
    snprintf(buffer, TT_NUMFMT_PERCENT_SIZE, "not finite");
  } else if (fraction == 0) {
    snprintf(buffer, TT_NUMFMT_PERCENT_SIZE, "0 %% (equal)");
  } else if (fabs(fraction) < 1e-4) {
    snprintf(buffer, TT_NUMFMT_PERCENT_SIZE, sign ? "< 0.01 %% (%+.2g relative)"
                                                  : "< 0.01 %% (%.2g relative)",
             sign ? fraction : fabs(fraction));
  } else {
    snprintf(buffer, TT_NUMFMT_PERCENT_SIZE, sign ? "%+.*g %%" : "%.*g %%",
             digits > 0 ? digits : 3, 100 * fraction);
  }
  return buffer;
}
