/* test_system_cost.c: what a tether costs the system (system_cost.h,
 * src/MODEL.md section 15) against hand calculations written here from
 * the generated inputs, not from the library's structs:
 *
 * - on 5 generated designs (other materials, areas, lengths, cell counts,
 *   connectors or none, packing factors, kites), loaded from YAML text
 *   through the real loader: the diameter sqrt(4 (A_p + A_s) / (pi phi)),
 *   the mass per metre (connectors included), C_D,t = 1/4 Cd_cyl d L / S
 *   and the power loss against the Loyd formula itself,
 *   P = (2/27) rho_air v_w^3 S C_L (C_L / C_D)^2, 1 - P_with / P_without;
 * - the conventional tether at equal working load against its closed form
 *   (area, mass, energy, elongation), its chain through tt_chain_capacity
 *   and tt_chain_validate;
 * - its critical velocity by the exact model against the closed form of a
 *   massless rod with the steady force stepped on at the snap, and against
 *   an independent GSL integration of mu d'' = Feff - k d bisected on the
 *   velocity, on systems with small and large steady forces (and the
 *   approximate model's, exact for a rod whose first break is failure);
 * - where the working load comes from (tt_design_working_load). */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "chain.h"
#include "check.h"
#include "splitmix.h"
#include "design.h"
#include "model.h"
#include "path.h"
#include "problem_text.h"
#include "system_cost.h"

static const double pi = 3.14159265358979323846;

/* ---- a seeded generator ------------------------------------------------------------------ */

static uint64_t state = 0x27c057ULL;

static double uniform01(void) { return splitmix_uniform01(&state); }

static double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

/* One generated design, the numbers the file is written from. */
typedef struct {
  double modulus, strength, density;
  int cells;
  double primary_area, primary_length, secondary_area, secondary_length;
  int has_connector;
  double connector_area, connector_length;
  int has_packing; /* 0: the default */
  double packing;
  double kite_area, lift, drag;
  int has_cd_cylinder; /* 0: the default */
  double cd_cylinder;
  double airborne_mass, station_mass, airborne_force;
} generated;

static generated generate(int index) {
  generated g;
  memset(&g, 0, sizeof g);
  g.modulus = uniform(5e10, 1.5e11);
  g.strength = g.modulus * uniform(0.012, 0.04); /* fibres break at 1.2-4 % */
  g.density = uniform(900, 2600);
  g.cells = 3 + (int)(uniform01() * 300);
  g.primary_area = uniform(2e-6, 6e-5);
  g.primary_length = uniform(0.5, 12);
  g.secondary_area = g.primary_area * uniform(1.2, 2.0);
  /* the tailoring condition: slack D > the primary's stretch at break */
  g.secondary_length = g.primary_length * (1.0 + g.strength / g.modulus * uniform(1.2, 3.0));
  g.has_connector = index % 2 == 1;
  g.connector_area = (g.primary_area + g.secondary_area) * uniform(1.0, 1.6);
  g.connector_length = uniform(0.02, 0.2);
  g.has_packing = index != 0;
  g.packing = index == 4 ? 1.0 : uniform(0.5, 0.95); /* the upper bound itself once */
  g.kite_area = uniform(5, 300);
  g.lift = uniform(0.5, 1.6);
  g.drag = uniform(0.04, 0.3);
  g.has_cd_cylinder = index % 3 != 0;
  g.cd_cylinder = g.has_cd_cylinder ? uniform(0.9, 1.3) : 1.2;
  g.airborne_mass = uniform(5, 500);
  g.station_mass = uniform(500, 30000);
  g.airborne_force = uniform(0.2, 0.6) * g.strength * g.primary_area;
  return g;
}

