/* reliability.c: Monte Carlo over Weibull element strengths
 * (reliability.h). */
#include "reliability.h"

#include <dirent.h>
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "atomic_file.h"
#include "model.h"
#include "reliability_truth.h"
#include "strength.h"
#include "version.h"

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

/* ---- a block saved to disk ------------------------------------------------------ */

#define BLOCK_FOLDER "reliability-blocks"

static char *block_path(const char *folder, size_t block) {
  const size_t size = strlen(folder) + 32;
  char *path = malloc(size);
  if (path != NULL) snprintf(path, size, "%s/block-%06zu.txt", folder, block + 1);
  return path;
}

/* The model that judges a job's realisations, by name. */
static const char *job_model_name(const tt_realisation_job *job) {
  return (job->spec.model != NULL ? job->spec.model : tt_model_for_role(TT_ROLE_REFERENCE))->name;
}

/* The identity lines of a block file; a file whose lines differ belongs to
 * another input, seed, tool version, block or model (`tether reliability
 * --model` judges the same input by another) and is recomputed silently. */
#define IDENTITY_LINES 7
static void block_identity(const tt_realisation_job *job, size_t block, size_t count, char *out,
                           size_t size) {
  snprintf(out, size,
           "# tether reliability block %zu: realisations %zu to %zu\n"
           "tool_version %s\ninput_sha256 %s\nseed %" PRIu64 "\nfirst %zu\ncount %zu\n"
           "model %s\n",
           block + 1, block * TT_RELIABILITY_BLOCK, block * TT_RELIABILITY_BLOCK + count - 1,
           TT_VERSION, job->sha256 != NULL ? job->sha256 : "", job->spec.seed,
           block * TT_RELIABILITY_BLOCK, count, job_model_name(job));
}

static size_t block_count(const tt_realisation_job *job, size_t block) {
  const size_t first = block * TT_RELIABILITY_BLOCK;
  return job->samples - first < TT_RELIABILITY_BLOCK ? job->samples - first : TT_RELIABILITY_BLOCK;
}

/* A number of a block line: the 16 hexadecimal digits of its IEEE 754
 * binary64 bits (exact, and far cheaper to write than any decimal or %a
 * form: rank 0 saves every block of a run). */
static char *put_hex(char *out, uint64_t bits) {
  static const char digits[] = "0123456789abcdef";
  for (int k = 15; k >= 0; --k) {
    out[k] = digits[bits & 0xf];
    bits >>= 4;
  }
  out[16] = ' ';
  return out + 17;
}

static char *put_bits(char *out, double value) {
  uint64_t bits;
  memcpy(&bits, &value, sizeof bits);
  return put_hex(out, bits);
}

static char *put_small(char *out, size_t value, char after) {
  char reversed[24];
  int n = 0;
  do {
    reversed[n++] = (char)('0' + value % 10);
    value /= 10;
  } while (value > 0);
  while (n > 0) *out++ = reversed[--n];
  *out++ = after;
  return out;
}

/* A realisation line: the 4 numbers, 5 whole numbers and the load cases'
 * failed bits (16 hexadecimal digits).  The longest: 5 x 17 + 5 whole
 * numbers of up to 20 digits and their separators. */
#define BLOCK_FIELDS 10
#define BLOCK_LINE_MAX (5 * 17 + 5 * 21 + 1)

static tt_status save_block(const tt_realisation_job *job, size_t block,
                            const tt_realisation_block *b, tt_diag *diag) {
  char *path = block_path(job->folder, block);
  if (path == NULL) return tt_diag_set(diag, TT_ERR_NOMEM, job->folder, 0, 0, "out of memory");
  tt_atomic_file out;
  tt_status status = tt_atomic_file_open(&out, path, diag);
  if (status == TT_OK) {
    char identity[512];
    block_identity(job, block, (size_t)b->count, identity, sizeof identity);
    fputs(identity, out.stream);
    char line[BLOCK_LINE_MAX];
    for (size_t k = 0; k < b->count; ++k) {
      const tt_realisation *r = &b->realisations[k];
      char *p = put_bits(line, r->energy_to_failure_J);
      p = put_bits(p, r->elongation_at_failure_m);
      p = put_bits(p, r->first_break_force_N);
      p = put_bits(p, r->critical_velocity_mps);
      p = put_small(p, r->arrested ? 1u : 0u, ' ');
      p = put_small(p, r->full_progression ? 1u : 0u, ' ');
      p = put_small(p, r->failure_stage, ' ');
      p = put_small(p, (size_t)r->failed_by, ' ');
      p = put_small(p, r->untailored ? 1u : 0u, ' ');
      p = put_hex(p, r->cases_failed);
      p[-1] = '\n';
      fwrite(line, 1, (size_t)(p - line), out.stream);
    }
    fputs("end\n", out.stream);
    status = tt_atomic_file_commit(&out, diag);
  }
  free(path);
  return status;
}

