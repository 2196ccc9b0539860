/* rng.h: a small, seedable, reproducible random number generator
 * (xoshiro256** seeded through splitmix64).
 *
 * The generator's state lives in a caller-owned struct: there is no global
 * state, and the same seed gives the same stream on every platform. */
#ifndef TT_RNG_H
#define TT_RNG_H

#include <stdint.h>

typedef struct tt_rng_s {
  uint64_t state[4];
} tt_rng;

/* Seeds `rng` from a 64-bit seed; every seed, 0 included, is valid. */
void tt_rng_seed(tt_rng *rng, uint64_t seed);

/* Next 64 random bits. */
uint64_t tt_rng_next(tt_rng *rng);

/* A uniform double in the open interval (0, 1): never 0, never 1. */
double tt_rng_uniform_open(tt_rng *rng);

#endif
