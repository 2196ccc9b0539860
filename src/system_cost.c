/* system_cost.c: diameter, drag and power loss of a tether, and the
 * conventional tether at equal working load (MODEL.md section 15). */
#include "system_cost.h"

#include <math.h>
#include <string.h>

#include "snap.h"

static const double pi = 3.14159265358979323846;

void tt_cost_fibre_areas(const tt_problem *problem, const tt_chain *chain, double areas[2],
                         int *known) {
  const tt_element_spec *specs[2] = {&problem->primary_spec, &problem->secondary_spec};
  const tt_element *elements[2] = {&chain->primary, &chain->secondary};
  *known = 1;
  for (int k = 0; k < 2; ++k) {
    const tt_material *m = tt_problem_element_material(problem, specs[k]);
    if (m == NULL) {
      areas[k] = 0.0;
      *known = 0;
    } else {
      areas[k] = elements[k]->linear_density_kgpm / m->density_kgpm3;
    }
  }
}

double tt_cost_diameter(double area_m2, double packing_factor) {
  return sqrt(4.0 * area_m2 / (pi * packing_factor));
}

double tt_cost_tether_drag(const tt_kite *kite, double diameter_m, double length_m) {
  return 0.25 * kite->tether_drag_coefficient * diameter_m * length_m / kite->area_m2;
}

double tt_cost_power_loss(const tt_kite *kite, double tether_drag_coefficient) {
  const double share = kite->drag_coefficient / (kite->drag_coefficient + tether_drag_coefficient);
  return 1.0 - share * share;
}

/* Length and mass at real cell count n. */
static void length_and_mass(const tt_chain *chain, double n, double *length, double *mass) {
  *length = n * chain->primary.length_m;
  *mass = n * (chain->primary.linear_density_kgpm * chain->primary.length_m +
               chain->secondary.linear_density_kgpm * chain->secondary.length_m);
  if (chain->has_connector) {
    *length += (n + 1.0) * chain->connector.length_m;
    *mass += (n + 1.0) * chain->connector.linear_density_kgpm * chain->connector.length_m;
  }
}

/* The rod's elements at area `area_m2`: the primary a piece of the rod,
 * the secondary the token (TT_CONVENTIONAL_TOKEN of its area) of length
 * `secondary_length_m`. */
static void rod_elements(const tt_material *m, double area_m2, double piece_m,
                         double secondary_length_m, tt_chain *rod) {
  tt_material_element(m, area_m2, &rod->primary);
  rod->primary.length_m = piece_m;
  tt_material_element(m, TT_CONVENTIONAL_TOKEN * area_m2, &rod->secondary);
  rod->secondary.length_m = secondary_length_m;
}

/* The diameter and what follows from it, given the fibre area. */
static void cost_from_area(const tt_problem *problem, double fibre_area, tt_tether_cost *out) {
  out->has_diameter = 1;
  out->fibre_area_m2 = fibre_area;
  out->diameter_m = tt_cost_diameter(fibre_area, problem->packing_factor);
  if (problem->kite.present) {
    out->drag_coefficient_tether = tt_cost_tether_drag(&problem->kite, out->diameter_m,
                                                       out->length_m);
    out->power_loss = tt_cost_power_loss(&problem->kite, out->drag_coefficient_tether);
  }
}

void tt_cost_of_chain(const tt_problem *problem, const tt_chain *chain, double cells,
                      tt_tether_cost *out) {
  memset(out, 0, sizeof *out);
  out->fibre_area_m2 = out->diameter_m = NAN;
  out->drag_coefficient_tether = out->power_loss = NAN;
  length_and_mass(chain, cells, &out->length_m, &out->mass_kg);
  out->mass_per_length_kgpm = out->mass_kg / out->length_m;
  double areas[2];
  int known;
  tt_cost_fibre_areas(problem, chain, areas, &known);
  if (known) cost_from_area(problem, areas[0] + areas[1], out);
}