static tt_problem *load_generated(const generated *g, tt_study *study) {
  char text[4096], connector[256] = "", packing[128] = "", cd[128] = "";
  if (g->has_connector) {
    snprintf(connector, sizeof connector,
             "  connector: {material: fibre, area: %.17g, length: %.17g}\n", g->connector_area,
             g->connector_length);
  }
  if (g->has_packing) snprintf(packing, sizeof packing, "  packing_factor: %.17g\n", g->packing);
  if (g->has_cd_cylinder) {
    snprintf(cd, sizeof cd, ", tether_drag_coefficient: %.17g", g->cd_cylinder);
  }
  snprintf(text, sizeof text,
           "name: generated\n"
           "materials: {fibre: {modulus: %.17g, strength: %.17g, density: %.17g}}\n"
           "system:\n"
           "  airborne_mass: %.17g\n  station_mass: %.17g\n  airborne_force: %.17g\n"
           "  snap_velocity: 20\n"
           "  kite: {area: %.17g, lift_coefficient: %.17g, drag_coefficient: %.17g%s}\n"
           "tether:\n  cells: %d\n"
           "  primary: {material: fibre, area: %.17g, length: %.17g}\n"
           "  secondary: {material: fibre, area: %.17g, length: %.17g}\n%s%s",
           g->modulus, g->strength, g->density, g->airborne_mass, g->station_mass,
           g->airborne_force, g->kite_area, g->lift, g->drag, cd, g->cells, g->primary_area,
           g->primary_length, g->secondary_area, g->secondary_length, connector, packing);
  tt_study_init(study);
  return load_problem_text(text, study);
}

/* ---- hand calculations ------------------------------------------------------------------- */

/* Unstretched length n l_p + (n + 1) l_c at real cell count n. */
static double hand_length(const generated *g, double n) {
  return n * g->primary_length + (g->has_connector ? (n + 1) * g->connector_length : 0.0);
}

/* Mass: every element's rho A l, connectors included. */
static double hand_mass(const generated *g, double n) {
  double mass = n * g->density *
                (g->primary_area * g->primary_length + g->secondary_area * g->secondary_length);
  if (g->has_connector) mass += (n + 1) * g->density * g->connector_area * g->connector_length;
  return mass;
}

static double hand_packing(const generated *g) { return g->has_packing ? g->packing : 0.74; }

static double hand_diameter(double area, double packing) {
  return sqrt(4.0 * area / (pi * packing));
}

/* The Loyd crosswind power with total drag coefficient cd [W]. */
static double loyd_power(const generated *g, double cd) {
  const double rho_air = 1.225, wind = 11.0;
  return 2.0 / 27.0 * rho_air * wind * wind * wind * g->kite_area * g->lift *
         (g->lift / cd) * (g->lift / cd);
}

/* C_D,t and the power lost against a tether without drag. */
static void hand_drag(const generated *g, double diameter, double length, double *cd_tether,
                      double *power_loss) {
  *cd_tether = 0.25 * g->cd_cylinder * diameter * length / g->kite_area;
  *power_loss = 1.0 - loyd_power(g, g->drag + *cd_tether) / loyd_power(g, g->drag);
}

/* ---- 1. diameter, mass per metre, drag and power of 5 designs --------------------------- */

static void check_cost_at(const char *what, const generated *g, const tt_problem *p,
                          double cells) {
  char label[160];
  tt_tether_cost cost;
  tt_cost_of_chain(p, &p->chain, cells, &cost);
  const double length = hand_length(g, cells);
  const double diameter = hand_diameter(g->primary_area + g->secondary_area, hand_packing(g));
  double cd_tether, power_loss;
  hand_drag(g, diameter, length, &cd_tether, &power_loss);
  check_true(cost.has_diameter, "%s: a tether of material + area has a diameter", what);
  snprintf(label, sizeof label, "%s: length", what);
  check_close(label, cost.length_m, length, 1e-12, 0);
  snprintf(label, sizeof label, "%s: fibre area A_p + A_s", what);
  check_close(label, cost.fibre_area_m2, g->primary_area + g->secondary_area, 1e-12, 0);
  snprintf(label, sizeof label, "%s: diameter sqrt(4 (A_p + A_s) / (pi phi))", what);
  check_close(label, cost.diameter_m, diameter, 1e-12, 0);
  snprintf(label, sizeof label, "%s: mass", what);
  check_close(label, cost.mass_kg, hand_mass(g, cells), 1e-12, 0);
  snprintf(label, sizeof label, "%s: mass per metre (connectors included)", what);
  check_close(label, cost.mass_per_length_kgpm, hand_mass(g, cells) / length, 1e-12, 0);
  snprintf(label, sizeof label, "%s: C_D,t = 1/4 Cd_cyl d L / S", what);
  check_close(label, cost.drag_coefficient_tether, cd_tether, 1e-12, 0);
  snprintf(label, sizeof label, "%s: power loss 1 - P_Loyd(C_D,k + C_D,t) / P_Loyd(C_D,k)", what);
  check_close(label, cost.power_loss, power_loss, 1e-12, 0);
}

