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
 * With a truth model (reliability.model: lumped, reliability_truth.h) the
 * same realisation's critical velocity and arrest are that model's
 * instead, and so is the arrest of every load case; the rest stays the
 * exact walk's.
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
#include "units.h"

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
  /* the model of the critical velocity and the arrests (NULL: the exact
   * walk) and, with one, the arrest of every load case by it */
  const tt_model_type *model;
  size_t case_count;           /* the problem's load cases with a model, else 0 */
  tt_probability case_arrest[TT_LOAD_CASES_MAX];
  int has_arrest;              /* the file gives a snap velocity */
  int has_first_break;         /* the design section gives a working load */
  double first_break_load_N;   /* safety_factor x working_load */
  double first_break_probability; /* closed form */
  tt_realisation *realisations;   /* [samples], by index (owned) */
  int interrupted;
  double run_time_s;
  /* the run's blocks of TT_RELIABILITY_BLOCK realisations (not in any file:
   * they say how this run went, not what it found) */
  size_t blocks, blocks_computed, blocks_resumed;
  size_t bad_blocks;           /* saved blocks that did not read back (recomputed) */
  tt_diag first_bad_block;     /* where the first one went wrong */
  tt_units_stats units;        /* how the blocks' units went (timings) */
} tt_reliability_result;

/* Realisations are drawn in blocks of this many: the units of a run (a
 * stop request ends it at a block boundary; each block is saved). */
#define TT_RELIABILITY_BLOCK 1024

typedef struct {
  const volatile sig_atomic_t *stop; /* may be NULL */
  int threads;                       /* >= 1: realisations of a block in parallel */
  size_t samples;                    /* 0: the section's */
  const tt_unit_runner *runner;      /* NULL: blocks on this process */
  const char *folder;                /* NULL: blocks not saved; else each finished
                                      * block is saved at once in
                                      * FOLDER/reliability-blocks/ */
  int resume;                        /* read the blocks saved there back */
  void (*progress)(const tt_units_progress *, void *user); /* may be NULL */
  void *progress_user;
} tt_reliability_options;

/* Draws realisation `index` of `problem`'s tether (the stream of the
 * section's seed) and walks it by the exact model: tt_sample_realise()
 * (whatever spec->model says).  Returns TT_OK, TT_ERR_NOMEM or
 * TT_ERR_NONFINITE. */
tt_status tt_reliability_realise(const tt_problem *problem, const tt_reliability_spec *spec,
                                 size_t index, tt_realisation *out);

/* Runs the Monte Carlo of `study`'s reliability section (which must be
 * present) on `problem`, block by block through options->runner, each
 * realisation judged by the section's model (spec->model; a caller may
 * set it in its copy of the study).  With
 * options->folder each finished block is saved at once
 * (FOLDER/reliability-blocks/block-NNNNNN.txt: the tool version, the
 * input's sha256, seed, first index, count and model, then one line per
 * realisation, its numbers as the 16 hexadecimal digits of their IEEE 754
 * bits); with options->resume the blocks whose file
 * reads back and matches are taken from it instead of recomputed (a file
 * that does not read is counted, its first error kept, and the block
 * recomputed).  A stopped run keeps the longest run of finished blocks
 * from the first (result->interrupted); with a truth model a block stops
 * between realisations and is not kept.  Returns TT_OK with `result`
 * filled, or TT_ERR_NOMEM / TT_ERR_INVALID / TT_ERR_IO, TT_ERR_RANGE (the
 * chain does not suit the model), TT_ERR_BUDGET (a realisation's critical
 * velocity was not found within the model's budget) or TT_ERR_NONFINITE
 * with `diag` set; release the result in every case. */
tt_status tt_reliability_run(const tt_problem *problem, const tt_study *study,
                             const tt_reliability_options *options, tt_reliability_result *result,
                             tt_diag *diag);

void tt_reliability_result_release(tt_reliability_result *result);

/* The work of drawing realisations of `chain` (with `system` and `spec`,
 * `samples` of them, stream seed spec->seed) in blocks: what any process
 * computes.  `folder` (may be NULL) and `resume` as in the options.  The
 * context is caller-owned and must outlive the work; `sha256` names the
 * input in saved blocks. */
typedef struct {
  tt_chain chain;
  const tt_system *system;
  tt_reliability_spec spec;
  size_t samples;
  int threads;
  int resume;
  const char *folder;          /* the blocks' folder (FOLDER/reliability-blocks), or NULL */
  const char *sha256;
  /* with a truth model (spec.model): the problem whose load cases it
   * judges and whose settings it takes (its chain and system are the ones
   * above) */
  const tt_problem *problem;
  /* may be NULL: with a truth model, whose block takes minutes, a block
   * stops between realisations once it is set and is not finished (not
   * saved, not counted) */
  const volatile sig_atomic_t *stop;
} tt_realisation_job;

/* One block's result: TT_RELIABILITY_BLOCK realisations at most. */
typedef struct {
  int resumed;                 /* read back from its saved file */
  int stopped;                 /* stopped before its end: not finished (count 0) */
  tt_diag bad;                 /* its saved file did not read back */
  uint64_t count;
  tt_realisation realisations[TT_RELIABILITY_BLOCK];
} tt_realisation_block;

/* Removes the blocks a complete run saved in FOLDER/reliability-blocks/
 * (once its files are written), and the folder when nothing else is in
 * it.  Returns TT_OK or TT_ERR_NOMEM. */
tt_status tt_reliability_forget_blocks(const char *folder);

/* Fills `work` with the blocks of `job`. */
void tt_realisation_work(tt_realisation_job *job, tt_unit_work *work);

/* The header payload of a realisation job (chain, section, samples) and
 * back; tt_realisation_payload_read returns 0 on a payload of the wrong
 * size. */
void tt_realisation_payload_write(const tt_realisation_job *job, tt_units_header *header);
int tt_realisation_payload_read(const tt_units_header *header, tt_realisation_job *job);

/* The distribution of values[count] (sorted in place) at quantile q. */
void tt_distribution_of(double *values, size_t count, double q, tt_distribution *out);

/* The Wilson interval of `successes` of `count`. */
tt_probability tt_wilson(size_t successes, size_t count);

#endif
