/* test_design_reliability.c: designs for reliability (MODEL.md section 11).
 *
 * - a common sample (sampling.h) gives, for every design, the numbers of
 *   the same realisations drawn one by one (the ones `tether reliability`
 *   draws), bit for bit, on 1 and 2 threads, with and without connectors
 *   and the size effect;
 * - first_break_probability of a design against the Weibull law by hand,
 *   1 - (1 - F)^n with F = 1 - exp(-(L / lambda)^m);
 * - the reliability optimum of generated problems (other materials,
 *   masses, moduli, bounds) that no bundled file resembles:
 *     the re-check on the section's independent realisations completes and
 *     meets every constraint; the search's quantile (on its own polish
 *     sample) and the re-check's, two independent estimates, differ by
 *     less than the 95 % interval of a difference, sqrt(h_search^2 +
 *     h_recheck^2) from the half-widths; the deterministic optimum of the
 *     same problem has a lower quantile (the ratio is printed); another
 *     start and optimizer seed give the same optimum within the
 *     interval's half-width; and no design of an independent random
 *     search (the test's own random numbers, mostly within 1 % of the
 *     optimum, each assessed on the full sample) is feasible with a
 *     higher quantile than the optimum's by more than 1 %. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "splitmix.h"
#include "problem_text.h"
#include "design.h"
#include "optimize.h"
#include "problem.h"
#include "reliability.h"
#include "sampling.h"
#include "strength.h"
#include "study.h"

/* ---- the test's own random numbers ---------------------------------------------- */

static uint64_t state = 0x1234567ULL;

static double uniform01(void) { return splitmix_uniform01(&state); }

/* ---- problems -------------------------------------------------------------------------- */

typedef struct {
  const char *name, *material, *system;
  double area_min, area_max, length_min, length_max, mass_max, working_load;
  int cells_min, cells_max;
  double modulus;
  const char *extra;  /* more constraints */
} variant;

static const variant variants[] = {
    /* a 25 kg drone on an aramid tether, glass-fibre-like scatter */
    {"aramid-drone", "{modulus: 7.0e10, strength: 2.4e9, density: 1440}",
     "{airborne_mass: 25, station_mass: 800, airborne_force: 3000, station_force: 1500, "
     "snap_velocity: 40}",
     2.0e-6, 2.0e-5, 140, 160, 2.5, 3000, 3, 40, 12, ""},
    /* a 150 kg rigid wing on UHMWPE, rope-like scatter, with an arrest
     * requirement */
    {"uhmwpe-wing", "{modulus: 1.1e11, strength: 3.0e9, density: 975}",
     "{airborne_mass: 150, station_mass: 9000, airborne_force: 20000, snap_velocity: 30}",
     5.0e-6, 6.0e-5, 300, 330, 15, 20000, 5, 60, 25, "    arrest_probability_min: 0.99\n"},
};

static tt_problem *make_problem(const variant *v, const char *objective, int start_cells,
                                int seed, tt_study *study) {
  char text[4096];
  snprintf(text, sizeof text,
           "name: %s\n"
           "materials: {fibre: %s}\n"
           "system: %s\n"
           "tether:\n  cells: %d\n"
           "  primary: {material: fibre, area: %.6g, length: %.6g}\n"
           "  secondary: {material: fibre, area: %.6g, length: %.6g}\n"
           "  connector: {material: fibre, area: %.6g, length: 0.05}\n"
           "design:\n"
           "  objective: %s\n"
           "  variables:\n"
           "    cells: {min: %d, max: %d}\n"
           "    primary.length: {min: 1.0, max: 60}\n"
           "    primary.area: {min: %.6g, max: %.6g}\n"
           "    secondary.area: {min: %.6g, max: %.6g}\n"
           "    slack_ratio: {min: 0.01, max: 0.4}\n"
           "  constraints:\n"
           "    mass_max: %.6g\n    length_min: %.6g\n    length_max: %.6g\n"
           "    working_load: %.6g\n    safety_factor: 1.5\n%s"
           "  optimizer: {max_evaluations: 4000, seed: %d}\n"
           "reliability: {weibull_modulus: %.6g, samples: 2000, seed: 3}\n",
           v->name, v->material, v->system, start_cells, v->area_max * 0.5,
           v->length_min / start_cells, v->area_max * 0.6, v->length_min / start_cells * 1.1,
           v->area_max * 1.5, objective, v->cells_min, v->cells_max, v->area_min, v->area_max,
           v->area_min, v->area_max * 1.5, v->mass_max, v->length_min, v->length_max,
           v->working_load, v->extra, seed, v->modulus);
  return load_problem_text(text, study);
}

/* ---- the common sample against the realisations one by one ------------------------------ */

