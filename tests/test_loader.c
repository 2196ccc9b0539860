/* test_loader.c: the problem-file loader, on good files of every form and
 * on one bad file per error class, each with its expected status,
 * file:line:column and message. */
#include <math.h>
#include <nlopt.h>
#include <stdlib.h>
#include <string.h>

#include "algorithm.h"
#include "check.h"
#include "design.h"
#include "problem.h"
#include "study.h"

static void test_good_material(void) {
  tt_problem *p = NULL;
  tt_diag diag;
  tt_diag_init(&diag);
  tt_status status = tt_problem_load("data/good/material.yaml", &p, NULL, &diag);
  if (!check_true(status == TT_OK, "material.yaml loads (%s)", diag.message)) return;
  check_true(strcmp(p->name, "good-material") == 0, "name");
  check_true(p->description && strcmp(p->description, "all three element kinds from materials") == 0,
             "description");
  check_true(p->material_count == 2 && strcmp(p->materials[1].name, "aramid") == 0, "materials");
  check_close("aramid strength", p->materials[1].strength_Pa, 2.385e9, 0, 0);
  check_close("airborne_mass", p->system.airborne_mass_kg, 60.5, 0, 0);
  check_close("station_mass", p->system.station_mass_kg, 20000, 0, 0);
  check_close("airborne_force", p->system.airborne_force_N, 1200, 0, 0);
  check_close("station_force", p->system.station_force_N, 300, 0, 0);
  check_close("station_velocity", p->system.station_velocity_mps, 0.25, 0, 0);
  check_true(p->system.has_snap_velocity && p->system.snap_velocity_mps == 12.5, "snap_velocity");
  check_true(p->chain.cells == 12 && p->chain.has_connector, "cells and connector");
  check_close("primary EA = E A", p->chain.primary.axial_rigidity_N, 1.1e11 * 4.0e-6, 1e-15, 0);
  check_close("primary load = su A", p->chain.primary.breaking_load_N, 3.0e9 * 4.0e-6, 1e-15, 0);
  check_close("primary density = rho A", p->chain.primary.linear_density_kgpm, 975 * 4.0e-6, 1e-15, 0);
  check_close("secondary EA from aramid", p->chain.secondary.axial_rigidity_N, 7.0e10 * 6.0e-6, 1e-15, 0);
  check_close("connector length", p->chain.connector.length_m, 0.1, 0, 0);
  check_true(p->primary_spec.material_index == 0 && p->secondary_spec.material_index == 1,
             "element specs keep their materials");
  check_true(!p->scatter.enabled, "no scatter");
  check_close("reduced mass", tt_system_reduced_mass(&p->system), 60.5 * 20000 / 20060.5, 1e-15, 0);
  check_close("effective force", tt_system_effective_force(&p->system),
              (20000 * 1200 + 60.5 * 300) / 20060.5, 1e-15, 0);
  tt_problem_destroy(p);
}

static void test_good_direct(void) {
  tt_problem *p = NULL;
  tt_diag diag;
  tt_diag_init(&diag);
  tt_status status = tt_problem_load("data/good/direct.yaml", &p, NULL, &diag);
  if (!check_true(status == TT_OK, "direct.yaml loads (%s)", diag.message)) return;
  check_true(isinf(p->system.station_mass_kg), "station_mass .inf is a fixed anchor");
  check_true(!p->system.has_snap_velocity, "no snap_velocity");
  check_true(p->system.airborne_force_N == 0 && p->system.station_velocity_mps == 0, "defaults 0");
  check_true(!p->chain.has_connector, "no connector: rigid connectors");
  check_close("secondary linear_density default", p->chain.secondary.linear_density_kgpm, 0, 0, 0);
  check_close("primary linear_density", p->chain.primary.linear_density_kgpm, 0.45, 0, 0);
  check_true(p->primary_spec.material_index == -1, "direct element has no material");
  check_close("reduced mass of a fixed anchor", tt_system_reduced_mass(&p->system), 1700, 0, 0);
  tt_problem_destroy(p);
}

