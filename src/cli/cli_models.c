/* cli_models.c: running either model on a loaded case, and printing their
 * summaries and differences. */
#include <math.h>

#include "approx.h"
#include "cli.h"
#include "exact.h"

tt_status cli_case_law(const cli_case *c, tt_approx_law *law) {
  const tt_chain *chain = &c->problem->chain;
  if (c->strengths != NULL) return tt_approx_law_from_path(chain, c->strengths, law);
  return tt_approx_law_uniform(chain, (double)chain->cells, law);
}

tt_status cli_case_summary(const cli_case *c, cli_model model, double velocity,
                           tt_snap_summary *out) {
  tt_snap_setup setup;
  tt_status status = tt_snap_setup_init(&setup, &c->problem->chain, c->strengths,
                                        &c->problem->system, velocity, NULL);
  if (status != TT_OK) return status;
  if (model == CLI_MODEL_APPROX) {
    tt_approx_law law;
    status = cli_case_law(c, &law);
    return status != TT_OK ? status : tt_approx_summary(&setup, &law, out);
  }
  return tt_exact_summary(&setup, out);
}

tt_status cli_case_critical(const cli_case *c, cli_model model, double *critical) {
  const tt_system *system = &c->problem->system;
  const double mu = tt_system_reduced_mass(system), feff = tt_system_effective_force(system);
  if (model == CLI_MODEL_APPROX) {
    tt_approx_law law;
    tt_status status = cli_case_law(c, &law);
    return status != TT_OK ? status : tt_approx_critical_velocity(&law, mu, feff, critical);
  }
  return tt_exact_critical_velocity(&c->problem->chain, c->strengths, mu, feff, critical);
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
