/* problem_write.c: a problem as a YAML problem file.
 *
 * Every section is written by walking the key rows the loader reads
 * (problem_load.h, study_load.h, and each model's own in model.h), in their order.  Written
 * by hand, and said where: the element's form (a material by its name and
 * an area, or the direct values), the design's constraints (a constraint
 * given is enabled; working_load is written unscaled, with its safety
 * factor), the variables' names, a single Weibull modulus when the
 * three are equal, and a material's retardation_time_band (a list).  Not
 * written: job: and pareto: (an optimum and a Pareto point are one design
 * each). */
#include "problem_write.h"

#include <math.h>
#include <string.h>

#include "key_rows.h"
#include "system_cost.h"
#include "model.h"
#include "problem_load.h"
#include "study_load.h"
#include "yaml_out.h"

void tt_tether_values_of(const tt_problem *problem, tt_tether_values *values) {
  values->chain = problem->chain;
  values->area_m2[0] = problem->primary_spec.area_m2;
  values->area_m2[1] = problem->secondary_spec.area_m2;
  values->area_m2[2] = problem->connector_spec.area_m2;
}

/* Hand-written in part: an element given by material is written as the
 * material's name and the element's area, one given directly as its three
 * values; the length either way. */
static void write_element(tt_yaml_out *y, const char *key, const tt_problem *problem,
                          const tt_element_spec *spec, const tt_element *e, double area) {
  const tt_key_spec *rows = tt_element_keys.rows;
  tt_yaml_out_begin_map(y, key);
  const tt_material *m = tt_problem_element_material(problem, spec);
  if (m != NULL) {
    tt_element_spec written = *spec;
    written.area_m2 = area;
    tt_yaml_out_string(y, rows[TT_ELEMENT_KEY_MATERIAL].key, m->name);
    tt_key_rows_write_one(y, &rows[TT_ELEMENT_KEY_AREA], &written);
  } else {
    tt_key_rows_write(y, &rows[TT_ELEMENT_KEY_RIGIDITY],
                      TT_ELEMENT_KEY_DIRECT_LAST - TT_ELEMENT_KEY_RIGIDITY + 1, e);
  }
  tt_key_rows_write_one(y, &rows[TT_ELEMENT_KEY_LENGTH], e);
  tt_yaml_out_end_map(y);
}

/* Hand-written in part: the retardation time's band, a row without
 * storage, as a list after the retardation time; the rest by the rows. */
static void write_material(tt_yaml_out *y, const tt_material *m) {
  const tt_key_spec *rows = tt_material_keys.rows;
  for (size_t i = 0; i < tt_material_keys.count; ++i) {
    if (rows[i].kind == TT_KIND_SEQUENCE) {
      if (!m->has_retardation_time_band) continue;
      tt_yaml_out_begin_list(y, rows[i].key);
      tt_yaml_out_list_double(y, m->retardation_time_band_s[0]);
      tt_yaml_out_list_double(y, m->retardation_time_band_s[1]);
      tt_yaml_out_end_list(y);
    } else {
      tt_key_rows_write_one(y, &rows[i], m);
    }
  }
}

/* Hand-written in part: the variables by name, the constraints (see the
 * top of the file); the objective, truth_model, bounds and optimizer by
 * their rows. */
