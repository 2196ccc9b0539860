/* test_profile.c: the optimization job's answer is the best design from
 * any start, on problems it was not written for.
 *
 * - 24 generated problems (test-only code: 60-350 kg aircraft, UHMWPE,
 *   aramid and E-glass tethers, 150-700 m, fixed and free stations, with
 *   and without connectors, cell bounds from 2 up to 300, energy and
 *   critical-velocity objectives) are optimized and compared with a
 *   brute-force reference that scans every whole cell count in the bounds
 *   with its own continuous optimizer (NLopt's SLSQP on central-difference
 *   gradients, from the previous count's optimum and three random starts
 *   of its own generator) on the exact model: the job's optimum is within
 *   0.1 % of the reference on every problem;
 * - four different starting tethers (cells, lengths, areas) give the same
 *   optimum: cell count and objective to 1e-9;
 * - a design constructed exactly at its length, elongation and mass limits
 *   (a one-variable problem whose box holds only designs at or past them)
 *   is reported "optimized", not "infeasible";
 * - an infeasible problem (a mass budget below what the working load
 *   needs) names its conflicting constraints and a lightest feasible mass
 *   that the test confirms: the job at that mass (plus 1e-6) is feasible,
 *   at 1 % less it is not.
 *
 * - beyond TT_PROFILE_FULL counts, the grid-and-bracket profile over
 *   20-6000 cells finds the best count that two whole scans (20-4000 and
 *   4001-6000) find, on a problem whose best count is interior.
 *
 * TETHER_TEST_PROBLEMS=N runs N generated problems instead of 24. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <nlopt.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "problem_text.h"
#include "design.h"
#include "optimize.h"
#include "problem.h"
#include "study.h"

/* The optimizer without its lumped-mass re-check (tests/test_lumped.c and
 * cli_lumped.sh cover that), as a Pareto point runs it. */
static const tt_optimize_options no_lumped = {NULL, NULL, NULL, 1.0, 1, 1, NULL};

/* ---- the test's own random numbers (splitmix64) ------------------------------ */

static uint64_t rng_state;

static double uniform(double a, double b) {
  uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return a + (b - a) * (double)(z >> 11) * 0x1.0p-53;
}

static size_t uniform_count(size_t a, size_t b) {
  return a + (size_t)floor(uniform(0, (double)(b - a + 1) - 1e-9));
}

/* ---- generated problems -------------------------------------------------------- */

typedef struct {
  char text[4096];
  char variables[1024], constraints[1024];
  char name[64];
  size_t nmin, nmax;
  double length, area0;
  double connector_area, connector_length; /* relative to area0; [m] */
} generated;

static const struct {
  const char *name;
  double modulus, strength, density;
} materials[] = {
    {"uhmwpe", 1.1e11, 3.0e9, 975},
    {"aramid", 1.12e11, 2.9e9, 1440},
    {"eglass", 7.2e10, 2.0e9, 2550},
};

/* The problem text with tether `start` (0..3: different starting designs). */
static void problem_text(const generated *g, int start, const char *material, double modulus,
                         double strength, double density, const char *system, int connector,
                         char *out, size_t size) {
  static const double start_fraction[4] = {0.0, 0.3, 0.7, 1.0};
  size_t cells = g->nmin + (size_t)floor(start_fraction[start] * (double)(g->nmax - g->nmin));
  if (start == 0 && g->nmax >= 3) cells = 3 > g->nmin ? 3 : g->nmin;
  const double lp = g->length / (double)cells;
  const double area_p = g->area0 * (start % 2 == 0 ? 1.2 : 2.5);
  const double area_s = g->area0 * (start < 2 ? 1.6 : 3.5);
  const double slack = start == 3 ? 0.25 : 0.08;
  char conn[256] = "";
  if (connector) {
    snprintf(conn, sizeof conn, "  connector: {material: %s, area: %.9g, length: %.6g}\n", material,
             g->area0 * g->connector_area, g->connector_length);
  }
  snprintf(out, size,
           "name: %s\n"
           "materials:\n  %s: {modulus: %.9g, strength: %.9g, density: %.9g}\n"
           "%s"
           "tether:\n  cells: %zu\n"
           "  primary: {material: %s, area: %.9g, length: %.9g}\n"
           "  secondary: {material: %s, area: %.9g, length: %.9g}\n%s"
           "design:\n%s%s  optimizer: {seed: 3}\n",
           g->name, material, modulus, strength, density, system, cells, material, area_p, lp,
           material, area_s, lp * (1 + slack), conn, g->variables, g->constraints);
}


