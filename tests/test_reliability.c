/* test_reliability.c: Monte Carlo under Weibull strength scatter.
 *
 * - against an independent Monte Carlo written here (its own random
 *   numbers, its own inverse-CDF draws and its own walk of the break order
 *   by reference_chain.h): the mean, median and 5 % quantile of the energy
 *   to failure agree within their confidence intervals, on 6 designs from
 *   progression that stops early to full progression;
 * - the closed-form first_break_probability against 10^6 sampled weakest
 *   primaries of 20 cells (within its Wilson interval), and against the
 *   Weibull formula by hand for one cell;
 * - modulus 1000 on a short chain: the mean and median of every quantity
 *   equal the deterministic one to 1e-3 (the 5 % quantile to 5e-3: one
 *   element's 5 % quantile lies 3e-3 below its mean at that modulus);
 * - one cell with a nearly deterministic secondary: the energy to failure
 *   is a Pp^2 + b, whose distribution is the Weibull law's in closed form
 *   (Kolmogorov-Smirnov distance below its 1 % critical value);
 * - the same seed gives the same numbers bit for bit on 1 and 2 threads. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "splitmix.h"
#include "problem_text.h"
#include "model.h"
#include "path.h"
#include "problem.h"
#include "reference_chain.h"
#include "reliability.h"
#include "study.h"

/* ---- the test's own random numbers and walk ------------------------------------- */

static uint64_t state;

static double uniform01(void) { return splitmix_uniform01(&state); }

/* A Weibull draw of mean `mean` and shape m by its inverse CDF. */
static double weibull(double mean, double m) {
  const double lambda = mean / tgamma(1.0 + 1.0 / m);
  return lambda * pow(-log(uniform01()), 1.0 / m);
}

/* The energy to failure of one set of strengths, by the break order of
 * reference_chain.h and the stage compliances written out here. */
static double walk_energy(const tt_chain *c, const double *primary, const double *secondary,
                          double connector) {
  const size_t n = c->cells;
  int *broken = calloc(n, sizeof *broken);
  const double cp = c->primary.length_m / c->primary.axial_rigidity_N;
  const double cs = c->secondary.length_m / c->secondary.axial_rigidity_N;
  const double cc = c->has_connector ? (double)(n + 1) * c->connector.length_m /
                                           c->connector.axial_rigidity_N
                                     : 0.0;
  const double slack = c->secondary.length_m - c->primary.length_m;
  double work = 0, d = 0;
  for (size_t b = 0;; ++b) {
    const double compliance = (double)(n - b) * cp + (double)b * cs + cc;
    const double force = fmax(0.0, (d - (double)b * slack) / compliance);
    size_t next;
    int final;
    const double threshold = reference_threshold(n, primary, secondary, broken,
                                                 c->has_connector ? connector : HUGE_VAL, &next,
                                                 &final);
    if (force < threshold) {
      work += 0.5 * (threshold * threshold - force * force) * compliance;
      d = (double)b * slack + threshold * compliance;
    }
    if (final || next == n) break;
    broken[next] = 1;
  }
  free(broken);
  return work;
}

