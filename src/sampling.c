/* sampling.c: realisations under strength scatter, one by one and as a
 * common sample (sampling.h). */
#include "sampling.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "path.h"
#include "rng.h"
#include "strength.h"

/* The stream of realisation `index`: xoshiro256** seeded from the seed and
 * the index (an odd multiplier keeps the seeding splitmix64 sequences of
 * different indices apart). */
static void seed_stream(tt_rng *rng, uint64_t seed, size_t index) {
  tt_rng_seed(rng, seed + 0x632BE59BD9B4E019ULL * ((uint64_t)index + 1u));
}

/* The weakest of `count` connector factors from the stream. */
static double weakest_connector(tt_rng *rng, double modulus, size_t count) {
  double weakest = HUGE_VAL;
  tt_weibull_unit w;
  tt_weibull_unit_init(&w, modulus);
  for (size_t i = 0; i < count; ++i) {
    const double factor = tt_weibull_unit_draw(&w, tt_rng_uniform_open(rng));
    if (factor < weakest) weakest = factor;
  }
  return weakest;
}

/* Walks one realisation (the chain's connector load already the weakest
 * connector's): one pass along the quasi-static path gives the capacity
 * and, from the largest W_k - Feff d_k, the critical velocity (as the
 * exact model's tt_exact_critical_velocity). */
static tt_status walk(const tt_chain *chain, const tt_strengths *strengths,
                      const tt_system *system, tt_realisation *out) {
  const size_t n = chain->cells;
  out->untailored = !(tt_chain_tailoring_margin(chain, strengths->primary_N[n - 1]) > 0);
  const double force = tt_system_effective_force(system);
  tt_path path;
  tt_path_segment s;
  tt_path_init(&path, chain, strengths);
  double barrier = 0.0;
  int first = 1;
  while (tt_path_next(&path, &s)) {
    if (first) out->first_break_force_N = s.end_force_N;
    first = 0;
    const double u = s.work_before_J + s.work_J - force * s.end_elongation_m;
    if (u > barrier) barrier = u;
    if (s.is_final) {
      out->elongation_at_failure_m = s.end_elongation_m;
      out->failure_stage = s.stage.broken;
      out->failed_by = s.stage.ends_with;
    }
  }
  out->energy_to_failure_J = path.work_J;
  out->critical_velocity_mps = sqrt(2.0 * barrier / tt_system_reduced_mass(system));
  out->full_progression = out->failure_stage == n;
  out->arrested = !system->has_snap_velocity || system->snap_velocity_mps < out->critical_velocity_mps;
  if (!isfinite(out->energy_to_failure_J) || !isfinite(out->elongation_at_failure_m) ||
      !isfinite(out->critical_velocity_mps)) {
    return TT_ERR_NONFINITE;
  }
  return TT_OK;
}

tt_status tt_sample_draw(const tt_chain *chain_in, const tt_reliability_spec *spec, uint64_t seed,
                         size_t index, tt_chain *chain, tt_strengths **strengths) {
  *chain = *chain_in;
  *strengths = NULL;
  double means[3];
  tt_reliability_means(chain, spec, means);
  tt_rng rng;
  seed_stream(&rng, seed, index);
  if (tt_strengths_draw_from(chain, means, spec->modulus, &rng, strengths) != TT_OK) {
    return TT_ERR_NOMEM;
  }
  if (chain->has_connector) {
    chain->connector.breaking_load_N =
        means[2] * weakest_connector(&rng, spec->modulus[2], chain->cells + 1);
  }
  return TT_OK;
}

tt_status tt_sample_walk(const tt_chain *chain, const tt_strengths *strengths,
                         const tt_system *system, tt_realisation *out) {
  memset(out, 0, sizeof *out);
  return walk(chain, strengths, system, out);
}

tt_status tt_sample_realise(const tt_chain *chain_in, const tt_system *system,
                            const tt_reliability_spec *spec, uint64_t seed, size_t index,
                            tt_realisation *out) {
  memset(out, 0, sizeof *out);
  tt_chain chain;
  tt_strengths *strengths = NULL;
  tt_status status = tt_sample_draw(chain_in, spec, seed, index, &chain, &strengths);
  if (status == TT_OK) status = tt_sample_walk(&chain, strengths, system, out);
  tt_strengths_destroy(strengths);
  return status;
}