static void test_good_design(void) {
  tt_problem *p = NULL;
  tt_diag diag;
  tt_diag_init(&diag);
  tt_study study;
  tt_status status = tt_problem_load("../problems/kite-100kw.yaml", &p, &study, &diag);
  if (!check_true(status == TT_OK, "kite-100kw.yaml loads with its design (%s)", diag.message)) return;
  const tt_design_spec *d = &study.design;
  check_true(d->present && d->objective == TT_OBJECTIVE_ENERGY && d->variable_count == 5,
             "design: objective and five variables");
  check_true(d->variables[0].kind == TT_VAR_CELLS && d->variables[0].min == 20 &&
                 d->variables[0].max == 400,
             "cells bounds");
  check_true(d->enabled[TT_CON_MASS_MAX] && d->limit[TT_CON_MASS_MAX] == 25, "mass_max");
  check_true(d->truth_model != NULL && strcmp(d->truth_model->name, "lumped") == 0 &&
                 tt_design_steered(d),
             "truth_model: lumped, the job steered by it");
  check_true(d->enabled[TT_CON_LOAD_CASES] && d->enabled[TT_CON_FIRST_BREAK_PROBABILITY_MAX] &&
                 d->limit[TT_CON_FIRST_BREAK_PROBABILITY_MAX] == 0.01,
             "arrest_all_load_cases and first_break_probability_max 0.01");
  check_close("working load with its safety factor", d->limit[TT_CON_WORKING_LOAD], 45000, 1e-15, 0);
  check_close("strength_ratio_min", d->limit[TT_CON_STRENGTH_RATIO_MIN], 1.2, 0, 0);
  check_true(!d->enabled[TT_CON_ENERGY_MIN] && d->enabled[TT_CON_TAILORING], "tailoring always on");
  check_true(d->algorithm == TT_ALGORITHM_GN_ISRES && d->local_algorithm == TT_ALGORITHM_LN_COBYLA &&
                 d->max_evaluations == 20000 && d->seed == 1 && d->recheck_tolerance == 0.01,
             "optimizer settings");
  check_true(study.job == TT_JOB_OPTIMIZE, "job: optimize");
  check_true(strlen(p->sha256) == 64, "input SHA-256 recorded");
  tt_problem_destroy(p);
}

static void test_good_scatter(void) {
  tt_problem *p = NULL;
  tt_diag diag;
  tt_diag_init(&diag);
  tt_status status = tt_problem_load("data/good/scatter.yaml", &p, NULL, &diag);
  if (!check_true(status == TT_OK, "scatter.yaml loads (%s)", diag.message)) return;
  check_true(p->scatter.enabled && p->scatter.weibull_modulus == 8.5 && p->scatter.seed == 7,
             "scatter section");
  check_true(p->chain.has_connector && p->chain.connector.length_m == 0, "zero-length connector");
  tt_strengths *s = NULL;
  check_true(tt_problem_strengths(p, &s, &diag) == TT_OK && s != NULL, "strengths drawn");
  tt_strengths_destroy(s);
  tt_problem_destroy(p);
}

/* Material damping and the force rise time: a material's retardation time
 * (its band's low end when only the band is given) and dynamic modulus x
 * area reach every element made of it, an element given directly keeps
 * its own, and a load case takes the system's rise time.  Files without
 * them: undamped, the static rigidity, a step. */
