/* test_utf8.c: well-formed UTF-8 (utf8.h).
 *
 * 1. Hand cases of tt_utf8_sequence(): each length at its smallest and
 *    largest code point, overlong forms, surrogates, code points past
 *    U+10FFFF, stray continuation bytes, sequences cut by the end of the
 *    text or by a byte that does not continue them.
 * 2. tt_utf8_repaired(): every byte that is not UTF-8 becomes U+FFFD,
 *    whole code points are kept, valid text is copied unchanged.
 * 3. Random byte strings against an independent validator written from
 *    the ranges of the Unicode Standard's Table 3-7 (well-formed byte
 *    sequences), not from bit decoding as utf8.c does. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "rng.h"
#include "utf8.h"

static void expect_sequence(const char *bytes, size_t expected, const char *what) {
  const size_t n = tt_utf8_sequence((const unsigned char *)bytes);
  check_true(n == expected, "%s: sequence length %zu (expected %zu)", what, n, expected);
}

static void test_sequences(void) {
  expect_sequence("A", 1, "ASCII");
  expect_sequence("\x7f", 1, "U+007F, the last one-byte code point");
  expect_sequence("\xc2\x80", 2, "U+0080, the first two-byte code point");
  expect_sequence("\xdf\xbf", 2, "U+07FF");
  expect_sequence("\xe0\xa0\x80", 3, "U+0800");
  expect_sequence("\xe2\x82\xac", 3, "U+20AC euro sign");
  expect_sequence("\xed\x9f\xbf", 3, "U+D7FF, just below the surrogates");
  expect_sequence("\xee\x80\x80", 3, "U+E000, just above the surrogates");
  expect_sequence("\xef\xbf\xbf", 3, "U+FFFF");
  expect_sequence("\xf0\x90\x80\x80", 4, "U+10000");
  expect_sequence("\xf4\x8f\xbf\xbf", 4, "U+10FFFF, the last code point");
  expect_sequence("\xc0\xaf", 0, "overlong '/' in two bytes");
  expect_sequence("\xc1\xbf", 0, "overlong U+007F");
  expect_sequence("\xe0\x80\xaf", 0, "overlong '/' in three bytes");
  expect_sequence("\xe0\x9f\xbf", 0, "overlong U+07FF");
  expect_sequence("\xf0\x80\x80\xaf", 0, "overlong '/' in four bytes");
  expect_sequence("\xf0\x8f\xbf\xbf", 0, "overlong U+FFFF");
  expect_sequence("\xed\xa0\x80", 0, "U+D800, a high surrogate");
  expect_sequence("\xed\xbf\xbf", 0, "U+DFFF, a low surrogate");
  expect_sequence("\xf4\x90\x80\x80", 0, "U+110000, past the last code point");
  expect_sequence("\xf7\xbf\xbf\xbf", 0, "U+1FFFFF");
  expect_sequence("\xf8\x88\x80\x80\x80", 0, "a five-byte form");
  expect_sequence("\xfc\x84\x80\x80\x80\x80", 0, "a six-byte form");
  expect_sequence("\xfe", 0, "byte FE");
  expect_sequence("\xff", 0, "byte FF");
  expect_sequence("\x80", 0, "a stray continuation byte");
  expect_sequence("\xbf", 0, "the last continuation byte alone");
  expect_sequence("\xc3", 0, "a two-byte sequence cut by the end");
  expect_sequence("\xe2\x82", 0, "a three-byte sequence cut by the end");
  expect_sequence("\xf0\x9f\x98", 0, "a four-byte sequence cut by the end");
  expect_sequence("\xe2" "A" "\xac", 0, "a sequence cut by an ASCII byte");
  expect_sequence("\xc3\xc3\xa9", 0, "a lead byte where a continuation must be");
}

static void test_valid(void) {
  check_true(tt_utf8_valid(""), "the empty text is valid");
  check_true(tt_utf8_valid("plain ASCII, 100 % of it"), "ASCII is valid");
  check_true(tt_utf8_valid("Zugfestigkeit \xc3\xa4\xc3\xb6\xc3\xbc, \xe2\x82\xac, \xf0\x9f\x98\x80"),
             "mixed lengths are valid");
  check_true(!tt_utf8_valid("caf\xe9"), "Latin-1 'caf\\xe9' is not");
  check_true(!tt_utf8_valid("ok \xed\xa0\x80\xed\xb0\x80"), "a surrogate pair in CESU-8 is not");
  check_true(!tt_utf8_valid("ends cut \xe2\x82"), "a text cut inside its last code point is not");
}

static void expect_repaired(const char *text, const char *expected, const char *what) {
  char *repaired = tt_utf8_repaired(text);
  check_true(repaired != NULL && strcmp(repaired, expected) == 0 && tt_utf8_valid(repaired),
             "%s: repaired as expected and valid", what);
  free(repaired);
}

#define FFFD TT_UTF8_REPLACEMENT

static void test_repaired(void) {
  expect_repaired("", "", "the empty text");
  expect_repaired("caf\xc3\xa9", "caf\xc3\xa9", "valid text is copied unchanged");
  expect_repaired("caf\xe9", "caf" FFFD, "a Latin-1 byte");
  expect_repaired("a\xff" "b", "a" FFFD "b", "a byte that is never UTF-8, mid-text");
  /* a cut sequence: each of its bytes is replaced, the next code point kept */
  expect_repaired("\xe2\x82" "x", FFFD FFFD "x", "a cut three-byte sequence");
  expect_repaired("\xe2\x82\xac\xe2\x82", "\xe2\x82\xac" FFFD FFFD,
                  "a whole code point is kept before a cut one at the end");
  expect_repaired("\xc0\xaf", FFFD FFFD, "an overlong form, byte by byte");
  expect_repaired("\xed\xa0\x80", FFFD FFFD FFFD, "a surrogate, byte by byte");
  expect_repaired("\xf0\x9f\x98\x80\x80", "\xf0\x9f\x98\x80" FFFD,
                  "a stray continuation after a four-byte code point");
}

