/* test_approx.c: the approximate three-stage model.
 *
 * - digamma (special.h) against GSL's gsl_sf_psi, and its differences
 *   against direct sums;
 * - the closed-form law (real n) against the law from a walk of the exact
 *   path at integer n, and both against the exact energy to failure and
 *   elongation at failure (equal by construction, to 1e-9);
 * - n = 1: no zig-zag to replace, so the approximate response equals the
 *   exact one;
 * - continuity of the summary in n and in every continuous input;
 * - the closed-form dynamics against GSL odeiv2 integrating the same
 *   three-stage law, and the energy balance at sampled instants;
 * - the accuracy targets against the exact model on generated taut
 *   designs of slack ratio up to 10 % and Feff up to Pp / 1.5 (the regime
 *   the optimizer's constraints keep designs in; README and the closing
 *   note report where the model does worse). */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_sf_psi.h>
#include <math.h>
#include <stdlib.h>

#include "approx.h"
#include "chain.h"
#include "check.h"
#include "path.h"
#include "model.h"
#include "special.h"


/* The exact model, through the model table (the reference here). */
static void exact_critical(const tt_chain *chain, double mu, double feff, double *out) {
  tt_model model;
  if (tt_model_prepare(&model, tt_model_find("exact"), chain, NULL, (double)chain->cells, NULL, NULL) == TT_OK) {
    tt_model_critical_velocity(&model, mu, feff, out);
  }
  tt_model_release(&model);
}

static void exact_summary(const tt_snap_setup *setup, tt_snap_summary *out) {
  tt_model model;
  if (tt_model_prepare(&model, tt_model_find("exact"), setup->chain, setup->strengths,
                       (double)setup->chain->cells, NULL, NULL) == TT_OK) {
    tt_model_summary(&model, setup, out);
  }
  tt_model_release(&model);
}

static void test_digamma(void) {
  const double xs[] = {1e-3, 0.37, 1.0, 2.385, 9.999, 10.0, 47.5, 1e3, 1e8, 1e15};
  for (size_t i = 0; i < sizeof xs / sizeof xs[0]; ++i) {
    char name[64];
    snprintf(name, sizeof name, "digamma(%g) vs gsl_sf_psi", xs[i]);
    check_close(name, tt_digamma(xs[i]), gsl_sf_psi(xs[i]), 2e-15, 1e-15);
  }
  /* differences against direct sums of 1 / (z + j), including huge z */
  const double zs[] = {0.25, 3.5, 12.0, 2.5e4, 7.0e11};
  const int ns[] = {1, 7, 250};
  for (size_t i = 0; i < sizeof zs / sizeof zs[0]; ++i) {
    for (size_t j = 0; j < 3; ++j) {
      double sum = 0, comp = 0;
      for (int k = ns[j] - 1; k >= 0; --k) {  /* Kahan, small terms first */
        const double y = 1.0 / (zs[i] + k) - comp, t = sum + y;
        comp = (t - sum) - y;
        sum = t;
      }
      char name[80];
      snprintf(name, sizeof name, "psi(%g + %d) - psi(%g) vs direct sum", zs[i], ns[j], zs[i]);
      check_close(name, tt_digamma_difference(zs[i], ns[j]), sum, 1e-14, 0);
    }
  }
  check_true(isnan(tt_digamma(-1.0)) && isnan(tt_digamma_difference(-1, 2)),
             "digamma outside its domain is NaN");
}

static tt_chain make_chain(size_t cells, double ls, double eas, double ps, int connector,
                           double pc) {
  tt_chain chain;
  chain.cells = cells;
  chain.primary = (tt_element){1.0e5, 2000.0, 0.0028, 0.5, 0, 0};
  chain.secondary = (tt_element){eas, ps, 0.0056, ls, 0, 0};
  chain.connector = (tt_element){3.0e5, pc, 0.0083, 0.02, 0, 0};
  chain.has_connector = connector;
  return chain;
}

