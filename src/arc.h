/* arc.h: motion of the reduced mass under a linear force law, in closed
 * form, for every sign of the stiffness.
 *
 * Within one phase of any model the tether force is linear in the
 * elongation, P = P0 + K (d - d0), so x = d - d0 obeys
 *     x'' = a0 - kappa x,   a0 = (Feff - P0) / mu,   kappa = K / mu,
 * with x(0) = 0, x'(0) = v0 >= 0.  kappa > 0 is a harmonic swing (taut
 * phases), kappa < 0 an exponential one (a falling yield line), kappa = 0
 * a parabola (slack phases).  Everything here is written in the "universal"
 * form that is well conditioned as kappa passes through zero:
 *
 *   - energy: v^2 = v0^2 + 2 a0 x - kappa x^2, carried as v^2;
 *   - the chord rule: the time between two points of one arc with speeds
 *     v0, v1 >= 0 a distance s apart is
 *         t = 2 s / (v0 + v1) * G(kappa s^2 / (v0 + v1)^2),
 *     G(q) = atan(sqrt q) / sqrt q (q > 0), artanh(sqrt -q) / sqrt -q
 *     (q < 0), 1 (q = 0), from tan(w t / 2) = w s / (v0 + v1) for a swing
 *     (tanh for the exponential case);
 *   - the state at time t: x = v0 S(t) + a0 C2(t), v = v0 C(t) + a0 S(t),
 *     with C, S, C2 the cosine, sine / w and (1 - cosine) / w^2 of the
 *     swing (hyperbolic for kappa < 0), by series near kappa t^2 = 0.
 *
 * Pure inline functions: they are the inner loop of every model. */
#ifndef TT_ARC_H
#define TT_ARC_H

#include <math.h>

/* G(q) of the chord rule.  For |q| < 1/64 the series
 * sum (-q)^k / (2k + 1) to k = 8 is exact to rounding (the next term is
 * below 2^-54 / 19); beyond it the library's atan or log1p. */
static inline double tt_arc_chord_factor(double q) {
  if (fabs(q) < 0.015625) {
    double sum = 1.0 / 17.0;
    sum = sum * q - 1.0 / 15.0;
    sum = sum * q + 1.0 / 13.0;
    sum = sum * q - 1.0 / 11.0;
    sum = sum * q + 1.0 / 9.0;
    sum = sum * q - 1.0 / 7.0;
    sum = sum * q + 1.0 / 5.0;
    sum = sum * q - 1.0 / 3.0;
    return 1.0 + q * sum;
  }
  if (q > 0) {
    const double r = sqrt(q);
    return atan(r) / r;
  }
  const double r = sqrt(-q);
  return 0.5 * log1p(2.0 * r / (1.0 - r)) / r;
}

/* Time to cover a distance s >= 0 from speed v0 to speed v1 along one arc
 * (v0, v1 >= 0; both zero only for the half swing of a pull from rest). */
static inline double tt_arc_time(double s, double v0, double v1, double kappa) {
  const double sum = v0 + v1;
  if (s <= 0) return 0.0;
  if (sum <= 0) {
    /* from rest to rest: half a swing (only a swing can do that) */
    return kappa > 0 ? 3.14159265358979323846 / sqrt(kappa) : 0.0;
  }
  const double ratio = s / sum;
  return 2.0 * ratio * tt_arc_chord_factor(kappa * ratio * ratio);
}

/* Outcome of following an arc up to a distance s_end. */
typedef struct {
  int stopped;           /* 1: the speed reaches 0 first (at distance `distance`) */
  double distance;       /* s_end, or where it stops */
  double duration;       /* time taken */
  double end_speed;      /* speed at the end (0 when stopped) */
  double end_speed_sq;   /* its square, from the energy balance */
} tt_arc_result;

/* Follows the arc x'' = a0 - kappa x from x = 0 at speed v0 (v0^2 given
 * exactly as v0_sq) towards x = s_end >= 0.  Reaching s_end with zero
 * speed counts as reaching it. */
static inline void tt_arc_follow(double s_end, double v0, double v0_sq, double a0,
                                 double kappa, tt_arc_result *out) {
  const double end_sq = v0_sq + s_end * (2.0 * a0 - kappa * s_end);
  int stops = end_sq < 0.0;
  double stop = 0.0;
  if (!stops && kappa < 0.0 && a0 < 0.0) {
    /* convex v^2(x): it may dip below zero between the ends */
    const double x_min = a0 / kappa;
    if (x_min < s_end && v0_sq + a0 * x_min < 0.0) stops = 1;
  }
  if (stops) {
    /* first root of v0^2 + 2 a0 x - kappa x^2, rationalised */
    const double disc = a0 * a0 + kappa * v0_sq;
    const double root = sqrt(disc > 0.0 ? disc : 0.0);
    if (a0 > 0.0) {
      stop = (a0 + root) / kappa;  /* kappa > 0 here: it swings back */
    } else {
      const double denominator = root - a0;
      stop = denominator > 0.0 ? v0_sq / denominator : 0.0;
    }
    if (stop > s_end) stop = s_end;
    if (stop < 0.0) stop = 0.0;
    out->stopped = 1;
    out->distance = stop;
    out->end_speed = 0.0;
    out->end_speed_sq = 0.0;
    out->duration = tt_arc_time(stop, v0, 0.0, kappa);
    return;
  }
  out->stopped = 0;
  out->distance = s_end;
  out->end_speed_sq = end_sq;
  out->end_speed = sqrt(end_sq);
  out->duration = tt_arc_time(s_end, v0, out->end_speed, kappa);
}

/* Position x and speed v at time t on the arc. */
static inline void tt_arc_state(double t, double v0, double a0, double kappa, double *x,
                                double *v) {
  const double u = kappa * t * t;
  double c, s_over_t, c2_over_t2;
  if (fabs(u) < 0.01) {
    /* series of cos, sin(w t)/(w t), (1 - cos)/(w t)^2 in u = (w t)^2 */
    c = 1.0 + u * (-1.0 / 2 + u * (1.0 / 24 + u * (-1.0 / 720 + u * (1.0 / 40320 +
                                                                   u * (-1.0 / 3628800)))));
    s_over_t = 1.0 + u * (-1.0 / 6 + u * (1.0 / 120 + u * (-1.0 / 5040 + u * (1.0 / 362880 +
                                                                           u * (-1.0 / 39916800)))));
    c2_over_t2 = 0.5 + u * (-1.0 / 24 + u * (1.0 / 720 + u * (-1.0 / 40320 + u * (1.0 / 3628800 +
                                                                               u * (-1.0 / 479001600)))));
  } else if (kappa > 0) {
    const double w = sqrt(kappa), wt = w * t;
    c = cos(wt);
    s_over_t = sin(wt) / wt;
    c2_over_t2 = (1.0 - c) / u;
  } else {
    const double g = sqrt(-kappa), gt = g * t;
    c = cosh(gt);
    s_over_t = sinh(gt) / gt;
    c2_over_t2 = (1.0 - c) / u;
  }
  *x = t * (v0 * s_over_t + a0 * t * c2_over_t2);
  *v = v0 * c + a0 * t * s_over_t;
}

#endif
