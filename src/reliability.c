/* reliability.c: Monte Carlo over Weibull element strengths
 * (reliability.h). */
#include "reliability.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "strength.h"

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

tt_status tt_reliability_realise(const tt_problem *problem, const tt_reliability_spec *spec,
                                 size_t index, tt_realisation *out) {
  return tt_sample_realise(&problem->chain, &problem->system, spec, spec->seed, index, out);
}

void tt_distribution_of(double *values, size_t count, double q, tt_distribution *out) {
  memset(out, 0, sizeof *out);
  if (count == 0) return;
  tt_values_sort(values, count);
  double sum = 0;
  for (size_t i = 0; i < count; ++i) sum += values[i];
  out->mean = sum / (double)count;
  out->median = tt_empirical_quantile(values, count, 0.5);
  out->quantile = tt_empirical_quantile(values, count, q);
  tt_quantile_interval(values, count, q, &out->quantile_low, &out->quantile_high);
}

tt_probability tt_wilson(size_t successes, size_t count) {
  tt_probability p = {0, 0, 1};
  if (count == 0) return p;
  const double n = (double)count, phat = (double)successes / n, z = 1.96, z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (phat + z2 / (2 * n)) / denominator;
  const double half = z * sqrt(phat * (1 - phat) / n + z2 / (4 * n * n)) / denominator;
  p.value = phat;
  p.low = fmax(0.0, centre - half);
  p.high = fmin(1.0, centre + half);
  return p;
}

/* Realisations in blocks, so that a stop request ends the run at a block
 * boundary: the result then depends only on how many blocks finished. */
#define TT_RELIABILITY_BLOCK 1024

tt_status tt_reliability_run(const tt_problem *problem, const tt_study *study,
                             const tt_reliability_options *options, tt_reliability_result *result,
                             tt_diag *diag) {
  memset(result, 0, sizeof *result);
  const tt_reliability_spec *spec = &study->reliability;
  if (!spec->present) {
    return tt_diag_set(diag, TT_ERR_INVALID, problem->path, 0, 0,
                       "the problem has no reliability: section");
  }
  const double started = now_s();
  const size_t samples = options != NULL && options->samples > 0 ? options->samples
                                                                 : (size_t)spec->samples;
  const int threads = options != NULL && options->threads > 0 ? options->threads : 1;
  result->seed = spec->seed;
  result->quantile = spec->quantile;
  result->realisations = calloc(samples, sizeof *result->realisations);
  double *values = malloc(samples * sizeof *values);
  if (result->realisations == NULL || values == NULL) {
    free(values);
    return tt_diag_set(diag, TT_ERR_NOMEM, problem->path, 0, 0,
                       "out of memory for %zu realisations", samples);
  }
  int failed = 0;
  size_t done = 0;
  (void)threads; /* without OpenMP the loop runs on this thread */
  for (size_t block = 0; block < samples && !failed; block += TT_RELIABILITY_BLOCK) {
    if (options != NULL && options->stop != NULL && *options->stop) {
      result->interrupted = 1;
      break;
    }
    const size_t end = block + TT_RELIABILITY_BLOCK < samples ? block + TT_RELIABILITY_BLOCK : samples;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(| : failed)
    for (long k = (long)block; k < (long)end; ++k) {
      if (tt_reliability_realise(problem, spec, (size_t)k, &result->realisations[k]) != TT_OK) {
        failed = 1;
      }
    }
    done = end;
  }
  if (failed) {
    free(values);
    return tt_diag_set(diag, TT_ERR_NONFINITE, problem->path, spec->mark.line, spec->mark.column,
                       "a realisation could not be evaluated (out of memory or not finite)");
  }
  result->samples = done;
  const tt_realisation *r = result->realisations;
  size_t full = 0, arrested = 0, untailored = 0;
  for (size_t k = 0; k < done; ++k) {
    full += r[k].full_progression ? 1u : 0u;
    arrested += r[k].arrested ? 1u : 0u;
    untailored += r[k].untailored ? 1u : 0u;
  }
  result->full_progression = tt_wilson(full, done);
  result->arrest = tt_wilson(arrested, done);
  result->untailored = tt_wilson(untailored, done);
  result->has_arrest = problem->system.has_snap_velocity;
  for (int q = 0; q < 4; ++q) {
    for (size_t k = 0; k < done; ++k) {
      values[k] = q == 0 ? r[k].energy_to_failure_J
                  : q == 1 ? r[k].elongation_at_failure_m
                  : q == 2 ? r[k].first_break_force_N
                           : r[k].critical_velocity_mps;
    }
    tt_distribution *d = q == 0 ? &result->energy_to_failure
                         : q == 1 ? &result->elongation_at_failure
                         : q == 2 ? &result->first_break_force
                                  : &result->critical_velocity;
    tt_distribution_of(values, done, spec->quantile, d);
  }
  free(values);
  const tt_design_spec *design = &study->design;
  if (design->present && design->enabled[TT_CON_WORKING_LOAD]) {
    double means[3];
    tt_reliability_means(&problem->chain, spec, means);
    result->has_first_break = 1;
    result->first_break_load_N = design->limit[TT_CON_WORKING_LOAD];
    result->first_break_probability =
        tt_weakest_below(result->first_break_load_N, means[0], spec->modulus[0],
                         (double)problem->chain.cells);
  }
  result->run_time_s = now_s() - started;
  return TT_OK;
}

void tt_reliability_result_release(tt_reliability_result *result) {
  free(result->realisations);
  result->realisations = NULL;
  result->samples = 0;
}