static void test_good_damping(void) {
  tt_problem *p = NULL;
  tt_diag diag;
  tt_diag_init(&diag);
  tt_status status = tt_problem_load("data/good/damping.yaml", &p, NULL, &diag);
  if (!check_true(status == TT_OK, "damping.yaml loads (%s)", diag.message)) return;
  const tt_material *uhmwpe = &p->materials[0], *aramid = &p->materials[1];
  check_true(uhmwpe->has_retardation_time_band && uhmwpe->retardation_time_band_s[0] == 1.0e-6 &&
                 uhmwpe->retardation_time_band_s[1] == 1.2e-5,
             "uhmwpe's band");
  check_close("a band without retardation_time: its low end", uhmwpe->retardation_time_s, 1.0e-6, 0, 0);
  check_close("aramid's retardation_time", aramid->retardation_time_s, 5.0e-6, 0, 0);
  check_close("uhmwpe: no dynamic modulus", uhmwpe->dynamic_modulus_Pa, 0, 0, 0);
  const tt_chain *c = &p->chain;
  check_close("primary's tau, the material's", c->primary.retardation_time_s, 1.0e-6, 0, 0);
  check_close("primary: static rigidity", c->primary.dynamic_axial_rigidity_N, 0, 0, 0);
  check_close("secondary's tau", c->secondary.retardation_time_s, 5.0e-6, 0, 0);
  check_close("secondary's dynamic EA = Ed A", c->secondary.dynamic_axial_rigidity_N,
              8.0e10 * 6.0e-6, 1e-15, 0);
  check_close("connector's own tau", c->connector.retardation_time_s, 1.0e-5, 0, 0);
  check_close("connector's own dynamic EA", c->connector.dynamic_axial_rigidity_N, 2.5e6, 0, 0);
  check_close("force_rise_time", p->system.force_rise_time_s, 0.002, 0, 0);
  tt_system system;
  tt_load_case_system(p, &p->load_cases[0], &system);
  check_close("a load case takes the system's rise time", system.force_rise_time_s, 0.002, 0, 0);
  tt_problem_destroy(p);
  p = NULL;
  if (!check_true(tt_problem_load("data/good/material.yaml", &p, NULL, &diag) == TT_OK,
                  "material.yaml loads (%s)", diag.message)) {
    return;
  }
  check_true(p->chain.primary.retardation_time_s == 0 &&
                 p->chain.secondary.dynamic_axial_rigidity_N == 0 &&
                 p->system.force_rise_time_s == 0 && !p->materials[0].has_retardation_time_band,
             "without the keys: undamped, static rigidity, a step");
  tt_problem_destroy(p);
}

/* A design's new area of a material element keeps the material's damping:
 * tau, and dynamic modulus x the new area; a new rigidity of an element
 * given directly scales its dynamic rigidity with it. */
static void test_design_area_damping(void) {
  tt_problem *p = NULL;
  tt_study study;
  tt_diag diag;
  tt_diag_init(&diag);
  if (!check_true(tt_problem_load("data/good/every-key.yaml", &p, &study, &diag) == TT_OK,
                  "every-key.yaml loads (%s)", diag.message)) {
    return;
  }
  check_true(study.design.variable_count == 1 &&
                 study.design.variables[0].kind == TT_VAR_PRIMARY_AREA,
             "every-key.yaml frees primary.area");
  const double x[1] = {2.0e-5};
  tt_chain chain;
  double cells = 0;
  tt_design_apply(p, &study.design, x, &chain, &cells);
  check_close("design area: the material's tau", chain.primary.retardation_time_s, 2.0e-6, 0, 0);
  check_close("design area: dynamic EA = Ed x the new area", chain.primary.dynamic_axial_rigidity_N,
              1.33e11 * 2.0e-5, 1e-15, 0);
  check_close("design area: EA = E x the new area", chain.primary.axial_rigidity_N, 1.1e11 * 2.0e-5,
              1e-15, 0);
  tt_problem_destroy(p);
  p = NULL;
  if (!check_true(tt_problem_load("data/good/design-damping.yaml", &p, &study, &diag) == TT_OK,
                  "design-damping.yaml loads (%s)", diag.message)) {
    return;
  }
  const double rigidity[1] = {2.0e5};
  tt_design_apply(p, &study.design, rigidity, &chain, &cells);
  check_close("design rigidity: EA", chain.primary.axial_rigidity_N, 2.0e5, 0, 0);
  check_close("design rigidity: the dynamic EA keeps its ratio", chain.primary.dynamic_axial_rigidity_N,
              3.0e5, 1e-15, 0);
  check_close("design rigidity: tau kept", chain.primary.retardation_time_s, 4.0e-6, 0, 0);
  check_close("design rigidity: an element without a dynamic EA keeps none",
              chain.secondary.dynamic_axial_rigidity_N, 0, 0, 0);
  tt_problem_destroy(p);
}

typedef struct {
  const char *file;
  tt_status status;
  size_t line, column;
  const char *message;
} bad_case;

