/* cli_models.c: running a model (model.h) on a loaded case, and printing
 * summaries and differences. */
#include <math.h>
#include <stdio.h>

#include "cli.h"
#include "model.h"
#include "numfmt.h"

int cli_model_check(const cli_case *c, const tt_model_type *type) {
  const tt_chain *chain = &c->problem->chain;
  tt_diag diag;
  tt_diag_init(&diag);
  tt_model model;
  const tt_status status = tt_model_prepare(&model, type, chain, c->strengths,
                                            (double)chain->cells, &c->problem->models, &diag);
  tt_model_release(&model);
  if (status == TT_OK) return TT_EXIT_OK;
  if (status == TT_ERR_NOMEM) {
    fprintf(stderr, "%s: error: out of memory\n", c->problem->path);
    return TT_EXIT_FAILED;
  }
  fprintf(stderr, "%s:%zu:%zu: error: %s\n", c->problem->path, c->problem->tether_mark.line,
          c->problem->tether_mark.column,
          diag.code != TT_OK ? diag.message : "the model cannot be prepared for this design");
  return status == TT_ERR_RANGE ? TT_EXIT_INPUT : TT_EXIT_FAILED;
}

cli_model cli_model_reference(void) {
  const cli_model model = {tt_model_for_role(TT_ROLE_REFERENCE), 0};
  return model;
}

tt_status cli_case_summary_from(const cli_case *c, const tt_model_type *type,
                                const tt_system *system, double velocity, tt_start_state start,
                                tt_snap_summary *out, tt_model_stats *stats) {
  const tt_chain *chain = &c->problem->chain;
  tt_snap_setup setup;
  tt_status status = tt_snap_setup_init_state(&setup, chain, c->strengths, system, velocity, start,
                                              NULL);
  if (status != TT_OK) return status;
  tt_model model;
  status = tt_model_prepare(&model, type, chain, c->strengths, (double)chain->cells,
                            &c->problem->models, NULL);
  if (status == TT_OK) status = tt_model_response(&model, &setup, 0.0, NULL, NULL, out, stats);
  tt_model_release(&model);
  return status;
}

tt_status cli_case_summary(const cli_case *c, const tt_model_type *type, double velocity,
                           tt_snap_summary *out) {
  return cli_case_summary_from(c, type, &c->problem->system, velocity, TT_START_SLACK, out, NULL);
}

tt_status cli_case_critical_found(const cli_case *c, const tt_model_type *type,
                                  const tt_system *system, tt_start_state start,
                                  tt_model_progress_fn progress, void *user,
                                  tt_model_critical *out) {
  const tt_chain *chain = &c->problem->chain;
  /* the setup of a snap at any velocity: the critical one ignores it */
  tt_snap_setup setup;
  tt_status status =
      tt_snap_setup_init_state(&setup, chain, c->strengths, system, 1.0, start, NULL);
  if (status != TT_OK) return status;
  tt_model model;
  status = tt_model_prepare(&model, type, chain, c->strengths, (double)chain->cells,
                            &c->problem->models, NULL);
  model.progress = progress;
  model.progress_user = user;
  if (status == TT_OK) status = tt_model_critical_of(&model, &setup, out);
  tt_model_release(&model);
  return status;
}

tt_status cli_case_critical_from(const cli_case *c, const tt_model_type *type,
                                 const tt_system *system, tt_start_state start,
                                 double *critical) {
  tt_model_critical found = {0, 0, 0, 0, -1};
  const tt_status status = cli_case_critical_found(c, type, system, start, NULL, NULL, &found);
  *critical = found.critical_mps;
  return status;
}

tt_status cli_case_critical(const cli_case *c, const tt_model_type *type, double *critical) {
  return cli_case_critical_from(c, type, &c->problem->system, TT_START_SLACK, critical);
}

