/* test_pareto.c: Pareto sweeps.
 *
 * - every exported point is feasible by the exact model, and no exported
 *   point dominates another;
 * - on a small problem, an exhaustive grid over the same variables
 *   (exact model) finds no design that dominates an exported point by
 *   more than 0.5 % in the maximised quantity;
 * - every point is saved as a loadable problem file;
 * - a resumed sweep reads its points back instead of recomputing them and
 *   gives the same front;
 * - pareto.yaml parses with a strict YAML reading (libyaml, every mapping
 *   checked for duplicate keys), and pareto.csv's `marginal` equals the
 *   differences of the exported points;
 * - the bundled kite's sweep (cells free, 7 points): no exported point is
 *   dominated, and a point never loses to one with a tighter limit;
 * - what a review's Pareto figure may say below the lightest point: the
 *   highest infeasible limit swept below it (in memory and read back from
 *   pareto-rejected.csv), none for a sweep that started above every
 *   infeasible limit, and the problem file's own limit as it states it
 *   (not a point file's sweep limit). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <yaml.h>

#include "check.h"
#include "design.h"
#include "pareto.h"
#include "pareto_report.h"
#include "problem.h"

/* 1 when every mapping under `node` has distinct scalar keys; names the
 * first duplicate in `duplicate`. */
static int distinct_keys(yaml_document_t *doc, yaml_node_t *node, char *duplicate, size_t size) {
  if (node->type == YAML_SEQUENCE_NODE) {
    for (yaml_node_item_t *i = node->data.sequence.items.start; i < node->data.sequence.items.top; ++i) {
      if (!distinct_keys(doc, yaml_document_get_node(doc, *i), duplicate, size)) return 0;
    }
    return 1;
  }
  if (node->type != YAML_MAPPING_NODE) return 1;
  for (yaml_node_pair_t *a = node->data.mapping.pairs.start; a < node->data.mapping.pairs.top; ++a) {
    yaml_node_t *ka = yaml_document_get_node(doc, a->key);
    for (yaml_node_pair_t *b = node->data.mapping.pairs.start; b < a; ++b) {
      yaml_node_t *kb = yaml_document_get_node(doc, b->key);
      if (ka->type == YAML_SCALAR_NODE && kb->type == YAML_SCALAR_NODE &&
          strcmp((const char *)ka->data.scalar.value, (const char *)kb->data.scalar.value) == 0) {
        snprintf(duplicate, size, "'%s' at line %zu", (const char *)ka->data.scalar.value,
                 ka->start_mark.line + 1);
        return 0;
      }
    }
    if (!distinct_keys(doc, yaml_document_get_node(doc, a->value), duplicate, size)) return 0;
  }
  return 1;
}

static void check_strict_yaml(const char *path) {
  FILE *f = fopen(path, "rb");
  if (!check_true(f != NULL, "%s exists", path)) return;
  yaml_parser_t parser;
  yaml_document_t doc;
  yaml_parser_initialize(&parser);
  yaml_parser_set_input_file(&parser, f);
  const int loaded = yaml_parser_load(&parser, &doc);
  char duplicate[256] = "";
  int ok = loaded && yaml_document_get_root_node(&doc) != NULL &&
           distinct_keys(&doc, yaml_document_get_root_node(&doc), duplicate, sizeof duplicate);
  check_true(ok, "%s parses strictly (no duplicate keys%s%s)", path, duplicate[0] ? ": " : "",
             duplicate);
  if (loaded) yaml_document_delete(&doc);
  yaml_parser_delete(&parser);
  fclose(f);
}

