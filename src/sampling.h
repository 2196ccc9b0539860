/* sampling.h: realisations of a tether under Weibull strength scatter and
 * the sampled quantities of a design (MODEL.md section 10).
 *
 * A realisation draws every primary, secondary and connector of a chain
 * independently: load = mean x a Weibull factor of the element's modulus
 * and mean 1 (strength.h), the means from tt_reliability_means().
 * Realisation k of a seed draws from its own stream (xoshiro256** seeded
 * from the seed and k): cell 0's primary, cell 0's secondary, cell 1's
 * primary, ..., then the n + 1 connectors.  The connectors, in series and
 * carrying one force, act through the weakest.  The realisation is walked
 * along the exact model's quasi-static path once: energy to failure,
 * elongation at failure, first break force, critical velocity.
 *
 * Common random numbers.  The Weibull factors of a realisation do not
 * depend on the design, only on the cell count, the moduli, the seed and
 * the index; and the break order is that of the primary factors.  A
 * tt_sample_set keeps, for one cell count, the sorted factors of a fixed
 * set of realisations, so that every design at that count is evaluated on
 * the same realisations (the sampled objective is then a deterministic
 * function of the design, comparable between designs) at the cost of one
 * O(n) walk per realisation.  A set's realisation k is bit for bit
 * tt_sample_realise() of the same seed and index.
 *
 * Pure functions of plain data; a set is caller-owned. */
#ifndef TT_SAMPLING_H
#define TT_SAMPLING_H

#include <stddef.h>
#include <stdint.h>

#include "chain.h"
#include "design.h"
#include "status.h"
#include "system.h"

/* One realisation's answers. */
typedef struct {
  double energy_to_failure_J;
  double elongation_at_failure_m;
  double first_break_force_N;
  double critical_velocity_mps;
  int arrested;                /* at the snap velocity (1 when the file gives none: unknown) */
  int full_progression;        /* every primary broke before complete failure */
  size_t failure_stage;        /* primaries broken at complete failure */
  tt_break_kind failed_by;     /* the element whose break was complete failure */
  int untailored;              /* the strongest drawn primary stretches past the slack */
  /* with a truth model (reliability.model): bit k set when load case k's
   * snap is not arrested by it (0 otherwise) */
  uint64_t cases_failed;
} tt_realisation;

/* Draws realisation `index` of `chain` for stream seed `seed` and walks
 * it: tt_sample_draw() then tt_sample_walk().  Returns TT_OK, TT_ERR_NOMEM
 * or TT_ERR_NONFINITE. */
tt_status tt_sample_realise(const tt_chain *chain, const tt_system *system,
                            const tt_reliability_spec *spec, uint64_t seed, size_t index,
                            tt_realisation *out);

/* Draws realisation `index` of `chain_in` for stream seed `seed`: a new
 * tt_strengths (the caller's, freed with tt_strengths_destroy) and `chain`,
 * a copy of chain_in whose connectors all take the weakest drawn
 * connector's load.  Returns TT_OK, or TT_ERR_NOMEM with *strengths NULL. */
tt_status tt_sample_draw(const tt_chain *chain_in, const tt_reliability_spec *spec, uint64_t seed,
                         size_t index, tt_chain *chain, tt_strengths **strengths);

/* Walks a drawn realisation along the exact model's quasi-static path
 * under `system` (every field of `out`).  Returns TT_OK or
 * TT_ERR_NONFINITE. */
tt_status tt_sample_walk(const tt_chain *chain, const tt_strengths *strengths,
                         const tt_system *system, tt_realisation *out);

/* The sampled quantities of one design. */
typedef struct {
  size_t samples;
  double energy_quantile_J;          /* at spec->quantile */
  double critical_velocity_quantile_mps;
  double arrest_probability;         /* fraction arrested at the snap velocity */
  size_t arrested;
} tt_sample_summary;

/* The realisations 0 .. samples-1 of one cell count, design-independent. */
typedef struct {
  size_t cells, samples;
  uint64_t seed;
  double *primary;        /* [k cells + b]: realisation k's b-th weakest primary factor */
  double *secondary_min;  /* [k cells + b]: the least secondary factor of those b + 1 cells */
  double *connector;      /* [k]: the weakest connector factor (1 without connectors) */
} tt_sample_set;

/* Draws the set of `samples` realisations of `cells` cells for stream
 * seed `seed`.  Returns TT_OK or TT_ERR_NOMEM (set then empty). */
tt_status tt_sample_set_create(tt_sample_set *set, size_t cells, size_t samples,
                               const tt_reliability_spec *spec, uint64_t seed);

void tt_sample_set_release(tt_sample_set *set);

/* Evaluates design `chain` (chain->cells == set->cells) on every
 * realisation of the set, on `threads` threads (results identical for any
 * number); `energies` and `velocities` are [set->samples] scratch, left
 * sorted.  Returns TT_OK, TT_ERR_NOMEM or TT_ERR_NONFINITE. */
tt_status tt_sample_set_evaluate(const tt_sample_set *set, const tt_chain *chain,
                                 const tt_system *system, const tt_reliability_spec *spec,
                                 int threads, double *energies, double *velocities,
                                 tt_sample_summary *out);

/* The same on realisations 0 .. samples-1 of seed `seed` drawn one by one
 * (no set kept: for the full re-check sample).  Returns TT_OK, TT_ERR_NOMEM
 * or TT_ERR_NONFINITE. */
tt_status tt_sample_stream_evaluate(const tt_chain *chain, const tt_system *system,
                                    const tt_reliability_spec *spec, uint64_t seed,
                                    size_t samples, int threads, tt_sample_summary *out);

/* The seed of the search's sample: independent of the re-check's, which
 * is the reliability section's own seed (the realisations `tether
 * reliability` draws). */
uint64_t tt_sample_search_seed(const tt_reliability_spec *spec);

/* Caps on a sample's size, in cell factors (realisations x cells): the
 * search's common sample of one count (TT_SAMPLE_CACHE of them are kept)
 * and the polish sample. */
#define TT_SEARCH_SAMPLE_CELLS 2.0e6
#define TT_POLISH_SAMPLE_CELLS 4.0e6

/* The size of the search's common sample at `cells` cells: 10 / quantile
 * realisations (so that the quantile is at least the 10th smallest value),
 * at least 100, at most the section's samples, and at most
 * TT_SEARCH_SAMPLE_CELLS / cells (but at least 20). */
size_t tt_sample_search_size(const tt_reliability_spec *spec, size_t cells);

/* The size of the polish sample at `cells` cells (the same stream as the
 * search's, more realisations): the section's samples, at most
 * TT_POLISH_SAMPLE_CELLS / cells, at least the search's. */
size_t tt_sample_polish_size(const tt_reliability_spec *spec, size_t cells);

/* Sorts values[count] ascending. */
void tt_values_sort(double *values, size_t count);

/* The empirical quantile q of sorted[count] (count >= 1): the order
 * statistic of rank ceil(count q), at least the first. */
double tt_empirical_quantile(const double *sorted, size_t count, double q);

/* The 95 % confidence interval of the empirical quantile q of sorted[count]:
 * the order statistics whose ranks bound the binomial count of values
 * below it (normal approximation, one rank of margin either side). */
void tt_quantile_interval(const double *sorted, size_t count, double q, double *low,
                          double *high);

#endif
