/* test_lumped_damping.c: the lumped-mass tether's material damping
 * (Kelvin-Voigt dashpots C = tau EA / l per segment, lumped.h, MODEL.md
 * section 13) against independent references: the damped oscillator's
 * closed form (checked against GSL odeiv2 here), a suddenly engaged
 * secondary composed of closed-form phases, the massless exact model in
 * its limit with breaks, and the Kelvin-Voigt rod's wave front (its
 * asymptotic closed form checked against a numerical inversion of the
 * rod's transfer function). */
#include <complex.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_erf.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "check.h"
#include "exact.h"
#include "lumped.h"
#include "model.h"
#include "strength.h"
#include "system.h"
#include "lumped_chain.h"


/* ---- the damped oscillator: closed form -------------------------------------
 *
 * m x'' + c x' + k x = F, x(0) = 0, x'(0) = u0, zeta = c / (2 sqrt(k m)) < 1,
 * omega = sqrt(k / m), omega_d = omega sqrt(1 - zeta^2), theta = omega_d t:
 *     x = F/k + exp(-zeta omega t) (A cos theta + B sin theta),
 *     A = -F/k, B = (u0 + zeta omega A) / omega_d,
 *     x' = exp(-zeta omega t) (u0 cos theta + Q sin theta),
 *     Q = -(omega_d A + zeta omega B).
 * The first peak is the first zero of x': theta* = pi - atan2(u0, Q).  As
 * u0 -> 0, theta* -> pi and x* -> F/k (1 + exp(-pi zeta / sqrt(1 - zeta^2))):
 * the dynamic amplification factor; x* - that limit is of order u0^2
 * (the derivative of x* in u0 is exp(-zeta omega t*) sin(theta*) / omega_d,
 * 0 at u0 = 0). */
typedef struct {
  double m, k, c, F;
} oscillator;

static void oscillator_state(const oscillator *o, double u0, double t, double *x, double *v) {
  const double w = sqrt(o->k / o->m), z = o->c / (2 * sqrt(o->k * o->m));
  const double wd = w * sqrt(1 - z * z);
  const double a = -o->F / o->k, b = (u0 + z * w * a) / wd, q = -(wd * a + z * w * b);
  const double e = exp(-z * w * t), th = wd * t;
  *x = o->F / o->k + e * (a * cos(th) + b * sin(th));
  *v = e * (u0 * cos(th) + q * sin(th));
}

/* The first peak x* and its time. */
static double oscillator_peak(const oscillator *o, double u0, double *t_peak) {
  const double w = sqrt(o->k / o->m), z = o->c / (2 * sqrt(o->k * o->m));
  const double wd = w * sqrt(1 - z * z);
  const double a = -o->F / o->k, b = (u0 + z * w * a) / wd, q = -(wd * a + z * w * b);
  *t_peak = (M_PI - atan2(u0, q)) / wd;
  double x, v;
  oscillator_state(o, u0, *t_peak, &x, &v);
  return x;
}

static double daf(double zeta) { return 1 + exp(-M_PI * zeta / sqrt(1 - zeta * zeta)); }

/* ---- the same by GSL odeiv2: one mass on a primary and a slack secondary ----
 *
 * Phase 0: the primary carries T = max(0, kp x + cp x') until T reaches its
 * load pp; phase 1: free flight under F until x = slack; phase 2: the
 * secondary carries ks (x - slack) + cs x'.  Each phase's end is located by
 * bisection on the integration from the step's start; the run ends at the
 * first x' = 0 (the peak). */
typedef struct {
  double m, F, kp, cp, pp, ks, cs, slack;
  int phase;
} ode_mass;

static int ode_rhs(double t, const double y[], double f[], void *params) {
  (void)t;
  const ode_mass *p = params;
  double tension = 0.0;
  if (p->phase == 0) tension = fmax(0.0, p->kp * y[0] + p->cp * y[1]);
  if (p->phase == 2) tension = fmax(0.0, p->ks * (y[0] - p->slack) + p->cs * y[1]);
  f[0] = y[1];
  f[1] = (p->F - tension) / p->m;
  return GSL_SUCCESS;
}

/* > 0 once the phase has ended (2: the peak). */
static double ode_event(const ode_mass *p, const double y[], int *kind) {
  if (!(y[1] > 0)) {
    *kind = 2;
    return 1.0;
  }
  *kind = 1;
  if (p->phase == 0) return p->kp * y[0] + p->cp * y[1] - p->pp;
  if (p->phase == 1) return y[0] - p->slack;
  return -1.0;
}

static void ode_advance(gsl_odeiv2_driver *d, double t0, const double y0[2], double t1,
                        double y[2]) {
  double t = t0;
  y[0] = y0[0];
  y[1] = y0[1];
  gsl_odeiv2_driver_reset(d);
  gsl_odeiv2_driver_apply(d, &t, t1, y);
}

