/* cmd_capacity.c: `tether capacity FILE [--curve PATH] [--model NAME]`. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "atomic_file.h"
#include "chain.h"
#include "design.h"
#include "cli.h"
#include "numfmt.h"
#include "path.h"
#include "study.h"
#include "system_cost.h"
#include "yaml_out.h"

static const char *capacity_help =
    "usage: tether capacity FILE [--curve PATH] [--model NAME]\n"
    "\n"
    "Quasi-static energy capacity of the tether (src/MODEL.md section 3) and what\n"
    "it costs the system (section 15), printed as YAML: energy_to_failure [J],\n"
    "elongation_at_failure [m], first_break_force [N], ultimate_force [N] (largest\n"
    "force before complete failure), stages, mass [kg], length [m]; when the\n"
    "primary is given by a material, conventional_energy [J] (uniform rod of the\n"
    "primary's material, same mass) and energy_gain; when the primary and\n"
    "secondary are given by material and area, diameter [m] (tether.packing_factor),\n"
    "and with system.kite drag_coefficient_tether and power_loss (the fraction of\n"
    "the zero-drag Loyd power its drag takes); mass_per_length [kg/m];\n"
    "critical_velocity [m/s] and arrested_snap_energy [J] of the system's snap by\n"
    "every model (or --model's); and conventional_equal_load: the uniform tether\n"
    "of the primary's material that carries the working load with the file's\n"
    "safety factor (and meets its first_break_probability_max: reliability_margin\n"
    "over working_load x safety_factor), with the same quantities;\n"
    "conventional_equal_diameter: the rod of the design's own diameter (the same\n"
    "drag and power loss), no stronger than the design's peak_force_max\n"
    "(capped_at_peak_force); and tailoring: what the tailored\n"
    "design buys and costs against it (ratios, and the power loss added).\n"
    "\n"
    "  --curve PATH   write the force-elongation zig-zag as CSV\n"
    "                 elongation_m,force_N,stage with every corner point,\n"
    "                 ending with the drop to zero at complete failure\n"
    "  --model NAME   the critical velocities by this model only (default: every\n"
    "                 model; the lumped model takes seconds to minutes)\n";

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
  cli_model model = {NULL, 1};
  const cli_option_spec flags[] = {
      {"--curve", CLI_OPTION_TEXT, &curve, 0, 0},
      {"--model", CLI_OPTION_MODEL, &model, 0, 0},
  };
  int code = TT_EXIT_OK;
  if (cli_parse("capacity", capacity_help, argc, argv, flags, sizeof flags / sizeof *flags, &file,
                &code) != 0) {
    return code;
  }
  return cli_capacity(file, curve, model.both ? NULL : model.model);
}

/* One value per model: {exact: v, approx: v, lumped: v} (a model that gave
 * none is left out). */
static void write_per_model(tt_yaml_out *y, const char *key, const tt_cost_comparison *c,
                            const tt_cost_critical *critical, int energy) {
  tt_yaml_out_begin_map(y, key);
  for (size_t k = 0; k < c->model_count; ++k) {
    if (critical[k].status != TT_OK) continue;
    tt_yaml_out_double(y, c->model[k]->name, energy ? critical[k].arrested_snap_energy_J
                                                     : critical[k].critical.critical_mps);
  }
  tt_yaml_out_end_map(y);
}

/* The per-model difference design - conventional. */
static void write_added_per_model(tt_yaml_out *y, const char *key, const tt_cost_comparison *c,
                                  int energy) {
  tt_yaml_out_begin_map(y, key);
  for (size_t k = 0; k < c->model_count; ++k) {
    const tt_cost_critical *a = &c->design_critical[k], *b = &c->conventional_critical[k];
    if (a->status != TT_OK || b->status != TT_OK) continue;
    const double num = energy ? a->arrested_snap_energy_J : a->critical.critical_mps;
    const double den = energy ? b->arrested_snap_energy_J : b->critical.critical_mps;
    tt_yaml_out_double(y, c->model[k]->name, num - den);
  }
  tt_yaml_out_end_map(y);
}

/* diameter, mass_per_length, drag_coefficient_tether, power_loss (those known). */
static void write_cost(tt_yaml_out *y, const tt_tether_cost *cost) {
  if (cost->has_diameter) tt_yaml_out_double(y, "diameter", cost->diameter_m);
  tt_yaml_out_double(y, "mass_per_length", cost->mass_per_length_kgpm);
  if (isfinite(cost->power_loss)) {
    tt_yaml_out_double(y, "drag_coefficient_tether", cost->drag_coefficient_tether);
    tt_yaml_out_double(y, "power_loss", cost->power_loss);
  }
}

