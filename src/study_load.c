/* study_load.c: the study sections of a problem file: design:, pareto:
 * and job: (study_load.h), over the walker of schema.h. */
#include "study_load.h"

#include <math.h>
#include <nlopt.h>
#include <stdio.h>
#include <string.h>

/* ---- key tables ------------------------------------------------------- */

#define PARETO_KEYS(X) \
  X(PAR_MINIMIZE, "minimize", TT_KIND_STRING, 1, TT_LOWER_NONE, 0, 0, 0, 0, "") \
  X(PAR_MAXIMIZE, "maximize", TT_KIND_STRING, 1, TT_LOWER_NONE, 0, 0, 0, 0, "") \
  X(PAR_POINTS, "points", TT_KIND_INTEGER, 1, TT_LOWER_AT_LEAST, 2, 1000, 0, 0, "") \
  X(PAR_RANGE, "range", TT_KIND_SEQUENCE, 1, TT_LOWER_NONE, 0, 0, 0, 0, "")
enum { PARETO_KEYS(TT_KEY_ID) };
static const tt_key_spec pareto_keys[] = {PARETO_KEYS(TT_KEY_ROW)};

#define DESIGN_KEYS(X) \
  X(DES_OBJECTIVE, "objective", TT_KIND_STRING, 1, TT_LOWER_NONE, 0, 0, 0, 0, "") \
  X(DES_VARIABLES, "variables", TT_KIND_MAPPING, 1, TT_LOWER_NONE, 0, 0, 0, 0, "") \
  X(DES_CONSTRAINTS, "constraints", TT_KIND_MAPPING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "") \
  X(DES_OPTIMIZER, "optimizer", TT_KIND_MAPPING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "") \
  X(DES_TRUTH, "truth_model", TT_KIND_STRING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "")
enum { DESIGN_KEYS(TT_KEY_ID) };
static const tt_key_spec design_keys[] = {DESIGN_KEYS(TT_KEY_ROW)};

#define BOUND_KEYS(X) \
  X(BOUND_MIN, "min", TT_KIND_NUMBER, 1, TT_LOWER_NONE, 0, INFINITY, 0, 0, "") \
  X(BOUND_MAX, "max", TT_KIND_NUMBER, 1, TT_LOWER_NONE, 0, INFINITY, 0, 0, "") \
  X(BOUND_START, "start", TT_KIND_NUMBER, 0, TT_LOWER_NONE, 0, INFINITY, 0, 0, "")
enum { BOUND_KEYS(TT_KEY_ID) };
static const tt_key_spec bound_keys[] = {BOUND_KEYS(TT_KEY_ROW)};

/* The constraints' keys, from TT_CONSTRAINT_TABLE (row k is constraint k),
 * then safety_factor. */
static const tt_key_spec constraint_keys[] = {
#define ROW(id, key, quantity, unit, sense, lowest, inclusive, highest, default_limit) \
  {key, TT_KIND_NUMBER, 0, inclusive ? TT_LOWER_AT_LEAST : TT_LOWER_POSITIVE, lowest, highest, 0, \
   default_limit, unit},
    TT_CONSTRAINT_TABLE(ROW)
#undef ROW
    {"safety_factor", TT_KIND_NUMBER, 0, TT_LOWER_AT_LEAST, 1, 100, 0, TT_DEFAULT_SAFETY_FACTOR, ""},
    {"arrest_all_load_cases", TT_KIND_STRING, 0, TT_LOWER_NONE, 0, 0, 0, 0, ""},
};
enum { CON_SAFETY_FACTOR = TT_CON_KEYED, CON_ARREST_ALL };


#define OPTIMIZER_KEYS(X) \
  X(OPT_ALGORITHM, "algorithm", TT_KIND_STRING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "") \
  X(OPT_LOCAL, "local_algorithm", TT_KIND_STRING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "") \
  X(OPT_MAX_EVALUATIONS, "max_evaluations", TT_KIND_INTEGER, 0, TT_LOWER_AT_LEAST, 10, 100000000, 0, TT_DEFAULT_MAX_EVALUATIONS, "") \
  X(OPT_TOLERANCE, "relative_tolerance", TT_KIND_NUMBER, 0, TT_LOWER_POSITIVE, 0, 0.1, 0, TT_DEFAULT_RELATIVE_TOLERANCE, "") \
  X(OPT_SEED, "seed", TT_KIND_INTEGER, 0, TT_LOWER_AT_LEAST, 0, 9007199254740992.0, 0, TT_DEFAULT_SEED, "") \
  X(OPT_RECHECK, "recheck_tolerance", TT_KIND_NUMBER, 0, TT_LOWER_POSITIVE, 0, 1, 0, TT_DEFAULT_RECHECK_TOLERANCE, "") \
  X(OPT_FEASIBILITY, "feasibility_tolerance", TT_KIND_NUMBER, 0, TT_LOWER_AT_LEAST, 0, 1e-3, 0, TT_DEFAULT_FEASIBILITY_TOLERANCE, "")