void cli_print_model_failure(const char *file, const tt_model_type *type, tt_status status) {
  if (status == TT_ERR_BUDGET) {
    char budget[320] = "its budget cannot be met for this design";
    if (type->describe_budget != NULL) type->describe_budget(budget, sizeof budget);
    fprintf(stderr, "%s: error: the %s did not finish: %s\n", file, type->title, budget);
  } else if (status == TT_ERR_NOMEM) {
    fprintf(stderr, "%s: error: out of memory\n", file);
  } else {
    fprintf(stderr, "%s: error: the response is not finite for this design\n", file);
  }
}

void cli_write_model_settings(tt_yaml_out *y, const cli_case *c, cli_model model) {
  if (model.both || model.model->options == NULL) return;
  tt_yaml_out_begin_map(y, "settings");
  tt_model_options_write(y, model.model, tt_model_settings_of(&c->problem->models, model.model));
  tt_yaml_out_end_map(y);
}

void cli_write_summary(tt_yaml_out *y, const tt_snap_summary *s) {
  tt_yaml_out_string(y, "outcome", tt_outcome_str(s->outcome));
  tt_yaml_out_uint(y, "broken_primaries", s->broken_primaries);
  tt_yaml_out_double(y, "peak_force", s->peak_force_N);
  tt_yaml_out_double(y, "max_elongation", s->max_elongation_m);
  tt_yaml_out_double(y, "end_time", s->end_time_s);
  tt_yaml_out_double(y, "dissipated_energy", s->dissipated_energy_J);
  tt_yaml_out_double(y, "release_velocity", s->release_velocity_mps);
}

double cli_relative_difference(double a, double b) {
  if (a == b) return 0.0;
  if (b == 0) return a > 0 ? INFINITY : -INFINITY;
  return (a - b) / fabs(b);
}

void cli_write_difference(tt_yaml_out *y, const tt_snap_summary *a, const tt_snap_summary *e) {
  tt_yaml_out_bool(y, "outcome_match", a->outcome == e->outcome);
  char text[32];
  snprintf(text, sizeof text, "%lld",
           (long long)a->broken_primaries - (long long)e->broken_primaries);
  tt_yaml_out_raw(y, "broken_primaries", text);
  tt_yaml_out_double(y, "peak_force", cli_relative_difference(a->peak_force_N, e->peak_force_N));
  tt_yaml_out_double(y, "max_elongation",
                     cli_relative_difference(a->max_elongation_m, e->max_elongation_m));
  tt_yaml_out_double(y, "end_time", cli_relative_difference(a->end_time_s, e->end_time_s));
  tt_yaml_out_double(y, "dissipated_energy",
                     cli_relative_difference(a->dissipated_energy_J, e->dissipated_energy_J));
  tt_yaml_out_double(y, "release_velocity",
                     cli_relative_difference(a->release_velocity_mps, e->release_velocity_mps));
}

void cli_warn_domain(const char *file, const cli_case *c, const tt_model_type *type,
                     double critical) {
  tt_model_domain domain;
  tt_model_domain_of(type, &c->problem->chain, &c->problem->system, &domain);
  if (!domain.outside) return;
  const tt_model_type *reference = tt_model_for_role(TT_ROLE_REFERENCE);
  double exact = NAN;
  if (isnan(critical) && cli_case_critical(c, type, &critical) != TT_OK) critical = NAN;
  if (cli_case_critical(c, reference, &exact) != TT_OK) exact = NAN;
  /* outside the domain the model can still be right for a given design
   * (the bundled kite's optimum agrees to 1e-9): warn when it is not */
  if (!(fabs(critical - exact) > TT_DOMAIN_WARNING_GAP * fabs(exact)) && !isnan(critical) &&
      !isnan(exact)) {
    return;
  }
  char gap[TT_NUMFMT_PERCENT_SIZE];
  fprintf(stderr,
          "%s: warning: this tether lies outside the %s's validated domain (%s), and here the "
          "model is off: its critical velocity is %.6g m/s against the %s's %.6g m/s (%s): "
          "use --model %s\n",
          file, type->title, domain.why, critical, reference->title, exact,
          tt_numfmt_percent(gap, cli_relative_difference(critical, exact), 3, 1),
          reference->name);
}