/* ---- the brute-force reference ---------------------------------------------------- */

typedef struct {
  const tt_problem *problem;
  const tt_design_spec *spec;
  double x[TT_VAR_COUNT];
  size_t free_index[TT_VAR_COUNT], free_count;
  size_t evaluations;
  double scale;             /* |objective| at the centre of the box */
} reference_ctx;

/* The exact model at normalised u; fills the metrics; 0 when it fails. */
static int reference_eval(reference_ctx *r, const double *u, tt_design_metrics *m) {
  const tt_design_spec *spec = r->spec;
  double x[TT_VAR_COUNT];
  memcpy(x, r->x, sizeof x);
  for (size_t i = 0; i < r->free_count; ++i) {
    const tt_variable *v = &spec->variables[r->free_index[i]];
    x[r->free_index[i]] = v->min + fmin(1.0, fmax(0.0, u[i])) * (v->max - v->min);
  }
  tt_chain chain;
  double cells;
  tt_design_apply(r->problem, spec, x, &chain, &cells);
  r->evaluations++;
  return tt_design_evaluate_exact(r->problem, &chain, m) == TT_OK;
}

static double reference_value(reference_ctx *r, const double *u, int *ok) {
  tt_design_metrics m;
  *ok = reference_eval(r, u, &m);
  if (!*ok) return 0;
  return tt_design_objective_value(r->spec, &m);
}

static double ref_objective(unsigned n, const double *u, double *grad, void *data) {
  reference_ctx *r = data;
  int ok;
  const double scale = r->scale;
  const double v = reference_value(r, u, &ok);
  const double sign = r->spec->objective == TT_OBJECTIVE_MASS ? 1 : -1;
  if (grad != NULL) {
    for (unsigned i = 0; i < n; ++i) {
      double up[TT_VAR_COUNT], dn[TT_VAR_COUNT];
      memcpy(up, u, n * sizeof *u);
      memcpy(dn, u, n * sizeof *u);
      const double h = 1e-6;
      up[i] = fmin(1.0, u[i] + h);
      dn[i] = fmax(0.0, u[i] - h);
      int a, b;
      const double fu = reference_value(r, up, &a), fd = reference_value(r, dn, &b);
      grad[i] = a && b ? sign * (fu - fd) / (up[i] - dn[i]) / scale : 0.0;
    }
  }
  return ok ? sign * v / scale : 1e30;
}

static void ref_constraints(unsigned m, double *result, unsigned n, const double *u, double *grad,
                            void *data) {
  reference_ctx *r = data;
  const tt_design_spec *spec = r->spec;
  tt_constraint_kind kinds[TT_CON_COUNT];
  unsigned count = 0;
  for (int c = 0; c < TT_CON_COUNT; ++c) {
    if (spec->enabled[c]) kinds[count++] = (tt_constraint_kind)c;
  }
  tt_design_metrics base;
  const int ok = reference_eval(r, u, &base);
  for (unsigned c = 0; c < m; ++c) result[c] = ok ? tt_design_constraint(spec, kinds[c], &base) : 1.0;
  if (grad == NULL) return;
  for (unsigned i = 0; i < n; ++i) {
    double up[TT_VAR_COUNT], dn[TT_VAR_COUNT];
    memcpy(up, u, n * sizeof *u);
    memcpy(dn, u, n * sizeof *u);
    up[i] = fmin(1.0, u[i] + 1e-6);
    dn[i] = fmax(0.0, u[i] - 1e-6);
    tt_design_metrics mu, md;
    const int a = reference_eval(r, up, &mu), b = reference_eval(r, dn, &md);
    for (unsigned c = 0; c < m; ++c) {
      grad[c * n + i] = a && b ? (tt_design_constraint(spec, kinds[c], &mu) -
                                  tt_design_constraint(spec, kinds[c], &md)) /
                                     (up[i] - dn[i])
                               : 0.0;
    }
  }
}

/* The feasible exact objective at u, or NaN. */
static double reference_feasible(reference_ctx *r, const double *u) {
  tt_design_metrics m;
  if (!reference_eval(r, u, &m)) return NAN;
  if (tt_design_violation(r->spec, &m) > 0) return NAN;
  return tt_design_objective_value(r->spec, &m);
}

/* Scans every whole cell count; returns the best feasible exact objective
 * (NaN when none) and its cell count. */
