/* test_lumped.c: the lumped-mass tether (lumped.h) against closed forms,
 * the massless exact model in its limit, wave theory and an independent
 * integration by GSL odeiv2 (MODEL.md section 13); and its tension envelope
 * (tt_lumped_envelope) against the response it shadows. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "exact.h"
#include "lumped.h"
#include "strength.h"
#include "system.h"
#include "lumped_chain.h"

/* A small deterministic generator for the varied cases. */
static uint64_t lcg = 0x2545F4914F6CDD1DULL;
static double uniform(double lo, double hi) {
  lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
  return lo + (hi - lo) * (double)(lcg >> 11) / 9007199254740992.0;
}

typedef struct {
  double first_break;
} lumped_probe;

static int first_break_sample(void *user, const tt_model_sample *s) {
  lumped_probe *p = user;
  if (s->event == TT_EVENT_BREAK && !(p->first_break > 0)) p->first_break = s->time_s;
  return 1;
}

static double rel_error(double a, double b) { return fabs(a - b) / fmax(fabs(b), 1e-300); }

/* ---- 1. the massless limit ------------------------------------------------ */

typedef struct {
  tt_chain chain;
  tt_system system;
  tt_strengths *strengths;
  tt_start_state start;
  double velocity;
  int kind;     /* 0 arrest before a break, 1 failure at the first threshold */
} limit_case;

/* A varied case: cells, rigidities, loads, lengths, slack, masses, an
 * anchor or a finite station, traction, scatter, a tensioned start. */
static void make_case(limit_case *lc, int index) {
  memset(lc, 0, sizeof *lc);
  tt_chain *c = &lc->chain;
  c->cells = 1 + (size_t)uniform(0, 6);
  const double eap = uniform(5e4, 5e5), pp = uniform(1000, 5000), lp = uniform(0.3, 2.0);
  const double stretch = pp * lp / eap;
  c->primary = (tt_element){eap, pp, 0, lp, 0, 0};
  c->secondary = (tt_element){uniform(1.5, 3) * eap, uniform(2.5, 4) * pp, 0,
                              lp + stretch * uniform(1.5, 20), 0, 0};
  lc->kind = index % 4 == 3;
  c->has_connector = index % 2 == 1;
  if (c->has_connector) {
    c->connector = (tt_element){uniform(3, 10) * eap, (lc->kind ? 0.8 : 5.0) * pp, 0,
                                uniform(0.01, 0.1) * lp, 0, 0};
  }
  const double m = uniform(5, 50);
  lc->system.airborne_mass_kg = m;
  lc->system.station_mass_kg = index % 3 == 0 ? (double)INFINITY : uniform(10, 100) * m;
  lc->system.airborne_force_N = index % 5 == 2 || index == 10 ? 0.2 * pp : 0.0;
  lc->system.has_snap_velocity = 1;
  lc->start = index == 7 || index == 10 ? TT_START_TENSIONED : TT_START_SLACK;
  if (index % 4 == 1) {
    tt_scatter sc = {1, 20.0, (uint64_t)(1000 + index)};
    tt_strengths_create(c, &sc, &lc->strengths, NULL);
  }
  const double mu = tt_system_reduced_mass(&lc->system);
  const double feff = tt_system_effective_force(&lc->system);
  tt_stage first;
  tt_chain_stage(c, lc->strengths, 0, &first);
  const double c0 = first.compliance_mpN, threshold = first.threshold_N;
  if (lc->kind == 0) {
    /* the swing's peak at 80 % of the first threshold: no break */
    const double peak = 0.8 * threshold;
    const double d0 = lc->start == TT_START_TENSIONED ? feff * c0 : 0.0;
    /* mu u0^2 / 2 = (peak^2 - P0^2) c0 / 2 - Feff (d_peak - d0) */
    const double p0 = d0 / c0;
    const double w = 0.5 * (peak * peak - p0 * p0) * c0 - feff * (peak * c0 - d0);
    lc->velocity = sqrt(2 * w / mu);
  } else {
    double uc;
    tt_exact_critical_velocity(c, lc->strengths, mu, feff, &uc);
    lc->velocity = 1.5 * uc;
  }
}