/* Table 3-7: the length of the well-formed sequence at p, or 0. */
static size_t reference_sequence(const unsigned char *p) {
  static const struct {
    unsigned char lead_lo, lead_hi, second_lo, second_hi;
    size_t length;
  } ranges[] = {
      {0x00, 0x7f, 0, 0, 1},       {0xc2, 0xdf, 0x80, 0xbf, 2}, {0xe0, 0xe0, 0xa0, 0xbf, 3},
      {0xe1, 0xec, 0x80, 0xbf, 3}, {0xed, 0xed, 0x80, 0x9f, 3}, {0xee, 0xef, 0x80, 0xbf, 3},
      {0xf0, 0xf0, 0x90, 0xbf, 4}, {0xf1, 0xf3, 0x80, 0xbf, 4}, {0xf4, 0xf4, 0x80, 0x8f, 4},
  };
  for (size_t r = 0; r < sizeof ranges / sizeof ranges[0]; ++r) {
    if (p[0] < ranges[r].lead_lo || p[0] > ranges[r].lead_hi) continue;
    if (ranges[r].length == 1) return 1;
    if (p[1] < ranges[r].second_lo || p[1] > ranges[r].second_hi) return 0;
    for (size_t k = 2; k < ranges[r].length; ++k) {
      if (p[k] < 0x80 || p[k] > 0xbf) return 0;
    }
    return ranges[r].length;
  }
  return 0;
}

static void test_random_against_table(void) {
  /* bytes near every boundary of the table, and a few ordinary ones */
  static const unsigned char alphabet[] = {
      'a',  ' ',  0x7f, 0x80, 0x8f, 0x90, 0x9f, 0xa0, 0xbf, 0xc0, 0xc1, 0xc2, 0xdf,
      0xe0, 0xe1, 0xec, 0xed, 0xee, 0xef, 0xf0, 0xf1, 0xf3, 0xf4, 0xf5, 0xf8, 0xfe, 0xff};
  tt_rng rng;
  tt_rng_seed(&rng, 8);
  int sequence_wrong = 0, valid_wrong = 0, repair_wrong = 0, valid_count = 0;
  for (int i = 0; i < 20000; ++i) {
    unsigned char text[9] = {0};
    const size_t length = 1 + tt_rng_next(&rng) % 8;
    for (size_t k = 0; k < length; ++k) {
      text[k] = alphabet[tt_rng_next(&rng) % sizeof alphabet];
    }
    if (tt_utf8_sequence(text) != reference_sequence(text)) ++sequence_wrong;
    int valid = 1;
    for (const unsigned char *p = text; *p;) {
      const size_t n = reference_sequence(p);
      if (n == 0) {
        valid = 0;
        break;
      }
      p += n;
    }
    valid_count += valid;
    if (tt_utf8_valid((const char *)text) != valid) ++valid_wrong;
    char *repaired = tt_utf8_repaired((const char *)text);
    if (repaired == NULL || !tt_utf8_valid(repaired) ||
        (valid && strcmp(repaired, (const char *)text) != 0)) {
      ++repair_wrong;
    }
    free(repaired);
  }
  check_true(sequence_wrong == 0, "20000 random texts: sequence lengths as Table 3-7 (%d differ)",
             sequence_wrong);
  check_true(valid_wrong == 0 && valid_count > 200,
             "validity as Table 3-7 (%d differ; %d of the texts valid)", valid_wrong, valid_count);
  check_true(repair_wrong == 0, "every repaired text is valid, a valid one unchanged (%d wrong)",
             repair_wrong);
}

int main(void) {
  test_sequences();
  test_valid();
  test_repaired();
  test_random_against_table();
  return check_report();
}
