/* model.c: the table of registered snap models, their roles and settings,
 * and the operations every caller goes through (model.h). */
#include "model.h"

#include <assert.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "key_rows.h"

/* The table: one line X(name) per model, whose record tt_model_<name>
 * is defined in src/<name>.c (CMakeLists.txt compiles the files this
 * table names).  In this order in help texts; the first model of a role
 * is its default. */
#define TT_MODEL_TABLE(X) \
  X(exact)                \
  X(approx)               \
  X(lumped)               \
  /* end of the table */

#define TT_MODEL_DECLARE(name) extern const tt_model_type tt_model_##name;
#define TT_MODEL_ENTRY(name) &tt_model_##name,
TT_MODEL_TABLE(TT_MODEL_DECLARE)

const tt_model_type *const tt_model_types[] = {TT_MODEL_TABLE(TT_MODEL_ENTRY) NULL};

/* The table fits its settings (a model's own file checks its size). */
_Static_assert(sizeof tt_model_types / sizeof tt_model_types[0] <= TT_MODELS_MAX + 1,
               "more models than TT_MODELS_MAX");

const tt_model_type *tt_model_find(const char *name) {
  for (size_t i = 0; tt_model_types[i] != NULL; ++i) {
    if (strcmp(tt_model_types[i]->name, name) == 0) return tt_model_types[i];
  }
  return NULL;
}

const tt_model_type *tt_model_for_role(tt_model_role role) {
  for (size_t i = 0; tt_model_types[i] != NULL; ++i) {
    if (tt_model_types[i]->roles & (unsigned)role) return tt_model_types[i];
  }
  assert(!"no registered model plays this role");
  return tt_model_types[0];
}

int tt_model_index(const tt_model_type *type) {
  for (size_t i = 0; tt_model_types[i] != NULL; ++i) {
    if (tt_model_types[i] == type) return (int)i;
  }
  return -1;
}

/* The names of the models that play any of `roles`, joined by ", ". */
static void names_of(char *out, size_t size, unsigned roles) {
  size_t used = 0;
  if (size > 0) out[0] = '\0';
  for (size_t i = 0; tt_model_types[i] != NULL; ++i) {
    if (!(tt_model_types[i]->roles & roles)) continue;
    const int w =
        snprintf(out + used, size - used, "%s%s", used ? ", " : "", tt_model_types[i]->name);
    if (w < 0 || (size_t)w >= size - used) break;
    used += (size_t)w;
  }
}

void tt_model_names(char *out, size_t size) {
  names_of(out, size, TT_ROLE_SEARCH | TT_ROLE_REFERENCE | TT_ROLE_TRUTH);
}

int tt_model_find_judge(const char *name, const tt_model_type **out) {
  const tt_model_type *named = tt_model_find(name);
  *out = NULL;
  if (named != NULL && (named->roles & TT_ROLE_TRUTH)) {
    *out = named;
    return 1;
  }
  return named != NULL && (named->roles & TT_ROLE_REFERENCE);
}

void tt_model_judge_names(char *out, size_t size) {
  names_of(out, size, TT_ROLE_REFERENCE | TT_ROLE_TRUTH);
}

void tt_model_settings_init(tt_model_settings *settings) {
  memset(settings, 0, sizeof *settings);
  for (size_t i = 0; tt_model_types[i] != NULL; ++i) {
    const tt_model_options_type *o = tt_model_types[i]->options;
    if (o != NULL) {
      assert(o->size <= TT_MODEL_OPTIONS_SIZE);
      tt_schema_rows_defaults(o->table->rows, o->table->count, settings->options[i].bytes);
    }
  }
}

tt_status tt_model_options_load(tt_schema *ctx, const yaml_node_t *map, const tt_model_type *type,
                                void *options) {
  const tt_key_table *t = type->options->table;
  yaml_node_t *found[TT_SCHEMA_MAX_KEYS];
  assert(t->count <= TT_SCHEMA_MAX_KEYS);
  tt_schema_rows_defaults(t->rows, t->count, options);
  return tt_schema_read_rows(ctx, map, t->path, t->rows, t->count, options, found, NULL);
}

void tt_model_options_write(tt_yaml_out *y, const tt_model_type *type, const void *options) {
  const tt_key_table *t = type->options->table;
  tt_key_rows_write(y, t->rows, t->count, options);
}

void tt_model_discretisation_write(tt_yaml_out *y, size_t segments_per_element,
                                   int segments_converged) {
  if (segments_per_element == 0) return;
  tt_yaml_out_uint(y, "segments_per_element", segments_per_element);
  if (segments_converged == 0) tt_yaml_out_bool(y, "segments_converged", 0);
}

void tt_model_options_describe(char *out, size_t size, const tt_model_type *type,
                               const void *options) {
  const tt_key_table *t = type->options->table;
  tt_key_rows_phrase(out, size, t->rows, t->count, options);
}

const void *tt_model_settings_of(const tt_model_settings *settings, const tt_model_type *type) {
  if (type->options == NULL) return NULL;
  const int i = tt_model_index(type);
  assert(i >= 0);
  /* without settings the model takes its own defaults (model.h) */
  return settings != NULL ? settings->options[i].bytes : NULL;
}

