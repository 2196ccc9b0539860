/* study_load.c: the study sections of a problem file: design:, pareto:
 * and job: (study_load.h), over the walker of schema.h. */
#include "study_load.h"

#include <math.h>
#include <nlopt.h>
#include <stdio.h>
#include <string.h>

/* ---- key tables ------------------------------------------------------- */

/* Built bottom up: a mapping row names the table its value is walked by. */

static const tt_key_choice sweep_choices[] = {
    {"mass", TT_SWEEP_MASS, NULL},
    {"length", TT_SWEEP_LENGTH, NULL},
    {"elongation_at_failure", TT_SWEEP_ELONGATION, NULL},
    {"power_loss", TT_SWEEP_POWER_LOSS, "needs system.kite"},
};
static const tt_key_choice maximizable_choices[] = {
    {"energy_to_failure", TT_OBJECTIVE_ENERGY, NULL},
    {"critical_velocity", TT_OBJECTIVE_CRITICAL_VELOCITY, NULL},
    {"energy_quantile", TT_OBJECTIVE_ENERGY_QUANTILE, NULL},
    {"critical_velocity_quantile", TT_OBJECTIVE_CRITICAL_VELOCITY_QUANTILE, NULL},
    {"arrested_snap_energy", TT_OBJECTIVE_ARRESTED_SNAP_ENERGY, NULL},
};
/* choices are stored as int */
_Static_assert(sizeof(tt_objective) == sizeof(int) && sizeof(tt_sweep_quantity) == sizeof(int) &&
                   sizeof(tt_job) == sizeof(int),
               "enums stored by choice rows are ints");

#define PARETO_KEYS(X)                                                                         \
  X(PAR_MINIMIZE, "minimize", TT_KIND_STRING, 1, TT_LOWER_NONE, 0, 0, 0, 0, "",                \
    "the swept quantity, minimised across the front (its limit replaces mass_max, length_max, " \
    "elongation_max or power_loss_max)",                                                                  \
    TT_STORED(TT_STORE_CHOICE, tt_pareto_spec, minimize), TT_CHOICES(sweep_choices))          \
  X(PAR_MAXIMIZE, "maximize", TT_KIND_STRING, 1, TT_LOWER_NONE, 0, 0, 0, 0, "",                \
    "the objective maximised at every point",                                                 \
    TT_STORED(TT_STORE_CHOICE, tt_pareto_spec, maximize), TT_CHOICES(maximizable_choices))    \
  X(PAR_POINTS, "points", TT_KIND_INTEGER, 1, TT_LOWER_AT_LEAST, 2, 1000, 0, 0, "",            \
    "points on the front", TT_STORED(TT_STORE_SIZE, tt_pareto_spec, points))                  \
  X(PAR_RANGE, "range", TT_KIND_SEQUENCE, 1, TT_LOWER_NONE, 0, 0, 0, 0, "",                    \
    "[low, high]: the swept limit's range, 0 < low < high, in the unit of the swept quantity", \
    TT_NOT_STORED)
enum { PARETO_KEYS(TT_KEY_ID) };
static const tt_key_spec pareto_keys[] = {PARETO_KEYS(TT_KEY_ROW)};
const tt_key_table tt_pareto_keys = {
    "pareto",
    "Optional, needs design: an epsilon-constraint sweep; every point is optimized with the "
    "design section's variables, constraints and optimizer (src/MODEL.md section 7).  Not "
    "written into an optimum or a point file: they are one design each.",
    pareto_keys, TT_KEY_COUNT(pareto_keys), 0};

#define BOUND_KEYS(X)                                                                         \
  X(BOUND_MIN, "min", TT_KIND_NUMBER, 1, TT_LOWER_NONE, 0, INFINITY, 0, 0, "",                \
    "the lower bound (cells: a whole number; lengths and loads > 0)",                        \
    TT_STORED(TT_STORE_DOUBLE, tt_variable, min))                                            \
  X(BOUND_MAX, "max", TT_KIND_NUMBER, 1, TT_LOWER_NONE, 0, INFINITY, 0, 0, "",                \
    "the upper bound, >= min", TT_STORED(TT_STORE_DOUBLE, tt_variable, max))                 \
  X(BOUND_START, "start", TT_KIND_NUMBER, 0, TT_LOWER_NONE, 0, INFINITY, 0, 0, "",            \
    "the starting value, within the bounds",                                                 \
    TT_STORED(TT_STORE_DOUBLE, tt_variable, start), TT_GIVEN(tt_variable, has_start),        \
    .default_text = "the tether's own, clamped")