static void compare_laws(const tt_chain *chain, const char *label) {
  tt_approx_law a, b;
  tt_capacity cap;
  tt_approx_law_uniform(chain, (double)chain->cells, &a);
  tt_approx_law_from_path(chain, NULL, &b);
  tt_chain_capacity(chain, NULL, &cap);
  char name[160];
  snprintf(name, sizeof name, "%s: W closed form = exact", label);
  check_close(name, a.energy_to_failure_J, cap.energy_to_failure_J, 1e-9, 0);
  snprintf(name, sizeof name, "%s: W path = exact", label);
  check_close(name, b.energy_to_failure_J, cap.energy_to_failure_J, 1e-12, 0);
  snprintf(name, sizeof name, "%s: d3 closed form = exact", label);
  check_close(name, a.failure_elongation_m, cap.elongation_at_failure_m, 1e-9, 0);
  snprintf(name, sizeof name, "%s: d2 closed form = path", label);
  check_close(name, a.yield_end_elongation_m, b.yield_end_elongation_m, 1e-8,
              b.failure_elongation_m);
  snprintf(name, sizeof name, "%s: F2 closed form = path", label);
  check_close(name, a.yield_end_force_N, b.yield_end_force_N, 1e-8, b.failure_force_N);
  snprintf(name, sizeof name, "%s: area under the three stages = W", label);
  check_close(name, tt_approx_work(&a, a.failure_elongation_m), cap.energy_to_failure_J, 1e-9, 0);
  check_true(a.broken_at_failure == (double)cap.broken_primaries && a.has_yield == b.has_yield &&
                 fabs(a.failure_force_N - b.failure_force_N) <= 1e-12 * b.failure_force_N,
             "%s: same failure stage and force", label);
}

static void test_laws(void) {
  const size_t cells[] = {1, 2, 3, 15, 100, 777, 2000};
  /* secondary length, rigidity: taut, slack, mixed; delta = cs - cp of both signs and 0 */
  const double lengths[] = {0.512, 0.525, 0.6, 1.5, 6.0};
  const double rigidities[] = {1.0e5 * 0.512 / 0.5, 2.0e5, 0.7e5};
  for (size_t i = 0; i < sizeof cells / sizeof cells[0]; ++i) {
    for (size_t j = 0; j < 5; ++j) {
      for (size_t k = 0; k < 3; ++k) {
        for (int connector = 0; connector <= 1; ++connector) {
          /* delta = 0 exactly when EAs / ls = EAp / lp */
          const double eas = k == 0 ? 1.0e5 * lengths[j] / 0.5 : rigidities[k];
          tt_chain chain = make_chain(cells[i], lengths[j], eas, 4000, connector, 6000);
          char label[96];
          snprintf(label, sizeof label, "n=%zu ls=%g EAs=%g conn=%d", cells[i], lengths[j], eas,
                   connector);
          compare_laws(&chain, label);
        }
      }
    }
  }
  /* weak elements: connector first, secondary first, a tie */
  tt_chain weak = make_chain(40, 0.525, 2e5, 4000, 1, 1500);
  compare_laws(&weak, "weak connector");
  weak = make_chain(40, 0.525, 2e5, 1900, 1, 6000);
  compare_laws(&weak, "weak secondary");
  weak = make_chain(40, 0.525, 2e5, 2000, 1, 6000);
  compare_laws(&weak, "tie Ps = Pp");
  weak = make_chain(40, 0.7, 2e5, 150, 1, 6000);
  compare_laws(&weak, "secondary breaks at the drop");
}

static int same_summary(const tt_snap_summary *a, const tt_snap_summary *b, double tolerance) {
  const double pairs[][2] = {{a->peak_force_N, b->peak_force_N},
                             {a->max_elongation_m, b->max_elongation_m},
                             {a->end_time_s, b->end_time_s},
                             {a->dissipated_energy_J, b->dissipated_energy_J},
                             {a->release_velocity_mps, b->release_velocity_mps}};
  int ok = a->outcome == b->outcome && a->broken_primaries == b->broken_primaries;
  for (int k = 0; k < 5; ++k) {
    ok &= fabs(pairs[k][0] - pairs[k][1]) <= tolerance * fmax(fabs(pairs[k][1]), 1e-12);
  }
  return ok;
}

