/* reliability.h: the tether under strength scatter, by Monte Carlo over
 * Weibull element strengths (MODEL.md section 10).
 *
 * Nominal breaking loads are what tether: says: the mean at the section's
 * reference_length.  Each realisation draws every primary, every secondary
 * and every connector independently, load = mean x a Weibull factor of
 * the element's modulus and mean 1; with reference_length > 0 an element
 * of length l has the mean nominal x (reference_length / l)^(1/m) (the
 * weakest-link size effect).  The connectors, all in series and carrying
 * the same force, act through the weakest one.  The realisation is then
 * walked by the exact model: energy to failure, elongation at failure,
 * first break force, critical velocity, whether every primary broke before
 * complete failure, whether the snap at system.snap_velocity is arrested
 * (its velocity below the realisation's critical one), the stage of
 * complete failure and the element that caused it.
 *
 * Realisation k draws from its own stream (xoshiro256** seeded from the
 * section's seed and k), so every result depends only on the seed and the
 * index: identical for any thread count.  Quantiles come with 95 %
 * confidence intervals from order statistics (the binomial's normal
 * approximation with a continuity margin), probabilities with Wilson
 * intervals.  The probability that the weakest primary breaks below a load
 * is in closed form from the Weibull law, 1 - prod (1 - F_i), so that
 * 1e-6 can be stated. */
#ifndef TT_RELIABILITY_H
#define TT_RELIABILITY_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>

#include "chain.h"
#include "sampling.h"
#include "problem.h"
#include "status.h"
#include "study.h"

/* A quantity's distribution. */
typedef struct {
  double mean, median;
  double quantile;             /* at reliability.quantile */
  double quantile_low, quantile_high; /* its 95 % confidence interval */
} tt_distribution;

/* A probability with its 95 % (Wilson) interval. */
typedef struct {
  double value, low, high;
} tt_probability;

typedef struct {
  size_t samples;
  uint64_t seed;
  double quantile;
  tt_distribution energy_to_failure, elongation_at_failure, first_break_force, critical_velocity;
  tt_probability full_progression, arrest, untailored;
  int has_arrest;              /* the file gives a snap velocity */
  int has_first_break;         /* the design section gives a working load */
  double first_break_load_N;   /* safety_factor x working_load */
  double first_break_probability; /* closed form */
  tt_realisation *realisations;   /* [samples], by index (owned) */
  int interrupted;
  double run_time_s;
} tt_reliability_result;

typedef struct {
  const volatile sig_atomic_t *stop; /* may be NULL */
  int threads;                       /* >= 1 */
  size_t samples;                    /* 0: the section's */
} tt_reliability_options;

/* Draws realisation `index` of `problem`'s tether (the stream of the
 * section's seed) and walks it by the exact model: tt_sample_realise().
 * Returns TT_OK, TT_ERR_NOMEM or TT_ERR_NONFINITE. */
tt_status tt_reliability_realise(const tt_problem *problem, const tt_reliability_spec *spec,
                                 size_t index, tt_realisation *out);

/* Runs the Monte Carlo of `study`'s reliability section (which must be
 * present) on `problem`.  Returns TT_OK with `result` filled, or
 * TT_ERR_NOMEM / TT_ERR_INVALID with `diag` set; release the result in
 * every case. */
tt_status tt_reliability_run(const tt_problem *problem, const tt_study *study,
                             const tt_reliability_options *options, tt_reliability_result *result,
                             tt_diag *diag);

void tt_reliability_result_release(tt_reliability_result *result);

/* The distribution of values[count] (sorted in place) at quantile q. */
void tt_distribution_of(double *values, size_t count, double q, tt_distribution *out);

/* The Wilson interval of `successes` of `count`. */
tt_probability tt_wilson(size_t successes, size_t count);

#endif
