/* test_reliability_lumped.c: the Monte Carlo judged by the lumped-mass
 * model (reliability.model: lumped).
 *
 * - On a 2-cell chain with three load cases (a slack case with the
 *   system's forces, a slack one with its own, a tensioned one; 6
 *   realisations, a critical velocity costs 0.15 s there) and on a 1-cell
 *   chain with a tensioned case (60 realisations): every
 *   realisation's critical velocity, its arrest at the system's snap
 *   velocity and every load case's verdict equal an independent
 *   recomputation: the strengths drawn here (the stream's seeding, the
 *   Weibull inverse CDF and the break order written out in this file),
 *   each case's lumped tether built with tt_lumped_create() and its lowest
 *   failing snap found by tt_lumped_critical_velocity() directly (not the
 *   model table, not reliability_truth.c); the arrest probabilities are
 *   the counts of those verdicts; energy to failure stays the exact
 *   walk's (the exact run's numbers); 1 and 2 threads give the same bits
 *   (1-cell chain).
 * - On a 1-cell chain, 1100 realisations (two blocks): an exact run
 *   stopped after its first block leaves an exact block, which a lumped
 *   --resume run does not take (it computes its own, stopped again after
 *   one); the lumped --resume run after it takes that block and writes
 *   files byte-identical to an uninterrupted lumped run's.
 * (A tether without mass: tests/cli_reliability_lumped.sh.) */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "problem_text.h"
#include "lumped.h"
#include "model.h"
#include "path.h"
#include "problem.h"
#include "reliability.h"
#include "reliability_report.h"
#include "rng.h"
#include "snap.h"
#include "study.h"

/* ---- the test's own draw of realisation k ----------------------------------------- */

/* The stream of realisation k (sampling.h: xoshiro256** seeded from the
 * seed and the index). */
static void stream_of(tt_rng *rng, uint64_t seed, size_t k) {
  tt_rng_seed(rng, seed + 0x632BE59BD9B4E019ULL * ((uint64_t)k + 1u));
}

static double weibull_factor(double u, double m) {
  return pow(-log(u), 1.0 / m) / tgamma(1.0 + 1.0 / m);
}

/* Realisation k's strengths in break order (cell by cell: primary then
 * secondary, then the n + 1 connectors) and the chain whose connectors all
 * take the weakest one's load.  The arrays are the caller's (free them). */
static void draw_realisation(const tt_chain *nominal, const tt_reliability_spec *spec, size_t k,
                             tt_chain *chain, tt_strengths *s) {
  const size_t n = nominal->cells;
  *chain = *nominal;
  tt_rng rng;
  stream_of(&rng, spec->seed, k);
  double *p = malloc(n * sizeof *p), *q = malloc(n * sizeof *q);
  for (size_t i = 0; i < n; ++i) {
    p[i] = nominal->primary.breaking_load_N * weibull_factor(tt_rng_uniform_open(&rng), spec->modulus[0]);
    q[i] = nominal->secondary.breaking_load_N * weibull_factor(tt_rng_uniform_open(&rng), spec->modulus[1]);
  }
  double weakest = HUGE_VAL;
  for (size_t i = 0; i <= n; ++i) {
    weakest = fmin(weakest, weibull_factor(tt_rng_uniform_open(&rng), spec->modulus[2]));
  }
  chain->connector.breaking_load_N = nominal->connector.breaking_load_N * weakest;
  s->cells = n;
  s->primary_N = malloc(n * sizeof *s->primary_N);
  s->secondary_N = malloc(n * sizeof *s->secondary_N);
  s->secondary_min_N = malloc(n * sizeof *s->secondary_min_N);
  s->cell = malloc(n * sizeof *s->cell);
  int *taken = calloc(n, sizeof *taken);
  double running = HUGE_VAL;
  for (size_t b = 0; b < n; ++b) { /* the b-th weakest primary, ties to the lower cell */
    size_t best = n;
    for (size_t i = 0; i < n; ++i) {
      if (!taken[i] && (best == n || p[i] < p[best])) best = i;
    }
    taken[best] = 1;
    s->primary_N[b] = p[best];
    s->secondary_N[b] = q[best];
    s->cell[b] = best;
    running = fmin(running, q[best]);
    s->secondary_min_N[b] = running;
  }
  free(taken);
  free(p);
  free(q);
}