void tt_conventional_equal_load(const tt_problem *problem, const tt_chain *chain, double cells,
                                double working_load_N, double safety_factor,
                                tt_conventional *out) {
  tt_conventional_sized(problem, chain, cells, working_load_N, safety_factor, 1.0, out);
}

void tt_conventional_sized(const tt_problem *problem, const tt_chain *chain, double cells,
                           double working_load_N, double safety_factor, double margin,
                           tt_conventional *out) {
  memset(out, 0, sizeof *out);
  out->working_load_N = working_load_N;
  out->safety_factor = safety_factor;
  out->margin = margin;
  const tt_material *m = tt_problem_element_material(problem, &problem->primary_spec);
  if (m == NULL || !(working_load_N > 0) || !(safety_factor > 0) || !(margin >= 1)) return;
  double length, mass;
  length_and_mass(chain, cells, &length, &mass);
  out->present = 1;
  out->breaking_load_N = working_load_N * safety_factor * margin;
  out->area_m2 = out->breaking_load_N / m->strength_Pa;
  const double rigidity = m->modulus_Pa * out->area_m2;
  out->elongation_at_failure_m = out->breaking_load_N / rigidity * length;
  out->energy_to_failure_J = 0.5 * out->breaking_load_N * out->elongation_at_failure_m;

  tt_tether_cost *cost = &out->cost;
  cost->drag_coefficient_tether = cost->power_loss = NAN;
  cost->length_m = length;
  cost->mass_kg = m->density_kgpm3 * out->area_m2 * length;
  cost->mass_per_length_kgpm = m->density_kgpm3 * out->area_m2;
  cost_from_area(problem, out->area_m2, cost);

  /* the rod as a chain: n pieces, each with a token secondary */
  tt_chain *rod = &out->chain;
  memset(rod, 0, sizeof *rod);
  rod->cells = chain->cells >= 1 ? chain->cells : 1;
  const double piece = length / (double)rod->cells;
  rod_elements(m, out->area_m2, piece, piece * (1.0 + 2.0 * m->strength_Pa / m->modulus_Pa), rod);
  rod->has_connector = 0;
}

void tt_conventional_scaled(const tt_problem *problem, const tt_conventional *base, double factor,
                            tt_conventional *out) {
  *out = *base;
  if (!base->present) return;
  const tt_material *m = tt_problem_element_material(problem, &problem->primary_spec);
  out->margin = base->margin * factor;
  out->area_m2 = base->area_m2 * factor;
  out->breaking_load_N = base->breaking_load_N * factor;
  out->energy_to_failure_J = base->energy_to_failure_J * factor;
  tt_tether_cost *cost = &out->cost;
  cost->mass_kg = base->cost.mass_kg * factor;
  cost->mass_per_length_kgpm = base->cost.mass_per_length_kgpm * factor;
  cost->drag_coefficient_tether = cost->power_loss = NAN;
  cost_from_area(problem, out->area_m2, cost);
  rod_elements(m, out->area_m2, base->chain.primary.length_m, base->chain.secondary.length_m,
               &out->chain);
}

tt_status tt_cost_arrested_snap_energy(const tt_model *model, const tt_chain *chain,
                                       const tt_strengths *strengths, const tt_system *system,
                                       double critical_mps, double *energy_J) {
  const double v = critical_mps;
  if (!(v > 0)) {
    *energy_J = 0.0; /* the steady force alone fails it */
    return TT_OK;
  }
  tt_snap_setup at;
  tt_snap_summary summary;
  tt_status status = tt_snap_setup_init(&at, chain, strengths, system, v, NULL);
  if (status == TT_OK) status = tt_model_summary(model, &at, &summary);
  if (status == TT_OK) {
    *energy_J = 0.5 * tt_system_reduced_mass(system) * v * v +
                tt_system_effective_force(system) * summary.max_elongation_m;
  }
  return status;
}