static void test_massless_limit(void) {
  printf("-- massless limit: tether mass / airborne mass 1e-2, 1e-4, 1e-6\n");
  const double ratios[3] = {1e-2, 1e-4, 1e-6};
  tt_lumped_options o;
  tt_lumped_options_default(&o);
  /* one segment per element, every node at rest: the discretisation and
   * the start these limits are stated for */
  o.segments_per_element = 1;
  o.initial_velocity = TT_LUMPED_VELOCITY_REST;
  o.tolerance = 1e-6;
  for (int index = 0; index < 12; ++index) {
    limit_case lc;
    make_case(&lc, index);
    tt_snap_setup setup;
    tt_snap_summary exact;
    tt_snap_setup_init_state(&setup, &lc.chain, lc.strengths, &lc.system, lc.velocity, lc.start,
                             NULL);
    tt_exact_summary(&setup, &exact);
    double errors[3];
    int same = 1;
    for (int r = 0; r < 3; ++r) {
      set_mass_ratio(&lc.chain, ratios[r], lc.system.airborne_mass_kg);
      tt_snap_summary l;
      tt_status s = lumped_summary(&lc.chain, lc.strengths, &setup, &o, &l, NULL);
      if (s != TT_OK) {
        check_true(0, "case %d ratio %g: lumped status %d", index, ratios[r], (int)s);
        errors[r] = INFINITY;
        continue;
      }
      errors[r] = fmax(rel_error(l.peak_force_N, exact.peak_force_N),
                       rel_error(l.max_elongation_m, exact.max_elongation_m));
      if (r == 2) {
        same = l.outcome == exact.outcome && l.broken_primaries == exact.broken_primaries;
      }
    }
    printf("   case %2d (%zu cells, %s, %s%s%s): error %.3g, %.3g, %.3g (ratio 1e-4/1e-6: %.3g)\n",
           index, lc.chain.cells, lc.kind ? "fails at its first threshold" : "arrested unbroken",
           isinf(lc.system.station_mass_kg) ? "anchor" : "station mass",
           lc.strengths ? ", scatter" : "", lc.start == TT_START_TENSIONED ? ", tensioned" : "",
           errors[0], errors[1], errors[2], errors[1] / errors[2]);
    check_true(same, "case %d: the same outcome (%s) and broken primaries (%zu) at 1e-6", index,
               tt_outcome_str(exact.outcome), exact.broken_primaries);
    check_true(errors[2] <= 1e-2, "case %d: peak force and elongation within 1e-2 at 1e-6 (%.3g)",
               index, errors[2]);
    /* like the square root of the mass ratio: a factor 10 per factor 100
     * (observed 2.6 to 53, median about 8: the vibration's phase at the
     * peak varies; at least 2 each), unless already at the noise */
    check_true(errors[2] < 1e-6 || (errors[0] / errors[1] >= 2.0 && errors[1] / errors[2] >= 2.0),
               "case %d: the difference shrinks like sqrt(mass ratio): %.3g -> %.3g", index,
               errors[1], errors[2]);
    tt_strengths_destroy(lc.strengths);
  }
}

/* Where a primary breaks, the limit is not the massless model: the
 * energy the massless model loses at the break stays in the chain, the
 * released joints take up the slack at speed and the secondary's
 * engagement is an impact whose tension does not shrink with the mass. */
static void test_break_impact(void) {
  printf("-- after a break: the secondary's engagement is an impact at every mass ratio\n");
  tt_chain c = {0};
  c.cells = 3;
  c.primary = (tt_element){1e5, 2000, 0, 0.5, 0, 0};
  c.secondary = (tt_element){2e5, 8000, 0, 0.5125, 0, 0};
  tt_system sys = {10, INFINITY, 0, 0, 1, 1, 0, 0, ""};
  double uc;
  tt_exact_critical_velocity(&c, NULL, 10, 0, &uc);
  tt_snap_setup setup;
  tt_snap_setup_init(&setup, &c, NULL, &sys, 0.5 * uc, NULL);
  tt_snap_summary exact;
  tt_exact_summary(&setup, &exact);
  tt_lumped_options o;
  tt_lumped_options_default(&o);
  /* one segment per element, every node at rest: the discretisation and
   * the start these limits are stated for */
  o.segments_per_element = 1;
  o.initial_velocity = TT_LUMPED_VELOCITY_REST;
  const double ratios[3] = {1e-2, 1e-4, 1e-6};
  for (int r = 0; r < 3; ++r) {
    set_mass_ratio(&c, ratios[r], 10);
    tt_snap_summary l;
    if (!check_true(lumped_summary(&c, NULL, &setup, &o, &l, NULL) == TT_OK, "ratio %g runs",
                    ratios[r])) {
      continue;
    }
    printf("   ratio %g: peak force %.6g N against the massless %.6g N (%+.3g)\n", ratios[r],
           l.peak_force_N, exact.peak_force_N, l.peak_force_N / exact.peak_force_N - 1);
    check_true(l.peak_force_N > 1.3 * exact.peak_force_N && l.broken_primaries == 3,
               "ratio %g: all 3 primaries break and the peak tension stays > 1.3 x the massless "
               "one (%.6g N)",
               ratios[r], l.peak_force_N);
  }
}

/* ---- 2. waves --------------------------------------------------------------- */

typedef struct {
  double transit;           /* L / c */
  double impedance_force;   /* rho c A v */
  double sum, count;        /* the airborne end's tension over (0.2, 1.8) L/c */
  double arrival;           /* first time the station end reaches rho c A v */
} wave_probe;