static void free_strengths(tt_strengths *s) {
  free(s->primary_N);
  free(s->secondary_N);
  free(s->secondary_min_N);
  free(s->cell);
}

/* The lowest failing snap of `chain` with `s` under `system` from
 * `start`, by a lumped tether of one segment per element (0 when a
 * tensioned start has no equilibrium). */
static double lumped_critical(const tt_chain *chain, const tt_strengths *s,
                              const tt_system *system, tt_start_state start) {
  tt_snap_setup setup;
  if (tt_snap_setup_init_state(&setup, chain, s, system, 1.0, start, NULL) != TT_OK) return 0.0;
  tt_lumped_options o;
  tt_lumped_options_default(&o);
  o.segments_per_element = 1;
  tt_lumped *l = NULL;
  tt_model_critical found;
  found.critical_mps = NAN;
  if (tt_lumped_create(chain, s, &o, &l, NULL) == TT_OK) {
    tt_lumped_critical_velocity(l, &setup, NULL, NULL, &found);
  }
  tt_lumped_destroy(l);
  return found.critical_mps;
}

/* ---- the per-realisation verdicts ------------------------------------------------- */

#define TWO_CELLS \
    "name: rel-lumped-2\n" \
    "materials:\n" \
    "  glass: {modulus: 7.2e10, strength: 1.44e9, density: 2000, retardation_time: 1.0e-6}\n" \
    "system: {airborne_mass: 10.5791, station_mass: 500, airborne_force: 100, station_force: 0,\n" \
    "         snap_velocity: 2.9}\n" \
    "load_cases:\n" \
    "  - {name: slack, snap_velocity: 3.05}\n" \
    "  - {name: pull, snap_velocity: 2.6, airborne_force: 250}\n" \
    "  - {name: gust, snap_velocity: 2.2, airborne_force: 300, initial_state: tensioned}\n" \
    "tether:\n" \
    "  cells: 2\n" \
    "  primary:   {material: glass, area: 1.3888888888888889e-6, length: 0.5}\n" \
    "  secondary: {material: glass, area: 2.3e-6, length: 0.525}\n" \
    "  connector: {material: glass, area: 4.1666666666666667e-6, length: 0.02}\n" \
    "lumped: {segments_per_element: 1}\n" \
    "reliability: {weibull_modulus: 12, samples: %zu, seed: 11, model: lumped}\n"

/* The verdicts of `samples` realisations of the problem `text` (with
 * `cases` <= 3 load cases, each with its own snap velocity, start and
 * airborne_force or the system's) against the recomputation. */