static void check_design_cost(int i, const generated *g, const tt_problem *p) {
  char what[96];
  snprintf(what, sizeof what, "design %d (n %d, %s, phi %.3g, Cd_cyl %.3g)", i, g->cells,
           g->has_connector ? "connectors" : "no connectors", hand_packing(g), g->cd_cylinder);
  check_close("packing factor as given (or its default 0.74)", p->packing_factor,
              hand_packing(g), 0, 0);
  check_close("Cd_cyl as given (or its default 1.2)", p->kite.tether_drag_coefficient,
              g->cd_cylinder, 0, 0);
  check_cost_at(what, g, p, (double)g->cells);
  snprintf(what, sizeof what, "design %d at a real cell count %g", i, g->cells + 0.37);
  check_cost_at(what, g, p, g->cells + 0.37);
}

/* A small problem of 10 cells: `kite` (may be "") ends the system's
 * mapping, `primary` is its primary's mapping and `tail` (may be "")
 * follows the tether. */
static tt_problem *load_small(const char *kite, const char *primary, const char *tail,
                              tt_study *study) {
  char text[2048];
  snprintf(text, sizeof text,
           "name: small\n"
           "materials: {f: {modulus: 1.0e11, strength: 2.0e9, density: 1000}}\n"
           "system: {airborne_mass: 10, station_mass: 1000, airborne_force: 1234.5%s}\n"
           "tether:\n  cells: 10\n"
           "  primary: %s\n"
           "  secondary: {material: f, area: 2.0e-6, length: 2.1}\n%s",
           kite, primary, tail);
  tt_study_init(study);
  return load_problem_text(text, study);
}

/* Without system.kite: a diameter but no drag or power; with the primary
 * given directly: no diameter, the mass per metre still. */
static void check_unknown_costs(void) {
  tt_study study;
  tt_tether_cost cost;
  tt_problem *p = load_small("", "{material: f, area: 1.0e-6, length: 2}", "", &study);
  if (p != NULL) {
    tt_cost_of_chain(p, &p->chain, 10, &cost);
    check_close("no kite: diameter sqrt(4 3e-6 / (pi 0.74))", cost.diameter_m,
                sqrt(4 * 3e-6 / (pi * 0.74)), 1e-12, 0);
    check_true(isnan(cost.drag_coefficient_tether) && isnan(cost.power_loss),
               "no kite: no tether drag, no power loss (%g, %g)", cost.drag_coefficient_tether,
               cost.power_loss);
    check_close("no kite: mass per metre 1000 (1e-6 2 + 2e-6 2.1) / 2", cost.mass_per_length_kgpm,
                1000 * (1e-6 * 2 + 2e-6 * 2.1) / 2, 1e-12, 0);
    tt_problem_destroy(p);
  }
  p = load_small(", kite: {area: 20, lift_coefficient: 1, drag_coefficient: 0.1}",
                 "{axial_rigidity: 1.0e5, breaking_load: 2000, linear_density: 0.001, length: 2}",
                 "", &study);
  if (p != NULL) {
    tt_cost_of_chain(p, &p->chain, 10, &cost);
    check_true(!cost.has_diameter && isnan(cost.diameter_m) && isnan(cost.power_loss),
               "a primary given directly: no diameter, no power loss");
    check_close("a primary given directly: mass per metre (0.001 2 + 0.002 2.1) / 2",
                cost.mass_per_length_kgpm, (0.001 * 2 + 0.002 * 2.1) / 2, 1e-12, 0);
    tt_conventional conventional;
    tt_conventional_equal_load(p, &p->chain, 10, 1000, 1.5, &conventional);
    check_true(!conventional.present, "a primary given directly: no conventional tether");
    tt_problem_destroy(p);
  }
}

