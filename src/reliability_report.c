/* reliability_report.c: reliability.csv and reliability.yaml. */
#include "reliability_report.h"

#include <stdio.h>

#include "atomic_file.h"
#include "model.h"
#include "numfmt.h"
#include "versions.h"

static void distribution(tt_yaml_out *y, const char *key, const tt_distribution *d) {
  tt_yaml_out_begin_map(y, key);
  tt_yaml_out_double(y, "mean", d->mean);
  tt_yaml_out_double(y, "median", d->median);
  tt_yaml_out_double(y, "quantile", d->quantile);
  tt_yaml_out_double(y, "quantile_low", d->quantile_low);
  tt_yaml_out_double(y, "quantile_high", d->quantile_high);
  tt_yaml_out_end_map(y);
}

static void probability(tt_yaml_out *y, const char *key, const tt_probability *p) {
  tt_yaml_out_begin_map(y, key);
  tt_yaml_out_double(y, "value", p->value);
  tt_yaml_out_double(y, "low", p->low);
  tt_yaml_out_double(y, "high", p->high);
  tt_yaml_out_end_map(y);
}

/* The model that judged the critical velocity and the arrests, its
 * settings, and which quantities are whose. */
static void write_model(tt_yaml_out *y, const tt_problem *problem, const tt_reliability_result *r) {
  const tt_model_type *model = r->model != NULL ? r->model : tt_model_for_role(TT_ROLE_REFERENCE);
  tt_yaml_out_string(y, "model", model->name);
  if (r->model == NULL) return;
  if (model->options != NULL) {
    tt_yaml_out_begin_map(y, "settings");
    tt_model_options_write(y, model, tt_model_settings_of(&problem->models, model));
    tt_yaml_out_end_map(y);
  }
  char note[400];
  snprintf(note, sizeof note,
           "critical_velocity, arrest_probability and load_cases by the %s (the lowest failing "
           "snap of each realisation); energy_to_failure, elongation_at_failure, "
           "first_break_force, full_progression and untailored by the %s's quasi-static walk; "
           "first_break_probability in closed form",
           model->title, tt_model_for_role(TT_ROLE_REFERENCE)->title);
  tt_yaml_out_string(y, "model_note", note);
}

void tt_reliability_write_summary(tt_yaml_out *y, const tt_problem *problem,
                                  const tt_reliability_result *r) {
  tt_yaml_out_uint(y, "samples", r->samples);
  tt_yaml_out_uint(y, "seed", r->seed);
  tt_yaml_out_double(y, "quantile", r->quantile);
  write_model(y, problem, r);
  distribution(y, "energy_to_failure", &r->energy_to_failure);
  distribution(y, "elongation_at_failure", &r->elongation_at_failure);
  distribution(y, "first_break_force", &r->first_break_force);
  distribution(y, "critical_velocity", &r->critical_velocity);
  probability(y, "full_progression_probability", &r->full_progression);
  if (r->has_arrest) probability(y, "arrest_probability", &r->arrest);
  probability(y, "untailored_probability", &r->untailored);
  if (r->case_count > 0) {
    tt_yaml_out_begin_map(y, "load_cases");
    for (size_t c = 0; c < r->case_count; ++c) {
      const tt_probability *p = &r->case_arrest[c];
      tt_yaml_out_begin_map(y, problem->load_cases[c].name);
      tt_yaml_out_double(y, "arrest_probability", p->value);
      tt_yaml_out_double(y, "low", p->low);
      tt_yaml_out_double(y, "high", p->high);
      tt_yaml_out_end_map(y);
    }
    tt_yaml_out_end_map(y);
  }
  if (r->has_first_break) {
    tt_yaml_out_double(y, "first_break_probability", r->first_break_probability);
    tt_yaml_out_double(y, "first_break_load", r->first_break_load_N);
  }
}