static double reference_optimum(const tt_problem *p, const tt_design_spec *spec,
                                size_t *best_cells) {
  reference_ctx r;
  memset(&r, 0, sizeof r);
  r.problem = p;
  r.spec = spec;
  size_t cells_index = 0;
  for (size_t k = 0; k < spec->variable_count; ++k) {
    if (spec->variables[k].kind == TT_VAR_CELLS) cells_index = k;
    else r.free_index[r.free_count++] = k;
  }
  const unsigned n = (unsigned)r.free_count;
  unsigned m = 0;
  for (int c = 0; c < TT_CON_COUNT; ++c) m += spec->enabled[c] ? 1u : 0u;
  double best = NAN, previous[TT_VAR_COUNT];
  int have_previous = 0;
  const size_t nmin = (size_t)spec->variables[cells_index].min;
  const size_t nmax = (size_t)spec->variables[cells_index].max;
  {
    double centre[TT_VAR_COUNT];
    for (unsigned i = 0; i < n; ++i) centre[i] = 0.5;
    r.x[cells_index] = floor(0.5 * (double)(nmin + nmax));
    int ok;
    const double v = fabs(reference_value(&r, centre, &ok));
    r.scale = ok && v > 0 ? v : 1.0;
  }
  for (size_t cells = nmin; cells <= nmax; ++cells) {
    r.x[cells_index] = (double)cells;
    for (int s = 0; s < 4; ++s) {
      double u[TT_VAR_COUNT];
      if (s == 0 && !have_previous) continue;
      for (unsigned i = 0; i < n; ++i) u[i] = s == 0 ? previous[i] : uniform(0, 1);
      nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, n);
      double lower[TT_VAR_COUNT] = {0}, upper[TT_VAR_COUNT], tol[TT_CON_COUNT];
      for (unsigned i = 0; i < n; ++i) upper[i] = 1;
      for (unsigned c = 0; c < m; ++c) tol[c] = 1e-10;
      nlopt_set_lower_bounds(opt, lower);
      nlopt_set_upper_bounds(opt, upper);
      nlopt_set_min_objective(opt, ref_objective, &r);
      nlopt_add_inequality_mconstraint(opt, m, ref_constraints, &r, tol);
      nlopt_set_xtol_rel(opt, 1e-10);
      nlopt_set_maxeval(opt, 200);
      double f;
      nlopt_optimize(opt, u, &f);
      nlopt_destroy(opt);
      const double value = reference_feasible(&r, u);
      if (!isnan(value) && (isnan(best) || tt_design_better(spec, value, best))) {
        best = value;
        *best_cells = cells;
      }
      if (!isnan(value) && (s == 0 || !have_previous ||
                            tt_design_better(spec, value, reference_feasible(&r, previous)) ||
                            isnan(reference_feasible(&r, previous)))) {
        memcpy(previous, u, sizeof previous);
        have_previous = 1;
      }
    }
  }
  return best;
}

/* ---- generated problems against the reference ----------------------------------- */

