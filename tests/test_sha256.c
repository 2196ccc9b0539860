/* test_sha256.c: SHA-256 against the FIPS 180-4 example vectors and
 * lengths around the padding boundary (cross-checked with sha256sum). */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sha256.h"

int main(void) {
  char hex[TT_SHA256_HEX_SIZE];
  tt_sha256_hex("", 0, hex);
  check_true(strcmp(hex, "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855") == 0,
             "empty message: %s", hex);
  tt_sha256_hex("abc", 3, hex);
  check_true(strcmp(hex, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad") == 0,
             "abc: %s", hex);
  const char *two = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
  tt_sha256_hex(two, strlen(two), hex);
  check_true(strcmp(hex, "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1") == 0,
             "two-block message: %s", hex);
  char *million = malloc(1000000);
  memset(million, 'a', 1000000);
  tt_sha256_hex(million, 1000000, hex);
  check_true(strcmp(hex, "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0") == 0,
             "a million 'a': %s", hex);
  /* 55, 56 and 64 bytes: the padding's edge cases (values from sha256sum) */
  tt_sha256_hex(million, 55, hex);
  check_true(strcmp(hex, "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318") == 0,
             "55 bytes: %s", hex);
  tt_sha256_hex(million, 56, hex);
  check_true(strcmp(hex, "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a") == 0,
             "56 bytes: %s", hex);
  tt_sha256_hex(million, 64, hex);
  check_true(strcmp(hex, "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb") == 0,
             "64 bytes: %s", hex);
  free(million);
  return check_report();
}
