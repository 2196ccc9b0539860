/* cmd_capacity.c: `tether capacity FILE [--curve PATH]`. */
#include <stdio.h>
#include <string.h>

#include "atomic_file.h"
#include "chain.h"
#include "cli.h"
#include "numfmt.h"
#include "path.h"
#include "yaml_out.h"

static const char *capacity_help =
    "usage: tether capacity FILE [--curve PATH]\n"
    "\n"
    "Quasi-static energy capacity of the tether (src/MODEL.md section 3), printed as\n"
    "YAML: energy_to_failure [J], elongation_at_failure [m], first_break_force [N],\n"
    "ultimate_force [N] (largest force before complete failure), stages, mass [kg],\n"
    "length [m], and when the primary is given by a material, conventional_energy\n"
    "[J] (uniform rod of the primary's material, same mass) and energy_gain.\n"
    "\n"
    "  --curve PATH   write the force-elongation zig-zag as CSV\n"
    "                 elongation_m,force_N,stage with every corner point,\n"
    "                 ending with the drop to zero at complete failure\n";

static void write_curve(FILE *stream, const tt_chain *chain, const tt_strengths *strengths) {
  tt_path path;
  tt_path_segment s;
  char a[TT_NUMFMT_SIZE], b[TT_NUMFMT_SIZE];
  fprintf(stream, "elongation_m,force_N,stage\n");
  tt_path_init(&path, chain, strengths);
  while (tt_path_next(&path, &s)) {
    const size_t stage = s.stage.broken;
    fprintf(stream, "%s,%s,%zu\n", tt_numfmt_double(a, s.start_elongation_m),
            tt_numfmt_double(b, s.start_force_N), stage);
    if (s.taut_elongation_m > s.start_elongation_m) {
      fprintf(stream, "%s,0,%zu\n", tt_numfmt_double(a, s.taut_elongation_m), stage);
    }
    if (s.end_elongation_m > s.start_elongation_m || s.end_force_N != s.start_force_N) {
      fprintf(stream, "%s,%s,%zu\n", tt_numfmt_double(a, s.end_elongation_m),
              tt_numfmt_double(b, s.end_force_N), stage);
    }
    if (s.is_final) {
      fprintf(stream, "%s,0,%zu\n", tt_numfmt_double(a, s.end_elongation_m), stage);
    }
  }
}

int tt_cmd_capacity(int argc, char **argv) {
  const char *file = NULL, *curve = NULL;
  const cli_option_spec flags[] = {
      {"--curve", CLI_OPTION_TEXT, &curve, 0, 0},
  };
  int code = TT_EXIT_OK;
  if (cli_parse("capacity", capacity_help, argc, argv, flags, sizeof flags / sizeof *flags, &file,
                &code) != 0) {
    return code;
  }
  return cli_capacity(file, curve);
}

int cli_capacity(const char *file, const char *curve) {
  int code = TT_EXIT_OK;
  tt_problem *problem = NULL;
  code = cli_refuse_input_as_output("capacity", file, "--curve", curve);
  if (code != TT_EXIT_OK) return code;
  code = cli_load_problem(file, &problem, NULL);
  if (code != TT_EXIT_OK) return code;

  tt_diag diag;
  tt_diag_init(&diag);
  tt_strengths *strengths = NULL;
  tt_capacity cap;
  if (tt_problem_strengths(problem, &strengths, &diag) != TT_OK) {
    cli_print_diag(&diag);
    tt_problem_destroy(problem);
    return cli_exit_code(diag.code);
  }
  const tt_chain *chain = &problem->chain;
  if (tt_chain_capacity(chain, strengths, &cap) != TT_OK) {
    fprintf(stderr, "%s: error: the capacity is not a finite number for this design\n", file);
    code = TT_EXIT_FAILED;
  }
  if (code == TT_EXIT_OK && curve != NULL) {
    tt_atomic_file out;
    if (tt_atomic_file_open(&out, curve, &diag) == TT_OK) {
      write_curve(out.stream, chain, strengths);
      tt_atomic_file_commit(&out, &diag);
    }
    if (diag.code != TT_OK) {
      cli_print_diag(&diag);
      code = TT_EXIT_FAILED;
    }
  }
  if (code == TT_EXIT_OK) {
    tt_yaml_out y;
    tt_yaml_out_start(&y, stdout);
    tt_yaml_out_double(&y, "energy_to_failure", cap.energy_to_failure_J);
    tt_yaml_out_double(&y, "elongation_at_failure", cap.elongation_at_failure_m);
    tt_yaml_out_double(&y, "first_break_force", cap.first_break_force_N);
    tt_yaml_out_double(&y, "ultimate_force", cap.ultimate_force_N);
    tt_yaml_out_uint(&y, "stages", cap.stages);
    tt_yaml_out_double(&y, "mass", cap.mass_kg);
    tt_yaml_out_double(&y, "length", cap.length_m);
    const tt_material *m = tt_problem_element_material(problem, &problem->primary_spec);
    if (m != NULL) {
      const double conventional =
          tt_conventional_energy(m->modulus_Pa, m->strength_Pa, m->density_kgpm3, cap.mass_kg);
      tt_yaml_out_double(&y, "conventional_energy", conventional);
      tt_yaml_out_double(&y, "energy_gain", cap.energy_to_failure_J / conventional);
    }
    const int finished = cli_finish_summary(&y);
    if (code == TT_EXIT_OK) code = finished;
  }
  tt_strengths_destroy(strengths);
  tt_problem_destroy(problem);
  return code;
}