static void test_generated(int count) {
  rng_state = 20261213;
  double worst_shortfall = -HUGE_VAL, worst_excess = -HUGE_VAL;
  for (int index = 0; index < count; ++index) {
    generated g;
    memset(&g, 0, sizeof g);
    snprintf(g.name, sizeof g.name, "generated-%02d", index + 1);
    const int mat = (int)uniform_count(0, 2);
    const double E = materials[mat].modulus, su = materials[mat].strength, rho = materials[mat].density;
    const double mass = uniform(60, 350);
    const double force = mass * uniform(150, 350); /* 9 - 120 kN */
    const int fixed = uniform(0, 1) < 0.3;
    char system[256];
    snprintf(system, sizeof system,
             "system: {airborne_mass: %.6g, station_mass: %s, airborne_force: %.6g}\n", mass,
             fixed ? ".inf" : (uniform(0, 1) < 0.5 ? "5000" : "20000"), force);
    g.length = uniform(150, 700);
    static const size_t mins[] = {2, 3, 5, 10, 20};
    static const size_t maxs[] = {40, 60, 100, 150, 300};
    g.nmin = mins[uniform_count(0, 4)];
    g.nmax = maxs[uniform_count(0, 4)];
    const double safety = 1.5;
    g.area0 = safety * force / su;
    const int connector = uniform(0, 1) < 0.7;
    g.connector_area = uniform(2.0, 4.0);
    g.connector_length = uniform(0.1, 1.0);
    const double lp_min = fmax(0.2, 0.9 * g.length / (double)g.nmax);
    const double lp_max = fmin(60.0, 1.1 * g.length / (double)g.nmin);
    const int critical = index % 5 == 4;
    snprintf(g.variables, sizeof g.variables,
             "  objective: %s\n  variables:\n"
             "    cells: {min: %zu, max: %zu}\n"
             "    primary.length: {min: %.9g, max: %.9g}\n"
             "    primary.area: {min: %.9g, max: %.9g}\n"
             "    secondary.area: {min: %.9g, max: %.9g}\n"
             "    slack_ratio: {min: 0.01, max: %.3g}\n",
             critical ? "critical_velocity" : "energy_to_failure", g.nmin, g.nmax, lp_min, lp_max,
             0.5 * g.area0, 3.0 * g.area0, 0.5 * g.area0, 5.0 * g.area0, uniform(0.15, 0.35));
    const double mass_max = rho * g.length * g.area0 * uniform(2.6, 4.5);
    char peak[64] = "";
    if (uniform(0, 1) < 0.6) snprintf(peak, sizeof peak, "    peak_force_max: %.9g\n", force * uniform(2.6, 4));
    snprintf(g.constraints, sizeof g.constraints,
             "  constraints:\n    mass_max: %.9g\n    length_min: %.9g\n    length_max: %.9g\n"
             "    elongation_max: %.9g\n    working_load: %.9g\n    safety_factor: %.3g\n"
             "    strength_ratio_min: %.3g\n%s",
             mass_max, 0.97 * g.length, 1.03 * g.length, g.length * uniform(0.08, 0.25), force,
             safety, uniform(1.1, 1.4), peak);
    double results[4], cells[4];
    int same = 1, feasible = 0;
    tt_problem *first = NULL;
    tt_study first_study;
    char text[4096];
    for (int start = 0; start < 4; ++start) {
      problem_text(&g, start, materials[mat].name, E, su, rho, system, connector, text, sizeof text);
      tt_study st;
      tt_problem *p = load_problem_text(text, &st);
      if (p == NULL) {
        check_true(0, "%s: start %d loads", g.name, start);
        same = 0;
        break;
      }
      tt_optimize_result r;
      tt_optimize_run(p, &st.design, &no_lumped, &r, NULL);
      results[start] = tt_design_objective_value(&st.design, &r.optimum.exact);
      cells[start] = (double)r.optimum.chain.cells;
      if (start > 0 && (cells[start] != cells[0] ||
                        !(fabs(results[start] - results[0]) <= 1e-9 * fabs(results[0])))) {
        same = 0;
      }
      if (start == 0) feasible = r.run.status == TT_RUN_OPTIMIZED;
      tt_optimize_result_release(&r);
      if (start == 0) {
        first = p;
        first_study = st;
      } else {
        tt_problem_destroy(p);
      }
    }
    if (first == NULL) continue;
    check_true(same, "%s: four starting tethers give the same optimum (%.0f cells, %.10g; %.0f, "
                     "%.10g; %.0f, %.10g; %.0f, %.10g)",
               g.name, cells[0], results[0], cells[1], results[1], cells[2], results[2], cells[3],
               results[3]);
    size_t ref_cells = 0;
    const double ref = reference_optimum(first, &first_study.design, &ref_cells);
    const double job = results[0];
    const int minimize = first_study.design.objective == TT_OBJECTIVE_MASS;
    if (isnan(ref) || !feasible) {
      check_true(isnan(ref) && !feasible, "%s: neither the reference nor the job finds a feasible "
                 "design (job %s, reference %.10g)", g.name, feasible ? "feasible" : "infeasible", ref);
    } else {
      const double shortfall = minimize ? (job - ref) / ref : (ref - job) / ref;
      worst_shortfall = fmax(worst_shortfall, shortfall);
      worst_excess = fmax(worst_excess, -shortfall);
      check_true(shortfall <= 1e-3,
                 "%s (%s, %.0f kg, %.0f m, cells %zu-%zu, %s): job %.10g at %.0f cells, reference "
                 "%.10g at %zu cells (reference better by %.3g)",
                 g.name, materials[mat].name, first->system.airborne_mass_kg, g.length,
                 g.nmin, g.nmax, tt_objective_name(first_study.design.objective), job, cells[0], ref,
                 ref_cells, shortfall);
    }
    tt_problem_destroy(first);
  }
  printf("     worst shortfall against the reference %.3g, largest excess %.3g\n", worst_shortfall,
         worst_excess);
}