/* The peak elongation of the mass started at x = 0, x' = u0; *t_peak. */
static double ode_peak(ode_mass *p, double u0, double dt, double *t_peak) {
  gsl_odeiv2_system sys = {ode_rhs, NULL, 2, p};
  gsl_odeiv2_driver *d =
      gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, dt * 1e-3, 1e-16, 1e-13);
  double y[2] = {0.0, u0}, t = 0.0;
  p->phase = 0;
  for (int step = 0; step < 10000000; ++step) {
    double y0[2] = {y[0], y[1]}, yn[2];
    int kind;
    ode_advance(d, t, y0, t + dt, yn);
    if (ode_event(p, yn, &kind) < 0) {
      t += dt, y[0] = yn[0], y[1] = yn[1];
      continue;
    }
    double lo = 0.0, hi = dt;
    for (int it = 0; it < 100 && hi - lo > 1e-16 * (t + hi); ++it) {
      const double mid = 0.5 * (lo + hi);
      int k2;
      ode_advance(d, t, y0, t + mid, yn);
      if (ode_event(p, yn, &k2) < 0) lo = mid; else hi = mid;
    }
    ode_advance(d, t, y0, t + hi, y);
    t += hi;
    ode_event(p, y, &kind);
    if (kind == 2) break;
    p->phase += 1;
  }
  gsl_odeiv2_driver_free(d);
  *t_peak = t;
  return y[0];
}

/* ---- 1. the dynamic amplification factor ------------------------------------ */

/* The lumped energy tolerance of the single-mass tests: at 1e-7 the
 * undamped peak is already within 1e-12 of the closed form (1e-8 is below
 * what the balance's rounding allows on this start and ends in
 * TT_ERR_BUDGET). */
#define OSCILLATOR_TOLERANCE 1e-7

/* One element of stiffness k on an anchor with a negligible tether: the
 * airborne mass m (with the element's halves) under a step F on the
 * just-taut element is the damped oscillator of zeta = tau omega / 2. */
static void test_daf(void) {
  printf("-- DAF: a step force on a just-taut damped element (one segment)\n");
  const double k = 1e5, l = 1.0, m = 10.0, F = 1000.0, lambda = 1e-9;
  const double m_eff = m + 0.5 * lambda * (l + 2 * l), w = sqrt(k / m_eff);
  /* the snap velocity of a slack start must be > 0: u0 omega / (F / k
   * omega^2) = 1e-3 moves the peak by about 1e-7 of F/k */
  const double u0 = 1e-3 * F / (k / w);
  const double zetas[4] = {0.0, 0.05, 0.1, 0.3};
  for (int i = 0; i < 4; ++i) {
    const double tau = 2 * zetas[i] / w;
    tt_chain c = {0};
    c.cells = 1;
    c.primary = (tt_element){k * l, 1e12, lambda, l, tau, 0};
    c.secondary = (tt_element){k * l, 1e12, lambda, 2 * l, tau, 0};
    tt_system sys = {m, INFINITY, F, 0, u0, 1, 0, 0, ""};
    tt_snap_setup setup;
    tt_snap_setup_init(&setup, &c, NULL, &sys, u0, NULL);
    const oscillator o = {m_eff, k, tau * k, F};
    double t_ref, t_ode;
    const double x_ref = oscillator_peak(&o, u0, &t_ref);
    ode_mass om = {m_eff, F, k, tau * k, INFINITY, 0, 0, INFINITY, 0};
    const double x_ode = ode_peak(&om, u0, t_ref / 200, &t_ode);
    /* the reference itself: GSL's integration, and the u0 -> 0 limit */
    check_close("closed form against GSL odeiv2: the peak", x_ode, x_ref, 1e-10, 0);
    check_close("closed form against GSL odeiv2: its time", t_ode, t_ref, 1e-9, 0);
    check_close("closed form at u0 against DAF(zeta) F/k", x_ref * k / F, daf(zetas[i]), 1e-6, 0);
    tt_lumped_options o1 = {1, 0.0, OSCILLATOR_TOLERANCE, TT_LUMPED_VELOCITY_REST};
    tt_snap_summary out;
    tt_model_stats stats;
    const tt_status s = lumped_summary(&c, NULL, &setup, &o1, &out, &stats);
    if (!check_true(s == TT_OK, "zeta %g: the lumped response ran (%d)", zetas[i], (int)s)) {
      continue;
    }
    const double ratio = out.max_elongation_m * k / F;
    printf("   zeta %.2f (tau %.4g s): peak spring force / F %.8f, closed form %.8f, DAF %.8f "
           "(residual %.2e; %zu steps, energy residual %.2g)\n",
           zetas[i], tau, ratio, x_ref * k / F, daf(zetas[i]), ratio / (x_ref * k / F) - 1,
           stats.steps, stats.energy_residual);
    check_true(fabs(ratio / (x_ref * k / F) - 1) <= 1e-4,
               "zeta %g: peak spring force %.8f F = DAF x F (%.8f) within 1e-4 (%.2e)",
               zetas[i], ratio, x_ref * k / F, ratio / (x_ref * k / F) - 1);
  }
}