enum { BOUND_KEYS(TT_KEY_ID) };
static const tt_key_spec bound_keys[] = {BOUND_KEYS(TT_KEY_ROW)};
const tt_key_table tt_bound_keys = {
    "design.variables.<variable>",
    "The bounds of a free design variable, in its own unit (the variable's element must be "
    "given in the matching form: areas need material + area, loads and rigidities the direct "
    "form).",
    bound_keys, TT_KEY_COUNT(bound_keys), 1};

static const tt_key_choice true_false[] = {{"true", 1, NULL}, {"false", 0, NULL}};

/* The constraints' keys, from TT_CONSTRAINT_TABLE (row k is constraint k),
 * then safety_factor and arrest_all_load_cases.  The section loader reads
 * them (a constraint given is enabled, the working load scaled by the
 * safety factor) and problem_write.c writes them back. */
static const tt_key_spec constraint_keys[] = {
#define ROW(id, key, quantity, unit, sense, lowest, inclusive, highest, default_limit)     \
  {key, TT_KIND_NUMBER, 0, inclusive ? TT_LOWER_AT_LEAST : TT_LOWER_POSITIVE, lowest,     \
   highest, 0, default_limit, unit, "limit on the design's " quantity, .store = TT_STORE_NONE},
    TT_CONSTRAINT_TABLE(ROW)
#undef ROW
    {"safety_factor", TT_KIND_NUMBER, 0, TT_LOWER_AT_LEAST, 1, 100, 0, TT_DEFAULT_SAFETY_FACTOR,
     "", "needs working_load: the first break must be at least safety_factor x working_load",
     TT_STORED(TT_STORE_DOUBLE, tt_design_spec, safety_factor)},
    {"arrest_all_load_cases", TT_KIND_STRING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "",
     "true: every load case must be arrested (load_case_margin >= 1); needs load_cases",
     .store = TT_STORE_NONE, TT_CHOICES(true_false), .default_text = "false"},
};
enum { CON_SAFETY_FACTOR = TT_CON_KEYED, CON_ARREST_ALL };
const tt_key_table tt_constraint_keys = {
    "design.constraints",
    "Optional: the limits a design must meet, each off unless given (strength_ratio_min: 1.1 "
    "unless given); the tailoring condition always applies.",
    constraint_keys, TT_KEY_COUNT(constraint_keys), 0};

/* NLopt algorithms that take nonlinear inequality constraints without
 * derivatives, which is what the objective offers; the first is the
 * default. */
static const tt_key_choice global_algorithms[] = {
    {"GN_ISRES", TT_ALGORITHM_GN_ISRES, NULL},
    {"GN_ORIG_DIRECT", TT_ALGORITHM_GN_ORIG_DIRECT, NULL},
    {"GN_ORIG_DIRECT_L", TT_ALGORITHM_GN_ORIG_DIRECT_L, NULL},
    {"LN_COBYLA", TT_ALGORITHM_LN_COBYLA, NULL},
};
static const tt_key_choice local_algorithms[] = {
    {"LN_COBYLA", TT_ALGORITHM_LN_COBYLA, NULL},
    {"none", TT_ALGORITHM_NONE, NULL},
};
static tt_status check_algorithm(tt_schema *ctx, const yaml_node_t *node, const char *where,
                                 const tt_key_spec *row, void *out);

