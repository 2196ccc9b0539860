/* test_units.c: units of work and the local runner (units.h).
 *
 * - every unit is computed once into a zeroed result and accepted with its
 *   own index, on 1 and on 3 threads, with the same results;
 * - `todo` runs only the units it marks, progress counts them 1..total;
 * - a stop request before the run starts nothing; one raised by the
 *   accept after 5 units stops there (one thread); either returns TT_OK;
 * - a failing unit and a failing accept return their status and
 *   diagnostic, and no unit starts after them (one thread);
 * - the stats add up; a runner given is the one that runs;
 * - tt_units_header_init() makes the paths absolute; the clock is
 *   monotonic. */
#include <limits.h>
#include <signal.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "units.h"

#define UNITS 200

typedef struct {
  uint64_t square;
  uint64_t index;
  double padding[3];
} unit_result;

typedef struct {
  int fail_at;          /* compute fails for this index (-1: never) */
  int dirty;            /* results not zeroed on entry */
} work_state;

static tt_status compute(void *user, size_t index, void *result, tt_diag *diag) {
  work_state *w = user;
  const unsigned char *bytes = result;
  int zero = 1;
  for (size_t k = 0; k < sizeof(unit_result); ++k) zero &= bytes[k] == 0;
  if (!zero) {
#pragma omp atomic
    w->dirty += 1;
  }
  if ((int)index == w->fail_at) {
    return tt_diag_set(diag, TT_ERR_BUDGET, "", 0, 0, "unit %zu did not converge", index);
  }
  unit_result *r = result;
  r->square = (uint64_t)index * index;
  r->index = index;
  r->padding[0] = 1; /* dirty the buffer for the next unit */
  return TT_OK;
}

typedef struct {
  unit_result results[UNITS];
  int accepted[UNITS];
  size_t accept_count;
  size_t stop_after;          /* raise `stop` after this many (0: never) */
  volatile sig_atomic_t stop;
  int fail_accept_at;         /* -1: never */
  size_t progress_calls, progress_last, progress_total;
  int progress_ordered;
} sink_state;

static tt_status accept(void *user, size_t index, const void *result, tt_diag *diag) {
  sink_state *s = user;
  if ((int)index == s->fail_accept_at) {
    return tt_diag_set(diag, TT_ERR_IO, "out.yaml", 0, 0, "cannot save unit %zu", index);
  }
  memcpy(&s->results[index], result, sizeof(unit_result));
  s->accepted[index] += 1;
  s->accept_count += 1;
  if (s->stop_after > 0 && s->accept_count == s->stop_after) s->stop = 1;
  return TT_OK;
}

static void progress(const tt_units_progress *p, void *user) {
  sink_state *s = user;
  s->progress_calls += 1;
  if (p->done != s->progress_last + 1 || p->elapsed_s < 0) s->progress_ordered = 0;
  s->progress_last = p->done;
  s->progress_total = p->total;
}

static sink_state *new_sink(void) {
  sink_state *s = calloc(1, sizeof *s);
  s->fail_accept_at = -1;
  s->progress_ordered = 1;
  return s;
}

static tt_status run(work_state *w, sink_state *s, int parallel, const unsigned char *todo,
                     tt_units_stats *stats, tt_diag *diag) {
  tt_unit_work work = {UNITS, sizeof(unit_result), compute, w};
  tt_unit_sink sink = {accept, s, todo, &s->stop, parallel, progress, s, stats};
  return tt_units_run(NULL, NULL, &work, &sink, diag);
}

static void test_every_unit(int parallel) {
  work_state w = {-1, 0};
  sink_state *s = new_sink();
  tt_units_stats stats;
  memset(&stats, 0xff, sizeof stats);
  tt_diag diag;
  tt_diag_init(&diag);
  const tt_status status = run(&w, s, parallel, NULL, &stats, &diag);
  int once = 1, right = 1;
  for (size_t i = 0; i < UNITS; ++i) {
    once &= s->accepted[i] == 1;
    right &= s->results[i].square == (uint64_t)i * i && s->results[i].index == i;
  }
  check_true(status == TT_OK && once && right,
             "%d thread(s): every unit accepted once with its own result", parallel);
  check_true(w.dirty == 0, "%d thread(s): every result buffer is zeroed for its unit", parallel);
  check_true(s->progress_calls == UNITS && s->progress_last == UNITS &&
                 s->progress_total == UNITS && s->progress_ordered,
             "%d thread(s): progress counts 1..%d of %zu", parallel, UNITS, s->progress_total);
  check_true(stats.units == UNITS && stats.compute_s >= 0 && stats.compute_max_s >= 0 &&
                 stats.compute_max_s <= stats.compute_s + 1e-12 && stats.owner_s >= 0,
             "%d thread(s): stats of %zu units, max %.3g <= sum %.3g s", parallel, stats.units,
             stats.compute_max_s, stats.compute_s);
  free(s);
}

static void test_todo(void) {
  unsigned char todo[UNITS] = {0};
  size_t marked = 0;
  for (size_t i = 0; i < UNITS; i += 7) todo[i] = 1, ++marked;
  work_state w = {-1, 0};
  sink_state *s = new_sink();
  tt_diag diag;
  tt_diag_init(&diag);
  const tt_status status = run(&w, s, 2, todo, NULL, &diag);
  int only_marked = 1;
  for (size_t i = 0; i < UNITS; ++i) only_marked &= s->accepted[i] == (todo[i] ? 1 : 0);
  check_true(status == TT_OK && only_marked && s->accept_count == marked,
             "todo: only the %zu marked units run", marked);
  check_true(s->progress_total == marked && s->progress_last == marked,
             "todo: progress counts to the marked units (%zu of %zu)", s->progress_last,
             s->progress_total);
  free(s);
}

