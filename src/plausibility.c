/* plausibility.c: implausible values and their likely unit slips
 * (plausibility.h). */
#include "plausibility.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

#include "chain.h"
#include "system.h"

/* The bounds a tether's values plausibly lie in. */
#define MODULUS_MIN 1e9
#define MODULUS_MAX 1e12
#define STRENGTH_MIN 1e6
#define STRENGTH_MAX 1e10
#define DENSITY_MIN 500.0
#define DENSITY_MAX 10000.0
#define AREA_MAX 0.01
#define MASS_RATIO_MAX 10.0
#define BREAKING_STRAIN_MIN TT_PLAUSIBLE_BREAKING_STRAIN_MIN
#define BREAKING_STRAIN_MAX TT_PLAUSIBLE_BREAKING_STRAIN_MAX
/* a loss factor omega tau of 1 at the 1e4 rad/s of a snap (src/MODEL.md section 13) */
#define RETARDATION_MAX 1e-4

typedef struct {
  tt_warning *out;
  size_t max, count;
} warnings;

#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static void warn(warnings *w, tt_mark mark, const char *format, ...) {
  if (w->count >= w->max) return;
  tt_warning *x = &w->out[w->count++];
  x->mark = mark;
  va_list args;
  va_start(args, format);
  vsnprintf(x->message, sizeof x->message, format, args);
  va_end(args);
}

static int within(double value, double low, double high) {
  return value >= low && value <= high;
}

/* Writes ": did you mean V <unit> = V x factor?" when that lands in
 * [low, high], for the first of the candidate units that does; "" otherwise. */
static void unit_hint(char *text, size_t size, double value, double low, double high,
                             const char *const *units, const double *factors, size_t count) {
  text[0] = '\0';
  for (size_t k = 0; k < count; ++k) {
    const double meant = value * factors[k];
    if (within(meant, low, high)) {
      snprintf(text, size, ": did you mean %g %s = %.6g?", value, units[k], meant);
      return;
    }
  }
}

/* A material's pressure-like value (modulus, strength) outside [low,
 * high]: below, the hint of the unit it was probably given in. */
static void check_pressure(warnings *w, const tt_material *m, const char *key, double value,
                           double low, double high, const char *below, const char *above) {
  if (within(value, low, high)) return;
  static const char *const units[] = {"GPa", "MPa", "kPa"};
  static const double factors[] = {1e9, 1e6, 1e3};
  char hint[128] = "", fallback[64];
  if (value < low) unit_hint(hint, sizeof hint, value, low, high, units, factors, 3);
  snprintf(fallback, sizeof fallback, " (the %s is in Pa)", key);
  warn(w, m->mark, "materials.%s.%s is %g Pa, %s, implausible for a tether material%s", m->name,
       key, value, value < low ? below : above, hint[0] ? hint : fallback);
}

/* A retardation time above RETARDATION_MAX: the hint of the unit (ms, us)
 * it was probably meant in. */
static void check_retardation(warnings *w, tt_mark mark, const char *where, double tau) {
  if (!(tau > RETARDATION_MAX)) return;
  static const char *const units[] = {"ms", "us"};
  static const double factors[] = {1e-3, 1e-6};
  char hint[128];
  unit_hint(hint, sizeof hint, tau, 1e-9, RETARDATION_MAX, units, factors, 2);
  warn(w, mark,
       "%s.retardation_time is %g s, above 1e-4 s (a loss factor above 1 at the 1e4 rad/s "
       "of a snap), implausible for a tether material%s",
       where, tau, hint[0] ? hint : " (the retardation time is in s)");
}

/* A breaking strain (strength / modulus, or breaking load / EA) outside
 * [BREAKING_STRAIN_MIN, BREAKING_STRAIN_MAX]; `what` names the thing that
 * breaks, `ratio` the quotient and `keys` the keys to check. */
static void check_breaking_strain(warnings *w, tt_mark mark, const char *what, double strain,
                                  const char *ratio, const char *keys) {
  if (!isfinite(strain) || within(strain, BREAKING_STRAIN_MIN, BREAKING_STRAIN_MAX)) return;
  warn(w, mark,
       "%s breaks at a strain of %.3g %% (%s = %.3g), %s: tether fibres break at 2-6 %% "
       "(UHMWPE about 3.5 %%, aramid 2.4-4.4 %%, E-glass 4.8 %%; only high-modulus carbon "
       "below 1 %%, only polyamide or polyester rope above 10 %%): check %s",
       what, 100 * strain, ratio, strain,
       strain < BREAKING_STRAIN_MIN ? "below 1 %" : "above 10 %", keys);
}

