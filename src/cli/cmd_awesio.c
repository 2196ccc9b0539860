/* cmd_awesio.c: `tether awesio export|import`: the problem's tether as an
 * awesIO system file and back (awesio.h, MODEL.md section 16). */
#include <stdio.h>
#include <string.h>

#include "atomic_file.h"
#include "awesio.h"
#include "cli.h"
#include "problem_write.h"
#include "yaml_out.h"

static const char *awesio_help =
    "usage: tether awesio export FILE --out OUT.yaml\n"
    "       tether awesio import AWESIO.yaml --out PROBLEM.yaml\n"
    "\n"
    "Exchanges a tether with other airborne wind energy tools through an awesIO\n"
    "system file (IEA Wind Task 48, github.com/awegroup/awesIO, draft 0.1.0;\n"
    "src/MODEL.md section 16 maps every field both ways).\n"
    "\n"
    "export: writes the problem's system and tether as an awesIO system file: one\n"
    "kite (its mass and area), one tether and the ground station (its mass).  The\n"
    "schema knows only conventional tethers: the tether's structure gets the\n"
    "tailored tether's equivalent conventional properties (length unstretched,\n"
    "diameter of the primary and secondary packed together, density = mass per\n"
    "length / circle area, youngs_modulus = first-stage stiffness x length / circle\n"
    "area, min_breaking_strength the first break, breaking_strength the ultimate\n"
    "force, breaking_strain the elongation there / length, max_tether_force the\n"
    "system's airborne_force, aerodynamics.drag_coefficient the kite section's\n"
    "tether_drag_coefficient or 1.2), and `" TT_AWESIO_EXTENSION "` the whole\n"
    "problem as a problem file (materials, system, kite, load cases, tether).\n"
    "Needs the primary and secondary given by material and area.  Prints\n"
    "`written: OUT`.\n"
    "\n"
    "import: writes a loadable problem file: the extension's problem exactly when\n"
    "the tether has `" TT_AWESIO_EXTENSION "`, else the conventional tether as a\n"
    "one-cell starting design (the rope as the primary, a token secondary of\n"
    "2^-44 of its area with twice its stretch at break as slack: the rope's\n"
    "length, diameter, density, modulus and breaking load come back unchanged).\n"
    "The kite's mass is its wing's, bridle's and control system's; a ground\n"
    "station of mass 0 or none is a fixed anchor; no snap velocity is set.\n"
    "Prints `exact:` (true: the extension's design).\n"
    "\n"
    "--out is required and may not be the input.  Exit code 2, with\n"
    "file:line:column and no output file, for a file that is not YAML, not an\n"
    "awesIO system file, has no tether or more than one, or a missing,\n"
    "non-numeric, negative or non-finite field.\n";

static int awesio_export(const char *file, const char *out_path) {
  tt_problem *problem = NULL;
  int code = cli_load_problem(file, &problem, NULL);
  if (code != TT_EXIT_OK) return code;
  tt_diag diag;
  tt_diag_init(&diag);
  tt_awesio_tether t;
  if (tt_awesio_tether_of(problem, &t, &diag) != TT_OK) {
    cli_print_diag(&diag);
    tt_problem_destroy(problem);
    return TT_EXIT_INPUT;
  }
  tt_atomic_file out;
  if (tt_atomic_file_open(&out, out_path, &diag) != TT_OK) {
    cli_print_diag(&diag);
    tt_problem_destroy(problem);
    return TT_EXIT_FAILED;
  }
  if (tt_atomic_file_finish(&out, tt_awesio_write(out.stream, problem), &diag) != TT_OK) {
    cli_print_diag(&diag);
    tt_problem_destroy(problem);
    return TT_EXIT_FAILED;
  }
  tt_problem_destroy(problem);
  tt_yaml_out y;
  tt_yaml_out_start(&y, stdout);
  tt_yaml_out_string(&y, "written", out_path);
  return cli_finish_summary(&y);
}

static int awesio_import(const char *file, const char *out_path) {
  tt_problem *problem = NULL;
  int exact = 0;
  tt_diag diag;
  tt_diag_init(&diag);
  const tt_status status = tt_awesio_read(file, &problem, &exact, &diag);
  if (status != TT_OK) {
    cli_print_diag(&diag);
    return cli_load_exit_code(status);
  }
  char source[600];
  snprintf(source, sizeof source, "Imported from the awesIO system file %s by `tether awesio import`:", file);
  const char *header[] = {
      source, exact ? "the exact tailored design of its " TT_AWESIO_EXTENSION " (src/MODEL.md section 16)."
                    : "its conventional tether as a one-cell starting design (src/MODEL.md section 16)."};
  tt_tether_values values;
  tt_tether_values_of(problem, &values);
  tt_atomic_file out;
  int code = TT_EXIT_OK;
  if (tt_atomic_file_open(&out, out_path, &diag) != TT_OK ||
      tt_atomic_file_finish(&out, tt_problem_write(out.stream, problem, NULL, NULL, &values, header, 2),
                            &diag) != TT_OK) {
    cli_print_diag(&diag);
    code = TT_EXIT_FAILED;
  }
  tt_problem_destroy(problem);
  if (code != TT_EXIT_OK) return code;
  tt_yaml_out y;
  tt_yaml_out_start(&y, stdout);
  tt_yaml_out_string(&y, "written", out_path);
  tt_yaml_out_bool(&y, "exact", exact);
  return cli_finish_summary(&y);
}

int tt_cmd_awesio(int argc, char **argv) {
  if (argc >= 2 && cli_is_help(argv[1])) {
    fputs(awesio_help, stdout);
    return cli_finish_stdout();
  }
  if (argc < 2 || (strcmp(argv[1], "export") != 0 && strcmp(argv[1], "import") != 0)) {
    return cli_usage_error("awesio", "expected `awesio export FILE --out OUT.yaml` or `awesio "
                                     "import AWESIO.yaml --out PROBLEM.yaml` (see --help)");
  }
  const int exporting = strcmp(argv[1], "export") == 0;
  const char *command = exporting ? "awesio export" : "awesio import";
  const char *file = NULL, *out_path = NULL;
  int code = TT_EXIT_OK;
  const cli_option_spec options[] = {{"--out", CLI_OPTION_TEXT, &out_path, 0, 0}};
  if (cli_parse(command, awesio_help, argc - 1, argv + 1, options, 1, &file, &code) != 0) {
    return code;
  }
  if (out_path == NULL) return cli_usage_error(command, "--out OUT.yaml is required");
  code = cli_refuse_input_as_output(command, file, "--out", out_path);
  if (code != TT_EXIT_OK) return code;
  return exporting ? awesio_export(file, out_path) : awesio_import(file, out_path);
}
