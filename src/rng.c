/* rng.c: xoshiro256** (Blackman and Vigna) with splitmix64 seeding. */
#include "rng.h"

static uint64_t splitmix64(uint64_t *x) {
  uint64_t z = (*x += UINT64_C(0x9E3779B97F4A7C15));
  z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
  z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
  return z ^ (z >> 31);
}

static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

void tt_rng_seed(tt_rng *rng, uint64_t seed) {
  uint64_t x = seed;
  for (int i = 0; i < 4; ++i) rng->state[i] = splitmix64(&x);
}

uint64_t tt_rng_next(tt_rng *rng) {
  uint64_t *s = rng->state;
  const uint64_t result = rotl(s[1] * 5, 7) * 9;
  const uint64_t t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl(s[3], 45);
  return result;
}

double tt_rng_uniform_open(tt_rng *rng) {
  /* 53 random bits, shifted by half a unit: strictly inside (0, 1).  But
   * 2^53 - 1/2 needs 54 bits and rounds to 2^53 (to even): the top value
   * is the largest double below 1 instead (every other value unchanged). */
  const double u = ((double)(tt_rng_next(rng) >> 11) + 0.5) * 0x1.0p-53;
  return u < 1.0 ? u : 0x1.fffffffffffffp-1;
}