static int compare(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* ---- problems ------------------------------------------------------------------------- */


static tt_problem *design_with_force(size_t cells, double strength_ratio, double modulus,
                                     int connector, size_t samples, double force,
                                     tt_study *study) {
  char text[2048];
  snprintf(text, sizeof text,
           "name: reliability-test\n"
           "system: {airborne_mass: 60, station_mass: 20000, airborne_force: %.6g, "
           "snap_velocity: 30}\n"
           "tether:\n  cells: %zu\n"
           "  primary: {axial_rigidity: 1.6e6, breaking_load: 45000, length: 4.0}\n"
           "  secondary: {axial_rigidity: 2.0e6, breaking_load: %.6g, length: 4.6}\n"
           "%s"
           "reliability: {weibull_modulus: %.6g, samples: %zu, seed: 11}\n",
           force, cells, 45000 * strength_ratio,
           connector ? "  connector: {axial_rigidity: 4.0e6, breaking_load: 140000, length: 0.1}\n"
                     : "",
           modulus, samples);
  return load_problem_text(text, study);
}

static tt_problem *design(size_t cells, double strength_ratio, double modulus, int connector,
                          size_t samples, tt_study *study) {
  return design_with_force(cells, strength_ratio, modulus, connector, samples, 20000, study);
}

/* ---- the checks ------------------------------------------------------------------------- */

static void test_against_independent(void) {
  static const struct {
    size_t cells;
    double ratio, modulus;
    int connector;
  } cases[] = {{20, 1.05, 8, 0}, {40, 1.15, 12, 1}, {100, 1.3, 20, 1},
               {60, 2.0, 30, 0}, {15, 3.0, 10, 1}, {200, 1.6, 25, 0}};
  const size_t samples = 4000;
  for (size_t c = 0; c < sizeof cases / sizeof *cases; ++c) {
    tt_study study;
    tt_problem *p = design(cases[c].cells, cases[c].ratio, cases[c].modulus, cases[c].connector,
                           samples, &study);
    if (p == NULL) continue;
    tt_reliability_options options = {.threads = 2};
    tt_reliability_result r;
    tt_diag diag;
    tt_diag_init(&diag);
    check_true(tt_reliability_run(p, &study, &options, &r, &diag) == TT_OK, "case %zu runs", c);
    /* the independent Monte Carlo */
    state = 1000 + c;
    const size_t n = p->chain.cells;
    double *primary = malloc(n * sizeof *primary), *secondary = malloc(n * sizeof *secondary);
    double *energy = malloc(samples * sizeof *energy);
    double sum = 0, sum2 = 0;
    const double m = cases[c].modulus;
    for (size_t k = 0; k < samples; ++k) {
      for (size_t i = 0; i < n; ++i) {
        primary[i] = weibull(p->chain.primary.breaking_load_N, m);
        secondary[i] = weibull(p->chain.secondary.breaking_load_N, m);
      }
      double connector = HUGE_VAL;
      if (p->chain.has_connector) {
        for (size_t i = 0; i <= n; ++i) connector = fmin(connector, weibull(p->chain.connector.breaking_load_N, m));
      }
      energy[k] = walk_energy(&p->chain, primary, secondary, connector);
      sum += energy[k];
      sum2 += energy[k] * energy[k];
    }
    qsort(energy, samples, sizeof *energy, compare);
    const double mean = sum / (double)samples;
    const double sd = sqrt(fmax(0.0, sum2 / (double)samples - mean * mean));
    /* the difference of two independent means: within 3 standard errors */
    const double se = sd * sqrt(2.0 / (double)samples);
    check_true(fabs(r.energy_to_failure.mean - mean) <= 3 * se,
               "case %zu (%zu cells, Ps/Pp %.2f, m %.0f%s): mean energy %.6g J, independent %.6g J "
               "(difference %.3g standard errors; full progression %.3f)",
               c, n, cases[c].ratio, m, cases[c].connector ? ", connectors" : "",
               r.energy_to_failure.mean, mean, fabs(r.energy_to_failure.mean - mean) / se,
               r.full_progression.value);
    /* quantiles: the independent estimate lies within the tool's 95 %
     * interval widened by its own half-width (two samples) */
    const double q05 = energy[(size_t)ceil(0.05 * (double)samples) - 1];
    const double q50 = energy[(size_t)ceil(0.5 * (double)samples) - 1];
    const tt_distribution *d = &r.energy_to_failure;
    const double width = d->quantile_high - d->quantile_low;
    check_true(q05 >= d->quantile_low - width && q05 <= d->quantile_high + width,
               "case %zu: 5 %% quantile %.6g J in [%.6g, %.6g], independent %.6g J", c, d->quantile,
               d->quantile_low, d->quantile_high, q05);
    check_true(fabs(d->median - q50) <= 3.5 * 1.2533 * sd / sqrt((double)samples) + 1e-9 * q50,
               "case %zu: median %.6g J, independent %.6g J", c, d->median, q50);
    free(primary);
    free(secondary);
    free(energy);
    tt_reliability_result_release(&r);
    tt_problem_destroy(p);
  }
}

static void test_first_break_probability(void) {
  /* one cell, by hand: 1 - exp(-(x / lambda)^m) */
  const double mean = 45000, m = 12, x = 36000;
  const double lambda = mean / tgamma(1 + 1 / m);
  check_close("one cell: weakest below 36 kN by the Weibull formula",
              tt_weakest_below(x, mean, m, 1), 1 - exp(-pow(x / lambda, m)), 1e-12, 0);
  /* 20 cells against 10^6 sampled weakest primaries */
  state = 77;
  const size_t trials = 1000000, cells = 20;
  size_t below = 0;
  for (size_t t = 0; t < trials; ++t) {
    double weakest = HUGE_VAL;
    for (size_t i = 0; i < cells; ++i) weakest = fmin(weakest, weibull(mean, m));
    below += weakest < x;
  }
  const tt_probability sampled = tt_wilson(below, trials);
  const double closed = tt_weakest_below(x, mean, m, (double)cells);
  check_true(closed >= sampled.low && closed <= sampled.high,
             "20 cells: closed form %.6g within the sampled interval [%.6g, %.6g]", closed,
             sampled.low, sampled.high);
  /* tiny probabilities stay accurate: 1e-12 of one element */
  const double tiny = lambda * pow(1e-12, 1 / m);
  check_close("a probability of 1e-12 in closed form", tt_weakest_below(tiny, mean, m, 1), 1e-12,
              1e-9, 0);
}

/* Modulus 1000: an element's load scatters by about 1.3e-3 of its mean, and
 * the weakest of n lies about (ln n + 0.58) / 1000 below it, the 5 %
 * quantile of one element 3e-3 below.  So on a short chain the means and
 * medians equal the deterministic values to 1e-3, the 5 % quantile to
 * 5e-3. */
static void test_deterministic_limit(void) {
  tt_study study;
  /* no traction: the critical velocity's energy barrier is the whole W, not
   * a near-cancelling W - Feff d */
  tt_problem *p = design_with_force(2, 1.4, 1000, 1, 2000, 0, &study);
  if (p == NULL) return;
  tt_reliability_options options = {.threads = 1};
  tt_reliability_result r;
  tt_reliability_run(p, &study, &options, &r, NULL);
  tt_capacity cap;
  tt_chain_capacity(&p->chain, NULL, &cap);
  tt_model exact;
  double critical = 0;
  const double mu = tt_system_reduced_mass(&p->system), feff = tt_system_effective_force(&p->system);
  tt_model_prepare(&exact, tt_model_find("exact"), &p->chain, NULL, 2, NULL, NULL);
  tt_model_critical_velocity(&exact, mu, feff, &critical);
  tt_model_release(&exact);
  const struct {
    const char *name;
    const tt_distribution *d;
    double deterministic;
  } q[] = {{"energy to failure", &r.energy_to_failure, cap.energy_to_failure_J},
           {"elongation at failure", &r.elongation_at_failure, cap.elongation_at_failure_m},
           {"first break force", &r.first_break_force, cap.first_break_force_N},
           {"critical velocity", &r.critical_velocity, critical}};
  for (int k = 0; k < 4; ++k) {
    char label[128];
    snprintf(label, sizeof label, "modulus 1000, 2 cells: mean %s = the deterministic one", q[k].name);
    check_close(label, q[k].d->mean, q[k].deterministic, 1e-3, 0);
    snprintf(label, sizeof label, "modulus 1000, 2 cells: median %s", q[k].name);
    check_close(label, q[k].d->median, q[k].deterministic, 1e-3, 0);
    snprintf(label, sizeof label, "modulus 1000, 2 cells: 5 %% quantile of the %s", q[k].name);
    check_close(label, q[k].d->quantile, q[k].deterministic, 5e-3, 0);
  }
  tt_reliability_result_release(&r);
  tt_problem_destroy(p);
}

static void test_one_cell(void) {
  char text[1024];
  snprintf(text, sizeof text,
           "name: one-cell\nsystem: {airborne_mass: 10, station_mass: .inf}\n"
           "tether:\n  cells: 1\n"
           "  primary: {axial_rigidity: 1.0e5, breaking_load: 1000, length: 1.0}\n"
           "  secondary: {axial_rigidity: 2.0e5, breaking_load: 3000, length: 1.1}\n"
           "reliability: {weibull_modulus: {primary: 8, secondary: 1000, connector: 1000}, "
           "samples: 20000, seed: 5}\n");
  tt_study study;
  tt_problem *p = load_problem_text(text, &study);
  if (p == NULL) return;
  tt_reliability_options options = {.threads = 2};
  tt_reliability_result r;
  tt_reliability_run(p, &study, &options, &r, NULL);
  /* W = Pp^2 cp / 2 + Ps^2 cs / 2 with Ps (nearly) fixed: W <= w exactly when
   * Pp <= sqrt(2 (w - Ps^2 cs / 2) / cp) */
  const double cp = 1.0 / 1.0e5, cs = 1.1 / 2.0e5;
  const size_t n = r.samples;
  double *w = malloc(n * sizeof *w);
  for (size_t k = 0; k < n; ++k) w[k] = r.realisations[k].energy_to_failure_J;
  qsort(w, n, sizeof *w, compare);
  const double lambda = 1000 / tgamma(1 + 1.0 / 8);
  double ks = 0;
  const double fixed = 0.5 * 3000 * 3000 * cs;
  for (size_t k = 0; k < n; ++k) {
    const double pp = sqrt(fmax(0.0, 2 * (w[k] - fixed) / cp));
    const double cdf = 1 - exp(-pow(pp / lambda, 8));
    ks = fmax(ks, fmax(fabs(cdf - (double)(k + 1) / (double)n), fabs(cdf - (double)k / (double)n)));
  }
  check_true(ks < 1.63 / sqrt((double)n),
             "one cell: the energy's distribution is the Weibull law's (KS distance %.4g, 1 %% "
             "critical %.4g)", ks, 1.63 / sqrt((double)n));
  free(w);
  tt_reliability_result_release(&r);
  tt_problem_destroy(p);
}

static void test_reproducible(void) {
  tt_study study;
  tt_problem *p = design(120, 1.3, 15, 1, 3000, &study);
  if (p == NULL) return;
  tt_reliability_options one = {.threads = 1}, two = {.threads = 2};
  tt_reliability_result a, b;
  tt_reliability_run(p, &study, &one, &a, NULL);
  tt_reliability_run(p, &study, &two, &b, NULL);
  check_true(a.samples == b.samples &&
                 memcmp(a.realisations, b.realisations, a.samples * sizeof *a.realisations) == 0 &&
                 memcmp(&a.energy_to_failure, &b.energy_to_failure, sizeof a.energy_to_failure) == 0,
             "1 and 2 threads give the same %zu realisations bit for bit", a.samples);
  tt_reliability_result_release(&a);
  tt_reliability_result_release(&b);
  tt_problem_destroy(p);
}

int main(void) {
  test_first_break_probability();
  test_deterministic_limit();
  test_one_cell();
  test_reproducible();
  test_against_independent();
  return check_report();
}
