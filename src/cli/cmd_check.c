/* cmd_check.c: `tether check FILE`: validate and print derived quantities. */
#include <stdio.h>
#include <string.h>

#include "chain.h"
#include "cli.h"
#include "design.h"
#include "optimize.h"
#include "study.h"
#include "plausibility.h"
#include "yaml_out.h"

static const char *check_help =
    "usage: tether check FILE\n"
    "\n"
    "Validates a problem file and prints, as YAML, the derived quantities of\n"
    "its tether: cells, unstretched length [m], mass [kg], the stage stiffness\n"
    "range [N/m], the slack D [m], the primary's elongation at break [m], the\n"
    "tailoring margin (D minus that elongation) [m] and its ratio, and the\n"
    "strength ratio Ps/Pp (with scatter also the weakest and strongest drawn\n"
    "primary); with a design: section, `design_constraints:`, each constraint on\n"
    "the file's own tether by the exact model (value, limit, margin, state) and\n"
    "whether it is feasible; and `warnings:`, the values that are valid but\n"
    "implausible for a tether (a modulus below 1 GPa, ...: the usual unit slips;\n"
    "also on stderr, as for every command).  Exit code 2, with\n"
    "file:line:column, on any invalid input.\n";

int tt_cmd_check(int argc, char **argv) {
  const char *file = NULL;
  int code = TT_EXIT_OK;
  if (cli_parse("check", check_help, argc, argv, NULL, 0, &file, &code) != 0) return code;
  tt_problem *problem = NULL;
  tt_study study;
  code = cli_load_problem(file, &problem, &study);
  if (code != TT_EXIT_OK) return code;

  tt_strengths *strengths = NULL;
  tt_diag diag;
  tt_diag_init(&diag);
  if (tt_problem_strengths(problem, &strengths, &diag) != TT_OK) {
    cli_print_diag(&diag);
    tt_problem_destroy(problem);
    return cli_exit_code(diag.code);
  }
  const tt_chain *chain = &problem->chain;
  const double stretch = chain->primary.breaking_load_N * chain->primary.length_m /
                         chain->primary.axial_rigidity_N;
  tt_yaml_out out;
  tt_yaml_out_start(&out, stdout);
  tt_yaml_out_string(&out, "name", problem->name);
  tt_yaml_out_string(&out, "status", "valid");
  tt_yaml_out_uint(&out, "cells", chain->cells);
  tt_yaml_out_double(&out, "length", tt_chain_length(chain));
  tt_yaml_out_double(&out, "mass", tt_chain_mass(chain));
  tt_yaml_out_double(&out, "stiffness_first_stage", 1.0 / tt_chain_compliance(chain, 0));
  tt_yaml_out_double(&out, "stiffness_last_stage",
                     1.0 / tt_chain_compliance(chain, chain->cells));
  tt_yaml_out_double(&out, "slack", tt_chain_slack(chain));
  tt_yaml_out_double(&out, "primary_elongation_at_break", stretch);
  tt_yaml_out_double(&out, "tailoring_margin",
                     tt_chain_tailoring_margin(chain, chain->primary.breaking_load_N));
  tt_yaml_out_double(&out, "tailoring_margin_ratio", tt_chain_slack(chain) / stretch - 1.0);
  tt_yaml_out_double(&out, "strength_ratio",
                     chain->secondary.breaking_load_N / chain->primary.breaking_load_N);
  if (strengths != NULL) {
    tt_yaml_out_double(&out, "weakest_primary", strengths->primary_N[0]);
    tt_yaml_out_double(&out, "strongest_primary", strengths->primary_N[chain->cells - 1]);
    tt_yaml_out_double(&out, "tailoring_margin_strongest",
                       tt_chain_tailoring_margin(chain, strengths->primary_N[chain->cells - 1]));
  }
  if (study.design.present) {
    /* the design section's constraints on the file's own tether, by the
     * exact model (a design for reliability: on the section's samples) */
    const tt_design_spec *spec = &study.design;
    double x[TT_VAR_COUNT] = {0};
    tt_design_values(problem, spec, x);
    tt_design_point point;
    if (tt_design_point_assess(problem, spec, x, &point) != TT_OK) {
      fprintf(stderr, "%s: error: out of memory assessing the design\n", file);
      tt_yaml_out_finish(&out);
      tt_strengths_destroy(strengths);
      tt_problem_destroy(problem);
      return TT_EXIT_FAILED;
    }
    tt_yaml_out_begin_map(&out, "design_constraints");
    tt_yaml_out_bool(&out, "feasible", tt_design_point_feasible(&point));
    for (int c = 0; c < TT_CON_COUNT && point.exact_ok; ++c) {
      if (!spec->enabled[c]) continue;
      const tt_constraint_kind kind = (tt_constraint_kind)c;
      double margin;
      const char *state = tt_design_constraint_state(spec, kind, &point.exact, &margin);
      tt_yaml_out_begin_map(&out, tt_constraint_name(kind));
      tt_yaml_out_string(&out, "quantity", tt_constraint_quantity(kind));
      tt_yaml_out_double(&out, "value", tt_design_constraint_value(kind, &point.exact));
      tt_yaml_out_double(&out, "limit", tt_design_constraint_limit(spec, kind));
      tt_yaml_out_double(&out, "margin", margin);
      tt_yaml_out_string(&out, "state", state);
      tt_yaml_out_end_map(&out);
    }
    tt_yaml_out_end_map(&out);
  }
  tt_warning warnings[TT_WARNINGS_MAX];
  const char *texts[TT_WARNINGS_MAX];
  const size_t count = tt_problem_warnings(problem, warnings, TT_WARNINGS_MAX);
  for (size_t i = 0; i < count; ++i) texts[i] = warnings[i].message;
  tt_yaml_out_string_list(&out, "warnings", texts, count);
  code = cli_finish_summary(&out);
  tt_strengths_destroy(strengths);
  tt_problem_destroy(problem);
  return code;
}