tt_status tt_model_prepare(tt_model *model, const tt_model_type *type, const tt_chain *chain,
                           const tt_strengths *strengths, double cells,
                           const tt_model_settings *settings, tt_diag *diag) {
  assert(type != NULL && chain != NULL);
  model->type = type;
  model->chain = chain;
  model->strengths = strengths;
  model->cells = type->real_cells && strengths == NULL ? cells : (double)chain->cells;
  /* NULL: the model takes its own defaults */
  model->options = tt_model_settings_of(settings, type);
  model->progress = NULL;
  model->progress_user = NULL;
  return type->prepare(model, diag);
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

tt_status tt_model_critical_of(const tt_model *model, const tt_snap_setup *setup,
                               tt_model_critical *out) {
  memset(out, 0, sizeof *out);
  return model->type->critical_velocity(model, setup, out);
}

tt_status tt_model_critical_velocity_for(const tt_model *model, const tt_snap_setup *setup,
                                         double *critical_mps) {
  tt_model_critical found;
  const tt_status status = tt_model_critical_of(model, setup, &found);
  *critical_mps = found.critical_mps;
  return status;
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
  return tt_model_critical_velocity_for(model, &setup, critical_mps);
}

tt_status tt_model_summary(const tt_model *model, const tt_snap_setup *setup,
                           tt_snap_summary *out) {
  return model->type->response(model, setup, 0.0, NULL, NULL, out, NULL);
}

tt_status tt_model_response(const tt_model *model, const tt_snap_setup *setup, double step_s,
                            tt_model_sample_fn fn, void *user, tt_snap_summary *out,
                            tt_model_stats *stats) {
  if (fn != NULL && !(step_s > 0 && isfinite(step_s))) return TT_ERR_INVALID;
  if (stats != NULL) memset(stats, 0, sizeof *stats);
  return model->type->response(model, setup, step_s, fn, user, out, stats);
}

tt_status tt_model_envelope(const tt_model *model, const tt_snap_setup *setup, double step_s,
                            tt_model_sample_fn fn, void *user, tt_model_element_peak *peaks,
                            tt_snap_summary *out) {
  if (model->type->envelope == NULL) return TT_ERR_INVALID;
  if (fn != NULL && !(step_s > 0 && isfinite(step_s))) return TT_ERR_INVALID;
  return model->type->envelope(model, setup, step_s, fn, user, peaks, out);
}

void tt_model_domain_of(const tt_model_type *type, const tt_chain *chain, const tt_system *system,
                        tt_model_domain *out) {
  out->outside = 0;
  out->why[0] = out->measured[0] = out->limits[0] = '\0';
  if (type->domain != NULL) type->domain(chain, system, out);
}

void tt_model_sim_start(tt_model_sim *sim, const tt_model *model, const tt_snap_setup *setup) {
  assert(model->type->sim_start != NULL);
  sim->type = model->type;
  model->type->sim_start(sim, model, setup);
}

int tt_model_sim_next(tt_model_sim *sim, tt_phase *phase) {
  return sim->type->sim_next(sim, phase);
}

/* ---- samples of closed-form phases ----------------------------------------- */

typedef struct {
  const tt_snap_setup *setup;
  double step_s;
  tt_model_sample_fn fn;
  void *user;
} phase_sampler;

static int emit_row(const phase_sampler *p, const tt_phase *phase, double t) {
  tt_snap_state s;
  tt_phase_state(p->setup, phase, t, &s);
  tt_model_sample out = {s.time_s,
                         s.airborne_position_m,
                         s.station_position_m,
                         s.airborne_velocity_mps,
                         s.station_velocity_mps,
                         s.airborne_velocity_mps - s.station_velocity_mps,
                         s.elongation_m,
                         s.force_N,
                         s.force_N,
                         s.stage,
                         1,
                         -1,
                         0,
                         0.0};
  return p->fn(p->user, &out);
}

static int emit_event(const phase_sampler *p, const tt_phase *phase) {
  tt_model_sample out;
  memset(&out, 0, sizeof out);
  out.time_s = phase->end_s;
  out.relative_velocity_mps = phase->end_velocity_mps;
  out.elongation_m = phase->end_elongation_m;
  out.force_N = phase->end_force_N;
  out.force_station_N = phase->end_force_N;
  out.stage = phase->stage;
  out.row = 0;
  out.event = (int)phase->ends_with;
  return p->fn(p->user, &out);
}

/* The rows of one phase; `opening`: also its start instant. */
static int phase_rows(const phase_sampler *p, const tt_phase *phase, int opening) {
  if (opening && !emit_row(p, phase, phase->start_s)) return 0;
  const double t0 = phase->start_s, t1 = phase->end_s;
  if (t1 > t0) {
    /* uniform grid points strictly inside the phase */
    double k = floor(t0 / p->step_s) + 1.0;
    const int curved = phase->kind != TT_PHASE_SLACK;
    const double fine = (t1 - t0) / (TT_MODEL_MIN_INTERIOR + 1);
    const int use_fine = curved && (t1 - t0) < p->step_s * (TT_MODEL_MIN_INTERIOR + 1);
    if (use_fine) {
      for (int i = 1; i <= TT_MODEL_MIN_INTERIOR; ++i) {
        if (!emit_row(p, phase, t0 + i * fine)) return 0;
      }
    } else {
      for (double t = k * p->step_s; t < t1; t = (++k) * p->step_s) {
        if (t > t0 && !emit_row(p, phase, t)) return 0;
      }
    }
  }
  return emit_row(p, phase, t1);
}

tt_status tt_model_phase_samples(const tt_model *model, const tt_snap_setup *setup,
                                 double step_s, tt_model_sample_fn fn, void *user) {
  assert(fn != NULL && step_s > 0);
  const phase_sampler p = {setup, step_s, fn, user};
  tt_model_sim sim;
  tt_phase phase;
  int first = 1, after_break = 0;
  tt_model_sim_start(&sim, model, setup);
  while (tt_model_sim_next(&sim, &phase)) {
    if (!phase_rows(&p, &phase, first || after_break) || !emit_event(&p, &phase)) {
      return TT_ERR_IO;
    }
    first = 0;
    after_break = phase.ends_with == TT_EVENT_BREAK;
  }
  return TT_OK;
}
