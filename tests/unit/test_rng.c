/* test_rng.c: the seedable generator (rng.h).
 *
 * 1. Published reference values: splitmix64's outputs for seed 0 (the
 *    seeded state) and xoshiro256**'s first outputs from the state
 *    {1, 2, 3, 4} (the authors' reference implementation).
 * 2. Determinism per seed (seed 0 included), different streams for
 *    neighbouring seeds and for the seeds sampling.c derives per block.
 * 3. tt_rng_uniform_open() stays inside (0, 1), also for the extreme
 *    outputs 0 and 2^64 - 1.
 * 4. Distribution: mean, variance and skewness of 10^6 uniforms (GSL's
 *    statistics), a chi-square test of 1000 bins (GSL's chi-square
 *    distribution for the p-value), the same test on GSL's MT19937 as a
 *    control, and the correlation of neighbouring streams. */
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "check.h"
#include "rng.h"

static void test_reference_values(void) {
  tt_rng rng;
  tt_rng_seed(&rng, 0);
  const uint64_t splitmix_seed0[4] = {UINT64_C(0xe220a8397b1dcdaf), UINT64_C(0x6e789e6aa1b965f4),
                                      UINT64_C(0x06c45d188009454f), UINT64_C(0xf88bb8a8724c81ec)};
  int same = 1;
  for (int i = 0; i < 4; ++i) same &= rng.state[i] == splitmix_seed0[i];
  check_true(same, "seed 0: the state is splitmix64's first four outputs");

  tt_rng ref = {{1, 2, 3, 4}};
  const uint64_t expected[4] = {UINT64_C(11520), UINT64_C(0), UINT64_C(1509978240),
                                UINT64_C(1215971899390074240)};
  same = 1;
  for (int i = 0; i < 4; ++i) {
    const uint64_t x = tt_rng_next(&ref);
    same &= x == expected[i];
  }
  check_true(same, "state {1,2,3,4}: xoshiro256** gives 11520, 0, 1509978240, 1215971899390074240");
}

static int compare_u64(const void *a, const void *b) {
  const uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
  return (x > y) - (x < y);
}

static void test_determinism(void) {
  int same = 1, differ = 0;
  for (uint64_t seed = 0; seed < 50; ++seed) {
    tt_rng a, b, c;
    tt_rng_seed(&a, seed);
    tt_rng_seed(&b, seed);
    tt_rng_seed(&c, seed + 1);
    for (int i = 0; i < 100; ++i) {
      const uint64_t x = tt_rng_next(&a);
      same &= x == tt_rng_next(&b);
      differ += x != tt_rng_next(&c);
    }
  }
  check_true(same, "the same seed gives the same stream (50 seeds x 100 outputs)");
  check_true(differ == 5000, "neighbouring seeds give different outputs (%d of 5000 differ)", differ);
  /* the first outputs of 10000 block streams as sampling.c seeds them are
   * all distinct (a collision of 64-bit values would be a broken seeding) */
  enum { BLOCKS = 10000 };
  uint64_t *first = malloc(BLOCKS * sizeof *first);
  for (uint64_t k = 0; k < BLOCKS; ++k) {
    tt_rng rng;
    tt_rng_seed(&rng, 7 + UINT64_C(0x632BE59BD9B4E019) * (k + 1));
    first[k] = tt_rng_next(&rng);
  }
  qsort(first, BLOCKS, sizeof *first, compare_u64);
  int distinct = 1;
  for (size_t i = 1; i < BLOCKS; ++i) distinct &= first[i] != first[i - 1];
  check_true(distinct, "%d block streams start with distinct outputs", BLOCKS);
  free(first);
}

/* The inverse of an odd number modulo 2^64 (Newton's iteration). */
static uint64_t inverse_odd(uint64_t a) {
  uint64_t x = a;
  for (int i = 0; i < 6; ++i) x *= 2 - a * x;
  return x;
}

/* A state whose next output is `target`: xoshiro256** outputs
 * rotl(s1 * 5, 7) * 9, so s1 = rotr(target / 9, 7) / 5 modulo 2^64. */
static tt_rng state_giving(uint64_t target) {
  const uint64_t t = target * inverse_odd(9);
  const uint64_t rotated = (t >> 7) | (t << 57);
  tt_rng rng = {{1, rotated * inverse_odd(5), 3, 4}};
  return rng;
}

