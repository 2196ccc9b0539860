/* model.c: the table of registered snap models (model.h). */
#include "model.h"

#include <stdio.h>
#include <string.h>

/* One line per model. */
const tt_model_type *const tt_model_types[] = {
    &tt_model_exact,
    &tt_model_approx,
    NULL,
};

const tt_model_type *tt_model_find(const char *name) {
  for (size_t i = 0; tt_model_types[i] != NULL; ++i) {
    if (strcmp(tt_model_types[i]->name, name) == 0) return tt_model_types[i];
  }
  return NULL;
}

void tt_model_names(char *out, size_t size) {
  size_t used = 0;
  if (size > 0) out[0] = '\0';
  for (size_t i = 0; tt_model_types[i] != NULL; ++i) {
    const int w = snprintf(out + used, size - used, "%s%s", i ? ", " : "", tt_model_types[i]->name);
    if (w < 0 || (size_t)w >= size - used) break;
    used += (size_t)w;
  }
}

tt_status tt_model_prepare(tt_model *model, const tt_model_type *type, const tt_chain *chain,
                           const tt_strengths *strengths, double cells) {
  model->type = type;
  model->chain = chain;
  model->strengths = strengths;
  model->cells = type->real_cells && strengths == NULL ? cells : (double)chain->cells;
  return type->prepare(model);
}

void tt_model_release(tt_model *model) {
  if (model->type != NULL && model->type->release != NULL) model->type->release(model);
  model->type = NULL;
}

tt_status tt_model_capacity_of(const tt_model *model, tt_model_capacity *out) {
  return model->type->capacity(model, out);
}

int tt_model_quasi_static(const tt_model *model, tt_curve_point_fn point, void *user) {
  return model->type->quasi_static(model, point, user);
}

tt_status tt_model_critical_velocity(const tt_model *model, double reduced_mass_kg,
                                     double effective_force_N, double *critical_mps) {
  return model->type->critical_velocity(model, reduced_mass_kg, effective_force_N, 0.0,
                                        critical_mps);
}

tt_status tt_model_critical_velocity_from(const tt_model *model, double reduced_mass_kg,
                                          double effective_force_N, double initial_elongation_m,
                                          double *critical_mps) {
  return model->type->critical_velocity(model, reduced_mass_kg, effective_force_N,
                                        initial_elongation_m, critical_mps);
}

tt_status tt_model_summary(const tt_model *model, const tt_snap_setup *setup,
                           tt_snap_summary *out) {
  return model->type->summary(model, setup, out);
}

void tt_model_sim_start(tt_model_sim *sim, const tt_model *model, const tt_snap_setup *setup) {
  sim->type = model->type;
  model->type->sim_start(sim, model, setup);
}

int tt_model_sim_next(tt_model_sim *sim, tt_phase *phase) {
  return sim->type->sim_next(sim, phase);
}
