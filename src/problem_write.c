/* problem_write.c: a problem as a YAML problem file. */
#include "problem_write.h"

#include <math.h>

#include "yaml_out.h"

void tt_tether_values_of(const tt_problem *problem, tt_tether_values *values) {
  values->chain = problem->chain;
  values->area_m2[0] = problem->primary_spec.area_m2;
  values->area_m2[1] = problem->secondary_spec.area_m2;
  values->area_m2[2] = problem->connector_spec.area_m2;
}

static void write_element(tt_yaml_out *y, const char *key, const tt_problem *problem,
                          const tt_element_spec *spec, const tt_element *e, double area) {
  tt_yaml_out_begin_map(y, key);
  const tt_material *m = tt_problem_element_material(problem, spec);
  if (m != NULL) {
    tt_yaml_out_string(y, "material", m->name);
    tt_yaml_out_double(y, "area", area);
  } else {
    tt_yaml_out_double(y, "axial_rigidity", e->axial_rigidity_N);
    tt_yaml_out_double(y, "breaking_load", e->breaking_load_N);
    tt_yaml_out_double(y, "linear_density", e->linear_density_kgpm);
  }
  tt_yaml_out_double(y, "length", e->length_m);
  tt_yaml_out_end_map(y);
}

static void write_design(tt_yaml_out *y, const tt_design_spec *d) {
  tt_yaml_out_begin_map(y, "design");
  tt_yaml_out_string(y, "objective", tt_objective_name(d->objective));
  if (d->truth_model != NULL) tt_yaml_out_string(y, "truth_model", d->truth_model->name);
  tt_yaml_out_begin_map(y, "variables");
  for (size_t k = 0; k < d->variable_count; ++k) {
    const tt_variable *v = &d->variables[k];
    tt_yaml_out_begin_map(y, tt_var_name(v->kind));
    tt_yaml_out_double(y, "min", v->min);
    tt_yaml_out_double(y, "max", v->max);
    if (v->has_start) tt_yaml_out_double(y, "start", v->start);
    tt_yaml_out_end_map(y);
  }
  tt_yaml_out_end_map(y);
  tt_yaml_out_begin_map(y, "constraints");
  for (int c = 0; c < TT_CON_TAILORING; ++c) {
    if (!d->enabled[c]) continue;
    if (c == TT_CON_LOAD_CASES) {
      tt_yaml_out_bool(y, "arrest_all_load_cases", 1);
      continue;
    }
    const double limit = c == TT_CON_WORKING_LOAD ? d->working_load_N : d->limit[c];
    tt_yaml_out_double(y, tt_constraint_name((tt_constraint_kind)c), limit);
    if (c == TT_CON_WORKING_LOAD) tt_yaml_out_double(y, "safety_factor", d->safety_factor);
  }
  tt_yaml_out_end_map(y);
  tt_yaml_out_begin_map(y, "optimizer");
  tt_yaml_out_string(y, "algorithm", tt_algorithm_name(d->algorithm));
  tt_yaml_out_string(y, "local_algorithm", tt_algorithm_name(d->local_algorithm));
  tt_yaml_out_uint(y, "max_evaluations", d->max_evaluations);
  tt_yaml_out_double(y, "relative_tolerance", d->relative_tolerance);
  tt_yaml_out_uint(y, "seed", d->seed);
  tt_yaml_out_double(y, "recheck_tolerance", d->recheck_tolerance);
  tt_yaml_out_double(y, "feasibility_tolerance", d->feasibility_tolerance);
  tt_yaml_out_end_map(y);
  tt_yaml_out_end_map(y);
}

static void write_reliability(tt_yaml_out *y, const tt_reliability_spec *r) {
  tt_yaml_out_begin_map(y, "reliability");
  if (r->modulus[0] == r->modulus[1] && r->modulus[1] == r->modulus[2]) {
    tt_yaml_out_double(y, "weibull_modulus", r->modulus[0]);
  } else {
    tt_yaml_out_begin_map(y, "weibull_modulus");
    tt_yaml_out_double(y, "primary", r->modulus[0]);
    tt_yaml_out_double(y, "secondary", r->modulus[1]);
    tt_yaml_out_double(y, "connector", r->modulus[2]);
    tt_yaml_out_end_map(y);
  }
  if (r->reference_length_m > 0) tt_yaml_out_double(y, "reference_length", r->reference_length_m);
  tt_yaml_out_uint(y, "samples", r->samples);
  tt_yaml_out_uint(y, "seed", r->seed);
  tt_yaml_out_double(y, "quantile", r->quantile);
  tt_yaml_out_end_map(y);
}