/* ---- 2. a suddenly engaged secondary ----------------------------------------
 *
 * One cell on an anchor, negligible tether mass, both elements of the same
 * material (tau): the steady force F > Pp breaks the primary, then the
 * mass flies free through the rest of the slack and the secondary engages
 * at speed.  The reference composes three closed forms:
 *  1. the primary phase is the oscillator (m, kp, cp = tau kp, F) from
 *     x = 0, x' = u0; the primary breaks at the first t1 where its tension
 *     kp x + cp x' reaches Pp (a brent root on the closed form), at
 *     (x1, v1);
 *  2. free flight under F from x1 to the slack D: v2^2 = v1^2 + 2 F (D - x1) / m;
 *  3. the secondary's elongation e = x - D is the oscillator (m, ks,
 *     cs = tau ks, F) from e = 0, e' = v2: its first peak e*.
 * zeta is the secondary's, tau omega_s / 2 (the primary's is
 * zeta sqrt(kp / ks)). */
typedef struct {
  const oscillator *o;
  double u0, load;
} break_root;

static double break_residual(double t, void *params) {
  const break_root *b = params;
  double x, v;
  oscillator_state(b->o, b->u0, t, &x, &v);
  return b->o->k * x + b->o->c * v - b->load;
}

/* The first instant in (0, t_end] at which the oscillator's tension k x +
 * c x' reaches `load` (a grid then brent), with its state. */
static double break_instant(const oscillator *o, double u0, double load, double t_end, double *x,
                            double *v) {
  break_root b = {o, u0, load};
  gsl_function f = {break_residual, &b};
  const int grid = 2000;
  double lo = 0.0, hi = t_end;
  for (int i = 1; i <= grid; ++i) {
    const double t = t_end * i / grid;
    if (break_residual(t, &b) >= 0) {
      lo = t_end * (i - 1) / grid, hi = t;
      break;
    }
  }
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_root_fsolver_set(s, &f, lo, hi);
  for (int it = 0; it < 200; ++it) {
    gsl_root_fsolver_iterate(s);
    lo = gsl_root_fsolver_x_lower(s), hi = gsl_root_fsolver_x_upper(s);
    if (gsl_root_test_interval(lo, hi, 0.0, 1e-15) == GSL_SUCCESS) break;
  }
  const double t1 = gsl_root_fsolver_root(s);
  gsl_root_fsolver_free(s);
  oscillator_state(o, u0, t1, x, v);
  return t1;
}

static void test_engaged_secondary(void) {
  printf("-- a suddenly engaged secondary: the primary breaks under the steady force\n");
  const double m = 10.0, F = 1000.0, lambda = 1e-9;
  const double eap = 1e5, lp = 1.0, pp = 500.0, D = 0.02, ls = lp + D, eas = 2e5 * ls;
  const double kp = eap / lp, ks = eas / ls;
  const double m_eff = m + 0.5 * lambda * (lp + ls), ws = sqrt(ks / m_eff);
  const double u0 = 1e-3 * F / (kp / sqrt(kp / m_eff));
  const double zetas[4] = {0.0, 0.05, 0.1, 0.3};
  for (int i = 0; i < 4; ++i) {
    const double tau = 2 * zetas[i] / ws;
    tt_chain c = {0};
    c.cells = 1;
    c.primary = (tt_element){eap, pp, lambda, lp, tau, 0};
    c.secondary = (tt_element){eas, 1e12, lambda, ls, tau, 0};
    tt_system sys = {m, INFINITY, F, 0, u0, 1, 0, 0, ""};
    tt_snap_setup setup;
    tt_snap_setup_init(&setup, &c, NULL, &sys, u0, NULL);
    /* the reference: three closed-form phases */
    const oscillator primary = {m_eff, kp, tau * kp, F}, secondary = {m_eff, ks, tau * ks, F};
    double tp, x1, v1;
    oscillator_peak(&primary, u0, &tp);
    const double t1 = break_instant(&primary, u0, pp, tp, &x1, &v1);
    const double v2 = sqrt(v1 * v1 + 2 * F / m_eff * (D - x1));
    const double t2 = t1 + (v2 - v1) / (F / m_eff);
    double te;
    const double e_ref = oscillator_peak(&secondary, v2, &te);
    /* ... checked against GSL's integration of the same mass */
    ode_mass om = {m_eff, F, kp, tau * kp, pp, ks, tau * ks, D, 0};
    double t_ode;
    const double x_ode = ode_peak(&om, u0, te / 400, &t_ode);
    check_close("composed closed form against GSL odeiv2: the secondary's peak", x_ode - D, e_ref,
                1e-9, 0);
    check_close("composed closed form against GSL odeiv2: its time", t_ode, t2 + te, 1e-9, 0);
    tt_lumped_options o1 = {1, 0.0, OSCILLATOR_TOLERANCE, TT_LUMPED_VELOCITY_REST};
    tt_snap_summary out;
    tt_model_stats stats;
    const tt_status s = lumped_summary(&c, NULL, &setup, &o1, &out, &stats);
    if (!check_true(s == TT_OK && out.broken_primaries == 1 && out.outcome == TT_OUTCOME_ARRESTED,
                    "zeta %g: the lumped response ran (%d), the primary broke (%zu), arrested",
                    zetas[i], (int)s, out.broken_primaries)) {
      continue;
    }
    const double e = out.max_elongation_m - D;
    printf("   zeta %.2f (tau %.4g s): break at %.6g m, %.6g m/s; engaged at %.6g m/s; secondary "
           "peak %.9g m, closed form %.9g m (residual %.2e; static F/ks %.6g m, %.4f x)\n",
           zetas[i], tau, x1, v1, v2, e, e_ref, e / e_ref - 1, F / ks, e_ref * ks / F);
    check_true(fabs(e / e_ref - 1) <= 1e-4,
               "zeta %g: the secondary's peak elongation %.9g m is the closed form's %.9g m within "
               "1e-4 (%.2e)",
               zetas[i], e, e_ref, e / e_ref - 1);
  }
}