/* pareto.csv's marginal column against the exported points' differences. */
static void check_marginal(const tt_study *study, const tt_pareto_result *r, const char *folder) {
  char path[512];
  snprintf(path, sizeof path, "%s/pareto.csv", folder);
  FILE *f = fopen(path, "r");
  if (!check_true(f != NULL, "%s exists", path)) return;
  char line[8192];
  int column = -1, rows = 0, matched = 0;
  if (fgets(line, sizeof line, f) != NULL) {
    int k = 0;
    for (char *t = strtok(line, ",\n"); t != NULL; t = strtok(NULL, ",\n"), ++k) {
      if (strcmp(t, "marginal") == 0) column = k;
    }
  }
  check_true(column > 0, "pareto.csv has a marginal column (%d)", column);
  while (column > 0 && fgets(line, sizeof line, f) != NULL && (size_t)rows < r->front_count) {
    /* the field `column`, possibly empty */
    const char *p = line;
    for (int k = 0; k < column && p != NULL; ++k) {
      p = strchr(p, ',');
      if (p != NULL) ++p;
    }
    const double value = p != NULL && *p != ',' ? strtod(p, NULL) : (double)NAN;
    if (rows == 0) {
      matched += isnan(value);
    } else {
      const tt_pareto_point *a = &r->points[r->front[rows - 1]], *b = &r->points[r->front[rows]];
      const double expected = (tt_pareto_maximized(study, b) - tt_pareto_maximized(study, a)) /
                              (tt_pareto_minimized(study, b) - tt_pareto_minimized(study, a));
      matched += fabs(value - expected) <= 1e-12 * fabs(expected);
    }
    ++rows;
  }
  fclose(f);
  check_true(rows == (int)r->front_count && matched == rows,
             "marginal of all %d exported points equals the difference quotient of the front "
             "(first empty)", rows);
}

/* The kite's sweep with cells free: nothing on the front is dominated, and
 * no point is worse than one with a tighter limit. */
static void test_kite_front(void) {
  tt_problem *problem = NULL;
  tt_diag diag;
  tt_diag_init(&diag);
  tt_study kite_study;
  const tt_study *study = &kite_study;
  if (!check_true(tt_problem_load("../problems/kite-100kw.yaml", &problem, &kite_study, &diag) == TT_OK,
                  "kite-100kw.yaml loads (%s)", diag.message)) {
    return;
  }
  kite_study.pareto.points = 7;
  char folder[] = "/tmp/tether-pareto-kite-XXXXXX";
  if (mkdtemp(folder) == NULL) return;
  tt_pareto_options options = {NULL, NULL, NULL, 2, 0, folder, NULL};
  tt_pareto_result r;
  check_true(tt_pareto_run(problem, study, &options, &r, &diag) == TT_OK, "kite sweep runs");
  int monotone = 1, dominated = 0;
  for (size_t i = 1; i < r.count; ++i) {
    const tt_pareto_point *a = &r.points[i - 1], *b = &r.points[i];
    if (tt_design_point_feasible(&a->optimum) && tt_design_point_feasible(&b->optimum) &&
        tt_pareto_maximized(study, b) < tt_pareto_maximized(study, a) * (1 - 1e-9)) {
      monotone = 0;
    }
  }
  for (size_t i = 0; i < r.front_count; ++i) {
    for (size_t j = 0; j < r.front_count; ++j) {
      const tt_pareto_point *p = &r.points[r.front[i]], *q = &r.points[r.front[j]];
      const double pmin = tt_pareto_minimized(study, p), pmax = tt_pareto_maximized(study, p);
      const double qmin = tt_pareto_minimized(study, q), qmax = tt_pareto_maximized(study, q);
      if (i != j && qmin <= pmin && qmax >= pmax && (qmin < pmin || qmax > pmax)) dominated = 1;
    }
  }
  check_true(monotone, "kite: every point's energy is at least that of every tighter-limit point");
  check_true(!dominated && r.front_count >= 5, "kite: %zu exported points, none dominated",
             r.front_count);
  check_true(tt_pareto_write(problem, study, &r, folder, &diag) == TT_OK, "kite: the tables are written");
  char path[512];
  snprintf(path, sizeof path, "%s/pareto.yaml", folder);
  check_strict_yaml(path);
  check_marginal(study, &r, folder);
  tt_pareto_result_release(&r);
  tt_problem_destroy(problem);
  char command[600];
  snprintf(command, sizeof command, "rm -rf '%s'", folder);
  if (system(command) != 0) printf("could not remove %s\n", folder);
}