/* ---- 2. the conventional tether at equal working load ------------------------------------ */

static void check_conventional_of(int index, const generated *g, const tt_problem *p,
                                  tt_conventional *out) {
  char label[200];
  const double working_load = uniform(0.2, 0.7) * g->strength * g->primary_area;
  const double safety = uniform(1.0, 2.5);
  tt_conventional_equal_load(p, &p->chain, (double)g->cells, working_load, safety, out);
  if (!check_true(out->present, "design %d: a conventional tether at %.6g N x %.4g", index,
                  working_load, safety)) {
    return;
  }
  const double load = working_load * safety;
  const double area = load / g->strength;
  const double length = hand_length(g, (double)g->cells);
  const double rigidity = g->modulus * area;
  const double diameter = hand_diameter(area, hand_packing(g));
  double cd_tether, power_loss;
  hand_drag(g, diameter, length, &cd_tether, &power_loss);
  const struct {
    const char *name;
    double observed, expected;
  } rows[] = {
      {"area = working load x safety factor / strength", out->area_m2, area},
      {"breaking load = working load x safety factor", out->breaking_load_N, load},
      {"length: the design's", out->cost.length_m, length},
      {"mass = rho A L", out->cost.mass_kg, g->density * area * length},
      {"mass per metre = rho A", out->cost.mass_per_length_kgpm, g->density * area},
      {"energy = 1/2 F^2 L / (E A)", out->energy_to_failure_J,
       0.5 * load * load * length / rigidity},
      {"elongation = F L / (E A)", out->elongation_at_failure_m, load * length / rigidity},
      {"diameter sqrt(4 A / (pi phi))", out->cost.diameter_m, diameter},
      {"C_D,t", out->cost.drag_coefficient_tether, cd_tether},
      {"power loss (Loyd)", out->cost.power_loss, power_loss},
  };
  for (size_t k = 0; k < sizeof rows / sizeof *rows; ++k) {
    snprintf(label, sizeof label, "design %d conventional: %s", index, rows[k].name);
    check_close(label, rows[k].observed, rows[k].expected, 1e-12, 0);
  }

  /* its chain, for the models: the rod to the token secondary's share */
  tt_diag diag;
  tt_diag_init(&diag);
  check_true(tt_chain_validate(&out->chain, &diag) == TT_OK,
             "design %d conventional: its chain is tailored (%s)", index, diag.message);
  check_true(out->chain.cells == (size_t)g->cells && !out->chain.has_connector,
             "design %d conventional: %zu pieces (the design's %d cells), no connectors", index,
             out->chain.cells, g->cells);
  tt_capacity cap;
  if (!check_true(tt_chain_capacity(&out->chain, NULL, &cap) == TT_OK,
                  "design %d conventional: its chain has a capacity", index)) {
    return;
  }
  snprintf(label, sizeof label, "design %d conventional chain: energy to failure", index);
  check_close(label, cap.energy_to_failure_J, 0.5 * load * load * length / rigidity, 1e-8, 0);
  snprintf(label, sizeof label, "design %d conventional chain: elongation at failure", index);
  check_close(label, cap.elongation_at_failure_m, load * length / rigidity, 1e-8, 0);
  snprintf(label, sizeof label, "design %d conventional chain: first break = F_b", index);
  check_close(label, cap.first_break_force_N, load, 1e-12, 0);
  snprintf(label, sizeof label, "design %d conventional chain: ultimate force = F_b", index);
  check_close(label, cap.ultimate_force_N, load, 1e-12, 0);
  snprintf(label, sizeof label, "design %d conventional chain: length", index);
  check_close(label, cap.length_m, length, 1e-12, 0);
  snprintf(label, sizeof label, "design %d conventional chain: mass rho A L", index);
  check_close(label, cap.mass_kg, g->density * area * length, 1e-8, 0);
}