static void check_material(warnings *w, const tt_material *m) {
  char hint[128];
  char where[160];
  snprintf(where, sizeof where, "materials.%s", m->name);
  check_retardation(w, m->mark, where, m->retardation_time_s);
  if (m->dynamic_modulus_Pa > 0 && m->dynamic_modulus_Pa < m->modulus_Pa) {
    warn(w, m->mark,
         "materials.%s.dynamic_modulus is %g Pa, below its modulus %g Pa: the high-rate "
         "modulus of a fibre is at least its static one (are the two swapped?)",
         m->name, m->dynamic_modulus_Pa, m->modulus_Pa);
  }
  check_pressure(w, m, "modulus", m->modulus_Pa, MODULUS_MIN, MODULUS_MAX, "below 1 GPa",
                 "above 1 TPa");
  check_pressure(w, m, "strength", m->strength_Pa, STRENGTH_MIN, STRENGTH_MAX, "below 1 MPa",
                 "above 10 GPa");
  /* with the modulus or the strength already out of bounds, that is the cause */
  if (within(m->modulus_Pa, MODULUS_MIN, MODULUS_MAX) &&
      within(m->strength_Pa, STRENGTH_MIN, STRENGTH_MAX)) {
    char what[192];
    snprintf(what, sizeof what, "materials.%s", m->name);
    check_breaking_strain(w, m->mark, what, m->strength_Pa / m->modulus_Pa, "strength / modulus",
                          "the strength and the modulus (both in Pa)");
  }
  if (!within(m->density_kgpm3, DENSITY_MIN, DENSITY_MAX)) {
    static const char *const low_units[] = {"g/cm^3"};
    static const double low_factors[] = {1e3};
    hint[0] = '\0';
    if (m->density_kgpm3 < DENSITY_MIN) {
      unit_hint(hint, sizeof hint, m->density_kgpm3, DENSITY_MIN, DENSITY_MAX, low_units,
                low_factors, 1);
    }
    warn(w, m->mark,
         "materials.%s.density is %g kg/m^3, outside 500-10000 kg/m^3, implausible for a "
         "tether material%s",
         m->name, m->density_kgpm3, hint[0] ? hint : " (the density is in kg/m^3)");
  }
}

static void check_area(warnings *w, const tt_element_spec *spec, const char *name) {
  if (!spec->present || spec->material_index < 0 || !(spec->area_m2 > AREA_MAX)) return;
  char hint[128];
  static const char *const units[] = {"mm^2", "cm^2"};
  static const double factors[] = {1e-6, 1e-4};
  unit_hint(hint, sizeof hint, spec->area_m2, 1e-9, AREA_MAX, units, factors, 2);
  warn(w, spec->mark, "tether.%s.area is %g m^2, above 0.01 m^2 (a rope of 113 mm diameter)%s",
       name, spec->area_m2, hint[0] ? hint : " (the area is in m^2)");
}

/* An element given directly: its own retardation time and dynamic rigidity. */
static void check_direct(warnings *w, const tt_element_spec *spec, const tt_element *e,
                         const char *name) {
  if (!spec->present || spec->material_index >= 0) return;
  char where[64];
  snprintf(where, sizeof where, "tether.%s", name);
  check_retardation(w, spec->mark, where, e->retardation_time_s);
  check_breaking_strain(w, spec->mark, where, e->breaking_load_N / e->axial_rigidity_N,
                        "breaking_load / axial_rigidity",
                        "the breaking load and the axial rigidity (both in N)");
  if (e->dynamic_axial_rigidity_N > 0 && e->dynamic_axial_rigidity_N < e->axial_rigidity_N) {
    warn(w, spec->mark,
         "tether.%s.dynamic_axial_rigidity is %g N, below its axial_rigidity %g N: the "
         "high-rate stiffness of a fibre is at least its static one (are the two swapped?)",
         name, e->dynamic_axial_rigidity_N, e->axial_rigidity_N);
  }
}

size_t tt_problem_warnings(const tt_problem *problem, tt_warning *out, size_t max) {
  return tt_problem_warnings_of(problem, TT_WARN_ALL, out, max);
}

size_t tt_problem_warnings_of(const tt_problem *problem, unsigned parts, tt_warning *out,
                              size_t max) {
  warnings w = {out, max, 0};
  if (parts & TT_WARN_MATERIALS) {
    for (size_t i = 0; i < problem->material_count; ++i) check_material(&w, &problem->materials[i]);
  }
  if (!(parts & TT_WARN_TETHER)) return w.count;
  check_area(&w, &problem->primary_spec, "primary");
  check_area(&w, &problem->secondary_spec, "secondary");
  check_area(&w, &problem->connector_spec, "connector");
  check_direct(&w, &problem->primary_spec, &problem->chain.primary, "primary");
  check_direct(&w, &problem->secondary_spec, &problem->chain.secondary, "secondary");
  check_direct(&w, &problem->connector_spec, &problem->chain.connector, "connector");
  if (!(parts & TT_WARN_SYSTEM)) return w.count;
  const double mass = tt_chain_mass(&problem->chain);
  const double airborne = problem->system.airborne_mass_kg;
  if (mass > MASS_RATIO_MAX * airborne) {
    warn(&w, problem->tether_mark,
         "the tether weighs %.4g kg, %.3g x the airborne mass of %g kg (more than 10 x): check "
         "the areas (m^2), lengths (m) and densities (kg/m^3)",
         mass, mass / airborne, airborne);
  }
  return w.count;
}