static int wave_sample(void *user, const tt_model_sample *s) {
  wave_probe *w = user;
  if (s->time_s > 0.2 * w->transit && s->time_s < 1.8 * w->transit) {
    w->sum += s->force_N;
    w->count += 1;
  }
  if (!(w->arrival > 0) && s->force_station_N >= w->impedance_force) w->arrival = s->time_s;
  return s->time_s < 2.5 * w->transit;
}

static void test_waves(void) {
  printf("-- a uniform element struck at its end\n");
  /* one 100 m element of UHMWPE-like rod, 200 segments; the struck end
   * moves at 10 m/s behind a very heavy airborne mass */
  const double E = 1.1e11, rho = 975, A = 1e-5, L = 100, v = 10;
  tt_chain c = {0};
  c.cells = 1;
  c.primary = (tt_element){E * A, 1e9, rho * A, L, 0, 0};
  /* a slack secondary rides with its primary: nearly massless here, so
   * that the rod alone carries the wave */
  c.secondary = (tt_element){E * A, 1e9, 1e-9 * rho * A, 2 * L, 0, 0};
  tt_system sys = {1000 * rho * A * L, INFINITY, 0, 0, v, 1, 0, 0, ""};
  tt_snap_setup setup;
  tt_snap_setup_init(&setup, &c, NULL, &sys, v, NULL);
  tt_lumped_options o = {200, 0.0, 1e-4, TT_LUMPED_VELOCITY_REST};
  tt_lumped *l = NULL;
  tt_lumped_create(&c, NULL, &o, &l, NULL);
  wave_probe w = {0};
  const double cw = sqrt(E / rho);
  w.transit = L / cw;
  w.impedance_force = rho * cw * A * v;
  check_close("transit time L/c", tt_chain_transit_time(&c), w.transit, 1e-12, 0);
  tt_snap_summary out;
  const tt_status s = tt_lumped_response(l, &setup, w.transit / 2000, wave_sample, &w, &out, NULL);
  check_true(s == TT_OK || s == TT_ERR_IO, "the response ran (%d)", (int)s);
  check_close("the front reaches the station at L/c", w.arrival, w.transit, 0.02, 0);
  check_close("the front carries rho c A v", w.sum / w.count, w.impedance_force, 0.02, 0);
  tt_lumped_destroy(l);
}

/* A conventional tether (one rod whose secondary cannot hold) cannot
 * survive a snap faster than eps_u c, whatever its mass says. */
static void test_conventional_bound(void) {
  printf("-- a conventional tether's critical velocity is at most eps_u c\n");
  const double E = 7.2e10, su = 1.44e9, rho = 2000, A = 1e-6, L = 50;
  tt_chain c = {0};
  c.cells = 1;
  c.primary = (tt_element){E * A, su * A, rho * A, L, 0, 0};
  /* a secondary that breaks at once: the rod is all there is */
  c.secondary = (tt_element){E * A, 1e-3 * su * A, rho * A, L * (1 + 2 * su / E), 0, 0};
  const double tether = rho * A * L;
  tt_system sys = {0.25 * tether, INFINITY, 0, 0, 1, 1, 0, 0, ""};
  double massless;
  tt_exact_critical_velocity(&c, NULL, sys.airborne_mass_kg, 0, &massless);
  const double bound = su / E * sqrt(E / rho);
  tt_lumped_options o = {40, 0.0, 1e-4, TT_LUMPED_VELOCITY_REST};
  tt_lumped *l = NULL;
  tt_lumped_create(&c, NULL, &o, &l, NULL);
  tt_snap_setup setup;
  tt_snap_setup_init(&setup, &c, NULL, &sys, 1.0, NULL);
  tt_model_critical found = {NAN, NAN, 0, 0, -1};
  tt_lumped_critical_velocity(l, &setup, NULL, NULL, &found);
  const double lumped = found.critical_mps;
  tt_lumped_destroy(l);
  printf("   massless %.4g m/s, eps_u c %.4g m/s, lumped %.4g m/s\n", massless, bound, lumped);
  check_true(massless > 1.5 * bound, "the massless model predicts more than eps_u c (%.4g)",
             massless);
  check_true(lumped <= 1.02 * bound && lumped > 0.3 * bound,
             "the lumped critical velocity %.4g is at most eps_u c = %.4g", lumped, bound);
}

/* ---- 3. convergence and energy -------------------------------------------- */