/* ---- the common sample --------------------------------------------------- */

void tt_sample_set_release(tt_sample_set *set) {
  free(set->primary);
  free(set->secondary_min);
  free(set->connector);
  memset(set, 0, sizeof *set);
}

tt_status tt_sample_set_create(tt_sample_set *set, size_t cells, size_t samples,
                               const tt_reliability_spec *spec, uint64_t seed) {
  memset(set, 0, sizeof *set);
  set->primary = malloc(cells * samples * sizeof *set->primary);
  set->secondary_min = malloc(cells * samples * sizeof *set->secondary_min);
  set->connector = malloc(samples * sizeof *set->connector);
  if (set->primary == NULL || set->secondary_min == NULL || set->connector == NULL) {
    tt_sample_set_release(set);
    return TT_ERR_NOMEM;
  }
  set->cells = cells;
  set->samples = samples;
  set->seed = seed;
  /* factors are loads of mean 1: the draw a realisation of any design makes */
  tt_chain unit;
  memset(&unit, 0, sizeof unit);
  unit.cells = cells;
  const double ones[2] = {1.0, 1.0};
  for (size_t k = 0; k < samples; ++k) {
    tt_rng rng;
    seed_stream(&rng, seed, k);
    tt_strengths *s = NULL;
    if (tt_strengths_draw_from(&unit, ones, spec->modulus, &rng, &s) != TT_OK) {
      tt_sample_set_release(set);
      return TT_ERR_NOMEM;
    }
    memcpy(set->primary + k * cells, s->primary_N, cells * sizeof *set->primary);
    memcpy(set->secondary_min + k * cells, s->secondary_min_N, cells * sizeof *set->secondary_min);
    tt_strengths_destroy(s);
    set->connector[k] = weakest_connector(&rng, spec->modulus[2], cells + 1);
  }
  return TT_OK;
}

/* Realisations below this many cell-walks run on one thread: a parallel
 * region would cost more than it saves. */
#define TT_SAMPLE_PARALLEL_CELLS 20000.0

static void summarise(const tt_reliability_spec *spec, size_t samples, size_t arrested,
                      double *energies, double *velocities, tt_sample_summary *out) {
  tt_values_sort(energies, samples);
  tt_values_sort(velocities, samples);
  out->samples = samples;
  out->arrested = arrested;
  out->energy_quantile_J = tt_empirical_quantile(energies, samples, spec->quantile);
  out->critical_velocity_quantile_mps = tt_empirical_quantile(velocities, samples, spec->quantile);
  out->arrest_probability = (double)arrested / (double)samples;
}

tt_status tt_sample_set_evaluate(const tt_sample_set *set, const tt_chain *chain_in,
                                 const tt_system *system, const tt_reliability_spec *spec,
                                 int threads, double *energies, double *velocities,
                                 tt_sample_summary *out) {
  memset(out, 0, sizeof *out);
  const size_t n = set->cells, samples = set->samples;
  double means[3];
  tt_reliability_means(chain_in, spec, means);
  if ((double)n * (double)samples < TT_SAMPLE_PARALLEL_CELLS || threads < 1) threads = 1;
  int failed = 0;
  size_t arrested = 0;
#pragma omp parallel num_threads(threads) reduction(| : failed) reduction(+ : arrested)
  {
    double *primary = malloc(n * sizeof *primary);
    double *secondary = malloc(n * sizeof *secondary);
    if (primary == NULL || secondary == NULL) failed |= 2;
    tt_strengths s;
    memset(&s, 0, sizeof s);
    s.cells = n;
    s.primary_N = primary;
    s.secondary_min_N = secondary;
    tt_chain chain = *chain_in;
#pragma omp for schedule(static)
    for (long k = 0; k < (long)samples; ++k) {
      if (failed) continue;
      const double *fp = set->primary + (size_t)k * n, *fs = set->secondary_min + (size_t)k * n;
      for (size_t b = 0; b < n; ++b) {
        primary[b] = means[0] * fp[b];
        secondary[b] = means[1] * fs[b];
      }
      if (chain.has_connector) chain.connector.breaking_load_N = means[2] * set->connector[k];
      tt_realisation r;
      memset(&r, 0, sizeof r);
      if (walk(&chain, &s, system, &r) != TT_OK) failed |= 1;
      energies[k] = r.energy_to_failure_J;
      velocities[k] = r.critical_velocity_mps;
      arrested += r.arrested ? 1u : 0u;
    }
    free(primary);
    free(secondary);
  }
  if (failed) return failed & 2 ? TT_ERR_NOMEM : TT_ERR_NONFINITE;
  summarise(spec, samples, arrested, energies, velocities, out);
  return TT_OK;
}