/* ---- 3. the conventional tether's critical velocity -------------------------------------- */

/* The rod: mu d'' = Feff - k d while taut (d > 0), from d = 0 at d' = v. */
typedef struct {
  double mu, feff, stiffness;
} rod_params;

static int rod_rhs(double t, const double y[], double f[], void *params) {
  (void)t;
  const rod_params *r = params;
  const double force = y[0] > 0 ? r->stiffness * y[0] : 0.0;
  f[0] = y[1];
  f[1] = (r->feff - force) / r->mu;
  return GSL_SUCCESS;
}

/* The largest force of the snap at velocity v by integration: steps of a
 * 400th of the period until the velocity turns, the turn itself located
 * by bisection on re-integrated states; stops early once `limit` is
 * reached. */
static double integrated_peak_force(const rod_params *r, double v, double limit) {
  rod_params params = *r;
  gsl_odeiv2_system sys = {rod_rhs, NULL, 2, &params};
  const double period = 2 * pi * sqrt(r->mu / r->stiffness);
  const double scale[2] = {limit / r->stiffness, limit / sqrt(r->stiffness * r->mu)};
  gsl_odeiv2_driver *driver = gsl_odeiv2_driver_alloc_scaled_new(
      &sys, gsl_odeiv2_step_rk8pd, period * 1e-4, 1e-14, 1e-14, 1.0, 0.0, scale);
  double t = 0, y[2] = {0, v}, peak = 0;
  const double dt = period / 400;
  for (int step = 0; step < 1000 && peak < limit; ++step) {
    const double t0 = t, y0[2] = {y[0], y[1]};
    gsl_odeiv2_driver_reset(driver);
    if (gsl_odeiv2_driver_apply(driver, &t, t0 + dt, y) != GSL_SUCCESS) break;
    peak = fmax(peak, r->stiffness * y[0]);
    if (y[1] > 0) continue;
    /* the turn lies in (t0, t]: bisect on the sign of the velocity */
    double lo = t0, hi = t, ylo[2] = {y0[0], y0[1]};
    for (int k = 0; k < 60 && hi - lo > 0; ++k) {
      double tm = lo, ym[2] = {ylo[0], ylo[1]};
      const double mid = 0.5 * (lo + hi);
      gsl_odeiv2_driver_reset(driver);
      gsl_odeiv2_driver_apply(driver, &tm, mid, ym);
      peak = fmax(peak, r->stiffness * ym[0]);
      if (ym[1] > 0) {
        lo = mid;
        ylo[0] = ym[0];
        ylo[1] = ym[1];
      } else {
        hi = mid;
      }
    }
    break;
  }
  gsl_odeiv2_driver_free(driver);
  return peak;
}

/* The critical velocity by integration: the lowest v whose peak force
 * reaches F_b, bisected (0 when the steady force alone reaches it). */
static double integrated_critical(const rod_params *r, double breaking_load) {
  if (integrated_peak_force(r, 0.0, breaking_load) >= breaking_load) return 0.0;
  double lo = 0, hi = 1;
  while (integrated_peak_force(r, hi, breaking_load) < breaking_load) hi *= 2;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (integrated_peak_force(r, mid, breaking_load) >= breaking_load) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return 0.5 * (lo + hi);
}

/* A system of reduced mass and effective force Feff = ratio x F_b (a fixed
 * anchor when `anchored`), its steady force shared between both ends. */
static tt_system make_system(double ratio, double breaking_load, int anchored) {
  tt_system s;
  memset(&s, 0, sizeof s);
  s.airborne_mass_kg = uniform(5, 500);
  s.station_mass_kg = anchored ? HUGE_VAL : uniform(200, 30000);
  s.has_snap_velocity = 1;
  s.snap_velocity_mps = 20;
  const double feff = ratio * breaking_load;
  if (anchored) {
    s.airborne_force_N = feff;
  } else {
    /* Feff = (M F1 + m F2) / (m + M) */
    const double m = s.airborne_mass_kg, M = s.station_mass_kg;
    s.station_force_N = uniform(0, 1) * feff;
    s.airborne_force_N = (feff * (m + M) - m * s.station_force_N) / M;
  }
  return s;
}