static void test_convergence(void) {
  printf("-- convergence with segments per element (a heavy tether, arrested unbroken)\n");
  tt_chain c = {0};
  c.cells = 4;
  c.primary = (tt_element){2e5, 3000, 0.02, 1.0, 0, 0};
  c.secondary = (tt_element){4e5, 9000, 0.02, 1.2, 0, 0};
  tt_system sys = {2.0, INFINITY, 0, 0, 1, 1, 0, 0, ""};
  tt_snap_setup setup;
  tt_snap_setup_init(&setup, &c, NULL, &sys, 3.0, NULL);
  double q[6];
  size_t ks[6] = {1, 2, 4, 8, 16, 32};
  for (int i = 0; i < 6; ++i) {
    tt_lumped_options o = {ks[i], 0.0, 1e-7, TT_LUMPED_VELOCITY_REST};
    tt_snap_summary out;
    check_true(lumped_summary(&c, NULL, &setup, &o, &out, NULL) == TT_OK, "k = %zu runs", ks[i]);
    q[i] = out.end_time_s;
    printf("   k = %2zu: end time %.12g s, max elongation %.9g m, outcome %s\n", ks[i],
           out.end_time_s, out.max_elongation_m, tt_outcome_str(out.outcome));
  }
  for (int i = 0; i + 2 < 6; ++i) {
    const double a = fabs(q[i] - q[i + 1]), b = fabs(q[i + 1] - q[i + 2]);
    printf("   observed order at k = %zu: %.3g\n", ks[i + 1], log2(a / b));
  }
  const double first = fabs(q[0] - q[1]), last = fabs(q[4] - q[5]);
  check_true(last < 0.1 * first, "the end time converges with k: successive differences %.3g -> "
                                 "%.3g",
             first, last);
  const double order = log2(fabs(q[3] - q[4]) / fabs(q[4] - q[5]));
  check_true(order > 1.5 && order < 2.5, "observed order %.3g is about 2 (lumped masses)", order);
}

static void test_energy(void) {
  printf("-- energy balance\n");
  /* undamped, one segment per element: each break dissipates exactly its
   * element's elastic energy at its load, P^2 (l/EA) / 2 */
  tt_chain c = {0};
  c.cells = 5;
  c.primary = (tt_element){1e5, 2000, 0.01, 0.5, 0, 0};
  c.secondary = (tt_element){2e5, 1e5, 0.01, 0.6, 0, 0};
  tt_system sys = {10, 500, 300, 100, 1, 1, 0, 0, ""};
  tt_snap_setup setup;
  double uc;
  tt_exact_critical_velocity(&c, NULL, tt_system_reduced_mass(&sys),
                             tt_system_effective_force(&sys), &uc);
  tt_snap_setup_init(&setup, &c, NULL, &sys, 0.9 * uc, NULL);
  tt_lumped_options o = {1, 0.0, 1e-6, TT_LUMPED_VELOCITY_REST};
  tt_snap_summary out;
  tt_model_stats stats;
  lumped_summary(&c, NULL, &setup, &o, &out, &stats);
  const double fragment = 0.5 * 2000.0 * 2000.0 * (0.5 / 1e5);
  const double final = out.outcome == TT_OUTCOME_FAILED ? 0.5 * 1e5 * 1e5 * (0.6 / 2e5) : 0.0;
  check_true(out.broken_primaries > 0, "primaries break (%zu, %s)", out.broken_primaries,
             tt_outcome_str(out.outcome));
  check_close("dissipated = the broken elements' energy at their loads", out.dissipated_energy_J,
              (double)out.broken_primaries * fragment + final, 1e-9, 0);
  check_true(stats.energy_residual <= 1e-6,
             "kinetic + elastic + dissipated - work of F1, F2 within 1e-6 of the input energy "
             "(largest residual %.3g over %zu steps)",
             stats.energy_residual, stats.steps);
  /* with damping the dashpots' work is counted too */
  tt_lumped_options damped = {2, 0.2, 1e-5, TT_LUMPED_VELOCITY_REST};
  lumped_summary(&c, NULL, &setup, &damped, &out, &stats);
  check_true(stats.energy_residual <= 1e-5 && out.dissipated_energy_J > 0,
             "damped (0.2): balance within 1e-5 (%.3g), dissipated %.6g J",
             stats.energy_residual, out.dissipated_energy_J);
}

/* The dashpot of the airborne mass's own spring: one element on an anchor
 * with a negligible tether is a damped oscillator of ratio zeta, whose
 * first peak is closed-form. */
static void test_damping(void) {
  printf("-- damping: one element on an anchor is an oscillator of the damping ratio\n");
  const double k = 1e5, l = 1.0, m = 10.0, u0 = 2.0;
  const double zetas[3] = {0.05, 0.2, 0.7};
  for (int i = 0; i < 3; ++i) {
    tt_chain c = {0};
    c.cells = 1;
    c.primary = (tt_element){k * l, 1e9, 1e-9, l, 0, 0};
    c.secondary = (tt_element){k * l, 1e9, 1e-9, 2 * l, 0, 0};
    tt_system sys = {m, INFINITY, 0, 0, u0, 1, 0, 0, ""};
    tt_snap_setup setup;
    tt_snap_setup_init(&setup, &c, NULL, &sys, u0, NULL);
    tt_lumped_options o = {1, zetas[i], 1e-8, TT_LUMPED_VELOCITY_REST};
    tt_snap_summary out;
    if (!check_true(lumped_summary(&c, NULL, &setup, &o, &out, NULL) == TT_OK, "zeta %g runs",
                    zetas[i])) {
      continue;
    }
    const double z = zetas[i], w = sqrt(k / (m + 0.5e-9 * (l + 2 * l)));
    const double wd = w * sqrt(1 - z * z), top = atan(sqrt(1 - z * z) / z) / wd;
    const double peak = u0 / wd * exp(-z * w * top) * sin(wd * top);
    check_close("time of the first peak", out.end_time_s, top, 1e-5, 0);
    check_close("the first peak", out.max_elongation_m, peak, 1e-5, 0);
    /* the dashpot took the kinetic energy the spring does not hold */
    check_close("dissipated by the dashpot", out.dissipated_energy_J,
                0.5 * m * u0 * u0 - 0.5 * k * peak * peak, 1e-4, 0.5 * m * u0 * u0);
  }
}

