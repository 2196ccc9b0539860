/* special.h: the digamma function, for closed-form sums over the stages.
 *
 * The approximate model sums 1 / (c0 + b delta) over the stages of a long
 * chain; that harmonic-like sum is a difference of digamma values, which
 * makes the sum O(1) and defined for a real number of cells.  C's libm has
 * no digamma (tgamma and lgamma only), and the library does not link GSL,
 * so it is written here: recurrence up to x >= 10, then the asymptotic
 * series to x^-14, accurate to a few ulp; tests compare it with GSL's
 * gsl_sf_psi. */
#ifndef TT_SPECIAL_H
#define TT_SPECIAL_H

/* psi(x) = Gamma'(x) / Gamma(x) for x > 0; NaN otherwise. */
double tt_digamma(double x);

/* psi(z + n) - psi(z) for z > 0 and n >= 0, accurate also when z is so
 * large that the two values agree to many digits (it is then close to
 * log1p(n / z)).  NaN outside that domain. */
double tt_digamma_difference(double z, double n);

#endif