static void check_critical_of(int index, const generated *g, const tt_conventional *c,
                              double ratio, int anchored) {
  char what[160], label[240];
  const tt_system system = make_system(ratio, c->breaking_load_N, anchored);
  const double mu = tt_system_reduced_mass(&system), feff = tt_system_effective_force(&system);
  const double fb = c->breaking_load_N;
  /* the rod's stiffness E A / L, A = F_b / strength */
  const double k = g->modulus * (fb / g->strength) / hand_length(g, (double)g->cells);
  /* 1/2 mu v^2 = F_b^2 / (2k) - Feff F_b / k, and 0 when Feff >= F_b / 2 */
  const double closed = feff >= 0.5 * fb ? 0.0 : sqrt((fb * fb / k - 2 * feff * fb / k) / mu);
  const rod_params rod = {mu, feff, k};
  const double integrated = integrated_critical(&rod, fb);
  snprintf(what, sizeof what, "design %d conventional, Feff %.3g F_b%s", index, ratio,
           anchored ? ", fixed anchor" : "");
  snprintf(label, sizeof label, "%s: the integration against the closed form", what);
  check_close(label, integrated, closed, 1e-9, 1e-9 * sqrt(fb * fb / k / mu));
  tt_cost_critical out;
  const tt_status status =
      tt_cost_critical_of(tt_model_find("exact"), &c->chain, NULL, &system, NULL, &out);
  if (!check_true(status == TT_OK && out.status == TT_OK, "%s: the exact model answers", what)) {
    return;
  }
  snprintf(label, sizeof label, "%s: exact critical velocity against the closed form", what);
  check_close(label, out.critical.critical_mps, closed, 1e-9, 1e-9 * sqrt(fb * fb / k / mu));
  snprintf(label, sizeof label, "%s: exact critical velocity against the integration", what);
  check_close(label, out.critical.critical_mps, integrated, 1e-9, 1e-9 * sqrt(fb * fb / k / mu));
  snprintf(label, sizeof label, "%s: its first break is complete failure", what);
  check_close(label, out.critical.first_break_mps, out.critical.critical_mps, 1e-12, 1e-12);
  /* arrested at v_c: 1/2 mu v_c^2 + Feff F_b / k = F_b^2 / (2k), or 0 */
  snprintf(label, sizeof label, "%s: arrested snap energy F_b^2 / (2k) (0 without a snap)", what);
  check_close(label, out.arrested_snap_energy_J, closed > 0 ? 0.5 * fb * fb / k : 0.0, 1e-9,
              1e-9 * 0.5 * fb * fb / k);
  /* the approximate model is exact for a rod whose first break is its failure */
  tt_cost_critical approx;
  tt_cost_critical_of(tt_model_find("approx"), &c->chain, NULL, &system, NULL, &approx);
  snprintf(label, sizeof label, "%s: approx critical velocity against the closed form", what);
  check_true(approx.status == TT_OK, "%s: the approximate model answers", what);
  check_close(label, approx.critical.critical_mps, closed, 1e-9, 1e-9 * sqrt(fb * fb / k / mu));
}

/* The rod sized with a margin, the rod of the design's own diameter
 * (tt_conventional_scaled) and the margin a first-break probability asks
 * (tt_design_conventional_margin), against their closed forms. */
