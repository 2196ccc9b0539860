/* test_optimize.c: the optimization job.
 *
 * - a known optimum in closed form (only slack_ratio free, the elongation
 *   at failure on its limit) is found to 1e-6;
 * - on small problems with 2 and 3 variables (one the integer cell count)
 *   a brute-force grid over the same variables, evaluated with the exact
 *   model, finds no feasible design better than the optimizer's by more
 *   than 0.5 %;
 * - the same file and seed give the same optimum bit for bit;
 * - a stop request ends the job with status "interrupted" and a design;
 * - evaluations the exact model cannot make (a drawn primary too strong
 *   for its slack) are counted and penalised, and the exact polish then
 *   finds a feasible design. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "design.h"
#include "optimize.h"
#include "problem.h"
#include "study.h"

/* The optimizer without its lumped-mass re-check (tests/test_lumped.c and
 * cli_lumped.sh cover that), as a Pareto point runs it. */
static const tt_optimize_options no_lumped = {NULL, NULL, NULL, 1.0, 1, 1, NULL};

static tt_problem *load(const char *path, tt_study *study) {
  tt_problem *p = NULL;
  tt_diag diag;
  tt_diag_init(&diag);
  if (tt_problem_load(path, &p, study, &diag) != TT_OK) {
    printf("FAIL cannot load %s: %s:%zu:%zu: %s\n", path, diag.file, diag.line, diag.column,
           diag.message);
    return NULL;
  }
  return p;
}

static void test_closed_form(void) {
  tt_study st;
  tt_problem *p = load("data/good/optimize-slack.yaml", &st);
  if (!p) return;
  tt_optimize_result r;
  tt_optimize_run(p, &st.design, &no_lumped, &r, NULL);
  const tt_chain *c = &p->chain;
  const double n = (double)c->cells, lp = c->primary.length_m, eas = c->secondary.axial_rigidity_N;
  const double t = fmin(c->secondary.breaking_load_N, c->connector.breaking_load_N);
  const double ccn = (n + 1) * c->connector.length_m / c->connector.axial_rigidity_N;
  const double limit = st.design.limit[TT_CON_ELONGATION_MAX];
  const double s_star = (limit - t * (n * lp / eas + ccn)) / (n * lp * (1 + t / eas));
  check_true(r.run.status == TT_RUN_OPTIMIZED, "closed form: status %s", tt_run_status_name(r.run.status));
  check_close("closed form: optimal slack_ratio", r.optimum.x[0], s_star, 1e-6, 0);
  check_close("closed form: elongation at failure on its limit",
              r.optimum.exact.elongation_at_failure_m, limit, 1e-6, 0);
  tt_optimize_result_release(&r);
  tt_problem_destroy(p);
}

/* Exact-model evaluation of a grid point; returns the objective or NaN
 * when infeasible. */
static double grid_value(const tt_problem *p, const tt_study *study, const double *x) {
  tt_chain chain;
  double cells;
  tt_design_metrics m;
  tt_design_apply(p, &study->design, x, &chain, &cells);
  if (tt_design_evaluate_exact(p, &chain, &m) != TT_OK) return NAN;
  for (int c = 0; c < TT_CON_COUNT; ++c) {
    if (study->design.enabled[c] && tt_design_constraint(&study->design, (tt_constraint_kind)c, &m) > 0) {
      return NAN;
    }
  }
  return tt_design_objective_value(&study->design, &m);
}

static void test_grid(const char *path, int steps) {
  tt_study st;
  tt_problem *p = load(path, &st);
  if (!p) return;
  const tt_design_spec *d = &st.design;
  tt_optimize_result r;
  tt_optimize_run(p, &st.design, &no_lumped, &r, NULL);
  const double found = tt_design_objective_value(d, &r.optimum.exact);
  check_true(tt_design_point_feasible(&r.optimum), "%s: the optimum is feasible by the exact model",
             path);
  /* grid: every whole cell count, `steps` points on each continuous variable */
  size_t counts[TT_VAR_COUNT], total = 1;
  for (size_t k = 0; k < d->variable_count; ++k) {
    const tt_variable *v = &d->variables[k];
    counts[k] = v->kind == TT_VAR_CELLS ? (size_t)(v->max - v->min) + 1u : (size_t)steps;
    total *= counts[k];
  }
  double best = NAN, best_x[TT_VAR_COUNT] = {0};
  for (size_t index = 0; index < total; ++index) {
    double x[TT_VAR_COUNT];
    size_t rest = index;
    for (size_t k = 0; k < d->variable_count; ++k) {
      const tt_variable *v = &d->variables[k];
      const size_t i = rest % counts[k];
      rest /= counts[k];
      x[k] = v->kind == TT_VAR_CELLS ? v->min + (double)i
                                     : v->min + (v->max - v->min) * (double)i / (double)(counts[k] - 1);
    }
    const double value = grid_value(p, &st, x);
    if (!isnan(value) && (isnan(best) || tt_design_better(d, value, best))) {
      best = value;
      memcpy(best_x, x, sizeof x);
    }
  }
  const double shortfall = d->objective == TT_OBJECTIVE_MASS ? (found - best) / best
                                                             : (best - found) / best;
  check_true(!isnan(best) && shortfall <= 0.005,
             "%s: grid of %zu exact evaluations: best %.9g, optimizer %.9g (grid better by %.3g)",
             path, total, best, found, shortfall);
  tt_optimize_result_release(&r);
  tt_problem_destroy(p);
}