enum { OPTIMIZER_KEYS(TT_KEY_ID) };
static const tt_key_spec optimizer_keys[] = {OPTIMIZER_KEYS(TT_KEY_ROW)};


/* ---- the design section --------------------------------------------------- */

/* The algorithm a setting names, parsed once into its enum (algorithm.h:
 * those NLopt algorithms that take nonlinear inequality constraints
 * without derivatives, which is what the objective offers). */
static tt_status check_algorithm(tt_schema *ctx, const yaml_node_t *node, const char *key,
                                 tt_algorithm_use use, tt_algorithm *out) {
  const char *name = tt_schema_text(node);
  tt_algorithm algorithm;
  if (!tt_algorithm_from_name(name, &algorithm) || !tt_algorithm_offered(algorithm, use)) {
    char allowed[256] = "";
    size_t used = 0;
    for (int a = 0; a < TT_ALGORITHM_COUNT; ++a) {
      if (!tt_algorithm_offered((tt_algorithm)a, use)) continue;
      int w = snprintf(allowed + used, sizeof allowed - used, "%s%s", used ? ", " : "",
                       tt_algorithm_name((tt_algorithm)a));
      if (w > 0) used += (size_t)w;
    }
    const int known = (int)nlopt_algorithm_from_string(name) >= 0;
    return tt_schema_fail(ctx, node, TT_ERR_SCHEMA,
                   "'design.optimizer.%s' is '%s', %s; algorithms that can take this problem's "
                   "inequality constraints without derivatives: %s",
                   key, name,
                   known ? "which cannot take nonlinear inequality constraints without "
                           "derivatives (the objective gives none)"
                         : "not an NLopt algorithm this tool offers",
                   allowed);
  }
  *out = algorithm;
  return TT_OK;
}

/* The element a variable acts on, and whether it needs a material form
 * (area) or the direct form (load, rigidity). */
static tt_status check_variable_fits(tt_schema *ctx, const yaml_node_t *key, tt_var_kind kind,
                                     const tt_problem *problem) {
  const char *name = tt_var_name(kind);
  const tt_element_spec *spec = NULL;
  int wants_material = 0, wants_direct = 0;
  switch (kind) {
    case TT_VAR_PRIMARY_AREA: spec = &problem->primary_spec; wants_material = 1; break;
    case TT_VAR_SECONDARY_AREA: spec = &problem->secondary_spec; wants_material = 1; break;
    case TT_VAR_CONNECTOR_AREA: spec = &problem->connector_spec; wants_material = 1; break;
    case TT_VAR_PRIMARY_LOAD:
    case TT_VAR_PRIMARY_RIGIDITY: spec = &problem->primary_spec; wants_direct = 1; break;
    case TT_VAR_SECONDARY_LOAD:
    case TT_VAR_SECONDARY_RIGIDITY: spec = &problem->secondary_spec; wants_direct = 1; break;
    case TT_VAR_CONNECTOR_LOAD:
    case TT_VAR_CONNECTOR_RIGIDITY: spec = &problem->connector_spec; wants_direct = 1; break;
    case TT_VAR_CONNECTOR_LENGTH: spec = &problem->connector_spec; break;
    default: return TT_OK;
  }
  if (!spec->present) {
    return tt_schema_fail(ctx, key, TT_ERR_SCHEMA,
                   "design variable '%s' needs a tether.connector; add one or drop the variable",
                   name);
  }
  if (wants_material && spec->material_index < 0) {
    return tt_schema_fail(ctx, key, TT_ERR_SCHEMA,
                   "design variable '%s' needs the element given by material + area; this one "
                   "is given by axial_rigidity + breaking_load: vary those instead",
                   name);
  }
  if (wants_direct && spec->material_index >= 0) {
    return tt_schema_fail(ctx, key, TT_ERR_SCHEMA,
                   "design variable '%s' needs the element given by axial_rigidity + "
                   "breaking_load; this one is given by material + area: vary its area instead",
                   name);
  }
  return TT_OK;
}

