/* check.h: a minimal assertion kit for the test programs.
 *
 * Every check prints what it observed and what it expected (%.17g for
 * numbers); the program ends with "N passed, N failed" and exits non-zero
 * on any failure.  State is per test program (tests are not the library). */
#ifndef TT_TEST_CHECK_H
#define TT_TEST_CHECK_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static int check_passed;
static int check_failed;
static int check_verbose = 1;

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3), unused))
#endif
static int check_true(int condition, const char *format, ...) {
  va_list args;
  va_start(args, format);
  if (condition) {
    check_passed++;
    if (check_verbose) {
      printf("ok   ");
      vprintf(format, args);
      printf("\n");
    }
  } else {
    check_failed++;
    printf("FAIL ");
    vprintf(format, args);
    printf("\n");
  }
  va_end(args);
  return condition;
}

/* |observed - expected| <= rel * max(|expected|, scale) */
__attribute__((unused)) static int check_close(const char *label, double observed,
                                               double expected, double rel, double scale) {
  const double size = fmax(fabs(expected), scale);
  const double error = fabs(observed - expected);
  const int ok = isfinite(observed) && error <= rel * size;
  return check_true(ok, "%s: observed %.17g expected %.17g (rel. error %.3g, allowed %.3g)",
                    label, observed, expected, size > 0 ? error / size : error, rel);
}

__attribute__((unused)) static int check_report(void) {
  printf("%d passed, %d failed\n", check_passed, check_failed);
  return check_failed == 0 && check_passed > 0 ? 0 : 1;
}

#endif
