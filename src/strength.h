/* strength.h: element strength scatter, one realisation per seed.
 *
 * With scatter, each primary and each secondary gets its own breaking load:
 * the nominal value times an independent Weibull factor of shape m and
 * mean 1, F = (-ln U)^(1/m) / Gamma(1 + 1/m), U uniform on (0, 1).  Draws
 * come from tt_rng seeded with the problem's seed, cell by cell (cell 0's
 * primary, cell 0's secondary, cell 1's primary, ...), so a realisation is
 * reproducible on every platform.
 *
 * The realisation is stored in break order: primaries sorted ascending (a
 * tie goes to the lower cell index), each with the secondary of its cell,
 * and the running minimum of the secondaries that are loaded once the
 * first b primaries have broken.  Connectors do not scatter. */
#ifndef TT_STRENGTH_H
#define TT_STRENGTH_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "chain.h"
#include "rng.h"
#include "status.h"

typedef struct {
  int enabled;             /* 0: identical cells, the rest is ignored */
  double weibull_modulus;  /* Weibull shape m, finite, > 0 */
  uint64_t seed;
} tt_scatter;

/* Draws a realisation for `chain` and `scatter` (which must be enabled)
 * into a new tt_strengths, owned by the caller.  Returns TT_OK,
 * TT_ERR_RANGE (bad modulus), TT_ERR_NOMEM, or TT_ERR_TAILORING when the
 * strongest drawn primary would load its own secondary before breaking
 * (D <= P_p,max / k_p); on error *out is NULL and `diag` says why. */
tt_status tt_strengths_create(const tt_chain *chain, const tt_scatter *scatter,
                              tt_strengths **out, tt_diag *diag);

/* As tt_strengths_create() without the tailoring check: for callers that
 * report the margin themselves (the optimizer's constraint).  Returns
 * TT_OK, TT_ERR_RANGE or TT_ERR_NOMEM. */
tt_status tt_strengths_draw(const tt_chain *chain, const tt_scatter *scatter,
                            tt_strengths **out, tt_diag *diag);

/* Draws a realisation of `chain` with mean primary and secondary loads
 * means[0], means[1] and Weibull moduli moduli[0], moduli[1] from `rng`
 * (cell 0's primary, cell 0's secondary, cell 1's primary, ...) into a new
 * tt_strengths.  Returns TT_OK or TT_ERR_NOMEM. */
tt_status tt_strengths_draw_from(const tt_chain *chain, const double means[2],
                                 const double moduli[2], tt_rng *rng,
                                 tt_strengths **out);

/* Frees a realisation; NULL is a no-op. */
void tt_strengths_destroy(tt_strengths *strengths);

/* The Weibull factor of shape m and mean 1 for a uniform draw u in (0,1). */
double tt_weibull_unit_mean(double u, double weibull_modulus);

/* The same with the shape's constants computed once, for draws in a loop:
 * tt_weibull_unit_draw(&w, u) == tt_weibull_unit_mean(u, m) to the bit. */
typedef struct {
  double inverse_shape;  /* 1 / m */
  double gamma;          /* Gamma(1 + 1/m) */
} tt_weibull_unit;

void tt_weibull_unit_init(tt_weibull_unit *w, double weibull_modulus);

static inline double tt_weibull_unit_draw(const tt_weibull_unit *w, double u) {
  return pow(-log(u), w->inverse_shape) / w->gamma;
}

/* The Weibull scale lambda of a load with mean `mean` and modulus m:
 * mean / Gamma(1 + 1/m). */
double tt_weibull_scale(double mean, double modulus);

/* The probability that the weakest of `count` elements of mean load `mean`
 * and modulus m breaks below `load`, in closed form:
 * 1 - exp(-count (load / lambda)^m), computed without cancellation
 * (count may be real: the search model's relaxed cell count). */
double tt_weakest_below(double load, double mean, double modulus, double count);

#endif