static tt_status load_variables(tt_schema *ctx, yaml_node_t *map, const tt_problem *problem,
                                tt_study *study) {
  tt_design_spec *design = &study->design;
  const size_t count = (size_t)(map->data.mapping.pairs.top - map->data.mapping.pairs.start);
  if (count == 0) {
    return tt_schema_fail(ctx, map, TT_ERR_SCHEMA, "'design.variables' is empty: free at least one "
                   "variable (for example cells or primary.area)");
  }
  yaml_node_t *keys[TT_VAR_COUNT] = {0};
  for (size_t i = 0; i < count; ++i) {
    yaml_node_pair_t *pair = &map->data.mapping.pairs.start[i];
    yaml_node_t *key = yaml_document_get_node(ctx->doc, pair->key);
    yaml_node_t *value = yaml_document_get_node(ctx->doc, pair->value);
    if (key->type != YAML_SCALAR_NODE) {
      return tt_schema_fail(ctx, key, TT_ERR_SCHEMA, "variable names must be plain names");
    }
    const tt_var_kind kind = tt_var_from_name(tt_schema_text(key));
    if (kind == TT_VAR_COUNT) {
      char allowed[512] = "";
      size_t used = 0;
      for (int k = 0; k < TT_VAR_COUNT; ++k) {
        int w = snprintf(allowed + used, sizeof allowed - used, "%s%s", k ? ", " : "",
                         tt_var_name((tt_var_kind)k));
        if (w > 0) used += (size_t)w;
      }
      return tt_schema_fail(ctx, key, TT_ERR_SCHEMA, "unknown design variable '%s'; allowed: %s",
                     tt_schema_text(key), allowed);
    }
    if (keys[kind] != NULL) {
      return tt_schema_fail(ctx, key, TT_ERR_SCHEMA,
                     "duplicate design variable '%s' (first given at line %zu)",
                     tt_schema_text(key), tt_schema_mark(keys[kind]).line);
    }
    keys[kind] = key;
    if (check_variable_fits(ctx, key, kind, problem) != TT_OK) return ctx->diag->code;
    char prefix[160];
    snprintf(prefix, sizeof prefix, "design.variables.%s", tt_var_name(kind));
    if (value->type != YAML_MAPPING_NODE) {
      return tt_schema_fail(ctx, value, TT_ERR_SCHEMA, "'%s' must be a mapping {min, max, start}, found %s",
                     prefix, tt_schema_kind_name(value));
    }
    yaml_node_t *found[TT_SCHEMA_MAX_KEYS];
    if (tt_schema_match(ctx, value, prefix, bound_keys, TT_KEY_COUNT(bound_keys), found, NULL) != TT_OK) {
      return ctx->diag->code;
    }
    /* the variable's own lower bound */
    tt_key_spec bound = bound_keys[BOUND_MIN];
    bound.lower = kind == TT_VAR_CONNECTOR_LENGTH ? TT_LOWER_AT_LEAST : TT_LOWER_POSITIVE;
    bound.min = kind == TT_VAR_CELLS ? 1 : 0;
    if (kind == TT_VAR_CELLS) bound.lower = TT_LOWER_AT_LEAST;
    bound.max = kind == TT_VAR_CELLS ? TT_CELLS_MAX : HUGE_VAL;
    bound.unit = tt_var_unit(kind);
    tt_variable *v = &design->variables[design->variable_count];
    v->kind = kind;
    bound.key = "min";
    if (tt_schema_read_number(ctx, found[BOUND_MIN], prefix, &bound, &v->min) != TT_OK) return ctx->diag->code;
    bound.key = "max";
    if (tt_schema_read_number(ctx, found[BOUND_MAX], prefix, &bound, &v->max) != TT_OK) return ctx->diag->code;
    if (kind == TT_VAR_CELLS && (v->min != floor(v->min) || v->max != floor(v->max))) {
      return tt_schema_fail(ctx, v->min != floor(v->min) ? found[BOUND_MIN] : found[BOUND_MAX],
                     TT_ERR_RANGE, "'%s' bounds must be whole numbers of cells", prefix);
    }
    if (v->min > v->max) {
      return tt_schema_fail(ctx, found[BOUND_MAX], TT_ERR_RANGE,
                     "'%s.max' is %s, below its min %s: give min <= max", prefix,
                     tt_schema_text(found[BOUND_MAX]), tt_schema_text(found[BOUND_MIN]));
    }
    if (found[BOUND_START] != NULL) {
      bound.key = "start";
      if (tt_schema_read_number(ctx, found[BOUND_START], prefix, &bound, &v->start) != TT_OK) {
        return ctx->diag->code;
      }
      if (v->start < v->min || v->start > v->max) {
        return tt_schema_fail(ctx, found[BOUND_START], TT_ERR_RANGE,
                       "'%s.start' is %s, outside its bounds [%s, %s]", prefix,
                       tt_schema_text(found[BOUND_START]), tt_schema_text(found[BOUND_MIN]),
                       tt_schema_text(found[BOUND_MAX]));
      }
      v->has_start = 1;
    }
    design->variable_count += 1;
  }
  if (keys[TT_VAR_SLACK_RATIO] != NULL && keys[TT_VAR_SECONDARY_LENGTH] != NULL) {
    const yaml_node_t *later = tt_schema_mark(keys[TT_VAR_SLACK_RATIO]).line >
                                       tt_schema_mark(keys[TT_VAR_SECONDARY_LENGTH]).line
                                   ? keys[TT_VAR_SLACK_RATIO]
                                   : keys[TT_VAR_SECONDARY_LENGTH];
    return tt_schema_fail(ctx, later, TT_ERR_SCHEMA,
                   "slack_ratio and secondary.length both set the secondary's length: free one "
                   "of them");
  }
  return TT_OK;
}