static void check_sized_and_scaled(int i, const generated *g, const tt_problem *p,
                                   const tt_conventional *base) {
  char label[200];
  tt_conventional sized, scaled;
  const double margin = uniform(1.0, 2.0);
  tt_conventional_sized(p, &p->chain, (double)g->cells, base->working_load_N,
                        base->safety_factor, margin, &sized);
  snprintf(label, sizeof label, "design %d: the rod sized with margin %.4g: area", i, margin);
  check_close(label, sized.area_m2, margin * base->area_m2, 1e-12, 0);
  const double fibre = g->primary_area + g->secondary_area;
  tt_conventional_scaled(p, base, fibre / base->area_m2, &scaled);
  tt_tether_cost design;
  tt_cost_of_chain(p, &p->chain, (double)g->cells, &design);
  snprintf(label, sizeof label, "design %d: the rod of the design's diameter: diameter", i);
  check_close(label, scaled.cost.diameter_m, design.diameter_m, 1e-12, 0);
  snprintf(label, sizeof label, "design %d: the rod of the design's diameter: power loss", i);
  check_close(label, scaled.cost.power_loss, design.power_loss, 1e-12, 0);
  const double load = fibre * g->strength, length = hand_length(g, (double)g->cells);
  snprintf(label, sizeof label, "design %d: the rod of the design's diameter: 1/2 F^2 L / EA", i);
  check_close(label, scaled.energy_to_failure_J, 0.5 * load * load * length / (g->modulus * fibre),
              1e-12, 0);
  snprintf(label, sizeof label, "design %d: the rod of the design's diameter: mass rho A L", i);
  check_close(label, scaled.cost.mass_kg, g->density * fibre * length, 1e-12, 0);
  tt_capacity cap;
  if (check_true(tt_chain_capacity(&scaled.chain, NULL, &cap) == TT_OK,
                 "design %d: the scaled rod's chain has a capacity", i)) {
    snprintf(label, sizeof label, "design %d: the scaled rod's chain: energy", i);
    check_close(label, cap.energy_to_failure_J, scaled.energy_to_failure_J, 1e-8, 0);
  }
  /* the rod of the design's diameter no stronger than a cap: the cap
   * decides where it is below the design's fibre area's load */
  int capped = 0;
  const double uncapped = tt_cost_equal_diameter_factor(base, fibre, INFINITY, &capped);
  snprintf(label, sizeof label, "design %d: equal-diameter factor without a cap", i);
  check_close(label, uncapped, fmax(1.0, fibre / base->area_m2), 1e-12, 0);
  check_true(!capped, "design %d: no cap, not capped", i);
  const double limit = 1.05 * base->breaking_load_N;
  const double factor = tt_cost_equal_diameter_factor(base, fibre, limit, &capped);
  snprintf(label, sizeof label, "design %d: equal-diameter factor under a cap of 1.05 F_b", i);
  check_close(label, factor, fibre / base->area_m2 > 1.05 ? 1.05 : fmax(1.0, fibre / base->area_m2),
              1e-12, 0);
  check_true(capped == (fibre / base->area_m2 > 1.05), "design %d: capped exactly when the cap decides",
             i);
  /* the margin of a first-break probability p, Weibull modulus m, no size
   * effect, over n pieces: the mean at which 1 - exp(-n (x / lambda)^m) = p,
   * lambda = x (n / -ln(1 - p))^(1/m), mean = lambda Gamma(1 + 1/m) */
  tt_design_spec spec;
  tt_design_spec_defaults(&spec);
  spec.present = 1;
  spec.enabled[TT_CON_WORKING_LOAD] = spec.enabled[TT_CON_FIRST_BREAK_PROBABILITY_MAX] = 1;
  spec.working_load_N = base->working_load_N;
  spec.safety_factor = base->safety_factor;
  const double x = base->working_load_N * base->safety_factor;
  spec.limit[TT_CON_WORKING_LOAD] = x;
  const double probability = uniform(1e-4, 0.1), m = uniform(5, 40);
  spec.limit[TT_CON_FIRST_BREAK_PROBABILITY_MAX] = probability;
  spec.reliability.present = 1;
  spec.reliability.modulus[0] = spec.reliability.modulus[1] = spec.reliability.modulus[2] = m;
  const double n = (double)g->cells;
  const double mean = x * pow(n / -log1p(-probability), 1.0 / m) * tgamma(1.0 + 1.0 / m);
  const double want = fmax(1.0, mean / x);
  snprintf(label, sizeof label,
           "design %d: the reliability margin of p %.3g, m %.3g over %d pieces (closed form)", i,
           probability, m, g->cells);
  check_close(label, tt_design_conventional_margin(&spec, p, &p->chain, n), want, 1e-10, 0);
  spec.enabled[TT_CON_FIRST_BREAK_PROBABILITY_MAX] = 0;
  check_true(tt_design_conventional_margin(&spec, p, &p->chain, n) == 1.0,
             "design %d: no first-break probability, margin 1", i);
}

