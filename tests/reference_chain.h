/* reference_chain.h: the break order of MODEL.md section 2, written afresh
 * for the tests' independent references (quadrature in test_chain, ODE
 * integration in test_exact): thresholds by scanning the cells for the
 * weakest unbroken primary and the weakest loaded secondary, with none of
 * the library's sorted realisation or running minima. */
#ifndef TT_TEST_REFERENCE_CHAIN_H
#define TT_TEST_REFERENCE_CHAIN_H

#include <math.h>
#include <stddef.h>

/* The threshold of the current stage: the next primary's breaking load, or,
 * when a loaded secondary or a connector (breaking load `pc`) is no
 * stronger, complete failure at the weakest of those (*final = 1).
 * *next_cell is the primary that breaks next (n when none is left). */
__attribute__((unused)) static double reference_threshold(size_t n, const double *primary,
                                                          const double *secondary,
                                                          const int *broken, double pc,
                                                          size_t *next_cell, int *final) {
  double next_primary = HUGE_VAL, weakest_secondary = HUGE_VAL;
  *next_cell = n;
  for (size_t i = 0; i < n; ++i) {
    if (!broken[i] && primary[i] < next_primary) {
      next_primary = primary[i];
      *next_cell = i;
    }
    if (broken[i] && secondary[i] < weakest_secondary) weakest_secondary = secondary[i];
  }
  const double cap = fmin(weakest_secondary, pc);
  *final = !(next_primary < cap);
  return *final ? cap : next_primary;
}

#endif
