/* selftest.c: a program with one planted allocation-failure defect per
 * mode, linked with the injection (alloc_fail.c), to show that a sweep
 * finds each kind: tests/cli_alloc_fail.sh expects every sweep of it to
 * fail but that of the mode "clean".
 *
 * usage: alloc_fail_selftest MODE (run in a folder holding out/)
 *   clean    two allocations, each failure handled: message, exit 1
 *   leak     the second failure returns without freeing the first block
 *   crash    the first allocation is used unchecked
 *   silent   a failure ends the program with exit 1 but no message
 *   partial  out/result.txt is written in two halves with an allocation
 *            between them, and left half-written when it fails
 *   stray    a failure leaves out/stray.tmp behind
 *   usage    a failure is reported as bad input: exit 2
 *   ignored  a failure is passed over: exit 0, other output */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int out_of_memory(void) {
  fprintf(stderr, "alloc_fail_selftest: error: out of memory\n");
  return 1;
}

int main(int argc, char **argv) {
  const char *mode = argc > 1 ? argv[1] : "clean";
  if (strcmp(mode, "partial") == 0) {
    FILE *out = fopen("out/result.txt", "w");
    if (out == NULL) return out_of_memory();
    fputs("first half\n", out);
    fflush(out);
    char *middle = malloc(64);
    if (middle == NULL) {
      fclose(out);
      return out_of_memory();
    }
    fputs("second half\n", out);
    free(middle);
    return fclose(out) == 0 ? 0 : 1;
  }
  char *first = malloc(32);
  if (first == NULL && strcmp(mode, "stray") == 0) {
    FILE *stray = fopen("out/stray.tmp", "w");
    if (stray != NULL) fclose(stray);
    return out_of_memory();
  }
  if (first == NULL && strcmp(mode, "usage") == 0) {
    out_of_memory();
    return 2;
  }
  if (strcmp(mode, "crash") == 0) {
    memset(first, 1, 32); /* the planted defect: NULL is written to */
  } else if (first == NULL) {
    return strcmp(mode, "silent") == 0 ? 1 : strcmp(mode, "ignored") == 0 ? (puts("none"), 0)
                                                                           : out_of_memory();
  }
  char *second = malloc(32);
  if (second == NULL) {
    if (strcmp(mode, "leak") != 0) free(first);
    return out_of_memory();
  }
  puts("both allocated");
  free(second);
  free(first);
  return 0;
}