static void test_common_sample(void) {
  tt_study st;
  tt_problem *p = make_problem(&variants[0], "energy_quantile", 17, 1, &st);
  if (p == NULL) return;
  for (int c = 0; c < 3; ++c) {
    tt_reliability_spec spec = st.reliability;
    tt_chain chain = p->chain;
    if (c == 1) chain.has_connector = 0;
    if (c == 2) {
      spec.reference_length_m = 2.0;
      spec.modulus[0] = 9;
      spec.modulus[1] = 15;
      spec.modulus[2] = 30;
    }
    tt_sample_set set;
    const size_t samples = 500;
    check_true(tt_sample_set_create(&set, chain.cells, samples, &spec, 99) == TT_OK,
               "a common sample of %zu realisations", samples);
    double *scratch = malloc(4 * samples * sizeof *scratch);
    tt_sample_summary one, two, stream;
    tt_sample_set_evaluate(&set, &chain, &p->system, &spec, 1, scratch, scratch + samples, &one);
    tt_sample_set_evaluate(&set, &chain, &p->system, &spec, 2, scratch + 2 * samples,
                           scratch + 3 * samples, &two);
    tt_sample_stream_evaluate(&chain, &p->system, &spec, 99, samples, 2, &stream);
    check_true(one.energy_quantile_J == stream.energy_quantile_J &&
                   one.critical_velocity_quantile_mps == stream.critical_velocity_quantile_mps &&
                   one.arrested == stream.arrested,
               "case %d: the common sample's quantiles and arrests equal the realisations drawn "
               "one by one, bit for bit (%.17g J, %.17g m/s, %zu arrested)",
               c, one.energy_quantile_J, one.critical_velocity_quantile_mps, one.arrested);
    check_true(memcmp(scratch, scratch + 2 * samples, 2 * samples * sizeof *scratch) == 0 &&
                   one.arrested == two.arrested,
               "case %d: every realisation's energy and critical velocity is the same on 1 and 2 "
               "threads", c);
    /* and each one is tt_sample_realise() of its index */
    int same = 1;
    for (size_t k = 0; k < samples; k += 97) {
      tt_realisation r;
      tt_sample_realise(&chain, &p->system, &spec, 99, k, &r);
      int found = 0;
      for (size_t i = 0; i < samples; ++i) found |= scratch[i] == r.energy_to_failure_J;
      same &= found;
    }
    check_true(same, "case %d: realisation k of the set is realisation k drawn alone", c);
    free(scratch);
    tt_sample_set_release(&set);
  }
  tt_problem_destroy(p);
}

/* ---- first_break_probability ----------------------------------------------------------- */

static void test_first_break_closed_form(void) {
  tt_study st;
  tt_problem *p = make_problem(&variants[1], "energy_quantile", 20, 1, &st);
  if (p == NULL) return;
  const tt_design_spec *spec = &st.design;
  tt_design_metrics m;
  memset(&m, 0, sizeof m);
  for (double n = 1; n <= 1000; n *= 10) {
    tt_design_reliability_closed_form(spec, &p->chain, n, &m);
    const double m_w = st.reliability.modulus[0];
    const double lambda = p->chain.primary.breaking_load_N / tgamma(1 + 1 / m_w);
    const double f = -expm1(-pow(spec->limit[TT_CON_WORKING_LOAD] / lambda, m_w));
    check_close("first_break_probability = 1 - (1 - F)^n", m.first_break_probability,
                -expm1(n * log1p(-f)), 1e-10, 1e-300);
  }
  tt_problem_destroy(p);
}

/* ---- the reliability optimum ----------------------------------------------------------------- */

static double quantile_of(const tt_problem *p, const tt_study *st, const tt_chain *chain) {
  tt_problem copy = *p;
  copy.chain = *chain;
  tt_reliability_result r;
  tt_reliability_options o = {.threads = 2};
  tt_reliability_run(&copy, st, &o, &r, NULL);
  const double q = r.energy_to_failure.quantile;
  tt_reliability_result_release(&r);
  return q;
}

/* Random designs, each assessed on the full sample: the best feasible
 * energy quantile, and how many were feasible.  A third are drawn from
 * the whole box, the others near the optimum x0 (within 1 % of every
 * range, cells within 1 of its count). */
static double random_search(const tt_problem *p, const tt_study *st, const double *x0, int count,
                            int *feasible) {
  const tt_design_spec *spec = &st->design;
  double best = -HUGE_VAL;
  *feasible = 0;
  for (int k = 0; k < count; ++k) {
    double x[TT_VAR_COUNT];
    for (size_t v = 0; v < spec->variable_count; ++v) {
      const tt_variable *var = &spec->variables[v];
      const double span = var->max - var->min;
      if (k % 3 == 0) {
        x[v] = var->min + uniform01() * span;
      } else if (var->kind == TT_VAR_CELLS) {
        x[v] = x0[v] + floor(3 * uniform01()) - 1;
      } else {
        x[v] = x0[v] + (uniform01() - 0.5) * 0.02 * span;
      }
      if (x[v] < var->min) x[v] = var->min;
      if (x[v] > var->max) x[v] = var->max;
      if (var->kind == TT_VAR_CELLS) x[v] = floor(x[v] + 0.5);
    }
    tt_design_point point;
    tt_design_point_assess(p, spec, x, &point);
    if (tt_design_point_feasible(&point)) {
      *feasible += 1;
      if (point.exact.energy_quantile_J > best) best = point.exact.energy_quantile_J;
    }
  }
  return best;
}

