/* test_numfmt.c: tt_numfmt_double() (numfmt.h).
 *
 * 1. Hand-written texts for the edge cases: zeros of both signs, the
 *    extremes of the doubles, values that need 15, 16 and 17 digits, the
 *    YAML spellings of the infinities and NaN.
 * 2. Every text reads back as the same double, bit for bit, and has as
 *    few significant digits as any text that does: the least precision
 *    found here by trying every one from 1 to 17, on random bit patterns
 *    (subnormals included). */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "numfmt.h"
#include "rng.h"

static void expect_text(double value, const char *expected) {
  char buffer[TT_NUMFMT_SIZE];
  const char *text = tt_numfmt_double(buffer, value);
  check_true(text == buffer && strcmp(text, expected) == 0, "%.17g is written '%s' (expected '%s')",
             value, text, expected);
}

static void test_hand_values(void) {
  expect_text(0.0, "0");
  expect_text(-0.0, "-0");
  expect_text(1.0, "1");
  expect_text(-2.5, "-2.5");
  expect_text(0.1, "0.1");
  expect_text(1e-300, "1e-300");
  expect_text(1e21, "1e+21");
  expect_text(123456.0, "123456");
  expect_text(9.9999995, "9.9999995");
  expect_text(0.1 + 0.2, "0.30000000000000004"); /* needs all 17 digits */
  expect_text(1.0 / 3.0, "0.3333333333333333"); /* 16 digits */
  expect_text(2.0 / 3.0, "0.6666666666666666");
  expect_text(5e-324, "5e-324"); /* the least subnormal: one digit */
  expect_text(DBL_MAX, "1.7976931348623157e+308");
  expect_text(DBL_MIN, "2.2250738585072014e-308");
  expect_text(9007199254740993.0, "9007199254740992"); /* 2^53 + 1 rounds to 2^53 */
  expect_text(0.000123, "0.000123");
  expect_text(0.0000123, "1.23e-05");
  expect_text(1e15, "1e+15");
  expect_text(123456789012345.0, "123456789012345");
  expect_text(1234567890123456.0, "1234567890123456");
  expect_text(2.2250738585072009e-308, "2.225073858507201e-308"); /* the largest subnormal */
  expect_text(HUGE_VAL, ".inf");
  expect_text(-HUGE_VAL, "-.inf");
  expect_text(NAN, ".nan");
  expect_text(-NAN, ".nan");
  char buffer[TT_NUMFMT_SIZE];
  const double back = strtod(tt_numfmt_double(buffer, -0.0), NULL);
  check_true(back == 0 && signbit(back), "-0 reads back with its sign");
}

/* The least precision N (1..17) whose %.Ng text reads back as `value`. */
static int least_digits(double value) {
  char text[64];
  for (int digits = 1; digits < 17; ++digits) {
    snprintf(text, sizeof text, "%.*g", digits, value);
    if (strtod(text, NULL) == value) return digits;
  }
  return 17;
}

/* The significant digits of a %g text: those of its mantissa, without
 * leading zeros or trailing ones ("41633000000" has 5, "1.25e-05" 3). */
static int significant_digits(const char *text) {
  const char *first = NULL, *last = NULL;
  for (const char *p = text; *p && *p != 'e'; ++p) {
    if (*p >= '1' && *p <= '9') {
      if (first == NULL) first = p;
      last = p;
    }
  }
  int count = 0;
  for (const char *p = first; p != NULL && p <= last; ++p) count += *p >= '0' && *p <= '9';
  return count;
}

static void test_round_trip(void) {
  tt_rng rng;
  tt_rng_seed(&rng, 2026);
  int wrong = 0, long_text = 0, cases = 0;
  char first_wrong[160] = "";
  for (int i = 0; i < 20000; ++i) {
    double value;
    const uint64_t bits = tt_rng_next(&rng);
    if (i % 4 == 0) {
      /* decimal-looking values: a few digits times a power of ten */
      value = (double)(bits % 100000) * pow(10.0, (double)((int)(bits >> 40) % 40 - 20));
    } else if (i % 4 == 1) {
      value = (double)(bits >> 11) * 0x1.0p-53 * 1e6; /* 53 random bits */
    } else {
      memcpy(&value, &bits, sizeof value); /* any double, subnormals included */
      if (i % 16 == 2) value = ldexp((double)(bits >> 12), -1074); /* subnormal range */
    }
    if (!isfinite(value) || value == 0) continue;
    ++cases;
    char text[TT_NUMFMT_SIZE];
    tt_numfmt_double(text, value);
    const int least = least_digits(value);
    const double back = strtod(text, NULL);
    if (memcmp(&back, &value, sizeof value) != 0 || significant_digits(text) > least) {
      if (wrong++ == 0) {
        snprintf(first_wrong, sizeof first_wrong, "%.17g: '%s', %d digits suffice", value, text,
                 least);
      }
    }
    if (strlen(text) >= TT_NUMFMT_SIZE - 1) ++long_text;
  }
  check_true(wrong == 0, "%d random doubles: each reads back bit for bit with the fewest digits "
             "(%d wrong%s%s)", cases, wrong, wrong ? ", first " : "", first_wrong);
  check_true(long_text == 0, "every text fits TT_NUMFMT_SIZE with room (%d too long)", long_text);
  char text[TT_NUMFMT_SIZE];
  check_true(strlen(tt_numfmt_double(text, -2.2250738585072009e-308)) <= 24,
             "the longest kind of text (a negative subnormal) is '%s'", text);
}

int main(void) {
  test_hand_values();
  test_round_trip();
  return check_report();
}