static void check_verdicts(const char *text, size_t samples, size_t cases) {
  tt_study study;
  tt_problem *p = load_problem_text(text, &study);
  if (p == NULL) return;
  check_true(study.reliability.model == tt_model_find("lumped"), "reliability.model: lumped is read");
  tt_reliability_result one, two, exact;
  tt_diag diag;
  tt_diag_init(&diag);
  /* 1 and 2 threads on the cheap chain; the other run once */
  tt_reliability_options o1 = {.threads = cases == 1 ? 1 : 2, .samples = samples},
                         o2 = {.threads = 2, .samples = samples};
  const tt_status s1 = tt_reliability_run(p, &study, &o1, &one, &diag);
  const tt_status s2 = cases == 1 ? tt_reliability_run(p, &study, &o2, &two, &diag) : TT_OK;
  tt_study plain = study;
  plain.reliability.model = NULL;
  const tt_status s3 = tt_reliability_run(p, &plain, &o2, &exact, &diag);
  if (check_true(s1 == TT_OK && s2 == TT_OK && s3 == TT_OK && one.samples == samples,
                 "the lumped and exact runs of %zu realisations (%s)", samples, diag.message)) {
    if (cases == 1) {
      check_true(memcmp(one.realisations, two.realisations, samples * sizeof *one.realisations) == 0,
                 "1 and 2 threads give the same realisations bit for bit");
    }
    check_true(one.model == study.reliability.model && one.case_count == cases &&
                   exact.case_count == 0,
               "the result names its model and its %zu load cases (the exact run none)", cases);
    size_t system_arrested = 0, case_arrested[3] = {0, 0, 0}, agree = 0, close = 0, walk = 0;
    int mixed[4] = {0, 0, 0, 0}; /* both verdicts seen, per case (3: the system's) */
    for (size_t k = 0; k < samples; ++k) {
      tt_chain chain;
      tt_strengths s;
      draw_realisation(&p->chain, &study.reliability, k, &chain, &s);
      const tt_realisation *r = &one.realisations[k];
      const double v = lumped_critical(&chain, &s, &p->system, TT_START_SLACK);
      close += fabs(r->critical_velocity_mps - v) <= 1e-9 * v ? 1u : 0u;
      const int arrested = p->system.snap_velocity_mps < v;
      int same = r->arrested == arrested;
      system_arrested += arrested ? 1u : 0u;
      mixed[3] |= arrested ? 1 : 2;
      for (size_t c = 0; c < cases; ++c) {
        const tt_load_case *lc = &p->load_cases[c];
        tt_system system = p->system;
        if (lc->has_airborne_force) system.airborne_force_N = lc->airborne_force_N;
        system.snap_velocity_mps = lc->snap_velocity_mps;
        /* a slack case with the system's forces is the system's snap (the
         * critical velocity does not depend on the snap velocity) */
        const int as_system = !lc->tensioned && !lc->has_airborne_force && !lc->has_station_force;
        const double vc = as_system ? v
                                    : lumped_critical(&chain, &s, &system,
                                                      lc->tensioned ? TT_START_TENSIONED
                                                                    : TT_START_SLACK);
        const int case_ok = lc->snap_velocity_mps < vc;
        case_arrested[c] += case_ok ? 1u : 0u;
        mixed[c] |= case_ok ? 1 : 2;
        same = same && ((r->cases_failed >> c & 1u) == (case_ok ? 0u : 1u));
      }
      agree += same ? 1u : 0u;
      const tt_realisation *x = &exact.realisations[k];
      walk += r->energy_to_failure_J == x->energy_to_failure_J &&
                      r->elongation_at_failure_m == x->elongation_at_failure_m &&
                      r->first_break_force_N == x->first_break_force_N &&
                      r->failure_stage == x->failure_stage
                  ? 1u
                  : 0u;
      if (k < 3) {
        printf("     realisation %zu: critical %.17g, recomputed %.17g; cases_failed %llu\n", k,
               r->critical_velocity_mps, v, (unsigned long long)r->cases_failed);
      }
      free_strengths(&s);
    }
    check_true(close == samples,
               "%zu of %zu realisations: the critical velocity is the independent recomputation's "
               "(1e-9)", close, samples);
    check_true(agree == samples,
               "%zu of %zu realisations: the system's and every load case's verdict are the "
               "recomputation's", agree, samples);
    check_true(walk == samples, "%zu of %zu: energy, elongation, first break and stage are the exact walk's",
               walk, samples);
    check_close("arrest_probability", one.arrest.value, (double)system_arrested / (double)samples,
                1e-15, 1e-300);
    for (size_t c = 0; c < cases; ++c) {
      check_close(p->load_cases[c].name, one.case_arrest[c].value,
                  (double)case_arrested[c] / (double)samples, 1e-15, 1e-300);
    }
    /* the chain is chosen so that the verdicts are not all alike: the
     * comparison above sees arrested and failed realisations */
    int some_case_mixed = 0;
    for (size_t c = 0; c < cases; ++c) some_case_mixed |= mixed[c] == 3;
    check_true(mixed[3] == 3 && some_case_mixed,
               "arrested and failed realisations both occur (system %d, cases %d %d %d)", mixed[3],
               mixed[0], mixed[1], mixed[2]);
  }
  tt_reliability_result_release(&one);
  if (cases == 1) tt_reliability_result_release(&two);
  tt_reliability_result_release(&exact);
  tt_problem_destroy(p);
}

