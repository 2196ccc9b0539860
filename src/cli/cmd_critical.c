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
  for (int i = 1; i < argc;) {
    const char *value;
    int r;
    if (cli_is_help(argv[i])) {
      fputs(critical_help, stdout);
      return cli_finish_stdout();
    }
    if ((r = cli_option("critical", argc, argv, &i, "--model", &value)) != 0) {
      if (r < 0 || cli_parse_model("critical", value, 1, &model) != 0) return TT_EXIT_INPUT;
      continue;
    }
    if (argv[i][0] == '-' && argv[i][1] != '\0') {
      return cli_usage_error("critical", "unknown option '%s'", argv[i]);
    }
    if (file != NULL) return cli_usage_error("critical", "more than one problem file given");
    file = argv[i++];
  }
  if (file == NULL) return cli_usage_error("critical", "no problem file given");
  cli_case c;
  int code = cli_case_load(file, &c);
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