tt_status tt_problem_write(FILE *stream, const tt_problem *problem, const tt_design_spec *design,
                           const tt_reliability_spec *reliability,
                           const tt_tether_values *tether, const char *const *header,
                           size_t header_lines) {
  for (size_t i = 0; i < header_lines; ++i) fprintf(stream, "# %s\n", header[i]);
  tt_yaml_out y;
  if (tt_yaml_out_start(&y, stream) != TT_OK) return TT_ERR_NOMEM;
  tt_yaml_out_string(&y, "name", problem->name);
  if (problem->description != NULL) tt_yaml_out_string(&y, "description", problem->description);
  if (problem->material_count > 0) {
    tt_yaml_out_begin_map(&y, "materials");
    for (size_t i = 0; i < problem->material_count; ++i) {
      const tt_material *m = &problem->materials[i];
      tt_yaml_out_begin_map(&y, m->name);
      tt_yaml_out_double(&y, "modulus", m->modulus_Pa);
      tt_yaml_out_double(&y, "strength", m->strength_Pa);
      tt_yaml_out_double(&y, "density", m->density_kgpm3);
      tt_yaml_out_end_map(&y);
    }
    tt_yaml_out_end_map(&y);
  }
  const tt_system *s = &problem->system;
  tt_yaml_out_begin_map(&y, "system");
  tt_yaml_out_double(&y, "airborne_mass", s->airborne_mass_kg);
  tt_yaml_out_double(&y, "station_mass", s->station_mass_kg);
  tt_yaml_out_double(&y, "airborne_force", s->airborne_force_N);
  tt_yaml_out_double(&y, "station_force", s->station_force_N);
  if (s->has_snap_velocity) tt_yaml_out_double(&y, "snap_velocity", s->snap_velocity_mps);
  tt_yaml_out_double(&y, "station_velocity", s->station_velocity_mps);
  tt_yaml_out_end_map(&y);
  if (problem->load_case_count > 0) {
    tt_yaml_out_begin_block_list(&y, "load_cases");
    for (size_t i = 0; i < problem->load_case_count; ++i) {
      const tt_load_case *lc = &problem->load_cases[i];
      tt_yaml_out_begin_item(&y);
      tt_yaml_out_string(&y, "name", lc->name);
      tt_yaml_out_double(&y, "snap_velocity", lc->snap_velocity_mps);
      if (lc->has_airborne_force) tt_yaml_out_double(&y, "airborne_force", lc->airborne_force_N);
      if (lc->has_station_force) tt_yaml_out_double(&y, "station_force", lc->station_force_N);
      tt_yaml_out_string(&y, "initial_state", lc->tensioned ? "tensioned" : "slack");
      tt_yaml_out_end_map(&y);
    }
    tt_yaml_out_end_list(&y);
  }
  const tt_chain *c = &tether->chain;
  tt_yaml_out_begin_map(&y, "tether");
  tt_yaml_out_uint(&y, "cells", c->cells);
  write_element(&y, "primary", problem, &problem->primary_spec, &c->primary, tether->area_m2[0]);
  write_element(&y, "secondary", problem, &problem->secondary_spec, &c->secondary,
                tether->area_m2[1]);
  if (c->has_connector) {
    write_element(&y, "connector", problem, &problem->connector_spec, &c->connector,
                  tether->area_m2[2]);
  }
  if (problem->scatter.enabled) {
    tt_yaml_out_begin_map(&y, "scatter");
    tt_yaml_out_double(&y, "weibull_modulus", problem->scatter.weibull_modulus);
    tt_yaml_out_uint(&y, "seed", problem->scatter.seed);
    tt_yaml_out_end_map(&y);
  }
  tt_yaml_out_end_map(&y);
  /* every model section the file gave, written by its model's record */
  for (size_t i = 0; tt_model_types[i] != NULL; ++i) {
    const tt_model_options_type *o = tt_model_types[i]->options;
    if (o == NULL || !problem->models.present[i]) continue;
    tt_yaml_out_begin_map(&y, o->section);
    o->write(&y, problem->models.options[i].bytes);
    tt_yaml_out_end_map(&y);
  }
  if (design != NULL && design->present) write_design(&y, design);
  if (reliability != NULL && reliability->present) write_reliability(&y, reliability);
  return tt_yaml_out_finish(&y);
}