#define OPTIMIZER_KEYS(X)                                                                     \
  X(OPT_ALGORITHM, "algorithm", TT_KIND_STRING, 0, TT_LOWER_NONE, 0, 0, 0,                   \
    TT_DEFAULT_ALGORITHM, "", "the NLopt algorithm of the global stage",                      \
    TT_STORED(TT_STORE_CHOICE, tt_design_spec, algorithm), TT_CHOICES(global_algorithms),    \
    .check = check_algorithm)                                                                \
  X(OPT_LOCAL, "local_algorithm", TT_KIND_STRING, 0, TT_LOWER_NONE, 0, 0, 0,                  \
    TT_DEFAULT_LOCAL_ALGORITHM, "", "the NLopt algorithm of the local polish, or none",       \
    TT_STORED(TT_STORE_CHOICE, tt_design_spec, local_algorithm), TT_CHOICES(local_algorithms), \
    .check = check_algorithm)                                                                \
  X(OPT_MAX_EVALUATIONS, "max_evaluations", TT_KIND_INTEGER, 0, TT_LOWER_AT_LEAST, 10,        \
    100000000, 0, TT_DEFAULT_MAX_EVALUATIONS, "", "evaluations of the global stage",         \
    TT_STORED(TT_STORE_UINT64, tt_design_spec, max_evaluations))                             \
  X(OPT_TOLERANCE, "relative_tolerance", TT_KIND_NUMBER, 0, TT_LOWER_POSITIVE, 0, 0.1, 0,     \
    TT_DEFAULT_RELATIVE_TOLERANCE, "", "the polish's relative tolerance on the variables",   \
    TT_STORED(TT_STORE_DOUBLE, tt_design_spec, relative_tolerance))                          \
  X(OPT_SEED, "seed", TT_KIND_INTEGER, 0, TT_LOWER_AT_LEAST, 0, 9007199254740992.0, 0,        \
    TT_DEFAULT_SEED, "", "the seed of the stochastic global algorithms",                     \
    TT_STORED(TT_STORE_UINT64, tt_design_spec, seed))                                        \
  X(OPT_RECHECK, "recheck_tolerance", TT_KIND_NUMBER, 0, TT_LOWER_POSITIVE, 0, 1, 0,          \
    TT_DEFAULT_RECHECK_TOLERANCE, "",                                                        \
    "the largest relative gap between the approximate optimum and its exact re-check",       \
    TT_STORED(TT_STORE_DOUBLE, tt_design_spec, recheck_tolerance))                           \
  X(OPT_FEASIBILITY, "feasibility_tolerance", TT_KIND_NUMBER, 0, TT_LOWER_AT_LEAST, 0, 1e-3,  \
    0, TT_DEFAULT_FEASIBILITY_TOLERANCE, "", "a constraint is met when g <= this",           \
    TT_STORED(TT_STORE_DOUBLE, tt_design_spec, feasibility_tolerance))
enum { OPTIMIZER_KEYS(TT_KEY_ID) };
static const tt_key_spec optimizer_keys[] = {OPTIMIZER_KEYS(TT_KEY_ROW)};
const tt_key_table tt_optimizer_keys = {
    "design.optimizer", "Optional: the optimizer's settings (src/MODEL.md section 6).",
    optimizer_keys, TT_KEY_COUNT(optimizer_keys), 0};

static const tt_key_choice objective_choices[] = {
#define CHOICE(id, key, minimised) {key, id, &"maximise\0minimise"[9 * (minimised)]},
    TT_OBJECTIVE_TABLE(CHOICE)
#undef CHOICE
};
static const tt_key_choice variable_choices[] = {
#define CHOICE(id, key, unit) {key, id, NULL},
    TT_VARIABLE_TABLE(CHOICE)
#undef CHOICE
};
/* The truth models for the documentation; the loader checks a name
 * against the model table (model.h: the reference model, or one with the
 * truth role), so a model added to the table is accepted without an edit
 * here. */
static const tt_key_choice truth_choices[] = {
    {"exact", 0, "the default: the re-check judges every constraint"},
    {"lumped", 1, "the search steers by the lumped-mass model: critical_velocity_min, "
               "arrest_all_load_cases and the velocity objectives by the inertia rule, every "
               "optimum checked by the lumped model, src/MODEL.md sections 13 and 14"},
};