static void test_single_cell(void) {
  const double lengths[] = {0.512, 0.6, 2.0};
  const double forces[] = {0, 700};
  const double factors[] = {0.3, 0.8, 0.99, 1.01, 1.7};
  for (int i = 0; i < 3; ++i) {
    for (int f = 0; f < 2; ++f) {
      tt_chain chain = make_chain(1, lengths[i], 2e5, 4000, 1, 6000);
      tt_system system = {10, 500, forces[f], 0, 1, 1, 0, 0, ""};
      tt_approx_law law;
      tt_approx_law_uniform(&chain, 1.0, &law);
      const double mu = tt_system_reduced_mass(&system), feff = tt_system_effective_force(&system);
      double ue, ua;
      exact_critical(&chain, mu, feff, &ue);
      tt_approx_critical_velocity(&law, mu, feff, &ua);
      char name[96];
      snprintf(name, sizeof name, "n=1 ls=%g F1=%g: critical velocity", lengths[i], forces[f]);
      check_close(name, ua, ue, 1e-12, 0);
      for (int k = 0; k < 5; ++k) {
        tt_snap_setup setup;
        tt_snap_summary e, a;
        tt_snap_setup_init(&setup, &chain, NULL, &system, factors[k] * ue, NULL);
        exact_summary(&setup, &e);
        tt_approx_summary(&setup, &law, &a);
        check_true(same_summary(&a, &e, 1e-10),
                   "n=1 ls=%g F1=%g u=%.2f u_c: approx = exact (%s %s, end %.17g / %.17g)",
                   lengths[i], forces[f], factors[k], tt_outcome_str(a.outcome),
                   tt_outcome_str(e.outcome), a.end_time_s, e.end_time_s);
      }
    }
  }
}

static void summary_at(const tt_chain *chain, double cells, const tt_system *system, double u0,
                       tt_snap_summary *s) {
  tt_approx_law law;
  tt_snap_setup setup;
  tt_approx_law_uniform(chain, cells, &law);
  tt_snap_setup_init(&setup, chain, NULL, system, u0, NULL);
  tt_approx_summary(&setup, &law, s);
}

static void test_continuity(void) {
  tt_chain chain = make_chain(100, 0.525, 2e5, 4000, 1, 6000);
  tt_system system = {10, 500, 600, 0, 1, 1, 0, 0, ""};
  const double u0 = 20.0; /* arrested on the yield line */
  tt_snap_summary base, near;
  summary_at(&chain, 100.0, &system, u0, &base);
  check_true(base.outcome == TT_OUTCOME_ARRESTED, "continuity case is arrested");
  /* in n, across an integer and between integers */
  const double ns[] = {100.0 - 1e-7, 100.0 + 1e-7, 100.5};
  for (int i = 0; i < 3; ++i) {
    summary_at(&chain, ns[i], &system, u0, &near);
    const double scale = fabs(ns[i] - 100.0) * 0.05 + 1e-9;
    check_true(fabs(near.max_elongation_m - base.max_elongation_m) <= scale * base.max_elongation_m &&
                   fabs(near.end_time_s - base.end_time_s) <= scale * base.end_time_s &&
                   fabs(near.dissipated_energy_J - base.dissipated_energy_J) <=
                       scale * base.dissipated_energy_J,
               "continuous in n at %.9g (elongation %.17g vs %.17g)", ns[i], near.max_elongation_m,
               base.max_elongation_m);
  }
  /* in each element property, by a relative step of 1e-9 */
  double *fields[] = {&chain.primary.axial_rigidity_N, &chain.primary.breaking_load_N,
                      &chain.primary.length_m, &chain.secondary.axial_rigidity_N,
                      &chain.secondary.breaking_load_N, &chain.secondary.length_m,
                      &chain.connector.axial_rigidity_N, &chain.connector.length_m};
  const char *names[] = {"EAp", "Pp", "lp", "EAs", "Ps", "ls", "EAc", "lc"};
  for (int i = 0; i < 8; ++i) {
    const double saved = *fields[i];
    *fields[i] = saved * (1 + 1e-9);
    summary_at(&chain, 100.0, &system, u0, &near);
    *fields[i] = saved;
    const double change = fmax(fabs(near.max_elongation_m / base.max_elongation_m - 1),
                               fabs(near.end_time_s / base.end_time_s - 1));
    check_true(change < 1e-6, "continuous in %s: relative change %.3g for a 1e-9 step", names[i],
               change);
  }
}