static void test_reproducible(void) {
  tt_study st;
  tt_problem *p = load("../problems/kite-100kw.yaml", &st);
  if (!p) return;
  tt_optimize_result a, b;
  tt_optimize_run(p, &st.design, &no_lumped, &a, NULL);
  tt_optimize_run(p, &st.design, &no_lumped, &b, NULL);
  check_true(memcmp(a.optimum.x, b.optimum.x, sizeof a.optimum.x) == 0 &&
                 a.run.evaluations == b.run.evaluations && a.history_count == b.history_count,
             "kite-100kw: the same file and seed give the same optimum bit for bit (%zu evaluations)",
             a.run.evaluations);
  check_true(a.run.status == TT_RUN_OPTIMIZED && tt_design_point_feasible(&a.optimum),
             "kite-100kw: optimized and feasible by the exact model");
  check_true(a.history_count + a.profile_evaluations + a.diagnosis_evaluations == a.run.evaluations,
             "every evaluation outside the profile scan is in the history (%zu)",
             a.history_count);
  /* the optimum beats the (feasible) start */
  check_true(a.optimum.exact.energy_to_failure_J > a.start.exact.energy_to_failure_J,
             "kite-100kw: the optimum absorbs more than the start (%.6g > %.6g J)",
             a.optimum.exact.energy_to_failure_J, a.start.exact.energy_to_failure_J);
  tt_optimize_result_release(&a);
  tt_optimize_result_release(&b);
  tt_problem_destroy(p);
}

static void test_interrupt(void) {
  tt_study st;
  tt_problem *p = load("../problems/kite-100kw.yaml", &st);
  if (!p) return;
  static volatile sig_atomic_t stop = 1;
  tt_optimize_options options = {&stop, NULL, NULL, 1.0, 1, 1, NULL};
  tt_optimize_result r;
  tt_optimize_run(p, &st.design, &options, &r, NULL);
  check_true(r.run.status == TT_RUN_INTERRUPTED && r.run.evaluations < 20,
             "a stop request interrupts the job at once (%s after %zu evaluations)", tt_run_status_name(r.run.status),
             r.run.evaluations);
  check_true(r.optimum.exact_ok && r.optimum.chain.cells >= 20,
             "an interrupted job still returns a design (%zu cells)", r.optimum.chain.cells);
  tt_optimize_result_release(&r);
  tt_problem_destroy(p);
}

static void test_failed_evaluations(void) {
  tt_study st;
  tt_problem *p = load("data/good/optimize-scatter.yaml", &st);
  if (!p) return;
  tt_optimize_result r;
  tt_optimize_run(p, &st.design, &no_lumped, &r, NULL);
  size_t failed_in_history = 0;
  for (size_t i = 0; i < r.history_count; ++i) failed_in_history += r.history[i].failed ? 1u : 0u;
  check_true(r.run.exact_polished, "scatter: the exact re-check failed, so the design was polished");
  check_true(failed_in_history > 0 && failed_in_history + r.profile_failed == r.run.failed_evaluations,
             "scatter: %zu failed evaluations counted and recorded", r.run.failed_evaluations);
  check_true(tt_design_point_feasible(&r.optimum) && r.run.status == TT_RUN_OPTIMIZED,
             "scatter: the polished optimum is feasible by the exact model (%s, margin %.3g m)",
             tt_run_status_name(r.run.status), r.optimum.exact.tailoring_margin_m);
  tt_optimize_result_release(&r);
  tt_problem_destroy(p);
}

int main(void) {
  test_closed_form();
  test_grid("data/good/optimize-grid2.yaml", 201);
  test_grid("data/good/optimize-grid3.yaml", 41);
  test_reproducible();
  test_interrupt();
  test_failed_evaluations();
  return check_report();
}
