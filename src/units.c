/* units.c: the local runner: units on this process's OpenMP threads
 * (units.h). */
/* realpath: XSI, beside the POSIX.1-2008 the build defines */
#define _XOPEN_SOURCE 700
#include "units.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

double tt_units_clock(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void absolute_path(const char *path, char *out, size_t size) {
  char *resolved = path != NULL && path[0] != '\0' ? realpath(path, NULL) : NULL;
  snprintf(out, size, "%s", resolved != NULL ? resolved : path != NULL ? path : "");
  free(resolved);
}

void tt_units_header_init(tt_units_header *header, tt_units_kind kind, const char *problem_path,
                          const char *sha256, int threads, int resume, const char *folder) {
  memset(header, 0, sizeof *header);
  header->kind = (uint32_t)kind;
  absolute_path(problem_path, header->problem_path, sizeof header->problem_path);
  snprintf(header->problem_sha256, sizeof header->problem_sha256, "%s", sha256);
  header->threads = threads;
  header->resume = resume;
  absolute_path(folder, header->folder, sizeof header->folder);
}

static int stop_requested(const tt_unit_sink *sink) {
  return sink->stop != NULL && *sink->stop;
}

static tt_status run_local(const tt_unit_work *work, const tt_unit_sink *sink, tt_diag *diag) {
  const double started = tt_units_clock();
  size_t total = 0;
  for (size_t i = 0; i < work->count; ++i) total += sink->todo == NULL || sink->todo[i] ? 1u : 0u;
  const int parallel = sink->parallel > 0 ? sink->parallel : 1;
  tt_diag first_error;
  tt_diag_init(&first_error);
  size_t done = 0;
  int out_of_memory = 0, halted = 0; /* halted: a unit or an accept failed */
  tt_units_stats stats = {0, 0, 0, 0, 0};
  (void)parallel; /* without OpenMP the loop below runs on this thread */
#pragma omp parallel num_threads(parallel)
  {
    unsigned char *result = malloc(work->result_size > 0 ? work->result_size : 1);
    if (result == NULL) {
#pragma omp atomic write
      out_of_memory = 1;
    }
#pragma omp for schedule(dynamic, 1)
    for (long k = 0; k < (long)work->count; ++k) {
      const size_t i = (size_t)k;
      int failed;
#pragma omp atomic read
      failed = halted;
      int no_memory;
#pragma omp atomic read
      no_memory = out_of_memory;
      if (failed || no_memory || result == NULL || stop_requested(sink) ||
          (sink->todo != NULL && !sink->todo[i])) {
        continue;
      }
      memset(result, 0, work->result_size);
      tt_diag local;
      tt_diag_init(&local);
      const double t0 = tt_units_clock();
      tt_status s = work->compute(work->user, i, result, &local);
      const double t1 = tt_units_clock();
#pragma omp critical(tt_units_accept)
      {
        const double t2 = tt_units_clock();
        if (s == TT_OK) s = sink->accept(sink->user, i, result, &local);
        stats.units += 1;
        stats.compute_s += t1 - t0;
        if (t1 - t0 > stats.compute_max_s) stats.compute_max_s = t1 - t0;
        stats.owner_s += tt_units_clock() - t2;
        if (s != TT_OK && first_error.code == TT_OK) {
          first_error = local;
          if (first_error.code == TT_OK) first_error.code = s;
#pragma omp atomic write
          halted = 1;
        }
        done += 1;
        if (sink->progress != NULL) {
          const tt_units_progress p = {done, total, tt_units_clock() - started};
          sink->progress(&p, sink->progress_user);
        }
      }
    }
    free(result);
  }
  if (sink->stats != NULL) *sink->stats = stats;
  if (first_error.code != TT_OK) {
    if (diag != NULL && diag->code == TT_OK) *diag = first_error;
    return first_error.code;
  }
  if (out_of_memory) return tt_diag_set(diag, TT_ERR_NOMEM, "", 0, 0, "out of memory");
  return TT_OK;
}

tt_status tt_units_run(const tt_unit_runner *runner, const tt_units_header *header,
                       const tt_unit_work *work, const tt_unit_sink *sink, tt_diag *diag) {
  if (runner != NULL && runner->run != NULL) return runner->run(runner, header, work, sink, diag);
  return run_local(work, sink, diag);
}
