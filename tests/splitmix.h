/* splitmix.h: the test programs' own seeded random numbers (splitmix64),
 * independent of the library's sampling.  A test keeps its state in a
 * uint64_t it seeds itself. */
#ifndef TT_TEST_SPLITMIX_H
#define TT_TEST_SPLITMIX_H

#include <stdint.h>

/* The next number of the stream *state, uniform in (0, 1): the midpoints
 * of 2^53 equal bins, never 0 or 1. */
__attribute__((unused)) static double splitmix_uniform01(uint64_t *state) {
  uint64_t z = (*state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return ((double)(z >> 11) + 0.5) * 0x1.0p-53;
}

#endif