tt_status tt_study_load_design(tt_schema *ctx, yaml_node_t *map, const tt_problem *problem,
                               tt_study *study) {
  tt_design_spec *design = &study->design;
  yaml_node_t *found[TT_SCHEMA_MAX_KEYS];
  study->design_mark = tt_schema_mark(map);
  design->present = 1;
  if (tt_schema_match(ctx, map, "design", design_keys, TT_KEY_COUNT(design_keys), found, NULL) != TT_OK) {
    return ctx->diag->code;
  }
  if (found[DES_TRUTH] != NULL) {
    const char *truth = tt_schema_text(found[DES_TRUTH]);
    const tt_model_type *named = tt_model_find(truth);
    if (named != NULL && (named->roles & TT_ROLE_TRUTH)) {
      design->truth_model = named;
    } else if (named == NULL || !(named->roles & TT_ROLE_REFERENCE)) {
      return tt_schema_fail(ctx, found[DES_TRUTH], TT_ERR_SCHEMA,
                            "'design.truth_model' is '%s'; allowed: exact (the default: the "
                            "re-check judges every constraint), lumped (critical_velocity_min "
                            "judged by the lumped-mass model, src/MODEL.md section 13)",
                            truth);
    }
    design->truth_mark = tt_schema_mark(found[DES_TRUTH]);
  }
  const char *objective = tt_schema_text(found[DES_OBJECTIVE]);
  int matched = 0;
  for (int k = 0; k < TT_OBJECTIVE_COUNT; ++k) {
    if (strcmp(objective, tt_objective_name((tt_objective)k)) == 0) {
      design->objective = (tt_objective)k;
      matched = 1;
    }
  }
  if (!matched) {
    char allowed[256] = "";
    size_t used = 0;
    for (int k = 0; k < TT_OBJECTIVE_COUNT; ++k) {
      const int w = snprintf(allowed + used, sizeof allowed - used, "%s%s (%s)", k ? ", " : "",
                             tt_objective_name((tt_objective)k),
                             tt_objective_minimised((tt_objective)k) ? "minimise" : "maximise");
      if (w > 0 && (size_t)w < sizeof allowed - used) used += (size_t)w;
    }
    return tt_schema_fail(ctx, found[DES_OBJECTIVE], TT_ERR_SCHEMA,
                          "'design.objective' is '%s'; allowed: %s", objective, allowed);
  }
  if (load_variables(ctx, found[DES_VARIABLES], problem, study) != TT_OK) return ctx->diag->code;

  if (found[DES_CONSTRAINTS] != NULL) {
    yaml_node_t *c[TT_SCHEMA_MAX_KEYS];
    const char *prefix = "design.constraints";
    if (tt_schema_match(ctx, found[DES_CONSTRAINTS], prefix, constraint_keys,
                   TT_KEY_COUNT(constraint_keys), c, NULL) != TT_OK) {
      return ctx->diag->code;
    }
    for (int k = 0; k < TT_CON_KEYED; ++k) {
      if (c[k] == NULL) continue;
      if (tt_schema_read_number(ctx, c[k], prefix, &constraint_keys[k], &design->limit[k]) != TT_OK) {
        return ctx->diag->code;
      }
      design->enabled[k] = 1;
      design->constraint_mark[k] = tt_schema_mark(c[k]);
    }
    if (c[CON_SAFETY_FACTOR] != NULL) {
      if (c[TT_CON_WORKING_LOAD] == NULL) {
        return tt_schema_fail(ctx, c[CON_SAFETY_FACTOR], TT_ERR_SCHEMA,
                       "'design.constraints.safety_factor' needs a working_load to apply to");
      }
      if (tt_schema_read_number(ctx, c[CON_SAFETY_FACTOR], prefix, &constraint_keys[CON_SAFETY_FACTOR],
                      &design->safety_factor) != TT_OK) {
        return ctx->diag->code;
      }
    }
    if (c[CON_ARREST_ALL] != NULL) {
      const char *text = tt_schema_text(c[CON_ARREST_ALL]);
      if (strcmp(text, "true") != 0 && strcmp(text, "false") != 0) {
        return tt_schema_fail(ctx, c[CON_ARREST_ALL], TT_ERR_SCHEMA,
                       "'design.constraints.arrest_all_load_cases' is '%s': must be true or "
                       "false",
                       text);
      }
      if (strcmp(text, "true") == 0) {
        if (problem->load_case_count == 0) {
          return tt_schema_fail(ctx, c[CON_ARREST_ALL], TT_ERR_SCHEMA,
                         "'design.constraints.arrest_all_load_cases' needs a load_cases: list "
                         "(each {name, snap_velocity, airborne_force, station_force, "
                         "initial_state})");
        }
        design->enabled[TT_CON_LOAD_CASES] = 1;
        design->limit[TT_CON_LOAD_CASES] = 1.0;
        design->constraint_mark[TT_CON_LOAD_CASES] = tt_schema_mark(c[CON_ARREST_ALL]);
      }
    }
    if (design->enabled[TT_CON_WORKING_LOAD]) {
      design->working_load_N = design->limit[TT_CON_WORKING_LOAD];
      design->limit[TT_CON_WORKING_LOAD] = design->safety_factor * design->working_load_N;
    }
    if (design->enabled[TT_CON_LENGTH_MIN] && design->enabled[TT_CON_LENGTH_MAX] &&
        design->limit[TT_CON_LENGTH_MIN] > design->limit[TT_CON_LENGTH_MAX]) {
      return tt_schema_fail(ctx, c[TT_CON_LENGTH_MAX], TT_ERR_RANGE,
                     "'design.constraints.length_max' is below length_min: no length can meet both");
    }
  }
  design->objective_mark = tt_schema_mark(found[DES_OBJECTIVE]);
  if (found[DES_OPTIMIZER] != NULL) {
    yaml_node_t *o[TT_SCHEMA_MAX_KEYS];
    const char *prefix = "design.optimizer";
    uint64_t evaluations = design->max_evaluations, seed = design->seed;
    if (tt_schema_match(ctx, found[DES_OPTIMIZER], prefix, optimizer_keys, TT_KEY_COUNT(optimizer_keys),
                   o, NULL) != TT_OK ||
        (o[OPT_ALGORITHM] != NULL &&
         check_algorithm(ctx, o[OPT_ALGORITHM], "algorithm", TT_ALGORITHM_FOR_GLOBAL,
                         &design->algorithm) != TT_OK) ||
        (o[OPT_LOCAL] != NULL &&
         check_algorithm(ctx, o[OPT_LOCAL], "local_algorithm", TT_ALGORITHM_FOR_LOCAL,
                         &design->local_algorithm) != TT_OK) ||
        (o[OPT_MAX_EVALUATIONS] != NULL &&
         tt_schema_integer(ctx, o[OPT_MAX_EVALUATIONS], "design.optimizer.max_evaluations",
                       &optimizer_keys[OPT_MAX_EVALUATIONS], &evaluations) != TT_OK) ||
        (o[OPT_TOLERANCE] != NULL &&
         tt_schema_read_number(ctx, o[OPT_TOLERANCE], prefix, &optimizer_keys[OPT_TOLERANCE],
                     &design->relative_tolerance) != TT_OK) ||
        (o[OPT_SEED] != NULL && tt_schema_integer(ctx, o[OPT_SEED], "design.optimizer.seed",
                                              &optimizer_keys[OPT_SEED], &seed) != TT_OK) ||
        (o[OPT_RECHECK] != NULL &&
         tt_schema_read_number(ctx, o[OPT_RECHECK], prefix, &optimizer_keys[OPT_RECHECK],
                     &design->recheck_tolerance) != TT_OK) ||
        (o[OPT_FEASIBILITY] != NULL &&
         tt_schema_read_number(ctx, o[OPT_FEASIBILITY], prefix, &optimizer_keys[OPT_FEASIBILITY],
                     &design->feasibility_tolerance) != TT_OK)) {
      return ctx->diag->code;
    }
    design->max_evaluations = evaluations;
    design->seed = seed;
  }
  return TT_OK;
}