/* ---- the dynamics against numerical integration of the same law ---------- */

typedef struct {
  const tt_approx_law *law;
  double mu, feff;
} law_params;

static int law_rhs(double t, const double y[], double f[], void *params) {
  (void)t;
  const law_params *p = params;
  f[0] = y[1];
  f[1] = (p->feff - tt_approx_force(p->law, y[0])) / p->mu;
  return GSL_SUCCESS;
}

/* Integrates from (0, u0) across the law's kinks (restarting at d1, d2 and
 * the slack edge) until d3 or the stop.  Returns 1 if failed. */
static int integrate_law(const tt_approx_law *law, double mu, double feff, double u0,
                         double *t_end, double *d_end, double *v_end) {
  law_params p = {law, mu, feff};
  gsl_odeiv2_system sys = {law_rhs, NULL, 2, &p};
  const double marks[] = {law->first_break_elongation_m, law->yield_end_elongation_m,
                          law->final_offset_m, law->failure_elongation_m};
  double t = 0, y[2] = {0, u0};
  const double scale = law->failure_elongation_m;
  gsl_odeiv2_step *step = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 2);
  gsl_odeiv2_evolve *evolve = gsl_odeiv2_evolve_alloc(2);
  const double scale_abs[2] = {1e-14 * scale, 1e-14 * u0};
  gsl_odeiv2_control *control = gsl_odeiv2_control_scaled_new(1.0, 1e-13, 1.0, 0.0, scale_abs, 2);
  double h = 1e-6 * sqrt(mu * law->first_compliance_mpN);
  int failed = 0;
  for (int guard = 0; guard < 1000000; ++guard) {
    double target = HUGE_VAL;
    for (int k = 0; k < 4; ++k) {
      if (marks[k] > y[0] * (1 + 1e-15) + 1e-300 && marks[k] < target) target = marks[k];
    }
    const double t0 = t, y0[2] = {y[0], y[1]};
    gsl_odeiv2_evolve_apply(evolve, control, step, &sys, &t, t + 1e3, &h, y);
    const int crossed = y[0] >= target, stopped = y[1] <= 0;
    if (!crossed && !stopped) continue;
    /* bisect on time for the first event in the step */
    double lo = t0, hi = t, ylo[2] = {y0[0], y0[1]};
    for (int it = 0; it < 90 && hi - lo > 1e-16 * hi; ++it) {
      const double tm = 0.5 * (lo + hi);
      double ym[2] = {ylo[0], ylo[1]}, ts = lo, hh = (tm - lo) / 4;
      gsl_odeiv2_evolve_reset(evolve);
      while (ts < tm) gsl_odeiv2_evolve_apply(evolve, control, step, &sys, &ts, tm, &hh, ym);
      if (ym[0] >= target || ym[1] <= 0) {
        hi = tm;
      } else {
        lo = tm;
        ylo[0] = ym[0];
        ylo[1] = ym[1];
      }
    }
    double ts = lo, ym[2] = {ylo[0], ylo[1]}, hh = (hi - lo) / 4;
    gsl_odeiv2_evolve_reset(evolve);
    while (ts < hi) gsl_odeiv2_evolve_apply(evolve, control, step, &sys, &ts, hi, &hh, ym);
    t = hi;
    y[0] = ym[0];
    y[1] = ym[1];
    gsl_odeiv2_evolve_reset(evolve);
    if (ym[1] <= 0 && !(ym[0] >= target)) {
      break; /* arrested */
    }
    y[0] = target; /* on the kink */
    if (target == law->failure_elongation_m) {
      failed = 1;
      break;
    }
  }
  *t_end = t;
  *d_end = y[0];
  *v_end = failed ? y[1] : 0.0;
  gsl_odeiv2_control_free(control);
  gsl_odeiv2_evolve_free(evolve);
  gsl_odeiv2_step_free(step);
  return failed;
}