static void check_conventional(int i, const generated *g, const tt_problem *p) {
  tt_conventional conventional;
  check_conventional_of(i, g, p, &conventional);
  if (conventional.present) {
    check_sized_and_scaled(i, g, p, &conventional);
    /* small and large steady forces: F_b / 2 is where no snap is needed */
    static const double ratios[5][2] = {
        {0.0, 0.45}, {0.02, 0.6}, {0.15, 0.499}, {0.3, 0.501}, {0.05, 0.9}};
    for (int j = 0; j < 2; ++j) {
      check_critical_of(i, g, &conventional, ratios[i][j], i == 3 && j == 0);
    }
  }
  tt_conventional_equal_load(p, &p->chain, (double)g->cells, 0.0, 1.5, &conventional);
  check_true(!conventional.present, "design %d: no conventional tether at a working load of 0",
             i);
  tt_conventional_equal_load(p, &p->chain, (double)g->cells, NAN, 1.5, &conventional);
  check_true(!conventional.present, "design %d: none at a working load NaN", i);
}

/* The 5 generated designs, each through every check above. */
static void check_generated_designs(void) {
  for (int i = 0; i < 5; ++i) {
    const generated g = generate(i);
    tt_study study;
    tt_problem *p = load_generated(&g, &study);
    if (p == NULL) continue;
    check_design_cost(i, &g, p);
    check_conventional(i, &g, p);
    tt_problem_destroy(p);
  }
}

/* ---- 4. where the working load comes from ------------------------------------------------ */

static void check_working_load_from(const char *design, double load, double safety,
                                    const char *source) {
  tt_study study;
  tt_problem *p = load_small("", "{material: f, area: 1.0e-6, length: 2}", design, &study);
  if (p == NULL) return;
  double got_load = NAN, got_safety = NAN;
  const char *got_source = "";
  tt_design_working_load(&study.design, p, &got_load, &got_safety, &got_source);
  check_true(got_load == load && got_safety == safety && strcmp(got_source, source) == 0,
             "working load %.17g x %.17g from %s (expected %.17g x %.17g from %s)", got_load,
             got_safety, got_source, load, safety, source);
  if (design[0] == '\0') {
    tt_design_working_load(NULL, p, &got_load, &got_safety, &got_source);
    check_true(got_load == load && got_safety == safety && strcmp(got_source, source) == 0,
               "no design spec at all: working load %.17g x %.17g from %s", got_load, got_safety,
               got_source);
  }
  tt_problem_destroy(p);
}

static void check_working_load(void) {
  const char *head = "design:\n  objective: energy_to_failure\n"
                     "  variables: {cells: {min: 5, max: 50}}\n";
  char design[512];
  snprintf(design, sizeof design,
           "%s  constraints: {mass_max: 1, working_load: 987.25, safety_factor: 1.75}\n", head);
  check_working_load_from(design, 987.25, 1.75, "design.constraints.working_load");
  snprintf(design, sizeof design, "%s  constraints: {mass_max: 1, working_load: 800}\n", head);
  check_working_load_from(design, 800, TT_DEFAULT_SAFETY_FACTOR,
                          "design.constraints.working_load");
  snprintf(design, sizeof design, "%s  constraints: {mass_max: 1}\n", head);
  check_working_load_from(design, 1234.5, 1.0, "system.airborne_force");
  check_working_load_from("", 1234.5, 1.0, "system.airborne_force");
}

int main(void) {
  gsl_set_error_handler_off();
  check_generated_designs();
  check_unknown_costs();
  check_working_load();
  return check_report();
}
