/* test_numfmt_percent.c: number text: the shortest round-trip decimals, and
 * percentages that never round to a misleading 0 (issue 26: "within 0 %
 * of the exact model's"). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "numfmt.h"

static void expect_percent(double fraction, int digits, int sign, const char *want) {
  char text[TT_NUMFMT_PERCENT_SIZE];
  tt_numfmt_percent(text, fraction, digits, sign);
  check_true(strcmp(text, want) == 0, "percent of %g (digits %d, sign %d): '%s', expected '%s'",
             fraction, digits, sign, text, want);
}

int main(void) {
  /* the shortest text that reads back as the same double */
  char number[TT_NUMFMT_SIZE];
  const double values[] = {0.1, 1.0 / 3.0, 1e-300, 123456789.0, -2.5e17, 5e-324};
  for (size_t i = 0; i < sizeof values / sizeof values[0]; ++i) {
    tt_numfmt_double(number, values[i]);
    check_true(strtod(number, NULL) == values[i], "%s reads back as %.17g", number, values[i]);
  }
  check_true(strcmp(tt_numfmt_double(number, 0.1), "0.1") == 0, "0.1 as '%s'", number);
  check_true(strcmp(tt_numfmt_double(number, INFINITY), ".inf") == 0 &&
                 strcmp(tt_numfmt_double(number, -INFINITY), "-.inf") == 0 &&
                 strcmp(tt_numfmt_double(number, NAN), ".nan") == 0,
             "infinities and NaN in YAML's spelling");

  /* percentages */
  expect_percent(0.0123, 3, 0, "1.23 %");
  expect_percent(0.0123, 2, 1, "+1.2 %");
  expect_percent(-0.0123, 3, 1, "-1.23 %");
  expect_percent(1e-4, 2, 0, "0.01 %");
  expect_percent(0, 2, 0, "0 % (equal)");
  expect_percent(-0.0, 2, 1, "0 % (equal)");
  expect_percent(3e-14, 2, 0, "< 0.01 % (3e-14 relative)");
  expect_percent(-3e-14, 2, 0, "< 0.01 % (3e-14 relative)");
  expect_percent(-3e-14, 2, 1, "< 0.01 % (-3e-14 relative)");
  expect_percent(9.9e-5, 2, 1, "< 0.01 % (+9.9e-05 relative)");
  expect_percent(NAN, 2, 0, "not finite");
  expect_percent(INFINITY, 2, 1, "not finite");
  return check_report();
}