static double grid_best(const tt_problem *problem, const tt_study *study, double mass_limit) {
  tt_design_spec spec;
  tt_pareto_point_design(study, mass_limit, &spec);
  const tt_design_spec *d = &spec;
  const int steps = 201;
  double best = -HUGE_VAL;
  for (int a = 0; a < steps; ++a) {
    for (int b = 0; b < steps; ++b) {
      double x[TT_VAR_COUNT] = {0};
      x[0] = d->variables[0].min + (d->variables[0].max - d->variables[0].min) * a / (steps - 1.0);
      x[1] = d->variables[1].min + (d->variables[1].max - d->variables[1].min) * b / (steps - 1.0);
      tt_chain chain;
      double cells;
      tt_design_metrics m;
      tt_design_apply(problem, d, x, &chain, &cells);
      if (tt_design_evaluate_exact(problem, &chain, &m) != TT_OK) continue;
      int feasible = 1;
      for (int c = 0; c < TT_CON_COUNT; ++c) {
        if (d->enabled[c] && tt_design_constraint(d, (tt_constraint_kind)c, &m) > 0) feasible = 0;
      }
      if (feasible && m.energy_to_failure_J > best) best = m.energy_to_failure_J;
    }
  }
  return best;
}

/* The table's account of what lies below the front, in memory and read
 * back, against the sweep's own points. */
static void check_established(const tt_study *study, const tt_pareto_result *r,
                              const char *folder, double expected_infeasible, const char *what) {
  tt_pareto_table memory, read;
  tt_diag diag;
  tt_diag_init(&diag);
  char path[512];
  snprintf(path, sizeof path, "%s/pareto.csv", folder);
  check_true(tt_pareto_table_of(study, r, &memory) == TT_OK, "%s: the table in memory", what);
  check_true(tt_pareto_table_read(path, &read, &diag) == TT_OK, "%s: the table read back (%s)",
             what, diag.message);
  const int none = isnan(expected_infeasible);
  check_true(none ? isnan(memory.infeasible_limit) : memory.infeasible_limit == expected_infeasible,
             "%s: highest infeasible limit below the front %.9g in memory (expected %.9g)", what,
             memory.infeasible_limit, expected_infeasible);
  check_true(none ? isnan(read.infeasible_limit) : read.infeasible_limit == expected_infeasible,
             "%s: and %.9g read back from pareto-rejected.csv", what, read.infeasible_limit);
  check_true(memory.row_count > 0 && (none || expected_infeasible < memory.rows[0].minimized),
             "%s: it lies below the lightest point", what);
  check_true(isnan(read.file_limit), "%s: a table read back does not know the file's limit", what);
  const tt_constraint_kind swept = tt_sweep_constraint(study->pareto.minimize);
  check_true(study->design.enabled[swept] ? memory.file_limit == study->design.limit[swept]
                                          : isnan(memory.file_limit),
             "%s: the file's own limit in memory, %.9g", what, memory.file_limit);
  tt_pareto_table_release(&memory);
  tt_pareto_table_release(&read);
}

/* A sweep of the small problem from `range_min` with the file's own mass
 * limit `mass_max` (NaN: none), into a fresh folder; checks the account
 * below its front. */
static void sweep_established(const tt_problem *problem, const tt_study *base, double range_min,
                              double mass_max, double expected_infeasible, const char *what) {
  tt_study study = *base;
  study.pareto.range_min = range_min;
  const tt_constraint_kind swept = tt_sweep_constraint(study.pareto.minimize);
  if (!isnan(mass_max)) {
    study.design.enabled[swept] = 1;
    study.design.limit[swept] = mass_max;
  }
  char folder[] = "/tmp/tether-pareto-below-XXXXXX";
  if (mkdtemp(folder) == NULL) return;
  tt_diag diag;
  tt_diag_init(&diag);
  tt_pareto_options options = {NULL, NULL, NULL, 1, 0, folder, NULL};
  tt_pareto_result r;
  if (check_true(tt_pareto_run(problem, &study, &options, &r, &diag) == TT_OK &&
                     tt_pareto_write(problem, &study, &r, folder, &diag) == TT_OK,
                 "%s: the sweep runs (%s)", what, diag.message)) {
    check_established(&study, &r, folder, expected_infeasible, what);
  }
  tt_pareto_result_release(&r);
  char command[600];
  snprintf(command, sizeof command, "rm -rf '%s'", folder);
  if (system(command) != 0) printf("could not remove %s\n", folder);
}