/* ---- 3. the massless limit with material damping, breaks included ----------- */

/* A small deterministic generator for the varied cases (reseeded per
 * case, so that each case is the same whichever others run). */
static uint64_t lcg = UINT64_C(0x9E3779B97F4A7C15);
static double uniform(double lo, double hi) {
  lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
  return lo + (hi - lo) * (double)(lcg >> 11) / 9007199254740992.0;
}


static void set_retardation(tt_chain *c, double tau) {
  c->primary.retardation_time_s = tau;
  c->secondary.retardation_time_s = tau;
  c->connector.retardation_time_s = tau;
}

typedef struct {
  tt_chain chain;
  tt_system system;
  tt_strengths *strengths;
  double velocity;
  double tau_omega;     /* tau sqrt(K_0 / mu): the retardation against the response */
  double first_break, critical; /* the exact model's velocities */
} break_case;

static tt_status exact_summary(const break_case *bc, double velocity, tt_snap_summary *out) {
  tt_snap_setup setup;
  tt_status s = tt_snap_setup_init(&setup, &bc->chain, bc->strengths, &bc->system, velocity, NULL);
  tt_model exact;
  if (s == TT_OK) {
    s = tt_model_prepare(&exact, tt_model_for_role(TT_ROLE_REFERENCE), &bc->chain,
                         bc->strengths, (double)bc->chain.cells, NULL, NULL);
    if (s == TT_OK) s = tt_model_summary(&exact, &setup, out);
    tt_model_release(&exact);
  }
  return s;
}

/* The exact model's outcome and broken primaries are the same at
 * velocity (1 +- 3 %): the case is not on an edge of the massless answer. */
static int robust(const break_case *bc, double velocity) {
  tt_snap_summary a, lo, hi;
  exact_summary(bc, velocity, &a);
  exact_summary(bc, 0.97 * velocity, &lo);
  exact_summary(bc, 1.03 * velocity, &hi);
  return a.outcome == lo.outcome && a.outcome == hi.outcome &&
         a.broken_primaries == lo.broken_primaries && a.broken_primaries == hi.broken_primaries;
}

/* Case 0 is test_lumped.c's 3-cell chain at half its critical velocity
 * (every primary breaks); the others are drawn: 1 to 6 cells, connectors
 * on the odd ones, an anchor or a free station, traction, scatter; a snap
 * between the exact model's first-break and critical velocities (arrested
 * after breaks) or above the critical one (index % 4 == 3: failed). */
static void make_break_case(break_case *bc, int index) {
  memset(bc, 0, sizeof *bc);
  lcg = UINT64_C(0x9E3779B97F4A7C15) + UINT64_C(0x2545F4914F6CDD1D) * (uint64_t)index;
  tt_chain *c = &bc->chain;
  tt_system *sys = &bc->system;
  sys->has_snap_velocity = 1;
  if (index == 0) {
    c->cells = 3;
    c->primary = (tt_element){1e5, 2000, 0, 0.5, 0, 0};
    c->secondary = (tt_element){2e5, 8000, 0, 0.5125, 0, 0};
    sys->airborne_mass_kg = 10;
    sys->station_mass_kg = INFINITY;
  } else {
    c->cells = 1 + (size_t)(index % 6);
    const double eap = uniform(5e4, 5e5), pp = uniform(1000, 5000), lp = uniform(0.3, 2.0);
    const double stretch = pp * lp / eap;
    c->primary = (tt_element){eap, pp, 0, lp, 0, 0};
    c->secondary = (tt_element){uniform(1.5, 3) * eap, uniform(2.5, 4) * pp, 0,
                                lp + stretch * uniform(1.5, 20), 0, 0};
    c->has_connector = index % 2 == 1;
    if (c->has_connector) {
      c->connector = (tt_element){uniform(3, 10) * eap, 6.0 * pp, 0, uniform(0.01, 0.1) * lp, 0,
                                  0};
    }
    const double m = uniform(5, 50);
    sys->airborne_mass_kg = m;
    sys->station_mass_kg = index % 3 == 0 ? (double)INFINITY : uniform(10, 100) * m;
    sys->airborne_force_N = index % 5 == 2 || index % 5 == 4 ? 0.2 * pp : 0.0;
    sys->station_force_N = index % 5 == 4 && index % 3 != 0 ? 0.05 * pp : 0.0;
    if (index % 3 == 1) {
      tt_scatter sc = {1, 20.0, (uint64_t)(2000 + index)};
      tt_strengths_create(c, &sc, &bc->strengths, NULL);
    }
  }
  const double mu = tt_system_reduced_mass(sys), feff = tt_system_effective_force(sys);
  tt_stage first;
  tt_chain_stage(c, bc->strengths, 0, &first);
  const double t0 = first.threshold_N, c0 = first.compliance_mpN;
  bc->first_break = sqrt(2 * (0.5 * t0 * t0 * c0 - feff * t0 * c0) / mu);
  tt_exact_critical_velocity(c, bc->strengths, mu, feff, &bc->critical);
  bc->tau_omega = index == 0 ? 3e-3 : uniform(2e-3, 6e-3);
  set_retardation(c, bc->tau_omega / sqrt(first.stiffness_Npm / mu));
  if (index == 0) {
    bc->velocity = 0.5 * bc->critical;
  } else {
    /* between the first break and failure, off the edges of the massless
     * answer; where that window has no such velocity (the first break
     * fails the tether, or nearly), above the critical velocity */
    int found = 0;
    for (int attempt = 0; attempt < 50 && index % 4 != 3 && !found; ++attempt) {
      bc->velocity = bc->first_break + uniform(0.15, 0.85) * (bc->critical - bc->first_break);
      found = robust(bc, bc->velocity);
    }
    if (!found) bc->velocity = uniform(1.2, 1.6) * bc->critical;
  }
  sys->snap_velocity_mps = bc->velocity;
}