static const bad_case bad_cases[] = {
    {"syntax", TT_ERR_SYNTAX, 3, 7, "malformed YAML: did not find expected ',' or '}'"},
    {"unknown_key", TT_ERR_SCHEMA, 4, 3, "unknown key 'cels' in tether (did you mean 'cells'?); allowed: cells, primary"},
    {"unknown_top", TT_ERR_SCHEMA, 2, 1, "unknown key 'systems' (did you mean 'system'?); allowed: name, description"},
    {"duplicate_key", TT_ERR_SCHEMA, 5, 3, "duplicate key 'system.airborne_mass' (first given at line 3)"},
    {"wrong_kind", TT_ERR_SCHEMA, 2, 9, "'system' must be a mapping, found a scalar"},
    {"wrong_kind_scalar", TT_ERR_SCHEMA, 3, 18, "'system.airborne_mass' must be a number, found a sequence"},
    {"missing_key", TT_ERR_SCHEMA, 3, 3, "missing required key 'system.airborne_mass'"},
    {"not_number", TT_ERR_RANGE, 3, 18, "'system.airborne_mass' must be a number (a finite number > 0 kg), found 'sixty'"},
    {"quoted_number", TT_ERR_RANGE, 3, 18, "found the quoted string \"60\"; remove the quotes"},
    {"hex_number", TT_ERR_RANGE, 3, 18, "must be a number (a finite number > 0 kg), found '0x10'"},
    {"infinite", TT_ERR_RANGE, 3, 18, "'system.airborne_mass' is .inf: must be a finite number > 0 kg"},
    {"nan", TT_ERR_RANGE, 4, 17, "'system.station_mass' is .nan: must be a finite number > 0 kg, or .inf"},
    {"station_minus_inf", TT_ERR_RANGE, 2, 43, "'system.station_mass' is -.inf"},
    {"overflow", TT_ERR_RANGE, 3, 18, "is 1e999, which a double cannot hold"},
    {"negative", TT_ERR_RANGE, 3, 18, "'system.airborne_mass' is -2.385: must be a finite number > 0 kg"},
    {"unknown_material", TT_ERR_SCHEMA, 7, 23, "names unknown material 'dyneema'; defined materials: uhmwpe"},
    {"mixed_forms", TT_ERR_SCHEMA, 8, 47, "'tether.secondary' mixes the two element forms"},
    {"incomplete_element", TT_ERR_SCHEMA, 5, 12, "'tether.primary' gives area without material"},
    {"tailoring", TT_ERR_TAILORING, 8, 55, "not a tailored tether: the secondary's slack D = secondary.length - primary.length = 0.05 m must exceed the primary's elongation at break Pp/kp = 0.133636 m"},
    {"cells_fraction", TT_ERR_RANGE, 4, 10, "'tether.cells' must be a whole number"},
    {"cells_zero", TT_ERR_RANGE, 4, 10, "'tether.cells' is 0: must be a whole number >= 1"},
    {"empty", TT_ERR_SCHEMA, 1, 1, "the file is empty"},
    {"not_mapping", TT_ERR_SCHEMA, 1, 1, "must be a mapping of keys"},
    {"bad_name", TT_ERR_RANGE, 1, 7, "'name' is '../etc': it names the folder results/<name>/"},
    {"scatter_modulus", TT_ERR_RANGE, 7, 30, "'tether.scatter.weibull_modulus' is 0: must be > 0"},
    {"two_documents", TT_ERR_SCHEMA, 8, 1, "holds one YAML document"},
    {"connector_negative", TT_ERR_RANGE, 7, 68, "'tether.connector.length' is -0.1: must be a finite number >= 0 m"},
    {"design_unknown_variable", TT_ERR_SCHEMA, 10, 5, "unknown design variable 'cels'; allowed: cells, primary.area"},
    {"design_min_gt_max", TT_ERR_RANGE, 10, 27, "'design.variables.cells.max' is 5, below its min 50: give min <= max"},
    {"design_start_outside", TT_ERR_RANGE, 10, 45, "'design.variables.primary.length.start' is 7.5, outside its bounds [1, 5]"},
    {"design_unbounded", TT_ERR_SCHEMA, 8, 14, "no constraint bounds the objective 'energy_to_failure': give mass_max"},
    {"design_unbounded_mass", TT_ERR_SCHEMA, 8, 14, "no constraint bounds the objective 'mass' from below"},
    {"design_bad_algorithm", TT_ERR_SCHEMA, 12, 26, "'LN_BOBYQA', which cannot take nonlinear inequality constraints without derivatives"},
    {"design_unknown_algorithm", TT_ERR_SCHEMA, 12, 26, "'SIMULATED_ANNEALING', not an NLopt algorithm this tool offers; algorithms that can take this problem's inequality constraints without derivatives: GN_ISRES, GN_ORIG_DIRECT, GN_ORIG_DIRECT_L, LN_COBYLA"},
    {"design_area_direct", TT_ERR_SCHEMA, 10, 5, "design variable 'primary.area' needs the element given by material + area"},
    {"design_slack_and_length", TT_ERR_SCHEMA, 11, 5, "slack_ratio and secondary.length both set the secondary's length"},
    {"design_cells_fraction", TT_ERR_RANGE, 10, 18, "bounds must be whole numbers of cells"},
    {"design_safety_without_load", TT_ERR_SCHEMA, 11, 45, "safety_factor' needs a working_load"},
    {"design_bad_objective", TT_ERR_SCHEMA, 8, 14, "'design.objective' is 'strength'; allowed: energy_to_failure"},
    {"design_no_connector", TT_ERR_SCHEMA, 10, 5, "design variable 'connector.length' needs a tether.connector"},
    {"job_unknown", TT_ERR_SCHEMA, 7, 6, "'job' is 'optimise'; allowed: optimize, pareto, review, capacity, simulate, critical"},
    {"job_without_design", TT_ERR_SCHEMA, 7, 6, "'job: optimize' needs a design: section"},
    {"pareto_one_point", TT_ERR_RANGE, 11, 63, "'pareto.points' is 1: must be a whole number >= 2"},
    {"pareto_reversed", TT_ERR_RANGE, 11, 73, "'pareto.range' is [5, 1]: it must be increasing, low < high"},
    {"pareto_empty_range", TT_ERR_RANGE, 11, 73, "'pareto.range' is [3, 3]: it must be increasing"},
    {"pareto_unknown_quantity", TT_ERR_SCHEMA, 11, 20, "'pareto.minimize' is 'cost'; allowed: mass, length, elongation_at_failure"},
    {"pareto_bad_maximize", TT_ERR_SCHEMA, 11, 36, "'pareto.maximize' is 'mass'; allowed: energy_to_failure, critical_velocity"},
    {"pareto_range_items", TT_ERR_RANGE, 11, 73, "'pareto.range' has 3 items: give two, [low, high]"},
    {"pareto_range_scalar", TT_ERR_SCHEMA, 11, 73, "'pareto.range' must be a sequence [a, b], found a scalar"},
    {"job_pareto_without_section", TT_ERR_SCHEMA, 12, 6, "'job: pareto' needs a pareto: section"},
    {"tau_negative", TT_ERR_RANGE, 3, 78, "'materials.uhmwpe.retardation_time' is -1.0e-6: must be >= 0 s and <= 1 s"},
    {"tau_infinite", TT_ERR_RANGE, 3, 78, "'materials.uhmwpe.retardation_time' is .inf: must be >= 0 s and <= 1 s"},
    {"tau_too_long", TT_ERR_RANGE, 3, 78, "'materials.uhmwpe.retardation_time' is 2: must be >= 0 s and <= 1 s"},
    {"tau_band_reversed", TT_ERR_RANGE, 3, 83, "'materials.uhmwpe.retardation_time_band' is [1.2e-5, 1.0e-6]: give it as [low, high], low <= high"},
    {"tau_band_items", TT_ERR_RANGE, 3, 83, "'materials.uhmwpe.retardation_time_band' has 1 items: give two, [low, high]"},
    {"tau_band_nan", TT_ERR_RANGE, 3, 84, "'materials.uhmwpe.retardation_time_band' is .nan: must be >= 0 s and <= 1 s"},
    {"tau_outside_band", TT_ERR_RANGE, 7, 23, "'materials.uhmwpe.retardation_time' is 5.0e-5 s, outside its retardation_time_band [1.0e-6, 1.2e-5] s: give a retardation time within the band, or widen the band"},
    {"tau_on_material_element", TT_ERR_SCHEMA, 7, 45, "'tether.primary.retardation_time' is given on an element made of material 'uhmwpe': give it on the material (materials.uhmwpe.retardation_time)"},
    {"dynamic_on_material_element", TT_ERR_SCHEMA, 8, 47, "'tether.secondary.dynamic_axial_rigidity' is given on an element made of material 'uhmwpe': give it on the material (materials.uhmwpe.dynamic_modulus)"},
    {"dynamic_modulus_zero", TT_ERR_RANGE, 3, 77, "'materials.uhmwpe.dynamic_modulus' is 0: must be a finite number > 0 Pa"},
    {"element_tau_negative", TT_ERR_RANGE, 5, 76, "'tether.primary.retardation_time' is -2.0e-6: must be >= 0 s and <= 1 s"},
    {"element_dynamic_infinite", TT_ERR_RANGE, 5, 82, "'tether.primary.dynamic_axial_rigidity' is .inf: must be a finite number > 0 N"},
    {"rise_time_negative", TT_ERR_RANGE, 2, 65, "'system.force_rise_time' is -0.01: must be a finite number >= 0 s"},
    {"rise_time_infinite", TT_ERR_RANGE, 2, 65, "'system.force_rise_time' is .inf: must be a finite number >= 0 s"},
    {"airborne_name_markup", TT_ERR_RANGE, 4, 44, "'system.airborne_name' must be 1 to 63 bytes without control characters"},
};

