/* utf8.c: well-formed UTF-8 (utf8.h). */
#include "utf8.h"

#include <stdlib.h>
#include <string.h>

size_t tt_utf8_sequence(const unsigned char *p) {
  if (p[0] < 0x80) return 1;
  size_t n;
  unsigned min;
  unsigned code;
  if ((p[0] & 0xe0) == 0xc0) {
    n = 2, min = 0x80, code = p[0] & 0x1fu;
  } else if ((p[0] & 0xf0) == 0xe0) {
    n = 3, min = 0x800, code = p[0] & 0x0fu;
  } else if ((p[0] & 0xf8) == 0xf0) {
    n = 4, min = 0x10000, code = p[0] & 0x07u;
  } else {
    return 0;
  }
  for (size_t k = 1; k < n; ++k) {
    if ((p[k] & 0xc0) != 0x80) return 0;
    code = code << 6 | (p[k] & 0x3fu);
  }
  if (code < min || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return 0;
  return n;
}

int tt_utf8_valid(const char *text) {
  for (const unsigned char *p = (const unsigned char *)text; *p;) {
    const size_t n = tt_utf8_sequence(p);
    if (n == 0) return 0;
    p += n;
  }
  return 1;
}

char *tt_utf8_repaired(const char *text) {
  const size_t length = strlen(text);
  /* each byte becomes at most the three of U+FFFD */
  char *copy = malloc(3 * length + 1);
  if (copy == NULL) return NULL;
  char *out = copy;
  for (const unsigned char *p = (const unsigned char *)text; *p;) {
    const size_t n = tt_utf8_sequence(p);
    if (n == 0) {
      memcpy(out, TT_UTF8_REPLACEMENT, 3);
      out += 3;
      p += 1;
    } else {
      memcpy(out, p, n);
      out += n;
      p += n;
    }
  }
  *out = '\0';
  return copy;
}