/* Scatter goes to the cell that drew it: with the weakest primary at the
 * station end of a heavy tether, the first break waits for the wave. */
static void test_scatter_cells(void) {
  printf("-- scatter: each cell keeps its own strength\n");
  const double E = 1e10, rho = 1000, A = 1e-5, lp = 10, pp = 1e4;
  tt_chain c = {0};
  c.cells = 4;
  c.primary = (tt_element){E * A, pp, rho * A, lp, 0, 0};
  c.secondary = (tt_element){2 * E * A, 3 * pp, 1e-3 * rho * A, lp * 1.05, 0, 0};
  double primary[4] = {0.5 * pp, pp, pp, pp}, secondary[4] = {3 * pp, 3 * pp, 3 * pp, 3 * pp};
  double minimum[4] = {3 * pp, 3 * pp, 3 * pp, 3 * pp};
  size_t cells[4] = {3, 0, 1, 2}; /* the weakest primary is the station end's */
  tt_strengths st = {4, primary, secondary, minimum, cells};
  const double cw = sqrt(E / rho), transit = 4 * lp / cw;
  const double u0 = 0.6 * pp / (rho * cw * A); /* the front's tension 0.6 Pp */
  tt_system sys = {1000, INFINITY, 0, 0, u0, 1, 0, 0, ""};
  tt_snap_setup setup;
  tt_snap_setup_init(&setup, &c, &st, &sys, u0, NULL);
  tt_lumped_options o = {8, 0.0, 1e-4, TT_LUMPED_VELOCITY_REST};
  tt_lumped *l = NULL;
  tt_lumped_create(&c, &st, &o, &l, NULL);
  lumped_probe probe = {0};
  tt_snap_summary out;
  const tt_status s = tt_lumped_response(l, &setup, transit / 100, first_break_sample, &probe,
                                         &out, NULL);
  tt_lumped_destroy(l);
  check_true(s == TT_OK && probe.first_break > 0.6 * transit,
             "the first break (%.4g s) comes after the front reaches the weak cell (L/c = %.4g s)",
             probe.first_break, transit);
}

/* The tolerance controls the event times (MODEL.md section 13, error
 * control): on generated chains with tether mass, damping or none, and
 * breaks, a response at the default tolerance that says its events
 * converged ends within 1 % of the same response integrated at a
 * tolerance 10^4 times tighter; most of them do say so; and what they
 * report agrees with that. */
static void test_event_times(void) {
  printf("-- event times: the default tolerance puts the end within 1 %% of a converged one\n");
  int checked = 0, cases = 0, said = 0;
  double worst = 0.0;
  for (int index = 0; index < 16; ++index) {
    limit_case lc;
    make_case(&lc, index);
    if (lc.kind == 0) lc.velocity *= 2.5; /* breaks, and mostly a failure */
    const double m = lc.system.airborne_mass_kg;
    set_mass_ratio(&lc.chain, uniform(0.02, 0.5), m);
    if (index % 3 != 2) {
      /* a retardation time of 0.1 - 3 % of a primary's transit */
      const double transit = lc.chain.primary.length_m *
                             sqrt(lc.chain.primary.linear_density_kgpm /
                                  lc.chain.primary.axial_rigidity_N);
      const double tau = uniform(1e-3, 3e-2) * transit;
      lc.chain.primary.retardation_time_s = tau;
      lc.chain.secondary.retardation_time_s = tau;
      lc.chain.connector.retardation_time_s = tau;
    }
    tt_snap_setup setup;
    tt_snap_setup_init_state(&setup, &lc.chain, lc.strengths, &lc.system, lc.velocity, lc.start,
                             NULL);
    const size_t k = 1 + (size_t)(index % 2);
    tt_lumped_options normal = {k, 0.0, 1e-4, TT_LUMPED_VELOCITY_LINEAR};
    tt_lumped_options tight = {k, 0.0, 1e-8, TT_LUMPED_VELOCITY_LINEAR};
    tt_snap_summary a, b;
    tt_model_stats sa, sb;
    const tt_status st = lumped_summary(&lc.chain, lc.strengths, &setup, &normal, &a, &sa);
    const tt_status sr = lumped_summary(&lc.chain, lc.strengths, &setup, &tight, &b, &sb);
    tt_strengths_destroy(lc.strengths);
    if (!check_true(st == TT_OK, "case %d runs at the default tolerance", index)) continue;
    if (sr != TT_OK || a.broken_primaries == 0) continue; /* no reference, or no event */
    cases += 1;
    if (sa.events_converged == 1) {
      said += 1;
      check_true(sa.event_time_difference <= 0.01,
                 "case %d: converged events moved at most 1 %% with half the step (%.3g)",
                 index, sa.event_time_difference);
    }
    if (sa.events_converged != 1 || sb.events_converged != 1) continue;
    const double e = rel_error(a.end_time_s, b.end_time_s);
    if (e > worst) worst = e;
    checked += 1;
    check_true(a.outcome == b.outcome && a.broken_primaries == b.broken_primaries && e <= 0.01,
               "case %d (%zu cells, k = %zu, %s, %zu broken): end %.6g s against %.6g s (%.2g)",
               index, lc.chain.cells, k, tt_outcome_str(a.outcome), a.broken_primaries,
               a.end_time_s, b.end_time_s, e);
  }
  printf("   %d of %d responses with breaks say their events converged; %d checked against the "
         "tight tolerance, worst %.3g\n",
         said, cases, checked, worst);
  check_true(cases >= 12 && 2 * checked >= cases,
             "most generated responses are checked (%d of %d)", checked, cases);
}

