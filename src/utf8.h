/* utf8.h: well-formed UTF-8, for text that goes into files which must
 * hold it (YAML, XML). */
#ifndef TT_UTF8_H
#define TT_UTF8_H

#include <stddef.h>

/* U+FFFD, what a byte that is not UTF-8 becomes. */
#define TT_UTF8_REPLACEMENT "\xef\xbf\xbd"

/* The length of the well-formed UTF-8 sequence at `p` (1 to 4 bytes), or
 * 0 when the bytes there are not one (a stray continuation byte, an
 * overlong form, a surrogate, a cut sequence).  `p` is NUL-terminated. */
size_t tt_utf8_sequence(const unsigned char *p);

/* 1 when the NUL-terminated text is well-formed UTF-8 throughout. */
int tt_utf8_valid(const char *text);

/* A malloc'ed copy of the text with every byte that is not UTF-8 replaced
 * by U+FFFD; NULL when out of memory. */
char *tt_utf8_repaired(const char *text);

#endif
