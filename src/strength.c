/* strength.c: Weibull strength realisations in break order. */
#include "strength.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>

#include "rng.h"

void tt_weibull_unit_init(tt_weibull_unit *w, double weibull_modulus) {
  w->inverse_shape = 1.0 / weibull_modulus;
  w->gamma = tgamma(1.0 + w->inverse_shape);
}

double tt_weibull_unit_mean(double u, double weibull_modulus) {
  tt_weibull_unit w;
  tt_weibull_unit_init(&w, weibull_modulus);
  return tt_weibull_unit_draw(&w, u);
}

void tt_strengths_destroy(tt_strengths *strengths) {
  if (strengths == NULL) return;
  free(strengths->primary_N);
  free(strengths->secondary_N);
  free(strengths->secondary_min_N);
  free(strengths->cell);
  free(strengths);
}

typedef struct {
  double primary_N;
  double secondary_N;
  size_t cell;
} cell_draw;

static int compare_draws(const void *a, const void *b) {
  const cell_draw *x = a, *y = b;
  if (x->primary_N < y->primary_N) return -1;
  if (x->primary_N > y->primary_N) return 1;
  return (x->cell > y->cell) - (x->cell < y->cell);
}

tt_status tt_strengths_draw_from(const tt_chain *chain, const double means[2],
                                 const double moduli[2], tt_rng *rng, tt_strengths **out) {
  *out = NULL;
  const size_t n = chain->cells;
  tt_strengths *s = calloc(1, sizeof *s);
  cell_draw *draws = malloc(n * sizeof *draws);
  if (s != NULL) {
    s->cells = n;
    s->primary_N = malloc(n * sizeof *s->primary_N);
    s->secondary_N = malloc(n * sizeof *s->secondary_N);
    s->secondary_min_N = malloc(n * sizeof *s->secondary_min_N);
    s->cell = malloc(n * sizeof *s->cell);
  }
  if (s == NULL || draws == NULL || s->primary_N == NULL ||
      s->secondary_N == NULL || s->secondary_min_N == NULL || s->cell == NULL) {
    free(draws);
    tt_strengths_destroy(s);
    return TT_ERR_NOMEM;
  }
  tt_weibull_unit wp, ws;
  tt_weibull_unit_init(&wp, moduli[0]);
  tt_weibull_unit_init(&ws, moduli[1]);
  for (size_t i = 0; i < n; ++i) {
    const double up = tt_rng_uniform_open(rng);
    const double us = tt_rng_uniform_open(rng);
    draws[i].primary_N = means[0] * tt_weibull_unit_draw(&wp, up);
    draws[i].secondary_N = means[1] * tt_weibull_unit_draw(&ws, us);
    draws[i].cell = i;
  }
  qsort(draws, n, sizeof *draws, compare_draws);
  double running_min = INFINITY;
  for (size_t k = 0; k < n; ++k) {
    s->primary_N[k] = draws[k].primary_N;
    s->secondary_N[k] = draws[k].secondary_N;
    s->cell[k] = draws[k].cell;
    if (draws[k].secondary_N < running_min) running_min = draws[k].secondary_N;
    s->secondary_min_N[k] = running_min;
  }
  free(draws);
  *out = s;
  return TT_OK;
}

tt_status tt_strengths_draw(const tt_chain *chain, const tt_scatter *scatter,
                            tt_strengths **out, tt_diag *diag) {
  assert(chain != NULL && scatter != NULL && out != NULL);
  *out = NULL;
  if (!scatter->enabled || !isfinite(scatter->weibull_modulus) ||
      !(scatter->weibull_modulus > 0)) {
    return tt_diag_set(diag, TT_ERR_RANGE, NULL, 0, 0,
                       "weibull_modulus must be a finite number > 0");
  }
  tt_rng rng;
  tt_rng_seed(&rng, scatter->seed);
  const double means[2] = {chain->primary.breaking_load_N, chain->secondary.breaking_load_N};
  const double moduli[2] = {scatter->weibull_modulus, scatter->weibull_modulus};
  if (tt_strengths_draw_from(chain, means, moduli, &rng, out) != TT_OK) {
    return tt_diag_set(diag, TT_ERR_NOMEM, NULL, 0, 0,
                       "out of memory drawing %zu cell strengths", chain->cells);
  }
  return TT_OK;
}

tt_status tt_strengths_create(const tt_chain *chain, const tt_scatter *scatter,
                              tt_strengths **out, tt_diag *diag) {
  tt_status status = tt_strengths_draw(chain, scatter, out, diag);
  if (status != TT_OK) return status;
  tt_strengths *s = *out;
  const size_t n = chain->cells;
  const double strongest = s->primary_N[n - 1];
  const double margin = tt_chain_tailoring_margin(chain, strongest);
  if (!(margin > 0) || !isfinite(strongest)) {
    const size_t cell = s->cell[n - 1];
    tt_strengths_destroy(s);
    *out = NULL;
    return tt_diag_set(
        diag, TT_ERR_TAILORING, NULL, 0, 0,
        "with strength scatter the strongest primary (cell %zu, breaking "
        "load %.6g N) stretches %.6g m before it breaks, more than the "
        "slack D = %.6g m: its secondary would take load first (short by "
        "%.6g m); lengthen the secondary, raise weibull_modulus, or change "
        "the seed",
        cell, strongest,
        strongest * chain->primary.length_m / chain->primary.axial_rigidity_N,
        tt_chain_slack(chain), -margin);
  }
  return TT_OK;
}

double tt_weibull_scale(double mean, double modulus) {
  return mean / tgamma(1.0 + 1.0 / modulus);
}

double tt_weakest_below(double load, double mean, double modulus, double count) {
  if (!(load > 0)) return 0.0;
  /* log of count (load / lambda)^m, then 1 - exp(-e^that) without cancellation */
  const double lambda = tt_weibull_scale(mean, modulus);
  const double exponent = log(count) + modulus * log(load / lambda);
  if (exponent > 700) return 1.0;
  return -expm1(-exp(exponent));
}
