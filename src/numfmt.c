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