tt_status tt_study_load_pareto(tt_schema *ctx, yaml_node_t *map, tt_study *study) {
  tt_pareto_spec *pareto = &study->pareto;
  yaml_node_t *found[TT_SCHEMA_MAX_KEYS];
  uint64_t points = 0;
  study->pareto_mark = tt_schema_mark(map);
  if (tt_schema_match(ctx, map, "pareto", pareto_keys, TT_KEY_COUNT(pareto_keys), found, NULL) != TT_OK) {
    return ctx->diag->code;
  }
  if (!study->design.present) {
    return tt_schema_fail(ctx, map, TT_ERR_SCHEMA,
                   "a pareto: section needs a design: section (its variables, constraints and "
                   "optimizer settings are used at every point)");
  }
  const char *minimize = tt_schema_text(found[PAR_MINIMIZE]);
  int matched = 0;
  for (int k = TT_SWEEP_MASS; k <= TT_SWEEP_ELONGATION; ++k) {
    if (strcmp(minimize, tt_sweep_name((tt_sweep_quantity)k)) == 0) {
      pareto->minimize = (tt_sweep_quantity)k;
      matched = 1;
    }
  }
  if (!matched) {
    return tt_schema_fail(ctx, found[PAR_MINIMIZE], TT_ERR_SCHEMA,
                   "'pareto.minimize' is '%s'; allowed: mass, length, elongation_at_failure",
                   minimize);
  }
  const char *maximize = tt_schema_text(found[PAR_MAXIMIZE]);
  static const tt_objective maximizable[] = {TT_OBJECTIVE_ENERGY, TT_OBJECTIVE_CRITICAL_VELOCITY,
                                             TT_OBJECTIVE_ENERGY_QUANTILE,
                                             TT_OBJECTIVE_CRITICAL_VELOCITY_QUANTILE};
  int known = 0;
  for (size_t k = 0; k < sizeof maximizable / sizeof *maximizable; ++k) {
    if (strcmp(maximize, tt_objective_name(maximizable[k])) == 0) {
      pareto->maximize = maximizable[k];
      known = 1;
    }
  }
  if (!known) {
    return tt_schema_fail(ctx, found[PAR_MAXIMIZE], TT_ERR_SCHEMA,
                   "'pareto.maximize' is '%s'; allowed: energy_to_failure, critical_velocity, "
                   "energy_quantile, critical_velocity_quantile",
                   maximize);
  }
  if (tt_schema_integer(ctx, found[PAR_POINTS], "pareto.points", &pareto_keys[PAR_POINTS], &points) != TT_OK) {
    return ctx->diag->code;
  }
  pareto->points = (size_t)points;
  yaml_node_t *range = found[PAR_RANGE];
  const size_t items = (size_t)(range->data.sequence.items.top - range->data.sequence.items.start);
  if (items != 2) {
    return tt_schema_fail(ctx, range, TT_ERR_RANGE,
                   "'pareto.range' has %zu items: give two, [low, high], in the unit of %s",
                   items, minimize);
  }
  tt_key_spec bound = {"range", TT_KIND_NUMBER, 1, TT_LOWER_POSITIVE, 0, INFINITY, 0, 0, ""};
  double limits[2];
  for (size_t i = 0; i < 2; ++i) {
    yaml_node_t *item = yaml_document_get_node(ctx->doc, range->data.sequence.items.start[i]);
    if (item->type != YAML_SCALAR_NODE) {
      return tt_schema_fail(ctx, item, TT_ERR_SCHEMA, "'pareto.range' items must be numbers, found %s",
                     tt_schema_kind_name(item));
    }
    if (tt_schema_number(ctx, item, "pareto.range", &bound, &limits[i]) != TT_OK) return ctx->diag->code;
  }
  if (!(limits[0] < limits[1])) {
    return tt_schema_fail(ctx, range, TT_ERR_RANGE,
                   "'pareto.range' is [%.17g, %.17g]: it must be increasing, low < high",
                   limits[0], limits[1]);
  }
  pareto->range_min = limits[0];
  pareto->range_max = limits[1];
  pareto->present = 1;
  return TT_OK;
}

