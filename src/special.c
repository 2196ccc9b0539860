/* special.c: digamma by recurrence and asymptotic series. */
#include "special.h"

#include <math.h>

/* -B_2k / (2k) for k = 1..7: the coefficients of x^-2k in psi(x). */
static const double asymptotic[] = {
    -1.0 / 12.0, 1.0 / 120.0, -1.0 / 252.0, 1.0 / 240.0,
    -1.0 / 132.0, 691.0 / 32760.0, -1.0 / 12.0,
};

/* The series part: sum of asymptotic[k] x^-2(k+1), for x >= 10. */
static double series(double x) {
  const double r = 1.0 / (x * x);
  double sum = 0.0;
  for (int k = 6; k >= 0; --k) sum = (sum + asymptotic[k]) * r;
  return sum;
}

double tt_digamma(double x) {
  if (!(x > 0) || isinf(x)) return isinf(x) && x > 0 ? INFINITY : NAN;
  double shift = 0.0;
  while (x < 10.0) {
    shift -= 1.0 / x;
    x += 1.0;
  }
  return shift + log(x) - 0.5 / x + series(x);
}

double tt_digamma_difference(double z, double n) {
  if (!(z > 0) || !(n >= 0) || isinf(z)) return NAN;
  if (n == 0) return 0.0;
  if (z < 10.0) return tt_digamma(z + n) - tt_digamma(z);
  /* Both arguments large: difference term by term, so no digit is lost. */
  const double w = z + n;
  return log1p(n / z) + 0.5 * n / (z * w) + (series(w) - series(z));
}