/* The algorithm table: every name parses back to its enum, and is the name
 * NLopt gives the algorithm the stage driver creates. */
static void test_algorithm_table(void) {
  for (int a = 0; a < TT_ALGORITHM_COUNT; ++a) {
    const tt_algorithm algorithm = (tt_algorithm)a;
    const char *name = tt_algorithm_name(algorithm);
    tt_algorithm back = TT_ALGORITHM_COUNT;
    check_true(tt_algorithm_from_name(name, &back) && back == algorithm, "%s parses back", name);
    const int nlopt = tt_algorithm_nlopt(algorithm);
    if (algorithm == TT_ALGORITHM_NONE) {
      check_true(nlopt < 0 && !tt_algorithm_offered(algorithm, TT_ALGORITHM_FOR_GLOBAL) &&
                     tt_algorithm_offered(algorithm, TT_ALGORITHM_FOR_LOCAL),
                 "none: no NLopt algorithm, a local setting only");
    } else {
      check_true(nlopt >= 0 && strcmp(nlopt_algorithm_to_string((nlopt_algorithm)nlopt), name) == 0,
                 "%s is NLopt's own name of its algorithm", name);
    }
  }
  tt_algorithm unknown;
  check_true(!tt_algorithm_from_name("LN_BOBYQA", &unknown) &&
                 !tt_algorithm_from_name("ln_cobyla", &unknown),
             "names outside the table (or in another case) do not parse");
  check_true(strcmp(tt_algorithm_name(TT_ALGORITHM_COUNT), "?") == 0,
             "a value outside the table is named ?");
}