#define LIMIT_CASES 12
static const double limit_ratios[3] = {1e-2, 1e-4, 1e-6};

/* One case at the three mass ratios: the table's line and the assertions
 * at 1e-6; *worst_peak the largest |peak / exact - 1| so far; *within
 * counts the cases whose peak is within 1 % of the exact model's. */
static void limit_case_run(int index, double *worst_peak, int *within) {
  break_case bc;
  make_break_case(&bc, index);
  tt_snap_summary exact;
  exact_summary(&bc, bc.velocity, &exact);
  tt_snap_setup setup;
  tt_snap_setup_init(&setup, &bc.chain, bc.strengths, &bc.system, bc.velocity, NULL);
  /* the slack left when a primary breaks, against its stretch then: where
   * the relaxing neighbours close it, the secondary engages at their
   * relaxation speed (about stretch / tau) */
  const double stretch = bc.chain.primary.breaking_load_N * tt_element_compliance(&bc.chain.primary);
  const double margin = (tt_chain_slack(&bc.chain) - stretch) / stretch;
  printf("   %2d  %zu %-7s %-3s %-3s %-4s %5.2f %6.4f  %4.2f  %-8s %zu", index, bc.chain.cells,
         isinf(bc.system.station_mass_kg) ? "anchor" : "station",
         bc.system.airborne_force_N > 0 ? "F1" : "-", bc.strengths ? "sc" : "-",
         bc.chain.has_connector ? "conn" : "-", margin, bc.tau_omega, bc.velocity / bc.critical,
         tt_outcome_str(exact.outcome), exact.broken_primaries);
  tt_lumped_options o = {1, 0.0, 1e-6, TT_LUMPED_VELOCITY_LINEAR};
  tt_snap_summary l[3];
  tt_status st[3];
  for (int r = 0; r < 3; ++r) {
    set_mass_ratio(&bc.chain, limit_ratios[r], bc.system.airborne_mass_kg);
    st[r] = lumped_summary(&bc.chain, bc.strengths, &setup, &o, &l[r], NULL);
    if (st[r] != TT_OK) {
      printf(" | status %d", (int)st[r]);
      continue;
    }
    printf(" | %-8s %zu %6.4f %6.4f", tt_outcome_str(l[r].outcome), l[r].broken_primaries,
           l[r].peak_force_N / exact.peak_force_N, l[r].max_elongation_m / exact.max_elongation_m);
  }
  printf("\n");
  if (!check_true(st[2] == TT_OK, "case %d: the lumped response at 1e-6 ran (%d)", index,
                  (int)st[2])) {
    tt_strengths_destroy(bc.strengths);
    return;
  }
  const double peak = l[2].peak_force_N / exact.peak_force_N;
  if (fabs(peak - 1) > *worst_peak) *worst_peak = fabs(peak - 1);
  check_true(l[2].outcome == exact.outcome && l[2].broken_primaries == exact.broken_primaries,
             "case %d at 1e-6: the exact model's outcome (%s, lumped %s) and broken primaries "
             "(%zu, lumped %zu)",
             index, tt_outcome_str(exact.outcome), tt_outcome_str(l[2].outcome),
             exact.broken_primaries, l[2].broken_primaries);
  /* Where a secondary engages while its joint still moves at the rate
   * the chain's relaxation (e / tau) gives it, its dashpot pulls
   * C_s e / tau = K_s e at once: an engagement the Kelvin-Voigt law itself
   * gives, whatever the mass (MODEL.md section 13); the peak is then
   * above the massless one, never below.  Elsewhere it is the massless
   * one. */
  if (fabs(peak - 1) <= 1e-2) {
    *within += 1;
  } else {
    printf("   case %d: not within 1 %% (margin %.3g, %zu cells): the lumped peak is %.3f x "
           "the massless one\n",
           index, margin, bc.chain.cells, peak);
  }
  check_true(peak >= 1 - 1e-2, "case %d at 1e-6: the peak force is at least the exact model's "
             "(less 1 %%; ratio %.5f)", index, peak);
  tt_strengths_destroy(bc.strengths);
}