/* The random search's size: 600, or TETHER_TEST_RANDOM_DESIGNS (the
 * sanitizer build runs 150, each run being ten times slower there). */
static int random_designs(void) {
  const char *env = getenv("TETHER_TEST_RANDOM_DESIGNS");
  const int n = env != NULL ? atoi(env) : 600;
  return n >= 60 ? n : 600;
}

static void test_optimum(const variant *v) {
  tt_study st, st2, det;
  tt_problem *p = make_problem(v, "energy_quantile", 10, 1, &st);
  tt_problem *p2 = make_problem(v, "energy_quantile", v->cells_max - 1, 7, &st2);
  tt_problem *pd = make_problem(v, "energy_to_failure", 10, 1, &det);
  if (p == NULL || p2 == NULL || pd == NULL) return;
  tt_optimize_options options = {NULL, NULL, NULL, 1.0, 2, 1, NULL};
  tt_optimize_result r, r2, rd;
  tt_optimize_run(p, &st.design, &options, &r, NULL);
  tt_optimize_run(p2, &st2.design, &options, &r2, NULL);
  tt_optimize_run(pd, &det.design, &options, &rd, NULL);
  const tt_sampling_check *c = &r.sampling;
  check_true(r.run.status == TT_RUN_OPTIMIZED && c->run && c->recheck_ok && c->passed,
             "%s: optimized (%s), re-checked on %zu realisations, every constraint met by the "
             "re-check", v->name, tt_run_status_name(r.run.status), c->recheck.samples);
  const double search = c->search.energy_quantile_J, recheck = r.optimum.exact.energy_quantile_J;
  const tt_distribution *d = &c->recheck.energy_to_failure;
  /* two independent estimates: their difference within its 95 % interval */
  const double hs = 0.5 * (c->search_high - c->search_low);
  const double hr = 0.5 * (d->quantile_high - d->quantile_low);
  check_true(fabs(search - recheck) <= sqrt(hs * hs + hr * hr) && c->objective_agrees &&
                 c->search_low <= search && search <= c->search_high,
             "%s: the search's 5 %% quantile %.6g J [%.6g, %.6g] and the re-check's %.6g J "
             "[%.6g, %.6g] agree within the interval of their difference (%.3g J)",
             v->name, search, c->search_low, c->search_high, recheck, d->quantile_low,
             d->quantile_high, sqrt(hs * hs + hr * hr));
  check_true(recheck == quantile_of(p, &st, &r.optimum.chain),
             "%s: the re-check is what `tether reliability` gives for the optimum", v->name);
  const double deterministic = quantile_of(pd, &det, &rd.optimum.chain);
  check_true(recheck > deterministic,
             "%s: the reliability optimum's 5 %% quantile %.6g J beats the deterministic "
             "optimum's %.6g J: ratio %.3f (%zu against %zu cells)",
             v->name, recheck, deterministic, recheck / deterministic, r.optimum.chain.cells,
             rd.optimum.chain.cells);
  const double half = 0.5 * (d->quantile_high - d->quantile_low);
  check_true(fabs(r2.optimum.exact.energy_quantile_J - recheck) <= half,
             "%s: another start (%d cells) and seed give %.6g J against %.6g J (within the "
             "interval's half-width %.3g J)",
             v->name, v->cells_max - 1, r2.optimum.exact.energy_quantile_J, recheck, half);
  int feasible = 0;
  const int designs = random_designs();
  const double random = random_search(p, &st, r.optimum.x, designs, &feasible);
  check_true(feasible >= designs / 60 && random <= recheck * 1.01,
             "%s: the best of %d feasible random designs (of %d, most near the optimum), %.6g J, "
             "is no better than the optimum's %.6g J", v->name, feasible, designs, random, recheck);
  tt_optimize_result_release(&r);
  tt_optimize_result_release(&r2);
  tt_optimize_result_release(&rd);
  tt_problem_destroy(p);
  tt_problem_destroy(p2);
  tt_problem_destroy(pd);
}

int main(void) {
  test_common_sample();
  test_first_break_closed_form();
  for (size_t k = 0; k < sizeof variants / sizeof *variants; ++k) test_optimum(&variants[k]);
  return check_report();
}