static void test_bad_files(void) {
  for (size_t i = 0; i < sizeof bad_cases / sizeof bad_cases[0]; ++i) {
    const bad_case *c = &bad_cases[i];
    char path[256];
    snprintf(path, sizeof path, "data/bad/%s.yaml", c->file);
    tt_problem *p = (tt_problem *)1;
    tt_diag diag;
    tt_diag_init(&diag);
    tt_status status = tt_problem_load(path, &p, NULL, &diag);
    check_true(status == c->status && diag.code == c->status && p == NULL,
               "%s: status %s (expected %s)", c->file, tt_status_str(status),
               tt_status_str(c->status));
    check_true(strcmp(diag.file, path) == 0 && diag.line == c->line && diag.column == c->column,
               "%s: at %s:%zu:%zu (expected %s:%zu:%zu)", c->file, diag.file, diag.line,
               diag.column, path, c->line, c->column);
    check_true(strstr(diag.message, c->message) != NULL, "%s: message \"%s\" contains \"%s\"",
               c->file, diag.message, c->message);
  }
  tt_problem *p = NULL;
  tt_diag diag;
  tt_diag_init(&diag);
  check_true(tt_problem_load("data/bad/no_such_file.yaml", &p, NULL, &diag) == TT_ERR_IO &&
                 strstr(diag.message, "cannot open") != NULL,
             "missing file: %s", diag.message);
}

int main(void) {
  test_good_material();
  test_good_direct();
  test_good_scatter();
  test_good_damping();
  test_design_area_damping();
  test_good_design();
  test_algorithm_table();
  test_bad_files();
  return check_report();
}