static void test_dynamics(void) {
  const size_t cells[] = {2, 15, 100, 1000};
  const double lengths[] = {0.525, 0.6, 2.0};
  const double forces[] = {0, 600, 1700};
  const double factors[] = {0.4, 0.9, 1.1, 1.6};
  int cases = 0, yield_arrests = 0, rising_or_falling[2] = {0, 0};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 3; ++j) {
      for (int f = 0; f < 3; ++f) {
        tt_chain chain = make_chain(cells[i], lengths[j], j == 1 ? 0.7e5 : 2e5, 4000, 1, 6000);
        tt_system system = {10, f == 1 ? HUGE_VAL : 500, forces[f], 0, 1, 1, 0, 0, ""};
        tt_approx_law law;
        tt_approx_law_uniform(&chain, (double)cells[i], &law);
        rising_or_falling[law.yield_stiffness_Npm > 0] += 1;
        const double mu = tt_system_reduced_mass(&system), feff = tt_system_effective_force(&system);
        double uc;
        tt_approx_critical_velocity(&law, mu, feff, &uc);
        for (int k = 0; k < 4; ++k) {
          const double u0 = factors[k] * (uc > 0 ? uc : 1.0);
          tt_snap_setup setup;
          tt_snap_summary s;
          tt_snap_setup_init(&setup, &chain, NULL, &system, u0, NULL);
          tt_approx_summary(&setup, &law, &s);
          double t, d, v;
          const int failed = integrate_law(&law, mu, feff, u0, &t, &d, &v);
          char label[128];
          snprintf(label, sizeof label, "approx dynamics n=%zu ls=%g F1=%g u=%.1f u_c", cells[i],
                   lengths[j], forces[f], factors[k]);
          cases += 1;
          check_true(failed == (s.outcome == TT_OUTCOME_FAILED), "%s: outcome", label);
          char name[160];
          snprintf(name, sizeof name, "%s: end_time vs odeiv2", label);
          check_close(name, s.end_time_s, t, 1e-7, 0);
          snprintf(name, sizeof name, "%s: max_elongation vs odeiv2", label);
          check_close(name, s.max_elongation_m, d, 1e-7, 0);
          snprintf(name, sizeof name, "%s: release_velocity vs odeiv2", label);
          check_close(name, s.release_velocity_mps, v, 1e-6, 1e-3 * u0);

          /* energy balance along the phases: kinetic + work - Feff d */
          tt_approx_sim sim;
          tt_phase phase;
          double worst = 0;
          tt_approx_start(&sim, &setup, &law);
          int last_stage = 0;
          while (tt_approx_next(&sim, &phase)) {
            last_stage = (int)phase.stage;
            for (int q = 0; q <= 5; ++q) {
              tt_snap_state st;
              tt_phase_state(&setup, &phase, phase.start_s + (phase.end_s - phase.start_s) * q / 5.0,
                             &st);
              const double energy = 0.5 * mu * st.elongation_rate_mps * st.elongation_rate_mps +
                                    tt_approx_work(&law, st.elongation_m) - feff * st.elongation_m;
              const double initial = 0.5 * mu * u0 * u0;
              worst = fmax(worst, fabs(energy - initial) /
                                      (initial + fabs(feff * st.elongation_m)));
              check_true(fabs(st.force_N - tt_approx_force(&law, st.elongation_m)) <=
                             1e-9 * law.failure_force_N || q == 5 || q == 0,
                         "%s: phase force follows the law", label);
            }
          }
          yield_arrests += s.outcome == TT_OUTCOME_ARRESTED && last_stage == 1;
          check_true(worst < 1e-9, "%s: energy balance (worst %.3g)", label, worst);
        }
      }
    }
  }
  /* (with identical cells the yield line always falls: every intermediate
   * peak is Pp; rising arcs are covered by test_arc) */
  check_true(yield_arrests > 0 && rising_or_falling[0] > 0,
             "coverage: %d cases, %d arrests on the yield line, falling %d / rising %d lines",
             cases, yield_arrests, rising_or_falling[0], rising_or_falling[1]);
}