tt_status tt_cost_critical_of(const tt_model_type *type, const tt_chain *chain,
                              const tt_strengths *strengths, const tt_system *system,
                              const tt_model_settings *settings, tt_cost_critical *out) {
  memset(out, 0, sizeof *out);
  out->critical.critical_mps = out->critical.first_break_mps = NAN;
  out->arrested_snap_energy_J = NAN;
  tt_model model;
  tt_status status =
      tt_model_prepare(&model, type, chain, strengths, (double)chain->cells, settings, NULL);
  tt_snap_setup setup;
  if (status == TT_OK) status = tt_snap_setup_init(&setup, chain, strengths, system, 1.0, NULL);
  if (status == TT_OK) status = tt_model_critical_of(&model, &setup, &out->critical);
  if (status == TT_OK) {
    status = tt_cost_arrested_snap_energy(&model, chain, strengths, system,
                                          out->critical.critical_mps, &out->arrested_snap_energy_J);
  }
  tt_model_release(&model);
  out->status = status;
  return status;
}

double tt_cost_equal_diameter_factor(const tt_conventional *c, double area_m2,
                                     double max_breaking_load_N, int *capped) {
  double factor = area_m2 / c->area_m2;
  *capped = 0;
  if (c->breaking_load_N * factor > max_breaking_load_N) {
    factor = max_breaking_load_N / c->breaking_load_N;
    *capped = 1;
  }
  return fmax(factor, 1.0);
}

tt_status tt_cost_compare(const tt_problem *problem, const tt_chain *chain,
                          const tt_strengths *strengths, double cells, double working_load_N,
                          double safety_factor, const tt_model_type *only,
                          tt_cost_comparison *out) {
  return tt_cost_compare_sized(problem, chain, strengths, cells, working_load_N, safety_factor,
                               1.0, INFINITY, only, out);
}

tt_status tt_cost_compare_sized(const tt_problem *problem, const tt_chain *chain,
                                const tt_strengths *strengths, double cells,
                                double working_load_N, double safety_factor, double margin,
                                double max_breaking_load_N, const tt_model_type *only,
                                tt_cost_comparison *out) {
  memset(out, 0, sizeof *out);
  tt_cost_of_chain(problem, chain, cells, &out->design);
  tt_conventional_sized(problem, chain, cells, working_load_N, safety_factor, margin,
                        &out->conventional);
  out->equal_diameter_cap_N = max_breaking_load_N;
  if (out->conventional.present && out->design.has_diameter) {
    const double factor =
        tt_cost_equal_diameter_factor(&out->conventional, out->design.fibre_area_m2,
                                      max_breaking_load_N, &out->equal_diameter_capped);
    tt_conventional_scaled(problem, &out->conventional, factor, &out->equal_diameter);
  }
  int nomem = 0;
  for (size_t i = 0; tt_model_types[i] != NULL && out->model_count < TT_COST_MODELS_MAX; ++i) {
    const tt_model_type *type = tt_model_types[i];
    if (only != NULL && type != only) continue;
    const size_t k = out->model_count++;
    out->model[k] = type;
    nomem |= tt_cost_critical_of(type, chain, type->real_cells ? NULL : strengths,
                                 &problem->system, &problem->models,
                                 &out->design_critical[k]) == TT_ERR_NOMEM;
    if (out->conventional.present) {
      nomem |= tt_cost_critical_of(type, &out->conventional.chain, NULL, &problem->system,
                                   &problem->models,
                                   &out->conventional_critical[k]) == TT_ERR_NOMEM;
    }
    if (out->equal_diameter.present) {
      nomem |= tt_cost_critical_of(type, &out->equal_diameter.chain, NULL, &problem->system,
                                   &problem->models,
                                   &out->equal_diameter_critical[k]) == TT_ERR_NOMEM;
    }
  }
  return nomem ? TT_ERR_NOMEM : TT_OK;
}