#define DESIGN_KEYS(X)                                                                        \
  X(DES_OBJECTIVE, "objective", TT_KIND_STRING, 1, TT_LOWER_NONE, 0, 0, 0, 0, "",             \
    "the quantity optimized", TT_STORED(TT_STORE_CHOICE, tt_design_spec, objective),         \
    TT_CHOICES(objective_choices))                                                           \
  X(DES_VARIABLES, "variables", TT_KIND_MAPPING, 1, TT_LOWER_NONE, 0, 0, 0, 0, "",            \
    "the free variables, each {min, max, start}; slack_ratio and secondary.length exclude "  \
    "each other",                                                                            \
    TT_CHOICES(variable_choices), .table = &tt_bound_keys)                                     \
  X(DES_CONSTRAINTS, "constraints", TT_KIND_MAPPING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "",        \
    "the limits a design must meet", .table = &tt_constraint_keys)                             \
  X(DES_OPTIMIZER, "optimizer", TT_KIND_MAPPING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "",            \
    "the optimizer's settings", .table = &tt_optimizer_keys)                                 \
  X(DES_TRUTH, "truth_model", TT_KIND_STRING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "",               \
    "the model that judges critical_velocity_min in the re-check",                           \
    TT_NOT_STORED, TT_CHOICES(truth_choices), .default_text = "exact")
enum { DESIGN_KEYS(TT_KEY_ID) };
_Static_assert((int)DES_OBJECTIVE == (int)TT_DESIGN_KEY_OBJECTIVE && (int)DES_TRUTH == (int)TT_DESIGN_KEY_TRUTH,
               "study_load.h names the design rows");
static const tt_key_spec design_keys[] = {DESIGN_KEYS(TT_KEY_ROW)};
const tt_key_table tt_design_keys = {
    "design",
    "Optional: the design space, its constraints and the optimizer (src/MODEL.md section 6).",
    design_keys, TT_KEY_COUNT(design_keys), 0};

const tt_key_choice tt_job_choices[TT_JOB_CHOICES] = {
    {"optimize", TT_JOB_OPTIMIZE, NULL}, {"pareto", TT_JOB_PARETO, NULL},
    {"review", TT_JOB_REVIEW, NULL},     {"capacity", TT_JOB_CAPACITY, NULL},
    {"simulate", TT_JOB_SIMULATE, NULL}, {"critical", TT_JOB_CRITICAL, NULL},
    {"reliability", TT_JOB_RELIABILITY, NULL},
};

/* ---- the design section --------------------------------------------------- */

/* The check of an algorithm row: one of its choices (algorithm.h), its
 * enum stored in `out` (a tt_algorithm), parsed once here. */