/* ---- 4. an independent integration: GSL odeiv2 ------------------------------ */

/* Two cells without connectors on an anchor: nodes 0 (airborne), 1 (the
 * joint), 2 (the station, fixed).  y = x0, x1, v0, v1. */
typedef struct {
  double m0, m1, F1;
  double lp, ls, kp, ks, pp, ps;
  int broken[2];
} ref_chain;

static double ref_tension(const ref_chain *c, const double *y, int cell, int secondary) {
  const double top = y[cell], bottom = cell == 0 ? y[1] : 0.0;
  const double e = top - bottom - (secondary ? c->ls : c->lp);
  if (secondary ? !c->broken[cell] : c->broken[cell]) return 0.0;
  return e > 0 ? (secondary ? c->ks : c->kp) * e : 0.0;
}

static int ref_rhs(double t, const double y[], double f[], void *params) {
  (void)t;
  const ref_chain *c = params;
  const double t0 = ref_tension(c, y, 0, 0) + ref_tension(c, y, 0, 1);
  const double t1 = ref_tension(c, y, 1, 0) + ref_tension(c, y, 1, 1);
  f[0] = y[2];
  f[1] = y[3];
  f[2] = (c->F1 - t0) / c->m0;
  f[3] = (t0 - t1) / c->m1;
  return GSL_SUCCESS;
}

typedef struct {
  double first_break, end_time, max_elongation, peak;
  int broken, failed;
} ref_result;

static double ref_max_tension(const ref_chain *c, const double *y, int *which) {
  double best = -1;
  for (int cell = 0; cell < 2; ++cell) {
    for (int s = 0; s < 2; ++s) {
      const double t = ref_tension(c, y, cell, s);
      const double load = s ? c->ps : c->pp;
      if (t - load > best) {
        best = t - load;
        *which = 2 * cell + s;
      }
    }
  }
  return best;
}

static double ref_peak(const ref_chain *c, const double *y) {
  double p = 0;
  for (int cell = 0; cell < 2; ++cell) {
    for (int s = 0; s < 2; ++s) p = fmax(p, ref_tension(c, y, cell, s));
  }
  return p;
}

/* Integrates from t to t1 (state y); returns the state at t1. */
static void ref_advance(gsl_odeiv2_driver *d, double *t, double t1, double *y) {
  gsl_odeiv2_driver_reset(d);
  gsl_odeiv2_driver_apply(d, t, t1, y);
}