tt_status tt_study_load_job(tt_schema *ctx, yaml_node_t *node, tt_study *study) {
  const char *text = tt_schema_text(node);
  study->job_mark = tt_schema_mark(node);
  for (int k = TT_JOB_OPTIMIZE; k <= TT_JOB_RELIABILITY; ++k) {
    if (strcmp(text, tt_job_name((tt_job)k)) == 0) study->job = (tt_job)k;
  }
  if (study->job == TT_JOB_NONE) {
    return tt_schema_fail(ctx, node, TT_ERR_SCHEMA,
                   "'job' is '%s'; allowed: optimize, pareto, review, capacity, simulate, critical, "
                   "reliability", text);
  }
  if (study->job == TT_JOB_RELIABILITY && !study->reliability.present) {
    return tt_schema_fail(ctx, node, TT_ERR_SCHEMA,
                   "'job: reliability' needs a reliability: section (weibull_modulus, seed)");
  }
  if (study->job == TT_JOB_PARETO && !study->pareto.present) {
    return tt_schema_fail(ctx, node, TT_ERR_SCHEMA,
                   "'job: pareto' needs a pareto: section (minimize, maximize, points, range)");
  }
  if (study->job == TT_JOB_OPTIMIZE && !study->design.present) {
    return tt_schema_fail(ctx, node, TT_ERR_SCHEMA,
                   "'job: optimize' needs a design: section (objective, variables, constraints)");
  }
  return TT_OK;
}