/* Bits of a block line: exactly 16 hexadecimal digits. */
static int block_hex(const char *field, uint64_t *out) {
  uint64_t bits = 0;
  size_t n = 0;
  for (; field[n] != '\0'; ++n) {
    const char c = field[n];
    const int digit = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
    if (digit < 0 || n >= 16) return 0;
    bits = bits << 4 | (uint64_t)digit;
  }
  *out = bits;
  return n == 16;
}

/* A number of a block line: its 16 hexadecimal digits, finite. */
static int block_number(const char *field, double *out) {
  uint64_t bits;
  if (!block_hex(field, &bits)) return 0;
  memcpy(out, &bits, sizeof *out);
  return isfinite(*out);
}

/* A whole number of a block line: decimal digits only, in [min, max]. */
static int block_flag(const char *field, long min, long max, long *out) {
  long value = 0;
  size_t n = 0;
  for (; field[n] >= '0' && field[n] <= '9'; ++n) {
    if (n >= 18) return 0;
    value = value * 10 + (field[n] - '0');
  }
  *out = value;
  return n > 0 && field[n] == '\0' && value >= min && value <= max;
}

/* Reads one line of a block file into `buffer` without its newline.
 * Returns 1, or 0 with `bad` set (the file ends, the line is cut or too
 * long, or it ends in a carriage return). */
static int block_line(FILE *f, const char *path, size_t line, char *buffer, size_t size,
                      tt_diag *bad) {
  if (fgets(buffer, (int)size, f) == NULL) {
    tt_diag_set(bad, TT_ERR_SCHEMA, path, line > 1 ? line - 1 : 1, 1,
                ferror(f) ? "cannot read this file" : "the file ends here, before its 'end' line");
    return 0;
  }
  size_t length = strlen(buffer);
  if (length == 0 || buffer[length - 1] != '\n') {
    tt_diag_set(bad, TT_ERR_SCHEMA, path, line, 1, "the line is cut or too long");
    return 0;
  }
  buffer[--length] = '\0';
  if (length > 0 && buffer[length - 1] == '\r') {
    tt_diag_set(bad, TT_ERR_SCHEMA, path, line, length,
                "the line ends in a carriage return: block files have Unix line ends");
    return 0;
  }
  return 1;
}

/* The identity lines.  Returns 1 when they are this block's, 0 when
 * they are well formed but name another input, seed, tool version, block
 * or model (recomputed without a word), -1 when malformed (`bad` says
 * where). */
static int read_identity(FILE *f, const char *path, const char *identity, tt_diag *bad) {
  static const char *const keys[IDENTITY_LINES] = {"#",     "tool_version", "input_sha256", "seed",
                                                   "first", "count",        "model"};
  int same = 1;
  const char *expected = identity;
  for (size_t i = 0; i < IDENTITY_LINES; ++i) {
    char buffer[512];
    if (!block_line(f, path, i + 1, buffer, sizeof buffer, bad)) return -1;
    const char *end = strchr(expected, '\n');
    const size_t expected_length = end != NULL ? (size_t)(end - expected) : strlen(expected);
    if (strlen(buffer) != expected_length || memcmp(buffer, expected, expected_length) != 0) {
      same = 0;
    }
    expected = end != NULL ? end + 1 : expected + expected_length;
    const size_t key_length = strlen(keys[i]);
    if (strncmp(buffer, keys[i], key_length) != 0 || buffer[key_length] != ' ' ||
        buffer[key_length + 1] == '\0') {
      tt_diag_set(bad, TT_ERR_SCHEMA, path, i + 1, 1,
                  "expected '%s' and a value: the block file's identity lines are the tool "
                  "version, input_sha256, seed, first, count and model", keys[i]);
      return -1;
    }
    const char *value = buffer + key_length + 1;
    if (i >= 3 && i <= 5 && (strspn(value, "0123456789") != strlen(value) || strlen(value) > 20)) {
      tt_diag_set(bad, TT_ERR_SCHEMA, path, i + 1, key_length + 2,
                  "'%s' is not a whole number", value);
      return -1;
    }
  }
  return same;
}