static void test_massless_limit_damped(void) {
  printf("-- massless limit with material damping, breaks included (one segment per element)\n");
  printf("   case: cells, station, traction, scatter, connectors, (D - Pp cp) / (Pp cp), tau "
         "omega_0, u0 / u_crit, exact outcome and broken;\n   then at tether / airborne mass 1e-2 | 1e-4 | 1e-6: lumped "
         "outcome, broken, peak force / exact, max elongation / exact\n");
  double worst = 0.0;
  int within = 0;
  for (int index = 0; index < LIMIT_CASES; ++index) limit_case_run(index, &worst, &within);
  printf("   largest |peak force / exact - 1| at 1e-6: %.3g\n", worst);
  /* the bar: at least 8 chains with breaks where the lumped peak
   * is the massless one within 1 % (found: 10 of 12.  Case 0, 2.8 x, is
   * the engagement the slack argument predicts (margin 0.25 < 2); case 5,
   * 1.35 x at 1e-2, 1e-4 and 1e-6 alike and converged in the step, is not
   * (margin 6.91 > 5): open, MODEL.md section 13) */
  check_true(within >= 8, "%d of %d chains: peak force within 1 %% of the exact model's at 1e-6 "
             "(at least 8)", within, LIMIT_CASES);
}

/* Undamped, the limit does not come back after a break: the released
 * joints take up the slack at a speed that grows as the mass shrinks and
 * the secondary's engagement is an impact (test_lumped.c's 3-cell chain,
 * case 0 above without its dashpots). */
static void test_no_limit_undamped(void) {
  printf("-- undamped: no massless limit after a break (case 0 without dashpots)\n");
  break_case bc;
  make_break_case(&bc, 0);
  set_retardation(&bc.chain, 0.0);
  tt_snap_summary exact;
  exact_summary(&bc, bc.velocity, &exact);
  tt_snap_setup setup;
  tt_snap_setup_init(&setup, &bc.chain, NULL, &bc.system, bc.velocity, NULL);
  tt_lumped_options o = {1, 0.0, 1e-6, TT_LUMPED_VELOCITY_REST};
  for (int r = 0; r < 3; ++r) {
    set_mass_ratio(&bc.chain, limit_ratios[r], bc.system.airborne_mass_kg);
    tt_snap_summary l;
    const tt_status s = lumped_summary(&bc.chain, NULL, &setup, &o, &l, NULL);
    if (!check_true(s == TT_OK, "ratio %g runs (%d)", limit_ratios[r], (int)s)) continue;
    printf("   ratio %g: peak force %.6g N against the massless %.6g N (x %.3f)\n",
           limit_ratios[r], l.peak_force_N, exact.peak_force_N,
           l.peak_force_N / exact.peak_force_N);
    if (r == 2) {
      check_true(l.peak_force_N > 1.3 * exact.peak_force_N,
                 "undamped at 1e-6: the peak force stays > 1.3 x the massless one (x %.3f)",
                 l.peak_force_N / exact.peak_force_N);
    }
  }
}

/* ---- 4. wave attenuation: the Kelvin-Voigt rod --------------------------------
 *
 * A uniform rod, stress E (eps + tau eps'), density rho: rho u_tt = E (u_xx +
 * tau u_xxt).  Laplace-transformed, rho s^2 U = E (1 + tau s) U_xx, so a
 * wave travels as exp(-gamma x), gamma = s / (c sqrt(1 + tau s)), c =
 * sqrt(E / rho).  Its end x = 0 driven at velocity v H(t) (U(0) = v / s^2)
 * and its end x = L fixed: the reflection at a fixed end doubles the
 * stress there (U = a (exp(-gamma x) - exp(-gamma (2L - x))), so U_x(L) =
 * 2 x the incident wave's), and until the reflection comes back (3 L / c)
 * the station-end tension is
 *     P(s) = 2 rho c A v sqrt(1 + tau s) / s exp(-s (L/c) / sqrt(1 + tau s)).
 * For L >> c tau, 1 / sqrt(1 + tau s) = 1 - tau s / 2 + 3 tau^2 s^2 / 8 - ...:
 *     exp(-s L/c) exp(s^2 tau L / (2c)) (1 + O(s^3 tau^2 L / c, tau s)),
 * the transform of a delay L/c convolved with a Gaussian of time variance
 * sigma^2 = tau L / c: the step front arrives as 2 rho c A v Phi((t - L/c) /
 * sigma): 50 % at L/c, 16 % to 84 % in 2 sigma.  The neglected terms move
 * the 50 % point by about -(1/2 + 3/8) tau (the factor sqrt(1 + tau s) is a
 * time advance tau/2, the cubic cumulant 9 tau^2 L / (4c) shifts the median
 * by -3 tau / 8): relative to L/c, 7/8 tau c / L.  The transfer function is
 * also inverted numerically (the Bromwich integral by GSL quadrature) to
 * check the closed form.  The lumped chain of N segments adds its own dispersion:
 * a front rising over about (L/c) N^(-2/3) (an Airy front), measured
 * undamped below and small against 2 sigma. */