static ref_result ref_run(ref_chain *c, double u0, double L, double watch) {
  gsl_odeiv2_system sys = {ref_rhs, NULL, 4, c};
  gsl_odeiv2_driver *d =
      gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-9, 1e-14, 1e-14);
  double y[4] = {L, c->lp, u0, 0};
  double t = 0;
  ref_result r = {0, 0, 0, 0, 0, 0};
  const double dt = 5e-7;
  int arrested = 0;
  double watch_end = 0;
  double prev_rate = u0;
  for (int step = 0; step < 10000000; ++step) {
    double y0[4], t0 = t;
    memcpy(y0, y, sizeof y);
    ref_advance(d, &t, t0 + dt, y);
    int which;
    if (ref_max_tension(c, y, &which) >= 0) {
      /* bisect the instant the tension reaches its load */
      double lo = t0, hi = t;
      for (int it = 0; it < 80 && hi - lo > 1e-15 * hi; ++it) {
        const double mid = 0.5 * (lo + hi);
        double ym[4], tm = t0;
        memcpy(ym, y0, sizeof ym);
        ref_advance(d, &tm, mid, ym);
        int w2;
        if (ref_max_tension(c, ym, &w2) >= 0) hi = mid; else lo = mid;
      }
      memcpy(y, y0, sizeof y);
      t = t0;
      ref_advance(d, &t, hi, y);
      ref_max_tension(c, y, &which);
      r.peak = fmax(r.peak, ref_peak(c, y));
      const double d_now = y[0] - L;
      r.max_elongation = fmax(r.max_elongation, d_now);
      if (which % 2 == 1) {
        r.failed = 1;
        r.end_time = t;
        break;
      }
      if (r.broken == 0) r.first_break = t;
      c->broken[which / 2] = 1;
      r.broken += 1;
      if (arrested && !(y[2] > 0)) watch_end = t + watch, r.end_time = t;
      else arrested = 0;
      prev_rate = y[2];
      continue;
    }
    r.peak = fmax(r.peak, ref_peak(c, y));
    r.max_elongation = fmax(r.max_elongation, y[0] - L);
    if (!arrested && prev_rate > 0 && !(y[2] > 0)) {
      double lo = t0, hi = t;
      for (int it = 0; it < 80 && hi - lo > 1e-15 * hi; ++it) {
        const double mid = 0.5 * (lo + hi);
        double ym[4], tm = t0;
        memcpy(ym, y0, sizeof ym);
        ref_advance(d, &tm, mid, ym);
        if (ym[2] > 0) lo = mid; else hi = mid;
      }
      double ym[4], tm = t0;
      memcpy(ym, y0, sizeof ym);
      ref_advance(d, &tm, lo, ym);
      r.end_time = lo;
      r.max_elongation = fmax(r.max_elongation, ym[0] - L);
      arrested = 1;
      watch_end = lo + watch;
    }
    prev_rate = y[2];
    if (arrested && t >= watch_end) break;
  }
  gsl_odeiv2_driver_free(d);
  return r;
}

static void test_gsl_reference(void) {
  printf("-- against GSL odeiv2 (rk8pd, events by bisection) on small chains\n");
  const double lambdas[2] = {0.05, 0.4};
  const double velocities[2] = {2.5, 4.0};
  for (int k = 0; k < 2; ++k) {
    tt_chain c = {0};
    c.cells = 2;
    c.primary = (tt_element){1e5, 2000, lambdas[k], 0.5, 0, 0};
    c.secondary = (tt_element){2e5, 20000, lambdas[k], 0.55, 0, 0};
    const double m = 10, F1 = 100;
    tt_system sys = {m, INFINITY, F1, 0, 1, 1, 0, 0, ""};
    tt_snap_setup setup;
    tt_snap_setup_init(&setup, &c, NULL, &sys, velocities[k], NULL);
    tt_lumped_options o = {1, 0.0, 1e-9, TT_LUMPED_VELOCITY_REST};
    tt_lumped *l = NULL;
    tt_lumped_create(&c, NULL, &o, &l, NULL);
    lumped_probe probe = {0};
    tt_snap_summary out;
    tt_model_stats stats;
    const tt_status status =
        tt_lumped_response(l, &setup, 1.0, first_break_sample, &probe, &out, &stats);
    tt_lumped_destroy(l);
    if (!check_true(status == TT_OK, "the lumped response ran (%d)", (int)status)) continue;
    /* the same equations: node masses from the elements' halves */
    const double half = 0.5 * lambdas[k] * (0.5 + 0.55);
    ref_chain rc = {m + half, 2 * half, F1, 0.5, 0.55, 1e5 / 0.5, 2e5 / 0.55, 2000, 20000, {0, 0}};
    const ref_result ref = ref_run(&rc, velocities[k], 1.0, 2 * tt_chain_transit_time(&c));
    printf("   tether/airborne mass %.3g: %zu broken, steps %zu (step %.3g s)\n",
           2 * 2 * half / m, out.broken_primaries, stats.steps, stats.step_s);
    check_true((int)out.broken_primaries == ref.broken && out.outcome == TT_OUTCOME_ARRESTED &&
                   !ref.failed,
               "same outcome and broken primaries (%zu, %d)", out.broken_primaries, ref.broken);
    check_close("first break time", probe.first_break, ref.first_break, 1e-6, 0);
    check_close("end time", out.end_time_s, ref.end_time, 1e-6, 0);
    check_close("max elongation", out.max_elongation_m, ref.max_elongation, 1e-6, 0);
    check_close("peak force", out.peak_force_N, ref.peak, 1e-6, 0);
  }
}

/* ---- the tension envelope ----------------------------------------------------- */

/* tt_lumped_envelope for one case: the same response as
 * tt_lumped_response; the largest element tension is the response's peak
 * force; an element reaches its load exactly when it breaks (the elements
 * at their load are the broken primaries, and the failing element of a
 * failed response); the primaries lie end to end from the airborne end
 * (0) to the tether's length. */
