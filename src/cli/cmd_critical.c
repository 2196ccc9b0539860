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
    "exact: and difference: (approx - exact, relative) mappings.\n";

int tt_cmd_critical(int argc, char **argv) {
  const char *file = NULL;
  cli_model model = {&tt_model_exact, 0};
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

int cli_critical(const char *file, cli_model model) {
  int code = TT_EXIT_OK;
  cli_case c;
  code = cli_case_load(file, &c);
  if (code != TT_EXIT_OK) return code;
  const tt_system *system = &c.problem->system;
  double approx = 0, exact = 0;
  tt_status status = TT_OK;
  if (model.both) {
    status = cli_case_critical(&c, &tt_model_approx, &approx);
    if (status == TT_OK) status = cli_case_critical(&c, &tt_model_exact, &exact);
  } else {
    status = cli_case_critical(&c, model.model, &exact);
  }
  if (status != TT_OK) {
    fprintf(stderr, "%s: error: the critical velocity is not finite for this design\n", file);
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
      if (system->has_snap_velocity) {
        tt_yaml_out_double(&y, "snap_velocity", system->snap_velocity_mps);
        tt_yaml_out_double(&y, "velocity_margin", critical / system->snap_velocity_mps);
      }
    }
    if (tt_yaml_out_finish(&y) != TT_OK) code = TT_EXIT_FAILED;
    if (code == TT_EXIT_OK) code = cli_finish_stdout();
  }
  cli_case_release(&c);
  return code;
}