/* Reads block `block`'s file.  Returns 1 when it belongs to this job and
 * reads (b filled), 0 when there is none or it belongs elsewhere, -1 when
 * it is bad (`bad` says where). */
static int read_block(const tt_realisation_job *job, size_t block, tt_realisation_block *b,
                      tt_diag *bad) {
  char *path = block_path(job->folder, block);
  if (path == NULL) return 0;
  FILE *f = fopen(path, "r");
  if (f == NULL) {
    free(path);
    return 0;
  }
  const size_t count = block_count(job, block);
  char identity[512];
  block_identity(job, block, count, identity, sizeof identity);
  int result = read_identity(f, path, identity, bad);
  if (result == 1) {
    size_t line = IDENTITY_LINES + 1;
    char buffer[512];
    size_t k = 0;
    for (;; ++line) {
      if (!block_line(f, path, line, buffer, sizeof buffer, bad)) {
        result = -1;
        break;
      }
      if (strcmp(buffer, "end") == 0) {
        if (k != count) {
          tt_diag_set(bad, TT_ERR_SCHEMA, path, line, 1,
                      "'end' after %zu realisations: the block has %zu", k, count);
          result = -1;
        } else if (fgetc(f) != EOF) {
          tt_diag_set(bad, TT_ERR_SCHEMA, path, line + 1, 1, "text after the 'end' line");
          result = -1;
        }
        break;
      }
      if (k == count) {
        tt_diag_set(bad, TT_ERR_SCHEMA, path, line, 1,
                    "more than the block's %zu realisations", count);
        result = -1;
        break;
      }
      char *fields[BLOCK_FIELDS];
      size_t n = 0, column = 1;
      size_t columns[BLOCK_FIELDS];
      for (char *p = buffer; n < BLOCK_FIELDS;) {
        fields[n] = p;
        columns[n++] = column;
        char *space = strchr(p, ' ');
        if (space == NULL) break;
        *space = '\0';
        column += (size_t)(space - p) + 1;
        p = space + 1;
      }
      if (n != BLOCK_FIELDS || strchr(fields[BLOCK_FIELDS - 1], ' ') != NULL) {
        tt_diag_set(bad, TT_ERR_SCHEMA, path, line, 1,
                    "a realisation line has %d fields separated by single spaces", BLOCK_FIELDS);
        result = -1;
        break;
      }
      tt_realisation *r = &b->realisations[k];
      double *numbers[4] = {&r->energy_to_failure_J, &r->elongation_at_failure_m,
                            &r->first_break_force_N, &r->critical_velocity_mps};
      long flags[5];
      const long flag_max[5] = {1, 1, (long)job->chain.cells, 2, 1};
      /* the failed bits name load cases only */
      const size_t cases = job->problem != NULL ? job->problem->load_case_count : 0;
      const uint64_t case_bits = cases >= 64 ? UINT64_MAX : ((uint64_t)1 << cases) - 1;
      size_t wrong = BLOCK_FIELDS;
      for (size_t i = 0; i < 4 && wrong == BLOCK_FIELDS; ++i) {
        if (!block_number(fields[i], numbers[i]) || *numbers[i] < 0) wrong = i;
      }
      for (size_t i = 0; i < 5 && wrong == BLOCK_FIELDS; ++i) {
        if (!block_flag(fields[4 + i], 0, flag_max[i], &flags[i])) wrong = 4 + i;
      }
      if (wrong == BLOCK_FIELDS &&
          (!block_hex(fields[9], &r->cases_failed) || (r->cases_failed & ~case_bits) != 0)) {
        wrong = 9;
      }
      if (wrong != BLOCK_FIELDS) {
        tt_diag_set(bad, TT_ERR_RANGE, path, line, columns[wrong],
                    "field %zu ('%s') is not %s", wrong + 1, fields[wrong],
                    wrong < 4    ? "16 hexadecimal digits of a finite number >= 0"
                    : wrong < 9  ? "a whole number in its range"
                                 : "16 hexadecimal digits, a bit per load case");
        result = -1;
        break;
      }
      r->arrested = (int)flags[0];
      r->full_progression = (int)flags[1];
      r->failure_stage = (size_t)flags[2];
      r->failed_by = (tt_break_kind)flags[3];
      r->untailored = (int)flags[4];
      ++k;
    }
    if (result == 1) b->count = count;
  }
  if (ferror(f) && result >= 0) {
    tt_diag_set(bad, TT_ERR_IO, path, 0, 0, "cannot read this file");
    result = -1;
  }
  fclose(f);
  free(path);
  return result;
}