static void test_stop(void) {
  work_state w = {-1, 0};
  sink_state *s = new_sink();
  s->stop = 1;
  tt_diag diag;
  tt_diag_init(&diag);
  tt_status status = run(&w, s, 1, NULL, NULL, &diag);
  check_true(status == TT_OK && s->accept_count == 0, "a stop before the run: no unit, TT_OK");
  free(s);
  s = new_sink();
  s->stop_after = 5;
  status = run(&w, s, 1, NULL, NULL, &diag);
  check_true(status == TT_OK && s->accept_count == 5 && s->accepted[4] == 1 && s->accepted[5] == 0,
             "a stop raised after 5 units: 5 accepted (%zu), TT_OK", s->accept_count);
  free(s);
}

static void test_failures(void) {
  work_state w = {7, 0};
  sink_state *s = new_sink();
  tt_diag diag;
  tt_diag_init(&diag);
  tt_status status = run(&w, s, 1, NULL, NULL, &diag);
  check_true(status == TT_ERR_BUDGET && diag.code == TT_ERR_BUDGET &&
                 strcmp(diag.message, "unit 7 did not converge") == 0,
             "a failing unit: its status and message (%s)", diag.message);
  check_true(s->accept_count == 7 && s->accepted[7] == 0 && s->accepted[8] == 0,
             "no unit starts after the failed one (%zu accepted)", s->accept_count);
  free(s);
  work_state ok = {-1, 0};
  s = new_sink();
  s->fail_accept_at = 3;
  tt_diag_init(&diag);
  status = run(&ok, s, 1, NULL, NULL, &diag);
  check_true(status == TT_ERR_IO && strcmp(diag.file, "out.yaml") == 0 && s->accept_count == 3,
             "a failing accept: its status and file, nothing after it (%s)", diag.message);
  free(s);
  /* with threads the first failure still wins and the run still stops */
  work_state late = {150, 0};
  s = new_sink();
  tt_diag_init(&diag);
  status = run(&late, s, 3, NULL, NULL, &diag);
  check_true(status == TT_ERR_BUDGET && s->accepted[150] == 0 && s->accept_count < UNITS,
             "3 threads: a failing unit is reported (%zu accepted)", s->accept_count);
  free(s);
}

typedef struct {
  int calls;
} runner_state;

static tt_status fake_run(const tt_unit_runner *self, const tt_units_header *header,
                          const tt_unit_work *work, const tt_unit_sink *sink, tt_diag *diag) {
  (void)header, (void)work, (void)sink, (void)diag;
  ((runner_state *)self->state)->calls += 1;
  return TT_ERR_USAGE;
}

static void test_runner_and_header(void) {
  runner_state state = {0};
  tt_unit_runner runner = {fake_run, &state, 4};
  work_state w = {-1, 0};
  sink_state *s = new_sink();
  tt_unit_work work = {UNITS, sizeof(unit_result), compute, &w};
  tt_unit_sink sink = {accept, s, NULL, NULL, 1, NULL, NULL, NULL};
  const tt_status status = tt_units_run(&runner, NULL, &work, &sink, NULL);
  check_true(status == TT_ERR_USAGE && state.calls == 1 && s->accept_count == 0,
             "a runner given runs the job, not the local one");
  free(s);

  tt_units_header *h = malloc(sizeof *h);
  char cwd[PATH_MAX], expected[PATH_MAX + 32];
  check_true(getcwd(cwd, sizeof cwd) != NULL, "the working directory");
  tt_units_header_init(h, TT_UNITS_REALISATIONS, "problems/../problems/kite-100kw.yaml",
                       "ab12", 2, 1, NULL);
  snprintf(expected, sizeof expected, "%s/problems/kite-100kw.yaml", cwd);
  check_true(strcmp(h->problem_path, expected) == 0, "the problem's path made absolute: %s",
             h->problem_path);
  check_true(h->kind == TT_UNITS_REALISATIONS && strcmp(h->problem_sha256, "ab12") == 0 &&
                 h->threads == 2 && h->resume == 1 && h->folder[0] == '\0' &&
                 h->payload_size == 0,
             "the header's fields; no folder is \"\"");
  tt_units_header_init(h, TT_UNITS_PARETO_POINTS, "/no/such/file.yaml", "", 1, 0, "results/.");
  snprintf(expected, sizeof expected, "%s/results", cwd);
  check_true(strcmp(h->problem_path, "/no/such/file.yaml") == 0 &&
                 strcmp(h->folder, expected) == 0,
             "a path that does not resolve is kept; the folder made absolute: %s", h->folder);
  free(h);

  const double t0 = tt_units_clock();
  const double t1 = tt_units_clock();
  check_true(t0 > 0 && t1 >= t0, "the clock is monotonic (%.9f, %.9f)", t0, t1);
}

int main(void) {
  test_every_unit(1);
  test_every_unit(3);
  test_todo();
  test_stop();
  test_failures();
  test_runner_and_header();
  return check_report();
}
