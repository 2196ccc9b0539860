/* test_arc.c: the universal linear-law arc (arc.h) against direct
 * closed forms (harmonic, exponential, parabolic) and GSL's odeiv2, for
 * every sign of the stiffness and across the series/library switch. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>

#include "arc.h"
#include "check.h"

typedef struct {
  double a0, kappa;
} arc_params;

static int rhs(double t, const double y[], double f[], void *params) {
  (void)t;
  const arc_params *p = params;
  f[0] = y[1];
  f[1] = p->a0 - p->kappa * y[0];
  return GSL_SUCCESS;
}

static void ode_state(double t, double v0, double a0, double kappa, double *x, double *v) {
  arc_params p = {a0, kappa};
  gsl_odeiv2_system sys = {rhs, NULL, 2, &p};
  gsl_odeiv2_driver *driver =
      gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-6 * (t > 0 ? t : 1), 1e-15, 1e-14);
  double y[2] = {0, v0}, t0 = 0;
  gsl_odeiv2_driver_apply(driver, &t0, t, y);
  gsl_odeiv2_driver_free(driver);
  *x = y[0];
  *v = y[1];
}

static void test_chord_factor(void) {
  /* continuity across the switch at |q| = 1/64 and agreement with atan/artanh */
  const double qs[] = {0.015625 * (1 - 1e-12), 0.015625 * (1 + 1e-12), -0.015625 * (1 - 1e-12),
                       -0.015625 * (1 + 1e-12), 1e-3, -1e-3, 0.3, -0.3, 5.0};
  for (size_t i = 0; i < sizeof qs / sizeof qs[0]; ++i) {
    const double q = qs[i];
    const double expected = q > 0 ? atan(sqrt(q)) / sqrt(q) : atanh(sqrt(-q)) / sqrt(-q);
    char name[64];
    snprintf(name, sizeof name, "chord factor G(%.17g)", q);
    check_close(name, tt_arc_chord_factor(q), expected, 4e-16, 0);
  }
  check_close("chord factor G(0)", tt_arc_chord_factor(0), 1.0, 0, 0);
}

static void test_follow(void) {
  /* (v0, a0, kappa, s_end): swings, exponential runs, parabolas, near-zero stiffness */
  const double cases[][4] = {
      {3.7, -2.385, 41.3, 0.05},     {3.7, -2.385, 41.3, 5.0},  /* reach / stop */
      {3.7, 12.5, 41.3, 2.0},        {0.0, 12.5, 41.3, 2.0},    /* accelerate, swing back */
      {3.7, -2.385, -7.5, 0.3},      {3.7, -9.5, -7.5, 2.0},    /* exponential: reach / dip to a stop */
      {3.7, 1.25, -7.5, 2.0},        {3.7, -2.385, 0.0, 1.0},   /* accelerate away / parabola */
      {3.7, -2.385, 1e-12, 2.0},     {3.7, -2.385, -1e-12, 2.0},
      {3.7, -30.0, 0.0, 2.0},        {0.0, -1.0, 5.0, 1.0},     /* parabola stops / at rest, pulled back */
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    const double v0 = cases[i][0], a0 = cases[i][1], kappa = cases[i][2], s_end = cases[i][3];
    tt_arc_result arc;
    tt_arc_follow(s_end, v0, v0 * v0, a0, kappa, &arc);
    /* the state at the returned duration must be where the arc says it is */
    double x, v, xo, vo;
    tt_arc_state(arc.duration, v0, a0, kappa, &x, &v);
    ode_state(arc.duration, v0, a0, kappa, &xo, &vo);
    char name[96];
    snprintf(name, sizeof name, "arc %zu: position at the end (closed form)", i);
    check_close(name, x, arc.distance, 1e-12, s_end);
    snprintf(name, sizeof name, "arc %zu: position at the end (odeiv2)", i);
    check_close(name, xo, arc.distance, 1e-10, s_end);
    snprintf(name, sizeof name, "arc %zu: speed at the end (odeiv2)", i);
    check_close(name, vo, arc.end_speed, 1e-9, v0 + sqrt(fabs(a0) * s_end));
    /* stopped arcs: the speed is 0 there and positive just before */
    if (arc.stopped && arc.duration > 0) {
      double xb, vb;
      tt_arc_state(arc.duration * (1 - 1e-6), v0, a0, kappa, &xb, &vb);
      check_true(vb > 0 && fabs(v) < 1e-9 * (v0 + fabs(a0)), "arc %zu: stops (v = %.3g)", i, v);
    }
  }
}

static void test_states(void) {
  /* the state evaluator against the textbook forms, on both sides of the series switch */
  const double kappas[] = {41.3, -7.5, 1e-9, -1e-9};
  const double times[] = {1e-4, 0.0154, 0.0156, 0.3};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      const double k = kappas[i], t = times[j], v0 = 3.7, a0 = -2.385;
      double x, v;
      tt_arc_state(t, v0, a0, k, &x, &v);
      double xe, ve;
      if (k > 0) {
        const double w = sqrt(k);
        xe = v0 * sin(w * t) / w + a0 * (1 - cos(w * t)) / k;
        ve = v0 * cos(w * t) + a0 * sin(w * t) / w;
      } else {
        const double g = sqrt(-k);
        xe = v0 * sinh(g * t) / g + a0 * (cosh(g * t) - 1) / (-k);
        ve = v0 * cosh(g * t) + a0 * sinh(g * t) / g;
      }
      if (fabs(k) < 1e-6) { /* textbook forms lose digits: compare with the parabola */
        xe = v0 * t + 0.5 * a0 * t * t - k * (v0 * t * t * t / 6 + a0 * t * t * t * t / 24);
        ve = v0 + a0 * t - k * (v0 * t * t / 2 + a0 * t * t * t / 6);
      }
      char name[96];
      snprintf(name, sizeof name, "state kappa=%g t=%g position", k, t);
      check_close(name, x, xe, 1e-13, v0 * t);
      snprintf(name, sizeof name, "state kappa=%g t=%g speed", k, t);
      check_close(name, v, ve, 1e-13, v0);
    }
  }
}

int main(void) {
  gsl_set_error_handler_off();
  test_chord_factor();
  test_follow();
  test_states();
  return check_report();
}