typedef double complex (*laplace_fn)(double complex s, const void *params);

typedef struct {
  laplace_fn F;
  const void *params;
  double t, gamma;
} bromwich_point;

static double bromwich_integrand(double w, void *params) {
  const bromwich_point *b = params;
  const double complex s = CMPLX(b->gamma, w);
  return creal(b->F(s, b->params) * cexp(s * b->t));
}

/* f(t) from its Laplace transform F (real on the real axis, singular only
 * left of Re s = 1): the Bromwich integral on Re s = 1, (1/pi) int_0^W
 * Re(F(s) exp(s t)) dw by GSL's adaptive Gauss-Kronrod; W = 2000 is far
 * beyond where these transforms have decayed (exp(-eps w^2 / 2)). */
static double bromwich(laplace_fn F, const void *params, double t) {
  bromwich_point b = {F, params, t, 1.0};
  gsl_function f = {bromwich_integrand, &b};
  gsl_integration_workspace *ws = gsl_integration_workspace_alloc(10000);
  double r = NAN, err;
  gsl_integration_qag(&f, 0.0, 2000.0, 1e-13, 1e-12, 10000, GSL_INTEG_GAUSS61, ws, &r, &err);
  gsl_integration_workspace_free(ws);
  return r / M_PI;
}

/* exp(-s + eps s^2 / 2) / s: the closed form's own transform, whose
 * inverse is Phi((t - 1) / sqrt(eps)): the check of the inversion. */
static double complex gaussian_step(double complex s, const void *params) {
  const double eps = *(const double *)params;
  return cexp(-s + 0.5 * eps * s * s) / s;
}

/* The station-end tension over 2 rho c A v, time in units of L/c, eps =
 * tau c / L. */
static double complex kv_station(double complex s, const void *params) {
  const double eps = *(const double *)params;
  const double complex q = csqrt(1 + eps * s);
  return q / s * cexp(-s / q);
}

typedef struct {
  double eps;
  double level;
} kv_root;

static double kv_residual(double t, void *params) {
  const kv_root *k = params;
  return bromwich(kv_station, &k->eps, t) - k->level;
}

/* The first time the Kelvin-Voigt rod's station tension reaches `level` x
 * 2 rho c A v (t in L/c). */
static double kv_crossing(double eps, double level) {
  kv_root k = {eps, level};
  gsl_function f = {kv_residual, &k};
  double lo = 0.5, hi = 0.5;
  while (kv_residual(hi, &k) < 0) lo = hi, hi += 0.002;
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_root_fsolver_set(s, &f, lo, hi);
  for (int it = 0; it < 100; ++it) {
    gsl_root_fsolver_iterate(s);
    lo = gsl_root_fsolver_x_lower(s), hi = gsl_root_fsolver_x_upper(s);
    if (gsl_root_test_interval(lo, hi, 1e-13, 0.0) == GSL_SUCCESS) break;
  }
  const double t = gsl_root_fsolver_root(s);
  gsl_root_fsolver_free(s);
  return t;
}

/* The station-end force's first crossings of 16, 50 and 84 % of the
 * plateau, interpolated between samples. */
typedef struct {
  double plateau, stop;
  double previous_t, previous_f;
  double crossing[3];
} front_probe;

static const double front_levels[3] = {0.16, 0.5, 0.84};

static int front_sample(void *user, const tt_model_sample *s) {
  front_probe *p = user;
  const double f = s->force_station_N / p->plateau;
  for (int i = 0; i < 3; ++i) {
    if (!(p->crossing[i] > 0) && f >= front_levels[i] && s->time_s > 0) {
      const double w = (front_levels[i] - p->previous_f) / (f - p->previous_f);
      p->crossing[i] = p->previous_t + w * (s->time_s - p->previous_t);
    }
  }
  p->previous_t = s->time_s;
  p->previous_f = f;
  return s->time_s < p->stop;
}

/* The front at the station of a rod of N segments and retardation tau
 * [s]: crossings[3] in units of L/c; returns the lumped status. */