int main(void) {
  tt_problem *problem = NULL;
  tt_diag diag;
  tt_diag_init(&diag);
  tt_study small_study;
  const tt_study *study = &small_study;
  if (!check_true(tt_problem_load("data/good/pareto-small.yaml", &problem, &small_study, &diag) == TT_OK,
                  "pareto-small.yaml loads (%s)", diag.message)) {
    return check_report();
  }
  char folder[] = "/tmp/tether-pareto-XXXXXX";
  if (mkdtemp(folder) == NULL) return 1;
  tt_pareto_options options = {NULL, NULL, NULL, 2, 0, folder, NULL};
  tt_pareto_result r;
  check_true(tt_pareto_run(problem, study, &options, &r, &diag) == TT_OK, "sweep runs (%s)", diag.message);
  check_true(r.finished == r.count && !r.interrupted && r.front_count >= 3,
             "every point finished, %zu of %zu on the front", r.front_count, r.count);
  for (size_t i = 0; i < r.front_count; ++i) {
    const tt_pareto_point *p = &r.points[r.front[i]];
    const double pmin = tt_pareto_minimized(study, p), pmax = tt_pareto_maximized(study, p);
    check_true(tt_design_point_feasible(&p->optimum), "point %zu: feasible by the exact model",
               p->index + 1);
    int dominated = 0;
    for (size_t j = 0; j < r.front_count; ++j) {
      const tt_pareto_point *q = &r.points[r.front[j]];
      const double qmin = tt_pareto_minimized(study, q), qmax = tt_pareto_maximized(study, q);
      if (j != i && qmin <= pmin && qmax >= pmax && (qmin < pmin || qmax > pmax)) dominated = 1;
    }
    check_true(!dominated, "point %zu: no exported point dominates it", p->index + 1);
    if (i > 0) {
      const tt_pareto_point *prev = &r.points[r.front[i - 1]];
      check_true(tt_pareto_minimized(study, prev) <= pmin, "front sorted by mass");
    }
    const double best = grid_best(problem, study, pmin);
    check_true(best <= pmax * 1.005,
               "point %zu (mass %.6g kg): the grid's best at no more mass is %.9g J, the "
               "point's %.9g J (grid better by %.3g)",
               p->index + 1, pmin, best, pmax, best / pmax - 1);
    /* the point file loads */
    char path[512];
    snprintf(path, sizeof path, "%s/pareto/point-%02zu.yaml", folder, p->index + 1);
    tt_problem *loaded = NULL;
    tt_diag d2;
    tt_diag_init(&d2);
    check_true(tt_problem_load(path, &loaded, NULL, &d2) == TT_OK, "%s loads (%s)", path, d2.message);
    tt_problem_destroy(loaded);
  }
  /* resume: everything is read back, nothing recomputed, the same front */
  options.resume = 1;
  options.threads = 1;
  tt_pareto_result again;
  tt_pareto_run(problem, study, &options, &again, &diag);
  int same = again.front_count == r.front_count;
  for (size_t i = 0; same && i < r.front_count; ++i) {
    const tt_pareto_point *a = &r.points[r.front[i]], *b = &again.points[again.front[i]];
    same = a->index == b->index && memcmp(a->optimum.x, b->optimum.x, sizeof a->optimum.x) == 0 &&
           a->optimum.exact.energy_to_failure_J == b->optimum.exact.energy_to_failure_J;
  }
  check_true(again.resumed_count == again.count && same,
             "resume reads all %zu points back and gives the same front", again.resumed_count);
  check_true(tt_pareto_write(problem, study, &r, folder, &diag) == TT_OK, "the tables are written");
  char yaml_path[512];
  snprintf(yaml_path, sizeof yaml_path, "%s/pareto.yaml", folder);
  check_strict_yaml(yaml_path);
  check_marginal(study, &r, folder);
  /* limits 0.1 to 0.3: 0.1 is infeasible, the lightest point 0.14 kg */
  check_established(study, &r, folder, 0.1, "small sweep");
  tt_pareto_result_release(&again);
  tt_pareto_result_release(&r);
  /* from 0.13: nothing infeasible was swept, the label may not claim it;
   * with the file's own mass_max, the table quotes that, not a point's */
  sweep_established(problem, study, 0.13, NAN, NAN, "sweep from 0.13");
  sweep_established(problem, study, 0.1, 0.22, 0.1, "sweep with mass_max 0.22");
  tt_problem_destroy(problem);
  char command[600];
  snprintf(command, sizeof command, "rm -rf '%s'", folder);
  if (system(command) != 0) printf("could not remove %s\n", folder);
  test_kite_front();
  return check_report();
}