static const char *break_name(tt_break_kind kind) {
  switch (kind) {
    case TT_BREAK_PRIMARY: return "primary";
    case TT_BREAK_SECONDARY: return "secondary";
    case TT_BREAK_CONNECTOR: return "connector";
  }
  return "";
}

typedef struct {
  const tt_problem *problem;
  const tt_study *study;
  const tt_reliability_result *result;
} files;

/* With a truth model its columns are named after it (critical_velocity_lumped,
 * outcome_lumped), as `tether compare` names them, followed by one column
 * per load case (<case>_lumped: arrested or failed). */
static tt_status write_csv(FILE *f, const void *context) {
  const files *files_of = context;
  const tt_reliability_result *r = files_of->result;
  const tt_problem *problem = files_of->problem;
  char suffix[40] = "";
  if (r->model != NULL) snprintf(suffix, sizeof suffix, "_%s", r->model->name);
  char a[TT_NUMFMT_SIZE], b[TT_NUMFMT_SIZE], c[TT_NUMFMT_SIZE], d[TT_NUMFMT_SIZE];
  fprintf(f, "index,energy_to_failure,elongation_at_failure,first_break_force,critical_velocity%s,"
             "outcome%s,full_progression,failure_stage,failed_by,tailored",
          suffix, suffix);
  for (size_t i = 0; i < r->case_count; ++i) fprintf(f, ",%s%s", problem->load_cases[i].name, suffix);
  fputc('\n', f);
  for (size_t k = 0; k < r->samples; ++k) {
    const tt_realisation *x = &r->realisations[k];
    fprintf(f, "%zu,%s,%s,%s,%s,%s,%s,%zu,%s,%s", k, tt_numfmt_double(a, x->energy_to_failure_J),
            tt_numfmt_double(b, x->elongation_at_failure_m),
            tt_numfmt_double(c, x->first_break_force_N),
            tt_numfmt_double(d, x->critical_velocity_mps),
            !r->has_arrest ? "" : x->arrested ? "arrested" : "failed",
            x->full_progression ? "true" : "false", x->failure_stage, break_name(x->failed_by),
            x->untailored ? "false" : "true");
    for (size_t i = 0; i < r->case_count; ++i) {
      fputs((x->cases_failed >> i & 1u) ? ",failed" : ",arrested", f);
    }
    fputc('\n', f);
  }
  return TT_OK;
}

static tt_status write_yaml(FILE *f, const void *context) {
  const files *c = context;
  const tt_reliability_result *r = c->result;
  const tt_reliability_spec *spec = &c->study->reliability;
  tt_yaml_out y;
  tt_yaml_out_start(&y, f);
  tt_yaml_out_string(&y, "name", c->problem->name);
  tt_yaml_out_string(&y, "status", r->interrupted ? "interrupted" : "complete");
  tt_reliability_write_summary(&y, c->problem, r);
  tt_yaml_out_begin_map(&y, "weibull_modulus");
  tt_yaml_out_double(&y, "primary", spec->modulus[0]);
  tt_yaml_out_double(&y, "secondary", spec->modulus[1]);
  tt_yaml_out_double(&y, "connector", spec->modulus[2]);
  tt_yaml_out_end_map(&y);
  tt_yaml_out_double(&y, "reference_length", spec->reference_length_m);
  tt_yaml_out_string(&y, "tool_version", TT_VERSION);
  tt_yaml_out_string(&y, "input", c->problem->path);
  tt_yaml_out_string(&y, "input_sha256", c->problem->sha256);
  return tt_yaml_out_finish(&y);
}

tt_status tt_reliability_write(const tt_problem *problem, const tt_study *study,
                               const tt_reliability_result *result, const char *folder,
                               tt_diag *diag) {
  const files context = {problem, study, result};
  tt_status status = tt_make_directories(folder, diag);
  if (status == TT_OK) status = tt_atomic_write(folder, "reliability.csv", write_csv, &context, diag);
  if (status == TT_OK) status = tt_atomic_write(folder, "reliability.yaml", write_yaml, &context, diag);
  return status;
}