/* ---- the reliability section ------------------------------------------------ */

#define RELIABILITY_KEYS(X)                                                                   \
  X(REL_MODULUS, "weibull_modulus", TT_KIND_ANY, 1, TT_LOWER_POSITIVE, 0, 1000, 0, 0, "")     \
  X(REL_REFERENCE, "reference_length", TT_KIND_NUMBER, 0, TT_LOWER_POSITIVE, 0, INFINITY, 0,  \
    0, "m")                                                                                   \
  X(REL_SAMPLES, "samples", TT_KIND_INTEGER, 0, TT_LOWER_AT_LEAST, 10, 1000000000, 0,         \
    TT_DEFAULT_RELIABILITY_SAMPLES, "")                                                       \
  X(REL_SEED, "seed", TT_KIND_INTEGER, 1, TT_LOWER_AT_LEAST, 0, 9007199254740992.0, 0, 0, "") \
  X(REL_QUANTILE, "quantile", TT_KIND_NUMBER, 0, TT_LOWER_POSITIVE, 0, 0.5, 0,                \
    TT_DEFAULT_RELIABILITY_QUANTILE, "")
enum { RELIABILITY_KEYS(TT_KEY_ID) };
static const tt_key_spec reliability_keys[] = {RELIABILITY_KEYS(TT_KEY_ROW)};

#define MODULUS_KEYS(X)                                                                       \
  X(MOD_PRIMARY, "primary", TT_KIND_NUMBER, 1, TT_LOWER_POSITIVE, 0, 1000, 0, 0, "")          \
  X(MOD_SECONDARY, "secondary", TT_KIND_NUMBER, 1, TT_LOWER_POSITIVE, 0, 1000, 0, 0, "")      \
  X(MOD_CONNECTOR, "connector", TT_KIND_NUMBER, 1, TT_LOWER_POSITIVE, 0, 1000, 0, 0, "")
enum { MODULUS_KEYS(TT_KEY_ID) };
static const tt_key_spec modulus_keys[] = {MODULUS_KEYS(TT_KEY_ROW)};