static void write_comparison(tt_yaml_out *y, const tt_cost_comparison *c, const char *source,
                             double design_energy) {
  write_cost(y, &c->design);
  write_per_model(y, "critical_velocity", c, c->design_critical, 0);
  write_per_model(y, "arrested_snap_energy", c, c->design_critical, 1);
  const tt_conventional *v = &c->conventional;
  if (!v->present) return;
  tt_yaml_out_begin_map(y, "conventional_equal_load");
  tt_yaml_out_double(y, "working_load", v->working_load_N);
  tt_yaml_out_double(y, "safety_factor", v->safety_factor);
  tt_yaml_out_string(y, "working_load_from", source);
  /* > 1: sized to the design's first-break probability too */
  tt_yaml_out_double(y, "reliability_margin", v->margin);
  tt_yaml_out_double(y, "area", v->area_m2);
  tt_yaml_out_double(y, "breaking_load", v->breaking_load_N);
  tt_yaml_out_double(y, "energy_to_failure", v->energy_to_failure_J);
  tt_yaml_out_double(y, "elongation_at_failure", v->elongation_at_failure_m);
  tt_yaml_out_double(y, "mass", v->cost.mass_kg);
  tt_yaml_out_double(y, "length", v->cost.length_m);
  write_cost(y, &v->cost);
  write_per_model(y, "critical_velocity", c, c->conventional_critical, 0);
  write_per_model(y, "arrested_snap_energy", c, c->conventional_critical, 1);
  tt_yaml_out_end_map(y);
  const tt_conventional *e = &c->equal_diameter;
  if (e->present) {
    tt_yaml_out_begin_map(y, "conventional_equal_diameter");
    /* true: thinner than the design, the design's peak_force_max decided */
    tt_yaml_out_bool(y, "capped_at_peak_force", c->equal_diameter_capped);
    tt_yaml_out_double(y, "area", e->area_m2);
    tt_yaml_out_double(y, "breaking_load", e->breaking_load_N);
    tt_yaml_out_double(y, "energy_to_failure", e->energy_to_failure_J);
    tt_yaml_out_double(y, "mass", e->cost.mass_kg);
    write_cost(y, &e->cost);
    write_per_model(y, "critical_velocity", c, c->equal_diameter_critical, 0);
    write_per_model(y, "arrested_snap_energy", c, c->equal_diameter_critical, 1);
    tt_yaml_out_end_map(y);
  }
  tt_yaml_out_begin_map(y, "tailoring");
  tt_yaml_out_double(y, "energy_ratio", design_energy / v->energy_to_failure_J);
  write_added_per_model(y, "critical_velocity_added", c, 0);
  write_added_per_model(y, "arrested_snap_energy_added", c, 1);
  tt_yaml_out_double(y, "mass_ratio", c->design.mass_kg / v->cost.mass_kg);
  if (c->design.has_diameter) {
    tt_yaml_out_double(y, "diameter_ratio", c->design.diameter_m / v->cost.diameter_m);
  }
  if (isfinite(c->design.power_loss)) {
    tt_yaml_out_double(y, "power_loss_added", c->design.power_loss - v->cost.power_loss);
  }
  tt_yaml_out_end_map(y);
}

int cli_capacity(const char *file, const char *curve, const tt_model_type *only) {
  int code = TT_EXIT_OK;
  tt_problem *problem = NULL;
  code = cli_refuse_input_as_output("capacity", file, "--curve", curve);
  if (code != TT_EXIT_OK) return code;
  tt_study study;
  code = cli_load_problem(file, &problem, &study);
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
  /* the comparison first: nothing is printed unless it is whole */
  const char *source = "";
  tt_cost_comparison comparison;
  if (code == TT_EXIT_OK &&
      tt_design_cost_compare(&study.design, problem, chain, strengths, (double)chain->cells,
                             only, &comparison, &source) != TT_OK) {
    fprintf(stderr, "%s: error: out of memory comparing the tether with the conventional one\n",
            file);
    code = TT_EXIT_FAILED;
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
    write_comparison(&y, &comparison, source, cap.energy_to_failure_J);
    const int finished = cli_finish_summary(&y);
    if (code == TT_EXIT_OK) code = finished;
  }
  tt_strengths_destroy(strengths);
  tt_problem_destroy(problem);
  return code;
}
