/* cmd_critical.c: `tether critical FILE`: the critical snap velocity. */
#include <stdio.h>

#include "cli.h"
#include "model.h"
#include "yaml_out.h"

static const char *critical_help =
    "usage: tether critical FILE [--model exact|approx|both]\n"
    "\n"
    "Critical snap velocity [m/s]: the smallest snap velocity at which the\n"
    "tether fails completely (every faster snap fails, every slower one is\n"
    "arrested), from the energy balance along the quasi-static path.  Prints\n"
    "YAML: model, critical_velocity, and the snap_velocity margin when the\n"
    "file gives one (critical / snap velocity).  With --model both: approx:,\n"
    "exact: and difference: (approx - exact, relative) mappings.  With a\n"
    "load_cases: list, also load_cases:, for each case its initial_state,\n"
    "snap_velocity, critical_velocity (from its own forces and start: a tensioned\n"
    "case from the steady forces' equilibrium) and velocity_margin (critical / snap\n"
    "velocity; not for a case at rest).\n";

int tt_cmd_critical(int argc, char **argv) {
  const char *file = NULL;
  cli_model model = cli_model_reference();
  const cli_option_spec flags[] = {
      {"--model", CLI_OPTION_MODEL_OR_BOTH, &model, 0, 0},
  };
  int code = TT_EXIT_OK;
  if (cli_parse("critical", critical_help, argc, argv, flags, sizeof flags / sizeof *flags, &file,
                &code) != 0) {
    return code;
  }
  return cli_critical(file, model);
}

/* The critical velocity of the chosen model, or with both the search
 * model's in *approx and the reference model's in *exact; *failed names
 * the model that failed. */
static tt_status critical_of(const cli_case *c, cli_model model, const tt_system *system,
                             tt_start_state start, double *approx, double *exact,
                             const tt_model_type **failed) {
  if (!model.both) {
    *failed = model.model;
    return cli_case_critical_from(c, model.model, system, start, exact);
  }
  *failed = tt_model_for_role(TT_ROLE_SEARCH);
  tt_status status = cli_case_critical_from(c, *failed, system, start, approx);
  if (status == TT_OK) {
    *failed = tt_model_for_role(TT_ROLE_REFERENCE);
    status = cli_case_critical_from(c, *failed, system, start, exact);
  }
  return status;
}

/* load_cases: every case's critical velocity by the chosen model (or both). */
static tt_status write_load_cases(tt_yaml_out *y, const cli_case *c, cli_model model,
                                  const tt_model_type **failed) {
  const tt_problem *p = c->problem;
  tt_yaml_out_begin_map(y, "load_cases");
  for (size_t k = 0; k < p->load_case_count; ++k) {
    const tt_load_case *lc = &p->load_cases[k];
    tt_system system;
    tt_load_case_system(p, lc, &system);
    const tt_start_state start = lc->tensioned ? TT_START_TENSIONED : TT_START_SLACK;
    double approx = 0, exact = 0;
    const tt_status status = critical_of(c, model, &system, start, &approx, &exact, failed);
    if (status != TT_OK) return status;
    tt_yaml_out_begin_map(y, lc->name);
    tt_yaml_out_string(y, "initial_state", tt_start_state_str(start));
    tt_yaml_out_double(y, "snap_velocity", lc->snap_velocity_mps);
    if (model.both) {
      tt_yaml_out_double(y, "critical_velocity_approx", approx);
      tt_yaml_out_double(y, "critical_velocity_exact", exact);
      tt_yaml_out_double(y, "difference", cli_relative_difference(approx, exact));
    } else {
      tt_yaml_out_double(y, "critical_velocity", exact);
    }
    /* a case at rest has no margin to state */
    if (lc->snap_velocity_mps > 0) {
      tt_yaml_out_double(y, "velocity_margin", exact / lc->snap_velocity_mps);
    }
    tt_yaml_out_end_map(y);
  }
  tt_yaml_out_end_map(y);
  return TT_OK;
}

int cli_critical(const char *file, cli_model model) {
  int code = TT_EXIT_OK;
  cli_case c;
  code = cli_case_load(file, &c);
  if (code != TT_EXIT_OK) return code;
  if (!model.both && (code = cli_model_check(&c, model.model)) != TT_EXIT_OK) {
    cli_case_release(&c);
    return code;
  }
  const tt_system *system = &c.problem->system;
  double approx = 0, exact = 0;
  const tt_model_type *failed = NULL;
  const tt_status status =
      critical_of(&c, model, system, TT_START_SLACK, &approx, &exact, &failed);
  if (status != TT_OK) {
    cli_print_model_failure(file, failed, status);
    code = TT_EXIT_FAILED;
  } else {
    tt_yaml_out y;
    tt_yaml_out_start(&y, stdout);
    tt_yaml_out_string(&y, "model", cli_model_name(model));
    if (model.both) {
      tt_yaml_out_begin_map(&y, "approx");
      tt_yaml_out_double(&y, "critical_velocity", approx);
      tt_yaml_out_end_map(&y);
      tt_yaml_out_begin_map(&y, "exact");
      tt_yaml_out_double(&y, "critical_velocity", exact);
      tt_yaml_out_end_map(&y);
      tt_yaml_out_begin_map(&y, "difference");
      tt_yaml_out_double(&y, "critical_velocity", cli_relative_difference(approx, exact));
      tt_yaml_out_end_map(&y);
    } else {
      const double critical = exact; /* the chosen model's */
      tt_yaml_out_double(&y, "critical_velocity", critical);
      if (model.model->critical_tolerance > 0) {
        /* found by a search on the outcome, to this tolerance */
        tt_yaml_out_double(&y, "relative_tolerance", model.model->critical_tolerance);
      }
      if (system->has_snap_velocity) {
        tt_yaml_out_double(&y, "snap_velocity", system->snap_velocity_mps);
        tt_yaml_out_double(&y, "velocity_margin", critical / system->snap_velocity_mps);
      }
    }
    const tt_status cases = c.problem->load_case_count > 0
                                ? write_load_cases(&y, &c, model, &failed)
                                : TT_OK;
    if (cases != TT_OK) {
      if (cases == TT_ERR_BUDGET || cases == TT_ERR_NOMEM) {
        cli_print_model_failure(file, failed, cases);
      } else {
        fprintf(stderr, "%s: error: a load case's critical velocity is not finite\n", file);
      }
      code = TT_EXIT_FAILED;
    }
    const int finished = cli_finish_summary(&y);
    if (code == TT_EXIT_OK) code = finished;
    if (code == TT_EXIT_OK && !model.both) cli_warn_domain(file, &c, model.model, exact);
  }
  cli_case_release(&c);
  return code;
}