/* ---- accuracy against the exact model ------------------------------------ */

static void test_accuracy(void) {
  const size_t cells[] = {15, 100, 300, 1000};
  const double slack_ratios[] = {0.025, 0.05, 0.1};   /* D / lp */
  const double rigidities[] = {1.0e5, 2.0e5};
  const double strengths[] = {2400, 4000};
  const double forces[] = {0, 600, 1300};               /* up to Pp / 1.5 */
  const double factors[] = {0.3, 0.5, 0.7, 0.9, 0.97, 1.03, 1.1, 1.5};
  double worst_critical[2] = {0, 0}, worst_arrest = 0;
  int mismatches = 0, compared = 0, arrests = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 2; ++k)
        for (int s = 0; s < 2; ++s)
          for (int f = 0; f < 3; ++f) {
            tt_chain chain = make_chain(cells[i], 0.5 * (1 + slack_ratios[j]), rigidities[k],
                                        strengths[s], 1, 6000);
            tt_system system = {10, f == 2 ? HUGE_VAL : 500, forces[f], 0, 1, 1, 0, 0, ""};
            const double mu = tt_system_reduced_mass(&system), feff = tt_system_effective_force(&system);
            tt_approx_law law;
            tt_approx_law_uniform(&chain, (double)cells[i], &law);
            double ue, ua;
            exact_critical(&chain, mu, feff, &ue);
            tt_approx_critical_velocity(&law, mu, feff, &ua);
            const double gap = fabs(ua - ue) / ue;
            const int big = cells[i] >= 100;
            worst_critical[big] = fmax(worst_critical[big], gap);
            for (int q = 0; q < 8; ++q) {
              tt_snap_setup setup;
              tt_snap_summary e, a;
              tt_snap_setup_init(&setup, &chain, NULL, &system, factors[q] * ue, NULL);
              exact_summary(&setup, &e);
              tt_approx_summary(&setup, &law, &a);
              compared += 1;
              mismatches += a.outcome != e.outcome;
              if (big && e.outcome == TT_OUTCOME_ARRESTED && a.outcome == TT_OUTCOME_ARRESTED &&
                  a.broken_primaries < cells[i] && a.max_elongation_m > law.first_break_elongation_m) {
                arrests += 1;
                worst_arrest = fmax(worst_arrest, fabs(a.max_elongation_m / e.max_elongation_m - 1));
                worst_arrest = fmax(worst_arrest, fabs(a.end_time_s / e.end_time_s - 1));
              }
            }
          }
  check_true(worst_critical[1] <= 0.01, "critical velocity within 1%% for n >= 100 (worst %.3g)",
             worst_critical[1]);
  check_true(worst_critical[0] <= 0.05, "critical velocity within 5%% for n = 15 (worst %.3g)",
             worst_critical[0]);
  check_true(mismatches == 0, "same outcome 2%% or more from the critical velocity (%d of %d differ)",
             mismatches, compared);
  check_true(arrests > 50 && worst_arrest <= 0.05,
             "stage II arrests, n >= 100: max_elongation and end_time within 5%% (worst %.3g over %d)",
             worst_arrest, arrests);
}

int main(void) {
  gsl_set_error_handler_off();
  test_digamma();
  test_laws();
  test_single_cell();
  test_continuity();
  test_dynamics();
  test_accuracy();
  return check_report();
}
