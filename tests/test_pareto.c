/* test_pareto.c: Pareto sweeps.
 *
 * - every exported point is feasible by the exact model, and no exported
 *   point dominates another;
 * - on a small problem, an exhaustive grid over the same variables
 *   (exact model) finds no design that dominates an exported point by
 *   more than 0.5 % in the maximised quantity;
 * - every point is saved as a loadable problem file;
 * - a resumed sweep reads its points back instead of recomputing them and
 *   gives the same front. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "design.h"
#include "pareto.h"
#include "problem.h"

static double grid_best(const tt_problem *problem, double mass_limit) {
  tt_problem p;
  tt_pareto_point_problem(problem, mass_limit, &p);
  const tt_design_spec *d = &p.design;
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
      tt_design_apply(&p, d, x, &chain, &cells);
      if (tt_design_evaluate_exact(&p, &chain, &m) != TT_OK) continue;
      int feasible = 1;
      for (int c = 0; c < TT_CON_COUNT; ++c) {
        if (d->enabled[c] && tt_design_constraint(d, (tt_constraint_kind)c, &m) > 0) feasible = 0;
      }
      if (feasible && m.energy_to_failure_J > best) best = m.energy_to_failure_J;
    }
  }
  return best;
}

int main(void) {
  tt_problem *problem = NULL;
  tt_diag diag;
  tt_diag_init(&diag);
  if (!check_true(tt_problem_load("data/good/pareto-small.yaml", &problem, &diag) == TT_OK,
                  "pareto-small.yaml loads (%s)", diag.message)) {
    return check_report();
  }
  char folder[] = "/tmp/tether-pareto-XXXXXX";
  if (mkdtemp(folder) == NULL) return 1;
  tt_pareto_options options = {NULL, NULL, NULL, 2, 0, folder};
  tt_pareto_result r;
  check_true(tt_pareto_run(problem, &options, &r, &diag) == TT_OK, "sweep runs (%s)", diag.message);
  check_true(r.finished == r.count && !r.interrupted && r.front_count >= 3,
             "every point finished, %zu of %zu on the front", r.front_count, r.count);
  for (size_t i = 0; i < r.front_count; ++i) {
    const tt_pareto_point *p = &r.points[r.front[i]];
    const double pmin = tt_pareto_minimized(problem, p), pmax = tt_pareto_maximized(problem, p);
    check_true(tt_design_point_feasible(&p->optimum), "point %zu: feasible by the exact model",
               p->index + 1);
    int dominated = 0;
    for (size_t j = 0; j < r.front_count; ++j) {
      const tt_pareto_point *q = &r.points[r.front[j]];
      const double qmin = tt_pareto_minimized(problem, q), qmax = tt_pareto_maximized(problem, q);
      if (j != i && qmin <= pmin && qmax >= pmax && (qmin < pmin || qmax > pmax)) dominated = 1;
    }
    check_true(!dominated, "point %zu: no exported point dominates it", p->index + 1);
    if (i > 0) {
      const tt_pareto_point *prev = &r.points[r.front[i - 1]];
      check_true(tt_pareto_minimized(problem, prev) <= pmin, "front sorted by mass");
    }
    const double best = grid_best(problem, pmin);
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
    check_true(tt_problem_load(path, &loaded, &d2) == TT_OK, "%s loads (%s)", path, d2.message);
    tt_problem_destroy(loaded);
  }
  /* resume: everything is read back, nothing recomputed, the same front */
  options.resume = 1;
  options.threads = 1;
  tt_pareto_result again;
  tt_pareto_run(problem, &options, &again, &diag);
  int same = again.front_count == r.front_count;
  for (size_t i = 0; same && i < r.front_count; ++i) {
    const tt_pareto_point *a = &r.points[r.front[i]], *b = &again.points[again.front[i]];
    same = a->index == b->index && memcmp(a->optimum.x, b->optimum.x, sizeof a->optimum.x) == 0 &&
           a->optimum.exact.energy_to_failure_J == b->optimum.exact.energy_to_failure_J;
  }
  check_true(again.resumed_count == again.count && same,
             "resume reads all %zu points back and gives the same front", again.resumed_count);
  tt_pareto_result_release(&again);
  tt_pareto_result_release(&r);
  tt_problem_destroy(problem);
  char command[600];
  snprintf(command, sizeof command, "rm -rf '%s'", folder);
  if (system(command) != 0) printf("could not remove %s\n", folder);
  return check_report();
}