static void check_envelope(const char *label, const tt_chain *chain, const tt_strengths *strengths,
                           const tt_snap_setup *setup, const tt_lumped_options *o) {
  tt_lumped *l = NULL;
  tt_snap_summary plain, with;
  const size_t n = 2 * chain->cells;
  tt_model_element_peak *peaks = calloc(n, sizeof *peaks);
  const int ok = peaks != NULL && tt_lumped_create(chain, strengths, o, &l, NULL) == TT_OK &&
                 tt_lumped_element_count(l) == n &&
                 tt_lumped_response(l, setup, 0.0, NULL, NULL, &plain, NULL) == TT_OK &&
                 tt_lumped_envelope(l, setup, 0.0, NULL, NULL, peaks, &with) == TT_OK;
  if (check_true(ok, "%s: the envelope runs", label)) {
    double largest = 0.0, end = 0.0;
    size_t primaries_reached = 0, reached = 0;
    int order = 1;
    for (size_t e = 0; e < n; ++e) {
      largest = fmax(largest, peaks[e].peak_N);
      const int at_load = peaks[e].peak_N >= peaks[e].load_N * (1 - 1e-6);
      reached += (size_t)at_load;
      if (!peaks[e].secondary) {
        order = order && fabs(peaks[e].top_m - end) <= 1e-9 * (1 + end) &&
                peaks[e].bottom_m > peaks[e].top_m && peaks[e].cell == e;
        end = peaks[e].bottom_m;
        primaries_reached += (size_t)at_load;
      }
    }
    const size_t failed = with.outcome == TT_OUTCOME_FAILED;
    printf("   %s (%zu cells, %s, %zu broken): largest element tension %.6g N, peak force "
           "%.6g N, %zu element(s) at their load\n",
           label, chain->cells, tt_outcome_str(with.outcome), with.broken_primaries, largest,
           with.peak_force_N, reached);
    check_true(with.outcome == plain.outcome && with.broken_primaries == plain.broken_primaries &&
                   with.peak_force_N == plain.peak_force_N && with.end_time_s == plain.end_time_s,
               "%s: the same response as tt_lumped_response", label);
    check_true(rel_error(largest, with.peak_force_N) <= 1e-6,
               "%s: the largest element tension is the peak force (%.3g apart)", label,
               rel_error(largest, with.peak_force_N));
    check_true(reached == with.broken_primaries + failed,
               "%s: %zu element(s) reached their load: the %zu broken primaries%s", label, reached,
               with.broken_primaries, failed ? " and the failing element" : "");
    check_true(primaries_reached <= with.broken_primaries + failed,
               "%s: no primary reached its load unbroken", label);
    check_true(order && fabs(end - tt_chain_length(chain)) <= 1e-9 * end,
               "%s: the primaries lie end to end over the tether's %.6g m (to %.6g m)", label,
               tt_chain_length(chain), end);
  }
  free(peaks);
  tt_lumped_destroy(l);
}

/* The envelope on the massless limit's varied cases (a tether of 1 % of
 * the airborne mass) and on the break impact's chain, whose 3 primaries
 * all break before it arrests. */
static void test_envelope(void) {
  printf("-- the tension envelope: every element's largest tension\n");
  tt_lumped_options o;
  tt_lumped_options_default(&o);
  o.segments_per_element = 2;
  for (int index = 0; index < 8; ++index) {
    limit_case lc;
    make_case(&lc, index);
    set_mass_ratio(&lc.chain, 1e-2, lc.system.airborne_mass_kg);
    tt_snap_setup setup;
    tt_snap_setup_init_state(&setup, &lc.chain, lc.strengths, &lc.system, lc.velocity, lc.start,
                             NULL);
    char label[32];
    snprintf(label, sizeof label, "case %d", index);
    check_envelope(label, &lc.chain, lc.strengths, &setup, &o);
    tt_strengths_destroy(lc.strengths);
  }
  tt_chain c = {0};
  c.cells = 3;
  c.primary = (tt_element){1e5, 2000, 0, 0.5, 0, 0};
  c.secondary = (tt_element){2e5, 8000, 0, 0.5125, 0, 0};
  set_mass_ratio(&c, 1e-2, 10);
  tt_system sys = {10, INFINITY, 0, 0, 1, 1, 0, 0, ""};
  double uc;
  tt_exact_critical_velocity(&c, NULL, 10, 0, &uc);
  tt_snap_setup setup;
  tt_snap_setup_init(&setup, &c, NULL, &sys, 0.5 * uc, NULL);
  check_envelope("break impact", &c, NULL, &setup, &o);
}

int main(void) {
  test_massless_limit();
  test_break_impact();
  test_waves();
  test_conventional_bound();
  test_convergence();
  test_energy();
  test_damping();
  test_scatter_cells();
  test_event_times();
  test_gsl_reference();
  test_envelope(); /* last: it draws cases from the generator the others share */
  return check_report();
}