/* ---- the bracket beyond TT_PROFILE_FULL counts ------------------------------------ */

/* The job on the kite with cells in [lo, hi], short primaries allowed and
 * light connectors, so that the best count is interior (about 3800). */
static double kite_many_cells(size_t lo, size_t hi, size_t *cells, int *bracketed) {
  tt_diag diag;
  tt_diag_init(&diag);
  tt_problem *p = NULL;
  tt_study study;
  if (tt_problem_load("../tests/data/kite-massless.yaml", &p, &study, &diag) != TT_OK) return NAN;
  tt_design_spec *d = &study.design;
  for (size_t k = 0; k < d->variable_count; ++k) {
    if (d->variables[k].kind == TT_VAR_CELLS) {
      d->variables[k].min = (double)lo;
      d->variables[k].max = (double)hi;
    }
    if (d->variables[k].kind == TT_VAR_PRIMARY_LENGTH) d->variables[k].min = 0.01;
  }
  p->chain.connector.length_m = 0.05;
  tt_optimize_result r;
  tt_optimize_run(p, d, &no_lumped, &r, NULL);
  const double value = r.run.status == TT_RUN_OPTIMIZED ? r.optimum.exact.energy_to_failure_J : (double)NAN;
  *cells = r.optimum.chain.cells;
  *bracketed = r.profile_bracketed;
  tt_optimize_result_release(&r);
  tt_problem_destroy(p);
  return value;
}

static void test_bracket(void) {
  size_t c_all, c_low, c_high;
  int b_all, b_low, b_high;
  const double all = kite_many_cells(20, 6000, &c_all, &b_all);
  const double low = kite_many_cells(20, 4000, &c_low, &b_low);
  const double high = kite_many_cells(4001, 6000, &c_high, &b_high);
  const double best = low >= high ? low : high;
  const size_t best_cells = low >= high ? c_low : c_high;
  check_true(b_all && !b_low && !b_high, "5981 counts are bracketed, 3981 and 2000 scanned whole");
  check_true(c_all == best_cells && fabs(all - best) <= 1e-9 * best,
             "the bracket over 20-6000 cells finds the best count of the two whole scans (20-4000 "
             "and 4001-6000): %zu cells, %.10g J; whole scans %zu cells, %.10g J",
             c_all, all, best_cells, best);
}

/* ---- a design exactly at its limits ------------------------------------------------ */

static void test_at_limits(void) {
  /* the only design in the box: its length is printed to 15 digits as both
   * length_min and length_max, so rounding puts it a hair past one of them;
   * its elongation at failure and mass likewise become elongation_max and
   * mass_max */
  const size_t cells = 100;
  double lp = 4.7, length = 0;
  for (int k = 0; k < 1000; ++k, lp += 1e-3) {
    length = (double)cells * lp + (double)(cells + 1) * 0.1;
    char text[64];
    snprintf(text, sizeof text, "%.15g", length);
    if (strtod(text, NULL) != length) break;
  }
  char text[4096], probe[2048];
#define AT_LIMITS_HEAD                                                           \
      "name: at-limits\n"                                                         \
      "materials:\n  uhmwpe: {modulus: 1.1e11, strength: 3.0e9, density: 975}\n"   \
      "system: {airborne_mass: 60, station_mass: 20000, airborne_force: 30000}\n" \
      "tether:\n  cells: 100\n"                                                   \
      "  primary: {material: uhmwpe, area: 1.5e-5, length: %.17g}\n"               \
      "  secondary: {material: uhmwpe, area: 2.0e-5, length: %.17g}\n"             \
      "  connector: {material: uhmwpe, area: 3.5e-5, length: 0.1}\n"
  snprintf(probe, sizeof probe, AT_LIMITS_HEAD, lp, lp * 1.08);
  tt_problem *p = load_problem_text(probe, NULL);
  if (p == NULL) return;
  tt_design_metrics m;
  tt_design_evaluate_exact(p, &p->chain, &m);
  tt_problem_destroy(p);
  for (int tolerance = 0; tolerance < 2; ++tolerance) {
    int w = snprintf(text, sizeof text, AT_LIMITS_HEAD, lp, lp * 1.08);
    snprintf(text + w, sizeof text - (size_t)w,
             "design:\n  objective: energy_to_failure\n  variables:\n"
             "    primary.length: {min: %.17g, max: %.17g}\n"
             "  constraints: {length_min: %.15g, length_max: %.15g, elongation_max: %.12g, "
             "mass_max: %.12g}\n"
             "  optimizer: {feasibility_tolerance: %s}\n",
             lp, lp, length, length, m.elongation_at_failure_m, m.mass_kg,
             tolerance ? "1.0e-9" : "0");
    tt_study st;
    p = load_problem_text(text, &st);
    if (p == NULL) return;
    tt_optimize_result r;
    tt_optimize_run(p, &st.design, &no_lumped, &r, NULL);
    const double g_min = tt_design_constraint(&st.design, TT_CON_LENGTH_MIN, &r.optimum.exact);
    const double g_max = tt_design_constraint(&st.design, TT_CON_LENGTH_MAX, &r.optimum.exact);
    if (tolerance) {
      check_true(r.run.status == TT_RUN_OPTIMIZED && fmax(g_min, g_max) > 0,
                 "a design at its limits (length_min and length_max %.17g, past one by %.3g) is "
                 "%s with the default feasibility tolerance",
                 length, fmax(g_min, g_max), tt_run_status_name(r.run.status));
    } else {
      check_true(r.run.status == TT_RUN_INFEASIBLE,
                 "the same design with feasibility_tolerance 0 is %s (the tolerance is what "
                 "accepts it)", tt_run_status_name(r.run.status));
    }
    tt_optimize_result_release(&r);
    tt_problem_destroy(p);
  }
}