/* ---- the blocks as units ----------------------------------------------------------- */

static tt_status compute_block(void *user, size_t block, void *out, tt_diag *diag) {
  const tt_realisation_job *job = user;
  tt_realisation_block *b = out;
  if (job->resume && job->folder != NULL) {
    tt_diag bad;
    memset(&bad, 0, sizeof bad); /* all of it travels between ranks */
    tt_diag_init(&bad);
    const int read = read_block(job, block, b, &bad);
    if (read > 0) {
      b->resumed = 1;
      return TT_OK;
    }
    if (read < 0) b->bad = bad;
  }
  const size_t first = block * TT_RELIABILITY_BLOCK, count = block_count(job, block);
  tt_status statuses[TT_RELIABILITY_BLOCK];
  const int threads = job->threads > 0 ? job->threads : 1;
  (void)threads; /* without OpenMP the loop runs on this thread */
  /* a truth model's realisations cost from milliseconds to seconds each:
   * handed out one by one; the exact walk's in even shares */
  if (job->spec.model != NULL) {
#pragma omp parallel num_threads(threads)
    {
      /* the realisations are the parallel work: the model's own search
       * (the lumped scan's batches) runs on the thread of its realisation.
       * On one thread too: a scan's batches of short responses spread
       * over threads are slower than one thread where the processors are
       * shared (every rank of an MPI job, a loaded machine) */
#ifdef _OPENMP
      omp_set_num_threads(1);
#endif
#pragma omp for schedule(dynamic, 1)
      for (long k = 0; k < (long)count; ++k) {
        statuses[k] = TT_OK;
        if (job->stop != NULL && *job->stop) {
#pragma omp atomic write
          b->stopped = 1;
          continue;
        }
        statuses[k] = tt_reliability_truth_realise(job, first + (size_t)k, &b->realisations[k]);
      }
    }
    if (b->stopped) {
      b->count = 0;
      return TT_OK;
    }
  } else {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long k = 0; k < (long)count; ++k) {
      statuses[k] = tt_sample_realise(&job->chain, job->system, &job->spec, job->spec.seed,
                                      first + (size_t)k, &b->realisations[k]);
    }
  }
  for (size_t k = 0; k < count; ++k) {
    if (statuses[k] == TT_OK) continue;
    /* the first by index, so that the message is the same on any thread count */
    if (statuses[k] == TT_ERR_NOMEM) {
      return tt_diag_set(diag, TT_ERR_NOMEM, "", 0, 0, "out of memory drawing a realisation");
    }
    char budget[400] = "";
    const tt_model_type *model = job->spec.model;
    if (statuses[k] == TT_ERR_BUDGET && model != NULL && model->describe_budget != NULL) {
      model->describe_budget(budget, sizeof budget);
    }
    return tt_diag_set(diag, statuses[k], "", job->spec.mark.line, job->spec.mark.column,
                       "realisation %zu could not be evaluated by the %s: %s%s%s", first + k,
                       model != NULL ? model->title : "exact walk", tt_status_str(statuses[k]),
                       budget[0] != '\0' ? ": " : "", budget);
  }
  b->count = count;
  return TT_OK;
}

void tt_realisation_work(tt_realisation_job *job, tt_unit_work *work) {
  work->count = (job->samples + TT_RELIABILITY_BLOCK - 1) / TT_RELIABILITY_BLOCK;
  work->result_size = sizeof(tt_realisation_block);
  work->compute = compute_block;
  work->user = job;
}