tt_status tt_study_load_reliability(tt_schema *ctx, yaml_node_t *map, tt_study *study) {
  tt_reliability_spec *r = &study->reliability;
  yaml_node_t *found[TT_SCHEMA_MAX_KEYS];
  const char *prefix = "reliability";
  r->mark = tt_schema_mark(map);
  r->present = 1;
  uint64_t samples = r->samples, seed = 0;
  if (tt_schema_match(ctx, map, prefix, reliability_keys, TT_KEY_COUNT(reliability_keys), found,
                      NULL) != TT_OK ||
      tt_schema_read_number(ctx, found[REL_REFERENCE], prefix, &reliability_keys[REL_REFERENCE],
                            &r->reference_length_m) != TT_OK ||
      (found[REL_SAMPLES] != NULL &&
       tt_schema_integer(ctx, found[REL_SAMPLES], "reliability.samples",
                         &reliability_keys[REL_SAMPLES], &samples) != TT_OK) ||
      tt_schema_integer(ctx, found[REL_SEED], "reliability.seed", &reliability_keys[REL_SEED],
                        &seed) != TT_OK ||
      tt_schema_read_number(ctx, found[REL_QUANTILE], prefix, &reliability_keys[REL_QUANTILE],
                            &r->quantile) != TT_OK) {
    return ctx->diag->code;
  }
  r->samples = samples;
  r->seed = seed;
  yaml_node_t *m = found[REL_MODULUS];
  if (m->type == YAML_SCALAR_NODE) {
    double modulus;
    if (tt_schema_read_number(ctx, m, prefix, &reliability_keys[REL_MODULUS], &modulus) != TT_OK) {
      return ctx->diag->code;
    }
    r->modulus[0] = r->modulus[1] = r->modulus[2] = modulus;
  } else if (m->type == YAML_MAPPING_NODE) {
    yaml_node_t *per[TT_SCHEMA_MAX_KEYS];
    const char *where = "reliability.weibull_modulus";
    if (tt_schema_match(ctx, m, where, modulus_keys, TT_KEY_COUNT(modulus_keys), per, NULL) !=
        TT_OK) {
      return ctx->diag->code;
    }
    for (int k = 0; k < 3; ++k) {
      if (tt_schema_read_number(ctx, per[k], where, &modulus_keys[k], &r->modulus[k]) != TT_OK) {
        return ctx->diag->code;
      }
    }
  } else {
    return tt_schema_fail(ctx, m, TT_ERR_SCHEMA,
                          "'reliability.weibull_modulus' must be a number or a mapping {primary, "
                          "secondary, connector}, found %s",
                          tt_schema_kind_name(m));
  }
  return TT_OK;
}

/* The first reliability quantity of the design section, for an error that
 * says where it is: the objective, else the first such constraint. */
static tt_mark reliability_use(const tt_design_spec *design, const char **what) {
  if (tt_objective_sampled(design->objective)) {
    *what = tt_objective_name(design->objective);
    return design->objective_mark;
  }
  for (int k = 0; k < TT_CON_COUNT; ++k) {
    const tt_constraint_kind kind = (tt_constraint_kind)k;
    if (design->enabled[k] &&
        (tt_constraint_sampled(kind) || kind == TT_CON_FIRST_BREAK_PROBABILITY_MAX)) {
      *what = tt_constraint_name(kind);
      return design->constraint_mark[kind];
    }
  }
  *what = "";
  return design->objective_mark;
}

tt_status tt_study_check(tt_schema *ctx, tt_study *study) {
  tt_design_spec *design = &study->design;
  /* the design section's copy of the reliability section */
  design->reliability = study->reliability;
  if (design->present && !study->reliability.present && tt_design_needs_reliability(design)) {
    const char *what;
    const tt_mark m = reliability_use(design, &what);
    return tt_diag_set(ctx->diag, TT_ERR_SCHEMA, ctx->path, m.line, m.column,
                       "'%s' is a quantity under strength scatter: it needs a reliability: "
                       "section (weibull_modulus, seed; optionally samples, quantile)",
                       what);
  }
  if (design->present && design->enabled[TT_CON_FIRST_BREAK_PROBABILITY_MAX] &&
      !design->enabled[TT_CON_WORKING_LOAD]) {
    const tt_mark m = design->constraint_mark[TT_CON_FIRST_BREAK_PROBABILITY_MAX];
    return tt_diag_set(ctx->diag, TT_ERR_SCHEMA, ctx->path, m.line, m.column,
                       "'design.constraints.first_break_probability_max' is the probability "
                       "that the weakest primary breaks below safety_factor x working_load: "
                       "give working_load (and safety_factor) too");
  }
  if (study->pareto.present && !study->reliability.present &&
      tt_objective_sampled(study->pareto.maximize)) {
    const tt_mark m = study->pareto_mark;
    return tt_diag_set(ctx->diag, TT_ERR_SCHEMA, ctx->path, m.line, m.column,
                       "'pareto.maximize: %s' is a quantity under strength scatter: it needs a "
                       "reliability: section (weibull_modulus, seed)",
                       tt_objective_name(study->pareto.maximize));
  }
  /* A maximised objective needs a limit; the pareto sweep supplies one. */
  if (design->present && !study->pareto.present && !tt_design_objective_bounded(design)) {
    const tt_mark m = design->objective_mark;
    return tt_diag_set(ctx->diag, TT_ERR_SCHEMA, ctx->path, m.line, m.column,
                       design->objective == TT_OBJECTIVE_MASS
                           ? "no constraint bounds the objective 'mass' from below: give "
                             "energy_min, critical_velocity_min, working_load or length_min"
                           : "no constraint bounds the objective '%s': give mass_max, "
                             "elongation_max, length_max or peak_force_max",
                       tt_objective_name(design->objective));
  }
  return TT_OK;
}