/* ---- an infeasible problem says what would make it feasible ------------------------ */

static int optimized_at_mass(const tt_problem *problem, const tt_design_spec *base,
                             double mass_max, double *found) {
  tt_design_spec spec = *base;
  spec.limit[TT_CON_MASS_MAX] = mass_max;
  tt_optimize_result r;
  tt_optimize_run(problem, &spec, &no_lumped, &r, NULL);
  const int ok = r.run.status == TT_RUN_OPTIMIZED;
  if (found != NULL) *found = r.optimum.exact.mass_kg;
  tt_optimize_result_release(&r);
  return ok;
}

static void test_infeasible(void) {
  tt_diag diag;
  tt_diag_init(&diag);
  tt_problem *p = NULL;
  tt_study study;
  if (tt_problem_load("../tests/data/kite-massless.yaml", &p, &study, &diag) != TT_OK) {
    check_true(0, "kite-100kw loads: %s", diag.message);
    return;
  }
  study.design.limit[TT_CON_MASS_MAX] = 12.0;
  tt_optimize_result r;
  tt_optimize_run(p, &study.design, &no_lumped, &r, NULL);
  check_true(r.run.status == TT_RUN_INFEASIBLE && r.violated[TT_CON_MASS_MAX],
             "kite with mass_max 12 kg: %s, mass_max violated", tt_run_status_name(r.run.status));
  const tt_relaxation *x = NULL;
  for (size_t i = 0; i < r.relaxation_count; ++i) {
    if (r.relaxations[i].constraint == TT_CON_MASS_MAX) x = &r.relaxations[i];
  }
  if (check_true(x != NULL && x->feasible, "the job relaxes mass_max and finds a feasible design")) {
    int conflicts = 0;
    for (int c = 0; c < TT_CON_COUNT; ++c) conflicts += x->conflicts[c];
    check_true(conflicts > 0 && x->conflicts[TT_CON_WORKING_LOAD],
               "the conflicting constraints are named (%d, working_load among them)", conflicts);
    const double lightest = x->best_value;
    double found = NAN;
    const int feasible = optimized_at_mass(p, &study.design, lightest * (1 + 1e-6), &found);
    check_true(feasible && found <= lightest * (1 + 1e-6) * (1 + 1e-9),
               "at the lightest feasible mass %.10g kg (+1e-6) the job is feasible (%.10g kg)",
               lightest, found);
    check_true(!optimized_at_mass(p, &study.design, lightest * 0.99, NULL),
               "at 1 %% less (%.10g kg) it is not", lightest * 0.99);
  }
  tt_optimize_result_release(&r);
  tt_problem_destroy(p);
}

int main(void) {
  int count = 24;
  const char *env = getenv("TETHER_TEST_PROBLEMS");
  if (env != NULL) count = atoi(env);
  test_at_limits();
  test_infeasible();
  if (getenv("TETHER_TEST_NO_BRACKET") == NULL) test_bracket();
  test_generated(count);
  return check_report();
}
