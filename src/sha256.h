/* sha256.h: SHA-256 (FIPS 180-4) of a byte buffer, for the provenance of
 * every result (the input file's hash).  Caller-owned state, no
 * allocation. */
#ifndef TT_SHA256_H
#define TT_SHA256_H

#include <stddef.h>
#include <stdint.h>

#define TT_SHA256_HEX_SIZE 65 /* 64 hex digits and the terminating NUL */

/* Writes the lowercase hex digest of `length` bytes at `data`. */
void tt_sha256_hex(const void *data, size_t length, char hex[TT_SHA256_HEX_SIZE]);

#endif
