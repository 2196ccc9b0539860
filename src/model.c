/* model.c: the table of registered snap models (model.h). */
#include "model.h"

#include <stdio.h>
#include <string.h>

/* One line per model. */
const tt_model_type *const tt_model_types[] = {
    &tt_model_exact,
    &tt_model_approx,
    &tt_model_lumped,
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
  return tt_model_prepare_with(model, type, chain, strengths, cells, NULL);
}

tt_status tt_model_prepare_with(tt_model *model, const tt_model_type *type, const tt_chain *chain,
                                const tt_strengths *strengths, double cells,
                                const tt_lumped_options *lumped) {
  model->lumped = lumped;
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

tt_status tt_model_critical_velocity_for(const tt_model *model, const tt_snap_setup *setup,
                                         double *critical_mps) {
  return model->type->critical_velocity(model, setup, critical_mps);
}

tt_status tt_model_critical_velocity(const tt_model *model, double reduced_mass_kg,
                                     double effective_force_N, double *critical_mps) {
  return tt_model_critical_velocity_from(model, reduced_mass_kg, effective_force_N, 0.0,
                                         critical_mps);
}

tt_status tt_model_critical_velocity_from(const tt_model *model, double reduced_mass_kg,
                                          double effective_force_N, double initial_elongation_m,
                                          double *critical_mps) {
  if (model->type->needs_system) return TT_ERR_INVALID;
  /* a massless model sees only mu, Feff and d0 */
  tt_snap_setup setup;
  memset(&setup, 0, sizeof setup);
  setup.chain = model->chain;
  setup.strengths = model->strengths;
  setup.reduced_mass_kg = reduced_mass_kg;
  setup.inverse_reduced_mass = 1.0 / reduced_mass_kg;
  setup.effective_force_N = effective_force_N;
  setup.initial_elongation_m = initial_elongation_m;
  setup.initial_force_N = initial_elongation_m > 0 ? effective_force_N : 0.0;
  setup.start = initial_elongation_m > 0 ? TT_START_TENSIONED : TT_START_SLACK;
  return model->type->critical_velocity(model, &setup, critical_mps);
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
