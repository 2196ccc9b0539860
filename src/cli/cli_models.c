/* cli_models.c: running a model (model.h) on a loaded case, and printing
 * summaries and differences. */
#include <math.h>
#include <stdio.h>

#include "cli.h"
#include "plausibility.h"
#include "model.h"

int cli_model_check(const cli_case *c, const tt_model_type *type) {
  if (type != &tt_model_lumped) return TT_EXIT_OK;
  tt_diag diag;
  tt_diag_init(&diag);
  tt_lumped *l = NULL;
  const tt_status status =
      tt_lumped_create(&c->problem->chain, c->strengths, &c->problem->lumped, &l, &diag);
  tt_lumped_destroy(l);
  if (status == TT_OK) return TT_EXIT_OK;
  fprintf(stderr, "%s:%zu:%zu: error: %s\n", c->problem->path, c->problem->tether_mark.line,
          c->problem->tether_mark.column, diag.message);
  return status == TT_ERR_NOMEM ? TT_EXIT_FAILED : TT_EXIT_INPUT;
}

tt_status cli_case_summary_from(const cli_case *c, const tt_model_type *type,
                                const tt_system *system, double velocity, tt_start_state start,
                                tt_snap_summary *out) {
  const tt_chain *chain = &c->problem->chain;
  tt_snap_setup setup;
  tt_status status = tt_snap_setup_init_state(&setup, chain, c->strengths, system, velocity, start,
                                              NULL);
  if (status != TT_OK) return status;
  tt_model model;
  status = tt_model_prepare_with(&model, type, chain, c->strengths, (double)chain->cells,
                                 &c->problem->lumped);
  if (status == TT_OK) status = tt_model_summary(&model, &setup, out);
  /* a model that could not finish, apart from a start without equilibrium */
  if (status == TT_ERR_RANGE) status = TT_ERR_INVALID;
  tt_model_release(&model);
  return status;
}

tt_status cli_case_summary(const cli_case *c, const tt_model_type *type, double velocity,
                           tt_snap_summary *out) {
  return cli_case_summary_from(c, type, &c->problem->system, velocity, TT_START_SLACK, out);
}

tt_status cli_case_critical_from(const cli_case *c, const tt_model_type *type,
                                 const tt_system *system, tt_start_state start,
                                 double *critical) {
  const tt_chain *chain = &c->problem->chain;
  /* the setup of a snap at any velocity: the critical one ignores it */
  tt_snap_setup setup;
  tt_status status =
      tt_snap_setup_init_state(&setup, chain, c->strengths, system, 1.0, start, NULL);
  if (status != TT_OK) return status;
  tt_model model;
  status = tt_model_prepare_with(&model, type, chain, c->strengths, (double)chain->cells,
                                 &c->problem->lumped);
  if (status == TT_OK) status = tt_model_critical_velocity_for(&model, &setup, critical);
  if (status == TT_ERR_RANGE) status = TT_ERR_INVALID;
  tt_model_release(&model);
  return status;
}

tt_status cli_case_critical(const cli_case *c, const tt_model_type *type, double *critical) {
  return cli_case_critical_from(c, type, &c->problem->system, TT_START_SLACK, critical);
}

void cli_print_model_failure(const char *file, tt_status status) {
  if (status == TT_ERR_INVALID) {
    fprintf(stderr, "%s: error: the model did not finish: the lumped model's step budget "
                    "(2e8 steps) or its energy tolerance cannot be met for this design (raise "
                    "lumped.tolerance or lower lumped.segments_per_element)\n",
            file);
  } else if (status == TT_ERR_NOMEM) {
    fprintf(stderr, "%s: error: out of memory\n", file);
  } else {
    fprintf(stderr, "%s: error: the response is not finite for this design\n", file);
  }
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

void cli_warn_approx_domain(const char *file, const cli_case *c, double approx_critical) {
  double slack_ratio = 0, traction_ratio = 0;
  if (!tt_approx_outside_validated(c->problem, &slack_ratio, &traction_ratio)) return;
  double exact = NAN;
  if (isnan(approx_critical) && cli_case_critical(c, &tt_model_approx, &approx_critical) != TT_OK) {
    approx_critical = NAN;
  }
  if (cli_case_critical(c, &tt_model_exact, &exact) != TT_OK) exact = NAN;
  /* outside the domain the model can still be right for a given design
   * (the bundled kite's optimum agrees to 1e-9): warn when it is not */
  if (!(fabs(approx_critical - exact) > TT_APPROX_WARN_GAP * fabs(exact)) && !isnan(approx_critical) &&
      !isnan(exact)) {
    return;
  }
  fprintf(stderr,
          "%s: warning: this tether lies outside the approximate model's validated domain "
          "(slack ratio %.3g %% against at most %.3g %%, steady traction %.3g x P_p against at "
          "most %.3g), and here the model is off: its critical velocity is %.6g m/s against the "
          "exact model's %.6g m/s (%+.3g %%): use --model exact\n",
          file, 100 * slack_ratio, 100 * TT_APPROX_SLACK_RATIO_MAX, traction_ratio,
          TT_APPROX_TRACTION_MAX, approx_critical, exact,
          100 * cli_relative_difference(approx_critical, exact));
}
