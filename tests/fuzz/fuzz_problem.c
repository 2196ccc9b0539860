/* fuzz_problem.c: a libFuzzer harness over the problem loader and the
 * massless models (built with -DTETHER_FUZZ=ON by clang; .ci/run runs it
 * for a bounded time, the bundled and test problems as its seed corpus).
 *
 * Each input is a problem file: loaded with its study sections, then, when
 * it loads, its strengths drawn and, for a chain of at most 20,000 cells,
 * the exact and approximate models' capacity, critical velocity and snap
 * summary at the file's snap velocity (10 m/s when it gives none).  The
 * lumped-mass model is left out: a legal but extreme file (tiny masses)
 * makes it take minutes by design, which a fuzzer reports as a hang.  The
 * input reaches the loader through a memory file, as a path, the way
 * every command reads its file. */
#define _GNU_SOURCE
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <sys/mman.h>
#include <unistd.h>

#include "model.h"
#include "problem.h"
#include "snap.h"
#include "strength.h"
#include "study.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void run_models(const tt_problem *problem, const tt_strengths *strengths) {
  const tt_chain *chain = &problem->chain;
  const double velocity =
      problem->system.has_snap_velocity ? problem->system.snap_velocity_mps : 10.0;
  for (size_t k = 0; tt_model_types[k] != NULL; ++k) {
    const tt_model_type *type = tt_model_types[k];
    if (type->needs_system) continue; /* an integrated model: seconds per input */
    tt_model model;
    if (tt_model_prepare(&model, type, chain, strengths, (double)chain->cells, &problem->models,
                         NULL) == TT_OK) {
      tt_model_capacity capacity;
      (void)tt_model_capacity_of(&model, &capacity);
      tt_snap_setup setup;
      tt_diag diag;
      tt_diag_init(&diag);
      if (tt_snap_setup_init(&setup, chain, strengths, &problem->system, velocity, &diag) ==
          TT_OK) {
        double critical = 0;
        (void)tt_model_critical_velocity_for(&model, &setup, &critical);
        tt_snap_summary summary;
        if (tt_model_summary(&model, &setup, &summary) == TT_OK) {
          (void)tt_snap_summary_check(&summary);
        }
      }
    }
    tt_model_release(&model);
  }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  /* one memory file for the whole run (the harness's only state) */
  static int fd = -1;
  if (fd < 0) fd = memfd_create("problem.yaml", 0);
  if (fd < 0 || ftruncate(fd, 0) != 0) return 0;
  if (size > 0 && pwrite(fd, data, size, 0) != (ssize_t)size) return 0;
  char path[64];
  snprintf(path, sizeof path, "/proc/self/fd/%d", fd);
  tt_problem *problem = NULL;
  tt_study study;
  tt_diag diag;
  tt_diag_init(&diag);
  if (tt_problem_load(path, &problem, &study, &diag) != TT_OK) return 0;
  tt_strengths *strengths = NULL;
  if (tt_problem_strengths(problem, &strengths, &diag) == TT_OK && problem->chain.cells <= 20000) {
    run_models(problem, strengths);
  }
  tt_strengths_destroy(strengths);
  tt_problem_destroy(problem);
  return 0;
}