static tt_status rod_front(size_t segments, double tau, double crossings[3], double *seconds) {
  const double E = 1.1e11, rho = 975, A = 1e-5, L = 100, v = 10;
  const double cw = sqrt(E / rho), transit = L / cw;
  tt_chain c = {0};
  c.cells = 1;
  c.primary = (tt_element){E * A, 1e12, rho * A, L, tau, 0};
  /* a slack secondary rides with its primary: nearly massless here */
  c.secondary = (tt_element){E * A, 1e12, 1e-9 * rho * A, 2 * L, tau, 0};
  /* heavy enough that the struck end keeps its speed while it emits the
   * front (it slows by rho A L / M x 0.2 = 2e-3 over that) */
  tt_system sys = {100 * rho * A * L, INFINITY, 0, 0, v, 1, 0, 0, ""};
  tt_snap_setup setup;
  tt_snap_setup_init(&setup, &c, NULL, &sys, v, NULL);
  tt_lumped_options o = {segments, 0.0, 1e-4, TT_LUMPED_VELOCITY_REST};
  tt_lumped *l = NULL;
  tt_status s = tt_lumped_create(&c, NULL, &o, &l, NULL);
  front_probe p = {2 * rho * cw * A * v, 1.6 * transit, 0, 0, {0, 0, 0}};
  tt_snap_summary out;
  const clock_t start = clock();
  if (s == TT_OK) s = tt_lumped_response(l, &setup, transit / 4000, front_sample, &p, &out, NULL);
  *seconds = (double)(clock() - start) / CLOCKS_PER_SEC;
  tt_lumped_destroy(l);
  for (int i = 0; i < 3; ++i) crossings[i] = p.crossing[i] / transit;
  return s == TT_ERR_IO ? TT_OK : s;
}

static void test_wave_attenuation(void) {
  printf("-- wave attenuation: the Kelvin-Voigt rod's front at a fixed end\n");
  const double L = 100, cw = sqrt(1.1e11 / 975), eps = 4e-3, tau = eps * L / cw;
  /* the inversion itself, on the closed form's transform */
  double worst = 0.0;
  for (int i = -4; i <= 4; ++i) {
    const double t = 1 + 0.05 * i;
    const double phi = 0.5 * gsl_sf_erfc(-(t - 1) / sqrt(2 * eps));
    worst = fmax(worst, fabs(bromwich(gaussian_step, &eps, t) - phi));
  }
  check_true(worst < 1e-10, "the Bromwich inversion of exp(-s + eps s^2 / 2) / s is Phi((t - 1) / "
                            "sqrt(eps)) within 1e-10 (%.2g)",
             worst);
  const double sigma = sqrt(eps); /* sqrt(tau L / c) in units of L/c */
  double kv[3];
  for (int i = 0; i < 3; ++i) kv[i] = kv_crossing(eps, front_levels[i]);
  printf("   tau c / L = %g (tau %.4g s): closed form 50 %% at 1, 16-84 %% rise 2 sigma = %.5f L/c; "
         "the rod's transfer function inverted: %.5f, %.5f\n",
         eps, tau, 2 * sigma, kv[1], kv[2] - kv[0]);
  check_close("inverted Kelvin-Voigt rod: 50 % at L/c", kv[1], 1.0, 5e-3, 0);
  check_close("... and at (1 - 7/8 tau c / L) L/c, the next order", kv[1], 1 - 0.875 * eps, 2e-4,
              0);
  check_close("inverted Kelvin-Voigt rod: rise 2 sqrt(tau L / c)", kv[2] - kv[0], 2 * sigma, 2e-2,
              0);
  const size_t N = 800;
  double undamped[3], damped[3], t_undamped, t_damped;
  const tt_status su = rod_front(N, 0.0, undamped, &t_undamped);
  const tt_status sd = rod_front(N, tau, damped, &t_damped);
  if (!check_true(su == TT_OK && sd == TT_OK, "the rods ran (%d, %d)", (int)su, (int)sd)) return;
  printf("   %zu segments undamped: 50 %% at %.5f L/c, rise %.5f L/c (%.3g x 2 sigma; %.2f s)\n", N,
         undamped[1], undamped[2] - undamped[0], (undamped[2] - undamped[0]) / (2 * sigma),
         t_undamped);
  printf("   %zu segments, tau: 50 %% at %.5f L/c, rise %.5f L/c (%.4f x 2 sigma, %.4f x the "
         "inverted rod's; %.2f s)\n",
         N, damped[1], damped[2] - damped[0], (damped[2] - damped[0]) / (2 * sigma),
         (damped[2] - damped[0]) / (kv[2] - kv[0]), t_damped);
  check_true(undamped[2] - undamped[0] < 0.25 * 2 * sigma,
             "the chain's own rise %.5f L/c is small against 2 sigma = %.5f L/c",
             undamped[2] - undamped[0], 2 * sigma);
  check_close("the damped front's 50 % arrives at L/c", damped[1], 1.0, 1e-2, 0);
  check_close("the damped front's 16-84 % rise is 2 sqrt(tau L / c)", damped[2] - damped[0],
              2 * sigma, 3e-2, 0);
  check_close("the damped front's 50 % against the inverted rod's", damped[1], kv[1], 3e-3, 0);
  check_close("the damped front's rise against the inverted rod's", damped[2] - damped[0],
              kv[2] - kv[0], 2e-2, 0);
}

int main(void) {
  gsl_set_error_handler_off();
  test_daf();
  test_engaged_secondary();
  test_wave_attenuation();
  test_massless_limit_damped();
  test_no_limit_undamped();
  return check_report();
}