tt_status tt_sample_stream_evaluate(const tt_chain *chain, const tt_system *system,
                                    const tt_reliability_spec *spec, uint64_t seed,
                                    size_t samples, int threads, tt_sample_summary *out) {
  memset(out, 0, sizeof *out);
  double *energies = malloc(samples * sizeof *energies);
  double *velocities = malloc(samples * sizeof *velocities);
  if (energies == NULL || velocities == NULL) {
    free(energies);
    free(velocities);
    return TT_ERR_NOMEM;
  }
  if (threads < 1) threads = 1;
  int failed = 0;
  size_t arrested = 0;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(| : failed) \
    reduction(+ : arrested)
  for (long k = 0; k < (long)samples; ++k) {
    tt_realisation r;
    const tt_status status = tt_sample_realise(chain, system, spec, seed, (size_t)k, &r);
    if (status != TT_OK) failed |= status == TT_ERR_NOMEM ? 2 : 1;
    energies[k] = r.energy_to_failure_J;
    velocities[k] = r.critical_velocity_mps;
    arrested += r.arrested ? 1u : 0u;
  }
  tt_status status = TT_OK;
  if (failed) status = failed & 2 ? TT_ERR_NOMEM : TT_ERR_NONFINITE;
  else summarise(spec, samples, arrested, energies, velocities, out);
  free(energies);
  free(velocities);
  return status;
}

uint64_t tt_sample_search_seed(const tt_reliability_spec *spec) {
  return spec->seed ^ 0x9E3779B97F4A7C15ULL;
}

size_t tt_sample_search_size(const tt_reliability_spec *spec, size_t cells) {
  double size = ceil(10.0 / spec->quantile);
  if (size < 100) size = 100;
  if (size > (double)spec->samples) size = (double)spec->samples;
  const double cap = floor(TT_SEARCH_SAMPLE_CELLS / (double)cells);
  if (size > cap) size = cap < 20 ? 20 : cap;
  return (size_t)size;
}

size_t tt_sample_polish_size(const tt_reliability_spec *spec, size_t cells) {
  double size = floor(TT_POLISH_SAMPLE_CELLS / (double)cells);
  if (size > (double)spec->samples) size = (double)spec->samples;
  const double search = (double)tt_sample_search_size(spec, cells);
  if (size < search) size = search;
  return (size_t)size;
}

/* ---- order statistics ------------------------------------------------------ */

static int compare_doubles(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

void tt_values_sort(double *values, size_t count) {
  qsort(values, count, sizeof *values, compare_doubles);
}

double tt_empirical_quantile(const double *sorted, size_t count, double q) {
  double rank = ceil((double)count * q);
  if (rank < 1) rank = 1;
  if (rank > (double)count) rank = (double)count;
  return sorted[(size_t)rank - 1];
}

void tt_quantile_interval(const double *sorted, size_t count, double q, double *low,
                          double *high) {
  const double n = (double)count, spread = 1.96 * sqrt(n * q * (1.0 - q));
  double lo = floor(n * q - spread), hi = ceil(n * q + spread) + 1.0;
  if (lo < 1) lo = 1;
  if (hi > n) hi = n;
  *low = sorted[(size_t)lo - 1];
  *high = sorted[(size_t)hi - 1];
}