static tt_status check_algorithm(tt_schema *ctx, const yaml_node_t *node, const char *where,
                                 const tt_key_spec *row, void *out) {
  const char *name = tt_schema_text(node);
  int listed = 0;
  tt_algorithm algorithm = TT_ALGORITHM_NONE;
  for (size_t i = 0; i < row->choice_count; ++i) {
    if (strcmp(name, row->choices[i].name) == 0) {
      listed = 1;
      algorithm = (tt_algorithm)row->choices[i].value;
    }
  }
  if (!listed) {
    char allowed[256];
    tt_schema_list_choices(allowed, sizeof allowed, row);
    const int known = (int)nlopt_algorithm_from_string(name) >= 0;
    return tt_schema_fail(ctx, node, TT_ERR_SCHEMA,
                   "'%s' is '%s', %s; algorithms that can take this problem's "
                   "inequality constraints without derivatives: %s",
                   where, name,
                   known ? "which cannot take nonlinear inequality constraints without "
                           "derivatives (the objective gives none)"
                         : "not an NLopt algorithm this tool offers",
                   allowed);
  }
  *(tt_algorithm *)out = algorithm;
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
    /* the rows' storage, with the variable's own bounds */
    tt_key_spec row = bound;
    row.key = "min";
    if (tt_schema_read_row(ctx, found[BOUND_MIN], prefix, &row, v) != TT_OK) return ctx->diag->code;
    row = bound_keys[BOUND_MAX];
    row.lower = bound.lower, row.min = bound.min, row.max = bound.max, row.unit = bound.unit;
    if (tt_schema_read_row(ctx, found[BOUND_MAX], prefix, &row, v) != TT_OK) return ctx->diag->code;
    if (kind == TT_VAR_CELLS && (v->min != floor(v->min) || v->max != floor(v->max))) {
      return tt_schema_fail(ctx, v->min != floor(v->min) ? found[BOUND_MIN] : found[BOUND_MAX],
                     TT_ERR_RANGE, "'%s' bounds must be whole numbers of cells", prefix);
    }
    if (v->min > v->max) {
      return tt_schema_fail(ctx, found[BOUND_MAX], TT_ERR_RANGE,
                     "'%s.max' is %s, below its min %s: give min <= max", prefix,
                     tt_schema_text(found[BOUND_MAX]), tt_schema_text(found[BOUND_MIN]));
    }
    row = bound_keys[BOUND_START];
    row.lower = bound.lower, row.min = bound.min, row.max = bound.max, row.unit = bound.unit;
    if (found[BOUND_START] != NULL) {
      if (tt_schema_read_row(ctx, found[BOUND_START], prefix, &row, v) != TT_OK) {
        return ctx->diag->code;
      }
      if (v->start < v->min || v->start > v->max) {
        return tt_schema_fail(ctx, found[BOUND_START], TT_ERR_RANGE,
                       "'%s.start' is %s, outside its bounds [%s, %s]", prefix,
                       tt_schema_text(found[BOUND_START]), tt_schema_text(found[BOUND_MIN]),
                       tt_schema_text(found[BOUND_MAX]));
      }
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

/* A key naming the model that judges (design.truth_model,
 * reliability.model): the reference model (the default, *out NULL) or a
 * model of the table with the truth role (tt_model_find_judge).  An
 * unknown name lists the allowed ones, each with its note from `notes`
 * (the key's documented choices) or, for a model added to the table
 * since, "`judged` the <title>". */
static tt_status load_judge(tt_schema *ctx, const yaml_node_t *node, const char *key,
                            const tt_key_choice *notes, size_t note_count, const char *judged,
                            const tt_model_type **out, tt_mark *mark) {
  *out = NULL;
  if (node == NULL) return TT_OK;
  const char *name = tt_schema_text(node);
  if (!tt_model_find_judge(name, out)) {
    char allowed[512] = "";
    size_t used = 0;
    for (size_t i = 0; tt_model_types[i] != NULL && used < sizeof allowed; ++i) {
      const tt_model_type *m = tt_model_types[i];
      const tt_model_type *judge;
      if (!tt_model_find_judge(m->name, &judge)) continue;
      const char *note = NULL;
      for (size_t k = 0; k < note_count; ++k) {
        if (strcmp(notes[k].name, m->name) == 0) note = notes[k].note;
      }
      char fallback[160];
      snprintf(fallback, sizeof fallback, "%s the %s", judged, m->title);
      const int w = snprintf(allowed + used, sizeof allowed - used, "%s%s (%s)", used ? ", " : "",
                             m->name, note != NULL ? note : fallback);
      if (w < 0) break;
      used += (size_t)w;
    }
    return tt_schema_fail(ctx, node, TT_ERR_SCHEMA, "'%s' is '%s'; allowed: %s", key, name,
                          allowed);
  }
  *mark = tt_schema_mark(node);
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
  if (load_judge(ctx, found[DES_TRUTH], "design.truth_model", truth_choices,
                 TT_KEY_COUNT(truth_choices), "critical_velocity_min judged by", &design->truth_model,
                 &design->truth_mark) != TT_OK ||
      tt_schema_read_row(ctx, found[DES_OBJECTIVE], "design", &design_keys[DES_OBJECTIVE],
                         design) != TT_OK) {
    return ctx->diag->code;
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
      if (tt_schema_read_row(ctx, c[CON_SAFETY_FACTOR], prefix, &constraint_keys[CON_SAFETY_FACTOR],
                             design) != TT_OK) {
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
    if (tt_schema_read_rows(ctx, found[DES_OPTIMIZER], tt_optimizer_keys.path, optimizer_keys,
                            TT_KEY_COUNT(optimizer_keys), design, o, NULL) != TT_OK) {
      return ctx->diag->code;
    }
  }
  return TT_OK;
}

tt_status tt_study_load_pareto(tt_schema *ctx, yaml_node_t *map, tt_study *study) {
  tt_pareto_spec *pareto = &study->pareto;
  yaml_node_t *found[TT_SCHEMA_MAX_KEYS];
  study->pareto_mark = tt_schema_mark(map);
  if (tt_schema_match(ctx, map, "pareto", pareto_keys, TT_KEY_COUNT(pareto_keys), found, NULL) != TT_OK) {
    return ctx->diag->code;
  }
  if (!study->design.present) {
    return tt_schema_fail(ctx, map, TT_ERR_SCHEMA,
                   "a pareto: section needs a design: section (its variables, constraints and "
                   "optimizer settings are used at every point)");
  }
  for (int k = PAR_MINIMIZE; k <= PAR_POINTS; ++k) {
    if (tt_schema_read_row(ctx, found[k], "pareto", &pareto_keys[k], pareto) != TT_OK) {
      return ctx->diag->code;
    }
  }
  const char *minimize = tt_schema_text(found[PAR_MINIMIZE]);
  yaml_node_t *range = found[PAR_RANGE];
  const size_t items = (size_t)(range->data.sequence.items.top - range->data.sequence.items.start);
  if (items != 2) {
    return tt_schema_fail(ctx, range, TT_ERR_RANGE,
                   "'pareto.range' has %zu items: give two, [low, high], in the unit of %s",
                   items, minimize);
  }
  /* the swept limit's own bounds: a power loss is a fraction, at most 1
   * (power_loss_max's row) */
  const double most = pareto->minimize == TT_SWEEP_POWER_LOSS ? 1.0 : (double)INFINITY;
  const tt_key_spec bound = {.key = "range", .kind = TT_KIND_NUMBER, .required = 1,
                             .lower = TT_LOWER_POSITIVE, .min = 0, .max = most, .unit = ""};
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
  const tt_key_spec row = {.key = "job", .kind = TT_KIND_STRING, .unit = "",
                           TT_STORED(TT_STORE_CHOICE, tt_study, job),
                           TT_CHOICES(tt_job_choices)};
  study->job_mark = tt_schema_mark(node);
  if (tt_schema_read_row(ctx, node, "", &row, study) != TT_OK) return ctx->diag->code;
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

#define MODULUS_KEYS(X)                                                                       \
  X(MOD_PRIMARY, "primary", TT_KIND_NUMBER, 1, TT_LOWER_POSITIVE, 0, 1000, 0, 0, "",          \
    "the primaries' Weibull modulus", TT_STORED(TT_STORE_DOUBLE, tt_reliability_spec, modulus[0])) \
  X(MOD_SECONDARY, "secondary", TT_KIND_NUMBER, 1, TT_LOWER_POSITIVE, 0, 1000, 0, 0, "",      \
    "the secondaries' Weibull modulus",                                                       \
    TT_STORED(TT_STORE_DOUBLE, tt_reliability_spec, modulus[1]))                              \
  X(MOD_CONNECTOR, "connector", TT_KIND_NUMBER, 1, TT_LOWER_POSITIVE, 0, 1000, 0, 0, "",      \
    "the connectors' Weibull modulus",                                                        \
    TT_STORED(TT_STORE_DOUBLE, tt_reliability_spec, modulus[2]))
enum { MODULUS_KEYS(TT_KEY_ID) };
static const tt_key_spec modulus_keys[] = {MODULUS_KEYS(TT_KEY_ROW)};
const tt_key_table tt_reliability_modulus_keys = {
    "reliability.weibull_modulus",
    "The Weibull moduli per element, when they differ (one number: the same for all three).",
    modulus_keys, TT_KEY_COUNT(modulus_keys), 0};

/* The reliability models for the documentation; the loader checks a name
 * against the model table, as design.truth_model's. */
static const tt_key_choice reliability_model_choices[] = {
    {"exact", 0, "the default: the quasi-static walk of each realisation"},
    {"lumped", 1,
     "each realisation's critical velocity and every load case's arrest by the lumped-mass "
     "model, src/MODEL.md section 13 (a critical velocity search per case: slow)"},
};

#define RELIABILITY_KEYS(X)                                                                   \
  X(REL_MODULUS, "weibull_modulus", TT_KIND_ANY, 1, TT_LOWER_POSITIVE, 0, 1000, 0, 0, "",     \
    "the Weibull shape of the strength factors (mean 1): one number, or a mapping per "      \
    "element",                                                                               \
    .table = &tt_reliability_modulus_keys)                                                                 \
  X(REL_REFERENCE, "reference_length", TT_KIND_NUMBER, 0, TT_LOWER_POSITIVE, 0, INFINITY, 0,  \
    0, "m",                                                                                  \
    "the length the strengths are quoted for (weakest-link size effect)",                    \
    TT_STORED(TT_STORE_DOUBLE, tt_reliability_spec, reference_length_m),                     \
    .write = TT_WRITE_UNLESS_DEFAULT, .default_text = "none: no size effect")                \
  X(REL_SAMPLES, "samples", TT_KIND_INTEGER, 0, TT_LOWER_AT_LEAST, 10, 1000000000, 0,         \
    TT_DEFAULT_RELIABILITY_SAMPLES, "", "realisations of a run and of every re-check",       \
    TT_STORED(TT_STORE_UINT64, tt_reliability_spec, samples))                                \
  X(REL_SEED, "seed", TT_KIND_INTEGER, 1, TT_LOWER_AT_LEAST, 0, 9007199254740992.0, 0, 0, "", \
    "the realisations' seed", TT_STORED(TT_STORE_UINT64, tt_reliability_spec, seed))        \
  X(REL_QUANTILE, "quantile", TT_KIND_NUMBER, 0, TT_LOWER_POSITIVE, 0, 0.5, 0,                \
    TT_DEFAULT_RELIABILITY_QUANTILE, "", "the lower quantile quoted and optimized",          \
    TT_STORED(TT_STORE_DOUBLE, tt_reliability_spec, quantile))                               \
  X(REL_MODEL, "model", TT_KIND_STRING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "",                     \
    "the model that finds each realisation's critical velocity and, per load case, whether " \
    "its snap is arrested (`tether reliability --model` overrides it); energy to failure, "  \
    "elongation and first break stay the exact model's",                                     \
    TT_NOT_STORED, TT_CHOICES(reliability_model_choices), .default_text = "exact")
enum { RELIABILITY_KEYS(TT_KEY_ID) };
static const tt_key_spec reliability_keys[] = {RELIABILITY_KEYS(TT_KEY_ROW)};
const tt_key_table tt_reliability_keys = {
    "reliability",
    "Optional: strength scatter as the design criterion, sampled by Monte Carlo (src/MODEL.md "
    "sections 10 and 11); needed by a design for reliability.",
    reliability_keys, TT_KEY_COUNT(reliability_keys), 0};

tt_status tt_study_load_reliability(tt_schema *ctx, yaml_node_t *map, tt_study *study) {
  tt_reliability_spec *r = &study->reliability;
  yaml_node_t *found[TT_SCHEMA_MAX_KEYS];
  const char *prefix = "reliability";
  r->mark = tt_schema_mark(map);
  r->present = 1;
  /* weibull_modulus (a number or a mapping) is read below, the rest by the rows */
  if (tt_schema_read_rows(ctx, map, prefix, reliability_keys, TT_KEY_COUNT(reliability_keys), r,
                          found, NULL) != TT_OK) {
    return ctx->diag->code;
  }
  tt_mark model_mark;
  if (load_judge(ctx, found[REL_MODEL], "reliability.model", reliability_model_choices,
                 TT_KEY_COUNT(reliability_model_choices), "each realisation judged by", &r->model,
                 &model_mark) != TT_OK) {
    return ctx->diag->code;
  }
  yaml_node_t *m = found[REL_MODULUS];
  if (m->type == YAML_SCALAR_NODE) {
    double modulus;
    if (tt_schema_read_number(ctx, m, prefix, &reliability_keys[REL_MODULUS], &modulus) != TT_OK) {
      return ctx->diag->code;
    }
    r->modulus[0] = r->modulus[1] = r->modulus[2] = modulus;
  } else if (m->type == YAML_MAPPING_NODE) {
    yaml_node_t *per[TT_SCHEMA_MAX_KEYS];
    if (tt_schema_read_rows(ctx, m, tt_reliability_modulus_keys.path, modulus_keys, TT_KEY_COUNT(modulus_keys),
                            r, per, NULL) != TT_OK) {
      return ctx->diag->code;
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
                             "elongation_max, length_max, peak_force_max or power_loss_max",
                       tt_objective_name(design->objective));
  }
  return TT_OK;
}