static void write_design(tt_yaml_out *y, const tt_design_spec *d) {
  const tt_key_spec *rows = tt_design_keys.rows;
  tt_yaml_out_begin_map(y, tt_design_keys.path);
  tt_key_rows_write_one(y, &rows[TT_DESIGN_KEY_OBJECTIVE], d);
  /* truth_model: the name of the study's truth model (model.h), when it
   * is not the reference model */
  if (d->truth_model != NULL) tt_yaml_out_string(y, rows[TT_DESIGN_KEY_TRUTH].key, d->truth_model->name);
  tt_yaml_out_begin_map(y, "variables");
  for (size_t k = 0; k < d->variable_count; ++k) {
    const tt_variable *v = &d->variables[k];
    tt_yaml_out_begin_map(y, tt_var_name(v->kind));
    tt_key_rows_write(y, tt_bound_keys.rows, tt_bound_keys.count, v);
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
  tt_key_rows_write(y, tt_optimizer_keys.rows, tt_optimizer_keys.count, d);
  tt_yaml_out_end_map(y);
  tt_yaml_out_end_map(y);
}

/* Hand-written in part: one weibull_modulus when the three are equal. */
static void write_reliability(tt_yaml_out *y, const tt_reliability_spec *r) {
  const tt_key_table *moduli = &tt_reliability_modulus_keys;
  tt_yaml_out_begin_map(y, tt_reliability_keys.path);
  if (r->modulus[0] == r->modulus[1] && r->modulus[1] == r->modulus[2]) {
    tt_yaml_out_double(y, "weibull_modulus", r->modulus[0]);
  } else {
    tt_yaml_out_begin_map(y, "weibull_modulus");
    tt_key_rows_write(y, moduli->rows, moduli->count, r);
    tt_yaml_out_end_map(y);
  }
  tt_key_rows_write(y, tt_reliability_keys.rows, tt_reliability_keys.count, r);
  if (r->model != NULL) tt_yaml_out_string(y, "model", r->model->name);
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
      write_material(&y, m);
      tt_yaml_out_end_map(&y);
    }
    tt_yaml_out_end_map(&y);
  }
  tt_yaml_out_begin_map(&y, tt_system_keys.path);
  tt_key_rows_write(&y, tt_system_keys.rows, tt_system_keys.count, &problem->system);
  if (problem->kite.present) {
    tt_yaml_out_begin_map(&y, tt_kite_keys.path + strlen("system."));
    tt_key_rows_write(&y, tt_kite_keys.rows, tt_kite_keys.count, &problem->kite);
    tt_yaml_out_end_map(&y);
  }
  tt_yaml_out_end_map(&y);
  if (problem->load_case_count > 0) {
    /* a case's name is a row without storage: its char array is written here */
    tt_yaml_out_begin_block_list(&y, "load_cases");
    for (size_t i = 0; i < problem->load_case_count; ++i) {
      const tt_load_case *lc = &problem->load_cases[i];
      tt_yaml_out_begin_item(&y);
      tt_yaml_out_string(&y, tt_load_case_keys.rows[0].key, lc->name);
      tt_key_rows_write(&y, tt_load_case_keys.rows, tt_load_case_keys.count, lc);
      tt_yaml_out_end_map(&y);
    }
    tt_yaml_out_end_list(&y);
  }
  const tt_chain *c = &tether->chain;
  tt_yaml_out_begin_map(&y, tt_tether_keys.path);
  tt_key_rows_write(&y, tt_tether_keys.rows, tt_tether_keys.count, c);
  if (problem->packing_factor != TT_PACKING_FACTOR_DEFAULT) {
    tt_yaml_out_double(&y, "packing_factor", problem->packing_factor);
  }
  write_element(&y, "primary", problem, &problem->primary_spec, &c->primary, tether->area_m2[0]);
  write_element(&y, "secondary", problem, &problem->secondary_spec, &c->secondary,
                tether->area_m2[1]);
  if (c->has_connector) {
    write_element(&y, "connector", problem, &problem->connector_spec, &c->connector,
                  tether->area_m2[2]);
  }
  if (problem->scatter.enabled) {
    tt_yaml_out_begin_map(&y, "scatter");
    tt_key_rows_write(&y, tt_scatter_keys.rows, tt_scatter_keys.count, &problem->scatter);
    tt_yaml_out_end_map(&y);
  }
  tt_yaml_out_end_map(&y);
  /* every model section the file gave, by its model's rows */
  for (size_t i = 0; tt_model_types[i] != NULL; ++i) {
    const tt_model_type *type = tt_model_types[i];
    if (type->options == NULL || !problem->models.present[i]) continue;
    tt_yaml_out_begin_map(&y, type->options->table->path);
    tt_model_options_write(&y, type, problem->models.options[i].bytes);
    tt_yaml_out_end_map(&y);
  }
  if (design != NULL && design->present) write_design(&y, design);
  if (reliability != NULL && reliability->present) write_reliability(&y, reliability);
  return tt_yaml_out_finish(&y);
}
