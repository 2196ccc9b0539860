/* numfmt.c: shortest round-trip formatting of doubles. */
#include "numfmt.h"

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
  for (int digits = 15; digits <= 17; ++digits) {
    snprintf(buffer, TT_NUMFMT_SIZE, "%.*g", digits, value);
    if (digits == 17 || strtod(buffer, NULL) == value) break;
  }
  return buffer;
}