#define ONE_CELL \
    "name: rel-lumped-1v\n" \
    "materials:\n" \
    "  glass: {modulus: 7.2e10, strength: 1.44e9, density: 2000, retardation_time: 1.0e-6}\n" \
    "system: {airborne_mass: 10.5791, station_mass: 500, airborne_force: 100, station_force: 0,\n" \
    "         snap_velocity: 1.88}\n" \
    "load_cases:\n" \
    "  - {name: tensioned, snap_velocity: 1.3, airborne_force: 300, initial_state: tensioned}\n" \
    "tether:\n" \
    "  cells: 1\n" \
    "  primary:   {material: glass, area: 1.3888888888888889e-6, length: 0.5}\n" \
    "  secondary: {material: glass, area: 1.5e-6, length: 0.525}\n" \
    "  connector: {material: glass, area: 4.1666666666666667e-6, length: 0.02}\n" \
    "lumped: {segments_per_element: 1}\n" \
    "reliability: {weibull_modulus: 20, samples: %zu, seed: 5, model: lumped}\n"

/* ---- resume --------------------------------------------------------------------- */

static volatile sig_atomic_t stop_flag;

/* Stops the run once its first block is in. */
static void stop_after_one(const tt_units_progress *progress, void *user) {
  (void)user;
  if (progress->done >= 1) stop_flag = 1;
}

static const char *one_cell =
    "name: rel-lumped-1\n"
    "materials:\n"
    "  glass: {modulus: 7.2e10, strength: 1.44e9, density: 2000, retardation_time: 1.0e-6}\n"
    "system: {airborne_mass: 10.5791, station_mass: 500, airborne_force: 100, station_force: 0,\n"
    "         snap_velocity: 1.88}\n"
    "load_cases:\n"
    "  - {name: gust, snap_velocity: 1.3, airborne_force: 300, initial_state: tensioned}\n"
    "tether:\n"
    "  cells: 1\n"
    "  primary:   {material: glass, area: 1.3888888888888889e-6, length: 0.5}\n"
    "  secondary: {material: glass, area: 1.5e-6, length: 0.525}\n"
    "  connector: {material: glass, area: 4.1666666666666667e-6, length: 0.02}\n"
    "lumped: {segments_per_element: 1}\n"
    "reliability: {weibull_modulus: 20, samples: 1100, seed: 3}\n";

static char *read_file(const char *path, size_t *length) {
  FILE *f = fopen(path, "rb");
  if (f == NULL) return NULL;
  char *text = malloc(1 << 22);
  *length = text != NULL ? fread(text, 1, (1 << 22) - 1, f) : 0;
  fclose(f);
  return text;
}

static int same_file(const char *a, const char *b) {
  size_t la = 0, lb = 0;
  char *x = read_file(a, &la), *y = read_file(b, &lb);
  const int same = x != NULL && y != NULL && la == lb && la > 0 && memcmp(x, y, la) == 0;
  free(x);
  free(y);
  return same;
}

static tt_status run_in(const tt_problem *p, const tt_study *study, const char *folder,
                        int resume, int stop_after_first, tt_reliability_result *out) {
  stop_flag = 0;
  tt_reliability_options o = {.stop = &stop_flag, .threads = 2, .folder = folder,
                              .resume = resume, .progress = stop_after_first ? stop_after_one : NULL};
  tt_diag diag;
  tt_diag_init(&diag);
  const tt_status s = tt_reliability_run(p, study, &o, out, &diag);
  if (s != TT_OK) printf("     run: %s\n", diag.message);
  return s;
}