static void test_open_interval(void) {
  tt_rng probe = state_giving(UINT64_C(0x0123456789abcdef));
  check_true(tt_rng_next(&probe) == UINT64_C(0x0123456789abcdef), "a state made to give an output");
  tt_rng low = state_giving(0);
  const double smallest = tt_rng_uniform_open(&low);
  check_true(smallest == 0x1.0p-54, "output 0 gives 2^-54, not 0 (%.17g)", smallest);
  tt_rng high = state_giving(UINT64_MAX);
  const double largest = tt_rng_uniform_open(&high);
  check_true(largest < 1.0 && largest > 1.0 - 0x1.0p-52,
             "output 2^64 - 1 gives just below 1, not 1 (1 - %.17g)", 1.0 - largest);
  tt_rng top = state_giving(UINT64_MAX << 11);
  check_true(tt_rng_uniform_open(&top) < 1.0, "nor does any output with the top 53 bits set");
  tt_rng rng;
  tt_rng_seed(&rng, 12345);
  int inside = 1;
  for (int i = 0; i < 100000; ++i) {
    const double u = tt_rng_uniform_open(&rng);
    inside &= u > 0 && u < 1;
  }
  check_true(inside, "100000 uniforms lie in (0, 1)");
}

/* Chi-square p-value of n uniforms from `draw` in `bins` equal bins. */
static double chi_square_p(double (*draw)(void *), void *state, int n, int bins) {
  long *count = calloc((size_t)bins, sizeof *count);
  for (int i = 0; i < n; ++i) {
    int b = (int)(draw(state) * (double)bins);
    if (b >= bins) b = bins - 1;
    count[b] += 1;
  }
  const double expected = (double)n / (double)bins;
  double chi2 = 0;
  for (int b = 0; b < bins; ++b) {
    const double off = (double)count[b] - expected;
    chi2 += off * off / expected;
  }
  free(count);
  return gsl_cdf_chisq_Q(chi2, bins - 1);
}

static double draw_tt(void *state) { return tt_rng_uniform_open(state); }
static double draw_gsl(void *state) { return gsl_rng_uniform_pos(state); }

static void test_distribution(void) {
  enum { N = 1000000 };
  double *u = malloc(N * sizeof *u);
  tt_rng rng;
  tt_rng_seed(&rng, 2026);
  for (int i = 0; i < N; ++i) u[i] = tt_rng_uniform_open(&rng);
  const double mean = gsl_stats_mean(u, 1, N);
  const double variance = gsl_stats_variance_m(u, 1, N, mean);
  const double skew = gsl_stats_skew_m_sd(u, 1, N, mean, sqrt(variance));
  /* standard errors: sqrt(1/12 / N), sqrt(1/180 / N), sqrt(1.2 / N) */
  check_close("mean of 10^6 uniforms", mean, 0.5, 5 * sqrt(1.0 / 12 / N) / 0.5, 0);
  check_close("variance", variance, 1.0 / 12, 5 * sqrt(1.0 / 180 / N) * 12, 0);
  check_true(fabs(skew) < 5 * sqrt(1.2 / N), "skewness %.3g is 0 within 5 standard errors", skew);

  tt_rng_seed(&rng, 99);
  const double p = chi_square_p(draw_tt, &rng, N, 1000);
  gsl_rng *mt = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(mt, 99);
  const double p_gsl = chi_square_p(draw_gsl, mt, N, 1000);
  gsl_rng_free(mt);
  check_true(p > 1e-3 && p < 1 - 1e-3, "chi-square of 1000 bins: p = %.4f", p);
  check_true(p_gsl > 1e-3 && p_gsl < 1 - 1e-3, "the same test on GSL's MT19937: p = %.4f", p_gsl);

  /* neighbouring streams are uncorrelated: |r| within 5 / sqrt(N) */
  double *v = malloc(N * sizeof *v);
  tt_rng a, b;
  tt_rng_seed(&a, 41);
  tt_rng_seed(&b, 42);
  for (int i = 0; i < N; ++i) {
    u[i] = tt_rng_uniform_open(&a);
    v[i] = tt_rng_uniform_open(&b);
  }
  const double r = gsl_stats_correlation(u, 1, v, 1, N);
  check_true(fabs(r) < 5 / sqrt((double)N), "seeds 41 and 42: correlation %.3g", r);
  /* and a stream is not correlated with itself one step later */
  const double lag = gsl_stats_correlation(u, 1, u + 1, 1, N - 1);
  check_true(fabs(lag) < 5 / sqrt((double)N), "lag-1 autocorrelation %.3g", lag);
  free(v);
  free(u);
}

int main(void) {
  test_reference_values();
  test_determinism();
  test_open_interval();
  test_distribution();
  return check_report();
}