/* The spec travels with its model as an index of the table (the ranks'
 * addresses differ). */
typedef struct {
  tt_chain chain;
  tt_reliability_spec spec;
  uint64_t samples;
  int32_t model;               /* index in tt_model_types, or -1: the exact walk */
} realisation_payload;

void tt_realisation_payload_write(const tt_realisation_job *job, tt_units_header *header) {
  realisation_payload p;
  memset(&p, 0, sizeof p);
  p.chain = job->chain;
  p.spec = job->spec;
  p.samples = job->samples;
  p.spec.model = NULL;
  p.model = job->spec.model != NULL ? (int32_t)tt_model_index(job->spec.model) : -1;
  _Static_assert(sizeof p <= sizeof header->payload, "the payload fits the header");
  memcpy(header->payload, &p, sizeof p);
  header->payload_size = sizeof p;
}

int tt_realisation_payload_read(const tt_units_header *header, tt_realisation_job *job) {
  realisation_payload p;
  if (header->payload_size != sizeof p) return 0;
  memcpy(&p, header->payload, sizeof p);
  size_t models = 0;
  while (tt_model_types[models] != NULL) ++models;
  if (p.model < -1 || p.model >= (int32_t)models) return 0;
  job->chain = p.chain;
  job->spec = p.spec;
  job->spec.model = p.model >= 0 ? tt_model_types[p.model] : NULL;
  job->samples = (size_t)p.samples;
  return 1;
}

/* What the owner keeps of the blocks. */
typedef struct {
  tt_realisation_job *job;
  tt_reliability_result *result;
  unsigned char *finished;     /* [blocks] */
  size_t first_bad;            /* the block of result->first_bad_block */
} block_sink;

static tt_status accept_block(void *user, size_t block, const void *data, tt_diag *diag) {
  block_sink *s = user;
  const tt_realisation_block *b = data;
  tt_reliability_result *result = s->result;
  if (b->stopped) return TT_OK; /* not finished: the run ends before it */
  memcpy(&result->realisations[block * TT_RELIABILITY_BLOCK], b->realisations,
         (size_t)b->count * sizeof *b->realisations);
  if (b->bad.code != TT_OK) {
    /* the first by index, so that the warning is the same on any rank count */
    if (result->bad_blocks == 0 || block < s->first_bad) {
      result->first_bad_block = b->bad;
      s->first_bad = block;
    }
    result->bad_blocks += 1;
  }
  if (b->resumed) {
    result->blocks_resumed += 1;
  } else {
    result->blocks_computed += 1;
    if (s->job->folder != NULL) {
      const tt_status status = save_block(s->job, block, b, diag);
      if (status != TT_OK) return status;
    }
  }
  s->finished[block] = 1;
  return TT_OK;
}

/* A run that failed leaves its block folder (malloc'ed; NULL when none)
 * only when blocks were saved in it for --resume: an empty one goes. */
static void leave_block_folder(char *folder) {
  if (folder != NULL) rmdir(folder);
  free(folder);
}