static void check_resume(void) {
  tt_study study;
  tt_problem *p = load_problem_text(one_cell, &study);
  if (p == NULL) return;
  char root[] = "/tmp/tether-rel-lumped-XXXXXX";
  if (!check_true(mkdtemp(root) != NULL, "a scratch folder")) return;
  char full[64], part[64], block[128];
  snprintf(full, sizeof full, "%s/full", root);
  snprintf(part, sizeof part, "%s/part", root);
  snprintf(block, sizeof block, "%s/reliability-blocks/block-000001.txt", part);
  tt_study lumped = study, exact = study;
  lumped.reliability.model = tt_model_find("lumped");
  exact.reliability.model = NULL;
  tt_reliability_result a, b, c, d;
  const tt_status sa = run_in(p, &lumped, NULL, 0, 0, &a);
  const tt_status sb = run_in(p, &exact, part, 0, 1, &b);
  size_t length = 0;
  char *text = read_file(block, &length);
  check_true(sb == TT_OK && b.interrupted && b.blocks_computed == 1 && text != NULL &&
                 strstr(text, "\nmodel exact\n") != NULL,
             "an exact run stopped after one block leaves it, its identity 'model exact'");
  free(text);
  const tt_status sc = run_in(p, &lumped, part, 1, 1, &c);
  text = read_file(block, &length);
  check_true(sc == TT_OK && c.interrupted && c.blocks_resumed == 0 && c.blocks_computed == 1 &&
                 c.bad_blocks == 0 && text != NULL && strstr(text, "\nmodel lumped\n") != NULL,
             "a lumped --resume run does not take the exact block (resumed %zu, computed %zu, "
             "bad %zu); its own block says 'model lumped'",
             c.blocks_resumed, c.blocks_computed, c.bad_blocks);
  free(text);
  const tt_status sd = run_in(p, &lumped, part, 1, 0, &d);
  check_true(sa == TT_OK && sd == TT_OK && !d.interrupted && d.blocks_resumed == 1 &&
                 d.blocks_computed == 1 && d.samples == 1100,
             "the lumped --resume run takes the lumped block and computes the other (resumed %zu, "
             "computed %zu)", d.blocks_resumed, d.blocks_computed);
  tt_diag diag;
  tt_diag_init(&diag);
  if (sa == TT_OK && sd == TT_OK &&
      tt_reliability_write(p, &lumped, &a, full, &diag) == TT_OK &&
      tt_reliability_write(p, &lumped, &d, part, &diag) == TT_OK) {
    const char *names[2] = {"reliability.csv", "reliability.yaml"};
    for (int i = 0; i < 2; ++i) {
      char x[300], y[300];
      snprintf(x, sizeof x, "%s/%s", full, names[i]);
      snprintf(y, sizeof y, "%s/%s", part, names[i]);
      check_true(same_file(x, y), "%s of the resumed lumped run is byte-identical to the "
                 "uninterrupted run's", names[i]);
    }
    printf("     arrest %.17g, gust %.17g, critical velocity median %.17g\n", a.arrest.value,
           a.case_arrest[0].value, a.critical_velocity.median);
    check_true(a.arrest.value > 0 && a.arrest.value < 1 && a.case_arrest[0].value > 0 &&
                   a.case_arrest[0].value < 1,
               "both verdicts occur in the system's case and in the gust");
  } else {
    check_true(0, "the files of the two runs are written (%s)", diag.message);
  }
  tt_reliability_result_release(&a);
  tt_reliability_result_release(&b);
  tt_reliability_result_release(&c);
  tt_reliability_result_release(&d);
  tt_reliability_forget_blocks(part);
  const char *files[] = {"full/reliability.csv", "full/reliability.yaml", "part/reliability.csv",
                         "part/reliability.yaml", "full", "part", ""};
  for (size_t i = 0; i < sizeof files / sizeof *files; ++i) {
    char path[300];
    snprintf(path, sizeof path, "%s/%s", root, files[i]);
    if (remove(path) != 0 && files[i][0] != '\0') printf("     left %s\n", path);
  }
  tt_problem_destroy(p);
}

int main(void) {
  /* the sanitizer build runs fewer realisations (TETHER_TEST_SAMPLES) */
  const char *env = getenv("TETHER_TEST_SAMPLES");
  const size_t samples = env != NULL && atoi(env) >= 10 ? (size_t)atoi(env) : 60;
  char text[2048];
  /* a 2-cell chain costs about 0.15 s per critical velocity: a few
   * realisations; the 1-cell chain many */
  snprintf(text, sizeof text, TWO_CELLS, (size_t)10);
  check_verdicts(text, 6, 3);
  snprintf(text, sizeof text, ONE_CELL, samples);
  check_verdicts(text, samples, 1);
  check_resume();
  return check_report();
}