tt_status tt_reliability_run(const tt_problem *problem, const tt_study *study,
                             const tt_reliability_options *options, tt_reliability_result *result,
                             tt_diag *diag) {
  memset(result, 0, sizeof *result);
  tt_diag_init(&result->first_bad_block);
  const tt_reliability_spec *spec = &study->reliability;
  if (!spec->present) {
    return tt_diag_set(diag, TT_ERR_INVALID, problem->path, 0, 0,
                       "the problem has no reliability: section");
  }
  if (spec->model != NULL) {
    /* the nominal chain's faults for the model (a tether without mass),
     * located, before any realisation is drawn */
    tt_model model;
    tt_diag why;
    tt_diag_init(&why);
    const tt_status suits = tt_model_prepare(&model, spec->model, &problem->chain, NULL,
                                             (double)problem->chain.cells, &problem->models, &why);
    tt_model_release(&model);
    if (suits != TT_OK) {
      return tt_diag_set(diag, suits, problem->path, spec->mark.line, spec->mark.column,
                         "reliability by the %s: %s", spec->model->title,
                         why.code != TT_OK ? why.message : tt_status_str(suits));
    }
  }
  const double started = now_s();
  const size_t samples = options != NULL && options->samples > 0 ? options->samples
                                                                 : (size_t)spec->samples;
  result->seed = spec->seed;
  result->quantile = spec->quantile;
  char *folder = NULL;
  if (options != NULL && options->folder != NULL) {
    folder = tt_path_join(options->folder, BLOCK_FOLDER);
    if (folder == NULL) return tt_diag_set(diag, TT_ERR_NOMEM, problem->path, 0, 0, "out of memory");
    const tt_status made = tt_make_directories(folder, diag);
    if (made != TT_OK) {
      free(folder);
      return made;
    }
  }
  tt_realisation_job job = {problem->chain, &problem->system, *spec, samples,
                            options != NULL && options->threads > 0 ? options->threads : 1,
                            options != NULL && options->resume, folder, problem->sha256, problem,
                            options != NULL ? options->stop : NULL};
  tt_unit_work work;
  tt_realisation_work(&job, &work);
  result->blocks = work.count;
  result->realisations = calloc(samples, sizeof *result->realisations);
  unsigned char *finished = calloc(work.count > 0 ? work.count : 1, 1);
  double *values = malloc(samples * sizeof *values);
  if (result->realisations == NULL || values == NULL || finished == NULL) {
    free(values);
    free(finished);
    leave_block_folder(folder);
    return tt_diag_set(diag, TT_ERR_NOMEM, problem->path, 0, 0,
                       "out of memory for %zu realisations", samples);
  }
  block_sink sink_state = {&job, result, finished, 0};
  const tt_unit_sink sink = {accept_block, &sink_state, NULL,
                             options != NULL ? options->stop : NULL, 1,
                             options != NULL ? options->progress : NULL,
                             options != NULL ? options->progress_user : NULL, &result->units};
  tt_units_header header;
  const tt_unit_runner *runner = options != NULL ? options->runner : NULL;
  if (runner != NULL) {
    tt_units_header_init(&header, TT_UNITS_REALISATIONS, problem->path, problem->sha256,
                         job.threads, job.resume, folder);
    tt_realisation_payload_write(&job, &header);
  }
  tt_diag failure;
  tt_diag_init(&failure);
  const tt_status status = tt_units_run(runner, runner != NULL ? &header : NULL, &work, &sink,
                                        &failure);
  if (status != TT_OK) {
    leave_block_folder(folder);
  } else {
    free(folder);
  }
  if (status != TT_OK) {
    free(values);
    free(finished);
    if (failure.file[0] == '\0') snprintf(failure.file, sizeof failure.file, "%s", problem->path);
    if (diag != NULL && diag->code == TT_OK) *diag = failure;
    return status;
  }
  size_t prefix = 0;
  while (prefix < work.count && finished[prefix]) ++prefix;
  free(finished);
  const size_t done = prefix == work.count ? samples : prefix * TT_RELIABILITY_BLOCK;
  result->interrupted = prefix < work.count;
  result->samples = done;
  result->has_arrest = problem->system.has_snap_velocity;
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
  result->model = spec->model;
  result->case_count = spec->model != NULL ? problem->load_case_count : 0;
  for (size_t c = 0; c < result->case_count; ++c) {
    size_t case_arrested = 0;
    for (size_t k = 0; k < done; ++k) case_arrested += (r[k].cases_failed >> c & 1u) ? 0u : 1u;
    result->case_arrest[c] = tt_wilson(case_arrested, done);
  }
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

tt_status tt_reliability_forget_blocks(const char *folder) {
  char *dir = tt_path_join(folder, BLOCK_FOLDER);
  if (dir == NULL) return TT_ERR_NOMEM;
  /* every block file, also those of a longer earlier run and the
   * temporary files a killed run left */
  DIR *listing = opendir(dir);
  if (listing != NULL) {
    struct dirent *entry;
    while ((entry = readdir(listing)) != NULL) {
      /* relative to the open folder: no path to build for each */
      if (strncmp(entry->d_name, "block-", 6) == 0) unlinkat(dirfd(listing), entry->d_name, 0);
    }
    closedir(listing);
  }
  rmdir(dir); /* left when something else is in it */
  free(dir);
  return TT_OK;
}

void tt_reliability_result_release(tt_reliability_result *result) {
  free(result->realisations);
  result->realisations = NULL;
  result->samples = 0;
}
