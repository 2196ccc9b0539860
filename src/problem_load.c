/* problem_load.c: strict, table-driven loading of a problem file (libyaml).
 *
 * The file is parsed into a libyaml document, whose nodes keep their marks,
 * and walked against schema tables (key, kind, bounds, default, unit,
 * required).  Unknown keys, duplicate keys, wrong node kinds, missing
 * required keys, numbers that are not plain finite decimals or lie out of
 * range, unknown materials and designs that break the tailoring condition
 * are all errors at the offending node.  Loading is all or nothing. */
#define _POSIX_C_SOURCE 200809L
#include "problem.h"
#include "study.h"

#include <errno.h>
#include <stdarg.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <nlopt.h>
#include <yaml.h>

/* ---- schema tables ---------------------------------------------------- */

typedef enum {
  KIND_SEQUENCE, /* a flow or block sequence */
  KIND_NUMBER,   /* a plain decimal scalar */
  KIND_INTEGER,  /* a plain scalar of decimal digits */
  KIND_STRING,   /* any scalar */
  KIND_MAPPING   /* a block or flow mapping, walked by its own table */
} value_kind;

typedef enum {
  LOWER_NONE,     /* any finite value */
  LOWER_POSITIVE, /* > min */
  LOWER_AT_LEAST  /* >= min */
} lower_bound;

typedef struct {
  const char *key;
  value_kind kind;
  int required;
  lower_bound lower;
  double min;          /* lower bound, per `lower` */
  double max;          /* inclusive upper bound, or INFINITY */
  int allow_infinity;  /* +inf (".inf") is a valid value */
  double fallback;     /* default when optional and absent */
  const char *unit;    /* for messages: "kg", "N", ... ("" when none) */
} key_spec;

#define SPEC_COUNT(table) (sizeof(table) / sizeof((table)[0]))

static const key_spec top_keys[] = {
    {"name", KIND_STRING, 1, LOWER_NONE, 0, 0, 0, 0, ""},
    {"description", KIND_STRING, 0, LOWER_NONE, 0, 0, 0, 0, ""},
    {"materials", KIND_MAPPING, 0, LOWER_NONE, 0, 0, 0, 0, ""},
    {"system", KIND_MAPPING, 1, LOWER_NONE, 0, 0, 0, 0, ""},
    {"tether", KIND_MAPPING, 1, LOWER_NONE, 0, 0, 0, 0, ""},
    {"design", KIND_MAPPING, 0, LOWER_NONE, 0, 0, 0, 0, ""},
    {"pareto", KIND_MAPPING, 0, LOWER_NONE, 0, 0, 0, 0, ""},
    {"job", KIND_STRING, 0, LOWER_NONE, 0, 0, 0, 0, ""},
};
enum { TOP_NAME, TOP_DESCRIPTION, TOP_MATERIALS, TOP_SYSTEM, TOP_TETHER, TOP_DESIGN, TOP_PARETO,
       TOP_JOB };

static const key_spec pareto_keys[] = {
    {"minimize", KIND_STRING, 1, LOWER_NONE, 0, 0, 0, 0, ""},
    {"maximize", KIND_STRING, 1, LOWER_NONE, 0, 0, 0, 0, ""},
    {"points", KIND_INTEGER, 1, LOWER_AT_LEAST, 2, 1000, 0, 0, ""},
    {"range", KIND_SEQUENCE, 1, LOWER_NONE, 0, 0, 0, 0, ""},
};
enum { PAR_MINIMIZE, PAR_MAXIMIZE, PAR_POINTS, PAR_RANGE };

static const key_spec material_keys[] = {
    {"modulus", KIND_NUMBER, 1, LOWER_POSITIVE, 0, INFINITY, 0, 0, "Pa"},
    {"strength", KIND_NUMBER, 1, LOWER_POSITIVE, 0, INFINITY, 0, 0, "Pa"},
    {"density", KIND_NUMBER, 1, LOWER_POSITIVE, 0, INFINITY, 0, 0, "kg/m^3"},
};
enum { MAT_MODULUS, MAT_STRENGTH, MAT_DENSITY };

static const key_spec system_keys[] = {
    {"airborne_mass", KIND_NUMBER, 1, LOWER_POSITIVE, 0, INFINITY, 0, 0, "kg"},
    {"station_mass", KIND_NUMBER, 1, LOWER_POSITIVE, 0, INFINITY, 1, 0, "kg"},
    {"airborne_force", KIND_NUMBER, 0, LOWER_AT_LEAST, 0, INFINITY, 0, 0, "N"},
    {"station_force", KIND_NUMBER, 0, LOWER_AT_LEAST, 0, INFINITY, 0, 0, "N"},
    {"snap_velocity", KIND_NUMBER, 0, LOWER_POSITIVE, 0, INFINITY, 0, 0, "m/s"},
    {"station_velocity", KIND_NUMBER, 0, LOWER_NONE, 0, INFINITY, 0, 0, "m/s"},
};
enum { SYS_M, SYS_MSTATION, SYS_F1, SYS_F2, SYS_U0, SYS_V0 };

#define TT_CELLS_MAX 10000000.0

static const key_spec tether_keys[] = {
    {"cells", KIND_INTEGER, 1, LOWER_AT_LEAST, 1, TT_CELLS_MAX, 0, 0, ""},
    {"primary", KIND_MAPPING, 1, LOWER_NONE, 0, 0, 0, 0, ""},
    {"secondary", KIND_MAPPING, 1, LOWER_NONE, 0, 0, 0, 0, ""},
    {"connector", KIND_MAPPING, 0, LOWER_NONE, 0, 0, 0, 0, ""},
    {"scatter", KIND_MAPPING, 0, LOWER_NONE, 0, 0, 0, 0, ""},
};
enum { TET_CELLS, TET_PRIMARY, TET_SECONDARY, TET_CONNECTOR, TET_SCATTER };

static const key_spec element_keys[] = {
    {"material", KIND_STRING, 0, LOWER_NONE, 0, 0, 0, 0, ""},
    {"area", KIND_NUMBER, 0, LOWER_POSITIVE, 0, INFINITY, 0, 0, "m^2"},
    {"axial_rigidity", KIND_NUMBER, 0, LOWER_POSITIVE, 0, INFINITY, 0, 0, "N"},
    {"breaking_load", KIND_NUMBER, 0, LOWER_POSITIVE, 0, INFINITY, 0, 0, "N"},
    {"linear_density", KIND_NUMBER, 0, LOWER_AT_LEAST, 0, INFINITY, 0, 0, "kg/m"},
    {"length", KIND_NUMBER, 1, LOWER_POSITIVE, 0, INFINITY, 0, 0, "m"},
};
enum { EL_MATERIAL, EL_AREA, EL_RIGIDITY, EL_LOAD, EL_DENSITY, EL_LENGTH };

static const key_spec scatter_keys[] = {
    {"weibull_modulus", KIND_NUMBER, 1, LOWER_POSITIVE, 0, 1000, 0, 0, ""},
    {"seed", KIND_INTEGER, 1, LOWER_AT_LEAST, 0, 9007199254740992.0, 0, 0, ""},
};
enum { SC_MODULUS, SC_SEED };

static const key_spec design_keys[] = {
    {"objective", KIND_STRING, 1, LOWER_NONE, 0, 0, 0, 0, ""},
    {"variables", KIND_MAPPING, 1, LOWER_NONE, 0, 0, 0, 0, ""},
    {"constraints", KIND_MAPPING, 0, LOWER_NONE, 0, 0, 0, 0, ""},
    {"optimizer", KIND_MAPPING, 0, LOWER_NONE, 0, 0, 0, 0, ""},
};
enum { DES_OBJECTIVE, DES_VARIABLES, DES_CONSTRAINTS, DES_OPTIMIZER };

static const key_spec bound_keys[] = {
    {"min", KIND_NUMBER, 1, LOWER_NONE, 0, INFINITY, 0, 0, ""},
    {"max", KIND_NUMBER, 1, LOWER_NONE, 0, INFINITY, 0, 0, ""},
    {"start", KIND_NUMBER, 0, LOWER_NONE, 0, INFINITY, 0, 0, ""},
};
enum { BOUND_MIN, BOUND_MAX, BOUND_START };

/* In the order of tt_constraint_kind up to the built-in tailoring, then
 * safety_factor. */
static const key_spec constraint_keys[] = {
    {"mass_max", KIND_NUMBER, 0, LOWER_POSITIVE, 0, INFINITY, 0, 0, "kg"},
    {"length_min", KIND_NUMBER, 0, LOWER_POSITIVE, 0, INFINITY, 0, 0, "m"},
    {"length_max", KIND_NUMBER, 0, LOWER_POSITIVE, 0, INFINITY, 0, 0, "m"},
    {"elongation_max", KIND_NUMBER, 0, LOWER_POSITIVE, 0, INFINITY, 0, 0, "m"},
    {"working_load", KIND_NUMBER, 0, LOWER_POSITIVE, 0, INFINITY, 0, 0, "N"},
    {"strength_ratio_min", KIND_NUMBER, 0, LOWER_AT_LEAST, 1, 100, 0, 1.1, ""},
    {"peak_force_max", KIND_NUMBER, 0, LOWER_POSITIVE, 0, INFINITY, 0, 0, "N"},
    {"energy_min", KIND_NUMBER, 0, LOWER_POSITIVE, 0, INFINITY, 0, 0, "J"},
    {"critical_velocity_min", KIND_NUMBER, 0, LOWER_POSITIVE, 0, INFINITY, 0, 0, "m/s"},
    {"safety_factor", KIND_NUMBER, 0, LOWER_AT_LEAST, 1, 100, 0, 1.0, ""},
};
enum { CON_SAFETY_FACTOR = TT_CON_TAILORING };

static const key_spec optimizer_keys[] = {
    {"algorithm", KIND_STRING, 0, LOWER_NONE, 0, 0, 0, 0, ""},
    {"local_algorithm", KIND_STRING, 0, LOWER_NONE, 0, 0, 0, 0, ""},
    {"max_evaluations", KIND_INTEGER, 0, LOWER_AT_LEAST, 10, 100000000, 0, 20000, ""},
    {"relative_tolerance", KIND_NUMBER, 0, LOWER_POSITIVE, 0, 0.1, 0, 1e-6, ""},
    {"seed", KIND_INTEGER, 0, LOWER_AT_LEAST, 0, 9007199254740992.0, 0, 1, ""},
    {"recheck_tolerance", KIND_NUMBER, 0, LOWER_POSITIVE, 0, 1, 0, 0.01, ""},
    {"feasibility_tolerance", KIND_NUMBER, 0, LOWER_AT_LEAST, 0, 1e-3, 0, 1e-9, ""},
};
enum { OPT_ALGORITHM, OPT_LOCAL, OPT_MAX_EVALUATIONS, OPT_TOLERANCE, OPT_SEED, OPT_RECHECK,
       OPT_FEASIBILITY };

#define MAX_KEYS 16

/* ---- walking context and errors ----------------------------------------- */

typedef struct {
  const char *path;
  yaml_document_t *doc;
  tt_diag *diag;
  tt_study *study;          /* the study sections go here */
} load_ctx;

static tt_mark node_mark(const yaml_node_t *node) {
  tt_mark mark = {node->start_mark.line + 1, node->start_mark.column + 1};
  return mark;
}

#if defined(__GNUC__)
__attribute__((format(printf, 4, 5)))
#endif
static tt_status fail_at(load_ctx *ctx, const yaml_node_t *node, tt_status code,
                         const char *format, ...) {
  if (ctx->diag->code != TT_OK) return ctx->diag->code;
  char message[TT_DIAG_MESSAGE_SIZE];
  va_list args;
  va_start(args, format);
  vsnprintf(message, sizeof message, format, args);
  va_end(args);
  tt_mark mark = node != NULL ? node_mark(node) : (tt_mark){0, 0};
  return tt_diag_set(ctx->diag, code, ctx->path, mark.line, mark.column, "%s",
                     message);
}

static const char *kind_name(const yaml_node_t *node) {
  switch (node->type) {
    case YAML_SCALAR_NODE: return "a scalar";
    case YAML_SEQUENCE_NODE: return "a sequence";
    case YAML_MAPPING_NODE: return "a mapping";
    default: return "an empty node";
  }
}

static const char *scalar_text(const yaml_node_t *node) {
  return (const char *)node->data.scalar.value;
}

/* "system.airborne_mass" from a prefix and a key; prefix may be "". */
static void join_key(char *out, size_t size, const char *prefix, const char *key) {
  if (prefix[0] == '\0') {
    snprintf(out, size, "%s", key);
  } else {
    snprintf(out, size, "%s.%s", prefix, key);
  }
}

static void list_keys(char *out, size_t size, const key_spec *specs, size_t count) {
  size_t used = 0;
  out[0] = '\0';
  for (size_t i = 0; i < count && used < size; ++i) {
    int written = snprintf(out + used, size - used, "%s%s", i ? ", " : "", specs[i].key);
    if (written < 0) break;
    used += (size_t)written;
  }
}

/* Matches the keys of a mapping node against a table: fills found[i] with
 * the value node of specs[i] (NULL when absent).  Unknown keys, duplicate
 * keys, non-scalar keys, missing required keys and values of the wrong
 * node kind are errors. */
static tt_status match_keys(load_ctx *ctx, const yaml_node_t *map, const char *prefix,
                            const key_spec *specs, size_t count, yaml_node_t **found,
                            yaml_node_t **found_keys) {
  for (size_t i = 0; i < count; ++i) {
    found[i] = NULL;
    if (found_keys) found_keys[i] = NULL;
  }
  char where[256];
  for (yaml_node_pair_t *pair = map->data.mapping.pairs.start;
       pair < map->data.mapping.pairs.top; ++pair) {
    yaml_node_t *key = yaml_document_get_node(ctx->doc, pair->key);
    yaml_node_t *value = yaml_document_get_node(ctx->doc, pair->value);
    if (key->type != YAML_SCALAR_NODE) {
      return fail_at(ctx, key, TT_ERR_SCHEMA, "keys must be plain names, found %s",
                     kind_name(key));
    }
    size_t index = count;
    for (size_t i = 0; i < count; ++i) {
      if (strcmp(scalar_text(key), specs[i].key) == 0) index = i;
    }
    if (index == count) {
      char allowed[512];
      list_keys(allowed, sizeof allowed, specs, count);
      return fail_at(ctx, key, TT_ERR_SCHEMA, "unknown key '%s'%s%s; allowed: %s",
                     scalar_text(key), prefix[0] ? " in " : "", prefix, allowed);
    }
    join_key(where, sizeof where, prefix, specs[index].key);
    if (found[index] != NULL) {
      tt_mark first = node_mark(found_keys ? found_keys[index] : found[index]);
      return fail_at(ctx, key, TT_ERR_SCHEMA,
                     "duplicate key '%s' (first given at line %zu); give each key once",
                     where, first.line);
    }
    found[index] = value;
    if (found_keys) found_keys[index] = key;
    const value_kind kind = specs[index].kind;
    if (kind == KIND_MAPPING && value->type != YAML_MAPPING_NODE) {
      return fail_at(ctx, value, TT_ERR_SCHEMA, "'%s' must be a mapping, found %s",
                     where, kind_name(value));
    }
    if (kind == KIND_SEQUENCE && value->type != YAML_SEQUENCE_NODE) {
      return fail_at(ctx, value, TT_ERR_SCHEMA, "'%s' must be a sequence [a, b], found %s",
                     where, kind_name(value));
    }
    if (kind != KIND_MAPPING && kind != KIND_SEQUENCE && value->type != YAML_SCALAR_NODE) {
      return fail_at(ctx, value, TT_ERR_SCHEMA, "'%s' must be %s, found %s", where,
                     kind == KIND_STRING ? "a string" : "a number", kind_name(value));
    }
  }
  for (size_t i = 0; i < count; ++i) {
    if (specs[i].required && found[i] == NULL) {
      join_key(where, sizeof where, prefix, specs[i].key);
      return fail_at(ctx, map, TT_ERR_SCHEMA, "missing required key '%s'", where);
    }
  }
  return TT_OK;
}

/* ---- scalars ------------------------------------------------------------ */

static int is_plain(const yaml_node_t *node) {
  return node->data.scalar.style == YAML_PLAIN_SCALAR_STYLE;
}

static int is_yaml_infinity(const char *text, int *sign) {
  *sign = 1;
  if (*text == '+' || *text == '-') {
    if (*text == '-') *sign = -1;
    ++text;
  }
  return strcmp(text, ".inf") == 0 || strcmp(text, ".Inf") == 0 ||
         strcmp(text, ".INF") == 0;
}

static int is_yaml_nan(const char *text) {
  return strcmp(text, ".nan") == 0 || strcmp(text, ".NaN") == 0 ||
         strcmp(text, ".NAN") == 0;
}

static void describe_bounds(char *out, size_t size, const key_spec *spec) {
  const char *unit = spec->unit;
  const char *space = unit[0] ? " " : "";
  char lower[64] = "";
  if (spec->lower == LOWER_POSITIVE) snprintf(lower, sizeof lower, "> %g%s%s", spec->min, space, unit);
  if (spec->lower == LOWER_AT_LEAST) snprintf(lower, sizeof lower, ">= %g%s%s", spec->min, space, unit);
  if (isinf(spec->max)) {
    snprintf(out, size, "a finite number%s%s%s", lower[0] ? " " : "", lower,
             spec->allow_infinity ? ", or .inf" : "");
  } else if (lower[0]) {
    snprintf(out, size, "%s and <= %g%s%s", lower, spec->max, space, unit);
  } else {
    snprintf(out, size, "<= %g%s%s", spec->max, space, unit);
  }
}

static tt_status check_bounds(load_ctx *ctx, const yaml_node_t *node, const char *where,
                              const key_spec *spec, double value) {
  int ok = 1;
  if (spec->lower == LOWER_POSITIVE && !(value > spec->min)) ok = 0;
  if (spec->lower == LOWER_AT_LEAST && !(value >= spec->min)) ok = 0;
  if (value > spec->max && !(isinf(value) && spec->allow_infinity)) ok = 0;
  if (!ok) {
    char allowed[160];
    describe_bounds(allowed, sizeof allowed, spec);
    return fail_at(ctx, node, TT_ERR_RANGE, "'%s' is %s: must be %s", where,
                   scalar_text(node), allowed);
  }
  return TT_OK;
}

/* A plain decimal number: [+-]digits[.digits][e[+-]digits], or .inf when
 * the spec allows it. */
static tt_status parse_number(load_ctx *ctx, const yaml_node_t *node, const char *where,
                              const key_spec *spec, double *out) {
  const char *text = scalar_text(node);
  char allowed[160];
  describe_bounds(allowed, sizeof allowed, spec);
  if (!is_plain(node)) {
    return fail_at(ctx, node, TT_ERR_RANGE,
                   "'%s' must be a number (%s), found the quoted string \"%s\"; remove the quotes",
                   where, allowed, text);
  }
  int sign;
  if (is_yaml_infinity(text, &sign) || is_yaml_nan(text)) {
    if (spec->allow_infinity && sign > 0 && !is_yaml_nan(text)) {
      *out = INFINITY;
      return TT_OK;
    }
    return fail_at(ctx, node, TT_ERR_RANGE, "'%s' is %s: must be %s", where, text, allowed);
  }
  int digits = 0;
  for (const char *p = text; *p; ++p) {
    if (*p >= '0' && *p <= '9') {
      digits = 1;
    } else if (strchr("+-.eE", *p) == NULL) {
      digits = -1;
      break;
    }
  }
  char *end = NULL;
  errno = 0;
  double value = digits > 0 ? strtod(text, &end) : 0.0;
  if (digits <= 0 || end == text || *end != '\0') {
    return fail_at(ctx, node, TT_ERR_RANGE, "'%s' must be a number (%s), found '%s'",
                   where, allowed, text);
  }
  if (errno == ERANGE || !isfinite(value)) {
    return fail_at(ctx, node, TT_ERR_RANGE,
                   "'%s' is %s, which a double cannot hold: must be %s", where, text,
                   allowed);
  }
  if (check_bounds(ctx, node, where, spec, value) != TT_OK) return ctx->diag->code;
  *out = value;
  return TT_OK;
}

static tt_status parse_integer(load_ctx *ctx, const yaml_node_t *node, const char *where,
                               const key_spec *spec, uint64_t *out) {
  const char *text = scalar_text(node);
  char allowed[160];
  describe_bounds(allowed, sizeof allowed, spec);
  const char *p = text;
  if (*p == '+') ++p;
  int ok = is_plain(node) && *p != '\0';
  for (const char *q = p; ok && *q; ++q) {
    if (*q < '0' || *q > '9') ok = 0;
  }
  if (!ok) {
    return fail_at(ctx, node, TT_ERR_RANGE, "'%s' must be a whole number (%s), found '%s'",
                   where, allowed, text);
  }
  errno = 0;
  unsigned long long value = strtoull(p, NULL, 10);
  if (errno == ERANGE || (double)value > spec->max ||
      (spec->lower == LOWER_AT_LEAST && (double)value < spec->min)) {
    return fail_at(ctx, node, TT_ERR_RANGE, "'%s' is %s: must be a whole number %s",
                   where, text, allowed);
  }
  *out = (uint64_t)value;
  return TT_OK;
}

/* Reads an optional number: the default when the node is absent. */
static tt_status read_number(load_ctx *ctx, yaml_node_t *node, const char *prefix,
                             const key_spec *spec, double *out) {
  if (node == NULL) {
    *out = spec->fallback;
    return TT_OK;
  }
  char where[256];
  join_key(where, sizeof where, prefix, spec->key);
  return parse_number(ctx, node, where, spec, out);
}

static tt_status copy_string(load_ctx *ctx, const yaml_node_t *node, char **out) {
  *out = strdup(scalar_text(node));
  if (*out == NULL) return fail_at(ctx, node, TT_ERR_NOMEM, "out of memory");
  return TT_OK;
}

/* ---- sections ----------------------------------------------------------- */

static tt_status load_name(load_ctx *ctx, yaml_node_t *node, tt_problem *problem) {
  const char *text = scalar_text(node);
  size_t length = strlen(text);
  int ok = length > 0 && length <= 100 && text[0] != '.' && text[0] != '-';
  for (const char *p = text; ok && *p; ++p) {
    const char c = *p;
    ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         c == '-' || c == '_' || c == '.';
  }
  if (!ok) {
    return fail_at(ctx, node, TT_ERR_RANGE,
                   "'name' is '%s': it names the folder results/<name>/, so it must be "
                   "1 to 100 letters, digits, '-', '_' or '.', not starting with '.' or '-'",
                   text);
  }
  return copy_string(ctx, node, &problem->name);
}

static tt_status load_materials(load_ctx *ctx, yaml_node_t *map, tt_problem *problem) {
  const size_t count = (size_t)(map->data.mapping.pairs.top - map->data.mapping.pairs.start);
  if (count == 0) return TT_OK;
  problem->materials = calloc(count, sizeof *problem->materials);
  if (problem->materials == NULL) return fail_at(ctx, map, TT_ERR_NOMEM, "out of memory");
  for (size_t i = 0; i < count; ++i) {
    yaml_node_pair_t *pair = &map->data.mapping.pairs.start[i];
    yaml_node_t *key = yaml_document_get_node(ctx->doc, pair->key);
    yaml_node_t *value = yaml_document_get_node(ctx->doc, pair->value);
    if (key->type != YAML_SCALAR_NODE || scalar_text(key)[0] == '\0') {
      return fail_at(ctx, key, TT_ERR_SCHEMA, "material names must be non-empty strings");
    }
    for (size_t j = 0; j < i; ++j) {
      if (strcmp(problem->materials[j].name, scalar_text(key)) == 0) {
        return fail_at(ctx, key, TT_ERR_SCHEMA,
                       "duplicate material '%s' (first given at line %zu); give each "
                       "material once",
                       scalar_text(key), problem->materials[j].mark.line);
      }
    }
    tt_material *material = &problem->materials[i];
    material->mark = node_mark(key);
    if (copy_string(ctx, key, &material->name) != TT_OK) return ctx->diag->code;
    problem->material_count = i + 1;
    char prefix[160];
    snprintf(prefix, sizeof prefix, "materials.%s", material->name);
    if (value->type != YAML_MAPPING_NODE) {
      return fail_at(ctx, value, TT_ERR_SCHEMA,
                     "'%s' must be a mapping {modulus, strength, density}, found %s",
                     prefix, kind_name(value));
    }
    yaml_node_t *found[MAX_KEYS];
    if (match_keys(ctx, value, prefix, material_keys, SPEC_COUNT(material_keys), found,
                   NULL) != TT_OK ||
        read_number(ctx, found[MAT_MODULUS], prefix, &material_keys[MAT_MODULUS],
                    &material->modulus_Pa) != TT_OK ||
        read_number(ctx, found[MAT_STRENGTH], prefix, &material_keys[MAT_STRENGTH],
                    &material->strength_Pa) != TT_OK ||
        read_number(ctx, found[MAT_DENSITY], prefix, &material_keys[MAT_DENSITY],
                    &material->density_kgpm3) != TT_OK) {
      return ctx->diag->code;
    }
  }
  return TT_OK;
}

static tt_status load_system(load_ctx *ctx, yaml_node_t *map, tt_problem *problem) {
  yaml_node_t *found[MAX_KEYS];
  tt_system *s = &problem->system;
  const char *prefix = "system";
  problem->system_mark = node_mark(map);
  if (match_keys(ctx, map, prefix, system_keys, SPEC_COUNT(system_keys), found, NULL) != TT_OK ||
      read_number(ctx, found[SYS_M], prefix, &system_keys[SYS_M], &s->airborne_mass_kg) != TT_OK ||
      read_number(ctx, found[SYS_MSTATION], prefix, &system_keys[SYS_MSTATION],
                  &s->station_mass_kg) != TT_OK ||
      read_number(ctx, found[SYS_F1], prefix, &system_keys[SYS_F1], &s->airborne_force_N) != TT_OK ||
      read_number(ctx, found[SYS_F2], prefix, &system_keys[SYS_F2], &s->station_force_N) != TT_OK ||
      read_number(ctx, found[SYS_U0], prefix, &system_keys[SYS_U0], &s->snap_velocity_mps) != TT_OK ||
      read_number(ctx, found[SYS_V0], prefix, &system_keys[SYS_V0],
                  &s->station_velocity_mps) != TT_OK) {
    return ctx->diag->code;
  }
  s->has_snap_velocity = found[SYS_U0] != NULL;
  return TT_OK;
}

static tt_status load_element(load_ctx *ctx, yaml_node_t *map, const char *prefix,
                              int is_connector, tt_problem *problem, tt_element *element,
                              tt_element_spec *spec) {
  yaml_node_t *found[MAX_KEYS];
  yaml_node_t *keys[MAX_KEYS];
  spec->present = 1;
  spec->material_index = -1;
  spec->mark = node_mark(map);
  if (match_keys(ctx, map, prefix, element_keys, SPEC_COUNT(element_keys), found, keys) != TT_OK) {
    return ctx->diag->code;
  }
  key_spec length_spec = element_keys[EL_LENGTH];
  if (is_connector) length_spec.lower = LOWER_AT_LEAST;
  if (read_number(ctx, found[EL_LENGTH], prefix, &length_spec, &element->length_m) != TT_OK) {
    return ctx->diag->code;
  }
  spec->length_mark = node_mark(found[EL_LENGTH]);

  const int by_material = found[EL_MATERIAL] != NULL || found[EL_AREA] != NULL;
  const int direct = found[EL_RIGIDITY] != NULL || found[EL_LOAD] != NULL ||
                     found[EL_DENSITY] != NULL;
  if (by_material && direct) {
    const int first_direct = found[EL_RIGIDITY] ? EL_RIGIDITY
                             : found[EL_LOAD]   ? EL_LOAD
                                                : EL_DENSITY;
    return fail_at(ctx, keys[first_direct], TT_ERR_SCHEMA,
                   "'%s' mixes the two element forms: give either material + area, or "
                   "axial_rigidity + breaking_load (+ linear_density), not both",
                   prefix);
  }
  if (by_material) {
    if (found[EL_MATERIAL] == NULL || found[EL_AREA] == NULL) {
      return fail_at(ctx, map, TT_ERR_SCHEMA, "'%s' gives %s without %s: a material element "
                     "needs both material and area [m^2]",
                     prefix, found[EL_AREA] ? "area" : "material",
                     found[EL_AREA] ? "material" : "area");
    }
    const char *name = scalar_text(found[EL_MATERIAL]);
    for (size_t i = 0; i < problem->material_count; ++i) {
      if (strcmp(problem->materials[i].name, name) == 0) spec->material_index = (int)i;
    }
    if (spec->material_index < 0) {
      char defined[512] = "none (add a 'materials:' section)";
      if (problem->material_count > 0) {
        size_t used = 0;
        for (size_t i = 0; i < problem->material_count && used < sizeof defined; ++i) {
          int w = snprintf(defined + used, sizeof defined - used, "%s%s", i ? ", " : "",
                           problem->materials[i].name);
          if (w < 0) break;
          used += (size_t)w;
        }
      }
      return fail_at(ctx, found[EL_MATERIAL], TT_ERR_SCHEMA,
                     "'%s.material' names unknown material '%s'; defined materials: %s",
                     prefix, name, defined);
    }
    if (read_number(ctx, found[EL_AREA], prefix, &element_keys[EL_AREA], &spec->area_m2) != TT_OK) {
      return ctx->diag->code;
    }
    const tt_material *m = &problem->materials[spec->material_index];
    element->axial_rigidity_N = m->modulus_Pa * spec->area_m2;
    element->breaking_load_N = m->strength_Pa * spec->area_m2;
    element->linear_density_kgpm = m->density_kgpm3 * spec->area_m2;
    if (!(isfinite(element->axial_rigidity_N) && isfinite(element->breaking_load_N) &&
          element->axial_rigidity_N > 0 && element->breaking_load_N > 0)) {
      return fail_at(ctx, found[EL_AREA], TT_ERR_RANGE,
                     "'%s.area' with material '%s' gives a rigidity or breaking load "
                     "that is not a finite positive number",
                     prefix, name);
    }
    return TT_OK;
  }
  if (found[EL_RIGIDITY] == NULL || found[EL_LOAD] == NULL) {
    return fail_at(ctx, map, TT_ERR_SCHEMA,
                   "'%s' must give either material + area [m^2], or axial_rigidity [N] + "
                   "breaking_load [N] (+ optional linear_density [kg/m])",
                   prefix);
  }
  if (read_number(ctx, found[EL_RIGIDITY], prefix, &element_keys[EL_RIGIDITY],
                  &element->axial_rigidity_N) != TT_OK ||
      read_number(ctx, found[EL_LOAD], prefix, &element_keys[EL_LOAD],
                  &element->breaking_load_N) != TT_OK ||
      read_number(ctx, found[EL_DENSITY], prefix, &element_keys[EL_DENSITY],
                  &element->linear_density_kgpm) != TT_OK) {
    return ctx->diag->code;
  }
  return TT_OK;
}

static tt_status load_scatter(load_ctx *ctx, yaml_node_t *map, tt_problem *problem) {
  yaml_node_t *found[MAX_KEYS];
  const char *prefix = "tether.scatter";
  uint64_t seed = 0;
  problem->scatter_mark = node_mark(map);
  if (match_keys(ctx, map, prefix, scatter_keys, SPEC_COUNT(scatter_keys), found, NULL) != TT_OK ||
      read_number(ctx, found[SC_MODULUS], prefix, &scatter_keys[SC_MODULUS],
                  &problem->scatter.weibull_modulus) != TT_OK ||
      parse_integer(ctx, found[SC_SEED], "tether.scatter.seed", &scatter_keys[SC_SEED], &seed) != TT_OK) {
    return ctx->diag->code;
  }
  problem->scatter.enabled = 1;
  problem->scatter.seed = seed;
  return TT_OK;
}

static tt_status check_tailoring(load_ctx *ctx, const tt_problem *problem) {
  const tt_chain *chain = &problem->chain;
  const double margin = tt_chain_tailoring_margin(chain, chain->primary.breaking_load_N);
  if (margin > 0) return TT_OK;
  const double stretch = chain->primary.breaking_load_N * chain->primary.length_m /
                         chain->primary.axial_rigidity_N;
  tt_mark mark = problem->secondary_spec.length_mark;
  return tt_diag_set(
      ctx->diag, TT_ERR_TAILORING, ctx->path, mark.line, mark.column,
      "not a tailored tether: the secondary's slack D = secondary.length - "
      "primary.length = %.6g m must exceed the primary's elongation at break "
      "Pp/kp = %.6g m, or the secondary takes load before its primary breaks "
      "(short by %.6g m); make tether.secondary.length greater than %.6g m, or "
      "use a stiffer or weaker primary",
      tt_chain_slack(chain), stretch, -margin, chain->primary.length_m + stretch);
}

static tt_status load_tether(load_ctx *ctx, yaml_node_t *map, tt_problem *problem) {
  yaml_node_t *found[MAX_KEYS];
  uint64_t cells = 0;
  problem->tether_mark = node_mark(map);
  if (match_keys(ctx, map, "tether", tether_keys, SPEC_COUNT(tether_keys), found, NULL) != TT_OK ||
      parse_integer(ctx, found[TET_CELLS], "tether.cells", &tether_keys[TET_CELLS], &cells) != TT_OK) {
    return ctx->diag->code;
  }
  problem->cells_mark = node_mark(found[TET_CELLS]);
  tt_chain *chain = &problem->chain;
  chain->cells = (size_t)cells;
  if (load_element(ctx, found[TET_PRIMARY], "tether.primary", 0, problem, &chain->primary,
                   &problem->primary_spec) != TT_OK ||
      load_element(ctx, found[TET_SECONDARY], "tether.secondary", 0, problem,
                   &chain->secondary, &problem->secondary_spec) != TT_OK) {
    return ctx->diag->code;
  }
  if (found[TET_CONNECTOR] != NULL) {
    if (load_element(ctx, found[TET_CONNECTOR], "tether.connector", 1, problem,
                     &chain->connector, &problem->connector_spec) != TT_OK) {
      return ctx->diag->code;
    }
    chain->has_connector = 1;
  }
  if (found[TET_SCATTER] != NULL && load_scatter(ctx, found[TET_SCATTER], problem) != TT_OK) {
    return ctx->diag->code;
  }
  if (check_tailoring(ctx, problem) != TT_OK) return ctx->diag->code;
  tt_diag local;
  tt_diag_init(&local);
  if (tt_chain_validate(chain, &local) != TT_OK) {
    return fail_at(ctx, map, local.code, "%s", local.message);
  }
  return TT_OK;
}

/* ---- the design section --------------------------------------------------- */

/* NLopt algorithms that take nonlinear inequality constraints without
 * derivatives, which is what the objective offers. */
static const char *const global_algorithms[] = {"GN_ISRES", "GN_ORIG_DIRECT", "GN_ORIG_DIRECT_L",
                                                "LN_COBYLA"};
static const char *const local_algorithms[] = {"LN_COBYLA", "none"};

static int in_list(const char *name, const char *const *list, size_t count) {
  for (size_t i = 0; i < count; ++i) {
    if (strcmp(name, list[i]) == 0) return 1;
  }
  return 0;
}

static tt_status check_algorithm(load_ctx *ctx, const yaml_node_t *node, const char *key,
                                 const char *const *list, size_t count, char *out, size_t size) {
  const char *name = scalar_text(node);
  if (!in_list(name, list, count)) {
    char allowed[256] = "";
    size_t used = 0;
    for (size_t i = 0; i < count; ++i) {
      int w = snprintf(allowed + used, sizeof allowed - used, "%s%s", i ? ", " : "", list[i]);
      if (w > 0) used += (size_t)w;
    }
    const int known = (int)nlopt_algorithm_from_string(name) >= 0;
    return fail_at(ctx, node, TT_ERR_SCHEMA,
                   "'design.optimizer.%s' is '%s', %s; algorithms that can take this problem's "
                   "inequality constraints without derivatives: %s",
                   key, name,
                   known ? "which cannot take nonlinear inequality constraints without "
                           "derivatives (the objective gives none)"
                         : "not an NLopt algorithm this tool offers",
                   allowed);
  }
  snprintf(out, size, "%s", name);
  return TT_OK;
}

/* The element a variable acts on, and whether it needs a material form
 * (area) or the direct form (load, rigidity). */
static tt_status check_variable_fits(load_ctx *ctx, const yaml_node_t *key, tt_var_kind kind,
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
    return fail_at(ctx, key, TT_ERR_SCHEMA,
                   "design variable '%s' needs a tether.connector; add one or drop the variable",
                   name);
  }
  if (wants_material && spec->material_index < 0) {
    return fail_at(ctx, key, TT_ERR_SCHEMA,
                   "design variable '%s' needs the element given by material + area; this one "
                   "is given by axial_rigidity + breaking_load: vary those instead",
                   name);
  }
  if (wants_direct && spec->material_index >= 0) {
    return fail_at(ctx, key, TT_ERR_SCHEMA,
                   "design variable '%s' needs the element given by axial_rigidity + "
                   "breaking_load; this one is given by material + area: vary its area instead",
                   name);
  }
  return TT_OK;
}

static tt_status load_variables(load_ctx *ctx, yaml_node_t *map, tt_problem *problem) {
  tt_design_spec *design = &ctx->study->design;
  const size_t count = (size_t)(map->data.mapping.pairs.top - map->data.mapping.pairs.start);
  if (count == 0) {
    return fail_at(ctx, map, TT_ERR_SCHEMA, "'design.variables' is empty: free at least one "
                   "variable (for example cells or primary.area)");
  }
  yaml_node_t *keys[TT_VAR_COUNT] = {0};
  for (size_t i = 0; i < count; ++i) {
    yaml_node_pair_t *pair = &map->data.mapping.pairs.start[i];
    yaml_node_t *key = yaml_document_get_node(ctx->doc, pair->key);
    yaml_node_t *value = yaml_document_get_node(ctx->doc, pair->value);
    if (key->type != YAML_SCALAR_NODE) {
      return fail_at(ctx, key, TT_ERR_SCHEMA, "variable names must be plain names");
    }
    const tt_var_kind kind = tt_var_from_name(scalar_text(key));
    if (kind == TT_VAR_COUNT) {
      char allowed[512] = "";
      size_t used = 0;
      for (int k = 0; k < TT_VAR_COUNT; ++k) {
        int w = snprintf(allowed + used, sizeof allowed - used, "%s%s", k ? ", " : "",
                         tt_var_name((tt_var_kind)k));
        if (w > 0) used += (size_t)w;
      }
      return fail_at(ctx, key, TT_ERR_SCHEMA, "unknown design variable '%s'; allowed: %s",
                     scalar_text(key), allowed);
    }
    if (keys[kind] != NULL) {
      return fail_at(ctx, key, TT_ERR_SCHEMA,
                     "duplicate design variable '%s' (first given at line %zu)",
                     scalar_text(key), node_mark(keys[kind]).line);
    }
    keys[kind] = key;
    if (check_variable_fits(ctx, key, kind, problem) != TT_OK) return ctx->diag->code;
    char prefix[160];
    snprintf(prefix, sizeof prefix, "design.variables.%s", tt_var_name(kind));
    if (value->type != YAML_MAPPING_NODE) {
      return fail_at(ctx, value, TT_ERR_SCHEMA, "'%s' must be a mapping {min, max, start}, found %s",
                     prefix, kind_name(value));
    }
    yaml_node_t *found[MAX_KEYS];
    if (match_keys(ctx, value, prefix, bound_keys, SPEC_COUNT(bound_keys), found, NULL) != TT_OK) {
      return ctx->diag->code;
    }
    /* the variable's own lower bound */
    key_spec bound = bound_keys[BOUND_MIN];
    bound.lower = kind == TT_VAR_CONNECTOR_LENGTH ? LOWER_AT_LEAST : LOWER_POSITIVE;
    bound.min = kind == TT_VAR_CELLS ? 1 : 0;
    if (kind == TT_VAR_CELLS) bound.lower = LOWER_AT_LEAST;
    bound.max = kind == TT_VAR_CELLS ? TT_CELLS_MAX : HUGE_VAL;
    bound.unit = tt_var_unit(kind);
    tt_variable *v = &design->variables[design->variable_count];
    v->kind = kind;
    bound.key = "min";
    if (read_number(ctx, found[BOUND_MIN], prefix, &bound, &v->min) != TT_OK) return ctx->diag->code;
    bound.key = "max";
    if (read_number(ctx, found[BOUND_MAX], prefix, &bound, &v->max) != TT_OK) return ctx->diag->code;
    if (kind == TT_VAR_CELLS && (v->min != floor(v->min) || v->max != floor(v->max))) {
      return fail_at(ctx, v->min != floor(v->min) ? found[BOUND_MIN] : found[BOUND_MAX],
                     TT_ERR_RANGE, "'%s' bounds must be whole numbers of cells", prefix);
    }
    if (v->min > v->max) {
      return fail_at(ctx, found[BOUND_MAX], TT_ERR_RANGE,
                     "'%s.max' is %s, below its min %s: give min <= max", prefix,
                     scalar_text(found[BOUND_MAX]), scalar_text(found[BOUND_MIN]));
    }
    if (found[BOUND_START] != NULL) {
      bound.key = "start";
      if (read_number(ctx, found[BOUND_START], prefix, &bound, &v->start) != TT_OK) {
        return ctx->diag->code;
      }
      if (v->start < v->min || v->start > v->max) {
        return fail_at(ctx, found[BOUND_START], TT_ERR_RANGE,
                       "'%s.start' is %s, outside its bounds [%s, %s]", prefix,
                       scalar_text(found[BOUND_START]), scalar_text(found[BOUND_MIN]),
                       scalar_text(found[BOUND_MAX]));
      }
      v->has_start = 1;
    }
    design->variable_count += 1;
  }
  if (keys[TT_VAR_SLACK_RATIO] != NULL && keys[TT_VAR_SECONDARY_LENGTH] != NULL) {
    const yaml_node_t *later = node_mark(keys[TT_VAR_SLACK_RATIO]).line >
                                       node_mark(keys[TT_VAR_SECONDARY_LENGTH]).line
                                   ? keys[TT_VAR_SLACK_RATIO]
                                   : keys[TT_VAR_SECONDARY_LENGTH];
    return fail_at(ctx, later, TT_ERR_SCHEMA,
                   "slack_ratio and secondary.length both set the secondary's length: free one "
                   "of them");
  }
  return TT_OK;
}

static tt_status load_design(load_ctx *ctx, yaml_node_t *map, tt_problem *problem) {
  tt_design_spec *design = &ctx->study->design;
  yaml_node_t *found[MAX_KEYS];
  ctx->study->design_mark = node_mark(map);
  design->present = 1;
  if (match_keys(ctx, map, "design", design_keys, SPEC_COUNT(design_keys), found, NULL) != TT_OK) {
    return ctx->diag->code;
  }
  const char *objective = scalar_text(found[DES_OBJECTIVE]);
  int matched = 0;
  for (int k = 0; k <= TT_OBJECTIVE_MASS; ++k) {
    if (strcmp(objective, tt_objective_name((tt_objective)k)) == 0) {
      design->objective = (tt_objective)k;
      matched = 1;
    }
  }
  if (!matched) {
    return fail_at(ctx, found[DES_OBJECTIVE], TT_ERR_SCHEMA,
                   "'design.objective' is '%s'; allowed: energy_to_failure (maximise), "
                   "critical_velocity (maximise), mass (minimise)",
                   objective);
  }
  if (load_variables(ctx, found[DES_VARIABLES], problem) != TT_OK) return ctx->diag->code;

  if (found[DES_CONSTRAINTS] != NULL) {
    yaml_node_t *c[MAX_KEYS];
    const char *prefix = "design.constraints";
    if (match_keys(ctx, found[DES_CONSTRAINTS], prefix, constraint_keys,
                   SPEC_COUNT(constraint_keys), c, NULL) != TT_OK) {
      return ctx->diag->code;
    }
    for (int k = 0; k < TT_CON_TAILORING; ++k) {
      if (c[k] == NULL) continue;
      if (read_number(ctx, c[k], prefix, &constraint_keys[k], &design->limit[k]) != TT_OK) {
        return ctx->diag->code;
      }
      design->enabled[k] = 1;
    }
    if (c[CON_SAFETY_FACTOR] != NULL) {
      if (c[TT_CON_WORKING_LOAD] == NULL) {
        return fail_at(ctx, c[CON_SAFETY_FACTOR], TT_ERR_SCHEMA,
                       "'design.constraints.safety_factor' needs a working_load to apply to");
      }
      if (read_number(ctx, c[CON_SAFETY_FACTOR], prefix, &constraint_keys[CON_SAFETY_FACTOR],
                      &design->safety_factor) != TT_OK) {
        return ctx->diag->code;
      }
    }
    if (design->enabled[TT_CON_WORKING_LOAD]) {
      design->working_load_N = design->limit[TT_CON_WORKING_LOAD];
      design->limit[TT_CON_WORKING_LOAD] = design->safety_factor * design->working_load_N;
    }
    if (design->enabled[TT_CON_LENGTH_MIN] && design->enabled[TT_CON_LENGTH_MAX] &&
        design->limit[TT_CON_LENGTH_MIN] > design->limit[TT_CON_LENGTH_MAX]) {
      return fail_at(ctx, c[TT_CON_LENGTH_MAX], TT_ERR_RANGE,
                     "'design.constraints.length_max' is below length_min: no length can meet both");
    }
  }
  design->objective_mark = node_mark(found[DES_OBJECTIVE]);
  if (found[DES_OPTIMIZER] != NULL) {
    yaml_node_t *o[MAX_KEYS];
    const char *prefix = "design.optimizer";
    uint64_t evaluations = design->max_evaluations, seed = design->seed;
    if (match_keys(ctx, found[DES_OPTIMIZER], prefix, optimizer_keys, SPEC_COUNT(optimizer_keys),
                   o, NULL) != TT_OK ||
        (o[OPT_ALGORITHM] != NULL &&
         check_algorithm(ctx, o[OPT_ALGORITHM], "algorithm", global_algorithms,
                         SPEC_COUNT(global_algorithms), design->algorithm,
                         sizeof design->algorithm) != TT_OK) ||
        (o[OPT_LOCAL] != NULL &&
         check_algorithm(ctx, o[OPT_LOCAL], "local_algorithm", local_algorithms,
                         SPEC_COUNT(local_algorithms), design->local_algorithm,
                         sizeof design->local_algorithm) != TT_OK) ||
        (o[OPT_MAX_EVALUATIONS] != NULL &&
         parse_integer(ctx, o[OPT_MAX_EVALUATIONS], "design.optimizer.max_evaluations",
                       &optimizer_keys[OPT_MAX_EVALUATIONS], &evaluations) != TT_OK) ||
        (o[OPT_TOLERANCE] != NULL &&
         read_number(ctx, o[OPT_TOLERANCE], prefix, &optimizer_keys[OPT_TOLERANCE],
                     &design->relative_tolerance) != TT_OK) ||
        (o[OPT_SEED] != NULL && parse_integer(ctx, o[OPT_SEED], "design.optimizer.seed",
                                              &optimizer_keys[OPT_SEED], &seed) != TT_OK) ||
        (o[OPT_RECHECK] != NULL &&
         read_number(ctx, o[OPT_RECHECK], prefix, &optimizer_keys[OPT_RECHECK],
                     &design->recheck_tolerance) != TT_OK) ||
        (o[OPT_FEASIBILITY] != NULL &&
         read_number(ctx, o[OPT_FEASIBILITY], prefix, &optimizer_keys[OPT_FEASIBILITY],
                     &design->feasibility_tolerance) != TT_OK)) {
      return ctx->diag->code;
    }
    design->max_evaluations = evaluations;
    design->seed = seed;
  }
  return TT_OK;
}

static tt_status load_pareto(load_ctx *ctx, yaml_node_t *map) {
  tt_pareto_spec *pareto = &ctx->study->pareto;
  yaml_node_t *found[MAX_KEYS];
  uint64_t points = 0;
  ctx->study->pareto_mark = node_mark(map);
  if (match_keys(ctx, map, "pareto", pareto_keys, SPEC_COUNT(pareto_keys), found, NULL) != TT_OK) {
    return ctx->diag->code;
  }
  if (!ctx->study->design.present) {
    return fail_at(ctx, map, TT_ERR_SCHEMA,
                   "a pareto: section needs a design: section (its variables, constraints and "
                   "optimizer settings are used at every point)");
  }
  const char *minimize = scalar_text(found[PAR_MINIMIZE]);
  int matched = 0;
  for (int k = TT_SWEEP_MASS; k <= TT_SWEEP_ELONGATION; ++k) {
    if (strcmp(minimize, tt_sweep_name((tt_sweep_quantity)k)) == 0) {
      pareto->minimize = (tt_sweep_quantity)k;
      matched = 1;
    }
  }
  if (!matched) {
    return fail_at(ctx, found[PAR_MINIMIZE], TT_ERR_SCHEMA,
                   "'pareto.minimize' is '%s'; allowed: mass, length, elongation_at_failure",
                   minimize);
  }
  const char *maximize = scalar_text(found[PAR_MAXIMIZE]);
  if (strcmp(maximize, "energy_to_failure") == 0) {
    pareto->maximize = TT_OBJECTIVE_ENERGY;
  } else if (strcmp(maximize, "critical_velocity") == 0) {
    pareto->maximize = TT_OBJECTIVE_CRITICAL_VELOCITY;
  } else {
    return fail_at(ctx, found[PAR_MAXIMIZE], TT_ERR_SCHEMA,
                   "'pareto.maximize' is '%s'; allowed: energy_to_failure, critical_velocity",
                   maximize);
  }
  if (parse_integer(ctx, found[PAR_POINTS], "pareto.points", &pareto_keys[PAR_POINTS], &points) != TT_OK) {
    return ctx->diag->code;
  }
  pareto->points = (size_t)points;
  yaml_node_t *range = found[PAR_RANGE];
  const size_t items = (size_t)(range->data.sequence.items.top - range->data.sequence.items.start);
  if (items != 2) {
    return fail_at(ctx, range, TT_ERR_RANGE,
                   "'pareto.range' has %zu items: give two, [low, high], in the unit of %s",
                   items, minimize);
  }
  key_spec bound = {"range", KIND_NUMBER, 1, LOWER_POSITIVE, 0, INFINITY, 0, 0, ""};
  double limits[2];
  for (size_t i = 0; i < 2; ++i) {
    yaml_node_t *item = yaml_document_get_node(ctx->doc, range->data.sequence.items.start[i]);
    if (item->type != YAML_SCALAR_NODE) {
      return fail_at(ctx, item, TT_ERR_SCHEMA, "'pareto.range' items must be numbers, found %s",
                     kind_name(item));
    }
    if (parse_number(ctx, item, "pareto.range", &bound, &limits[i]) != TT_OK) return ctx->diag->code;
  }
  if (!(limits[0] < limits[1])) {
    return fail_at(ctx, range, TT_ERR_RANGE,
                   "'pareto.range' is [%.17g, %.17g]: it must be increasing, low < high",
                   limits[0], limits[1]);
  }
  pareto->range_min = limits[0];
  pareto->range_max = limits[1];
  pareto->present = 1;
  return TT_OK;
}

static tt_status load_job(load_ctx *ctx, yaml_node_t *node) {
  const char *text = scalar_text(node);
  ctx->study->job_mark = node_mark(node);
  for (int k = TT_JOB_OPTIMIZE; k <= TT_JOB_REVIEW; ++k) {
    if (strcmp(text, tt_job_name((tt_job)k)) == 0) ctx->study->job = (tt_job)k;
  }
  if (ctx->study->job == TT_JOB_NONE) {
    return fail_at(ctx, node, TT_ERR_SCHEMA,
                   "'job' is '%s'; allowed: optimize, pareto, review, capacity, simulate, critical", text);
  }
  if (ctx->study->job == TT_JOB_PARETO && !ctx->study->pareto.present) {
    return fail_at(ctx, node, TT_ERR_SCHEMA,
                   "'job: pareto' needs a pareto: section (minimize, maximize, points, range)");
  }
  if (ctx->study->job == TT_JOB_OPTIMIZE && !ctx->study->design.present) {
    return fail_at(ctx, node, TT_ERR_SCHEMA,
                   "'job: optimize' needs a design: section (objective, variables, constraints)");
  }
  return TT_OK;
}

/* ---- the document ------------------------------------------------------- */

static tt_status load_document(load_ctx *ctx, tt_problem *problem) {
  yaml_node_t *root = yaml_document_get_root_node(ctx->doc);
  if (root == NULL) {
    return tt_diag_set(ctx->diag, TT_ERR_SCHEMA, ctx->path, 1, 1,
                       "the file is empty: a problem needs at least name, system and tether");
  }
  if (root->type != YAML_MAPPING_NODE) {
    return fail_at(ctx, root, TT_ERR_SCHEMA,
                   "a problem file must be a mapping of keys (name, system, tether, ...), "
                   "found %s",
                   kind_name(root));
  }
  yaml_node_t *found[MAX_KEYS];
  if (match_keys(ctx, root, "", top_keys, SPEC_COUNT(top_keys), found, NULL) != TT_OK ||
      load_name(ctx, found[TOP_NAME], problem) != TT_OK) {
    return ctx->diag->code;
  }
  if (found[TOP_DESCRIPTION] != NULL &&
      copy_string(ctx, found[TOP_DESCRIPTION], &problem->description) != TT_OK) {
    return ctx->diag->code;
  }
  if (found[TOP_MATERIALS] != NULL && load_materials(ctx, found[TOP_MATERIALS], problem) != TT_OK) {
    return ctx->diag->code;
  }
  if (load_system(ctx, found[TOP_SYSTEM], problem) != TT_OK ||
      load_tether(ctx, found[TOP_TETHER], problem) != TT_OK) {
    return ctx->diag->code;
  }
  if (found[TOP_DESIGN] != NULL && load_design(ctx, found[TOP_DESIGN], problem) != TT_OK) {
    return ctx->diag->code;
  }
  if (found[TOP_PARETO] != NULL && load_pareto(ctx, found[TOP_PARETO]) != TT_OK) {
    return ctx->diag->code;
  }
  /* A maximised objective needs a limit; the pareto sweep supplies one. */
  tt_design_spec *design = &ctx->study->design;
  if (design->present && !ctx->study->pareto.present && !tt_design_objective_bounded(design)) {
    const tt_mark m = design->objective_mark;
    return tt_diag_set(ctx->diag, TT_ERR_SCHEMA, ctx->path, m.line, m.column,
                       design->objective == TT_OBJECTIVE_MASS
                           ? "no constraint bounds the objective 'mass' from below: give "
                             "energy_min, critical_velocity_min, working_load or length_min"
                           : "no constraint bounds the objective '%s': give mass_max, "
                             "elongation_max, length_max or peak_force_max",
                       tt_objective_name(design->objective));
  }
  if (found[TOP_JOB] != NULL && load_job(ctx, found[TOP_JOB]) != TT_OK) {
    return ctx->diag->code;
  }
  return TT_OK;
}

static tt_status syntax_error(load_ctx *ctx, const yaml_parser_t *parser) {
  const yaml_mark_t *mark = &parser->problem_mark;
  if (parser->context != NULL) {
    return tt_diag_set(ctx->diag, TT_ERR_SYNTAX, ctx->path, mark->line + 1, mark->column + 1,
                       "malformed YAML: %s %s (line %zu)", parser->problem,
                       parser->context, parser->context_mark.line + 1);
  }
  return tt_diag_set(ctx->diag, TT_ERR_SYNTAX, ctx->path, mark->line + 1, mark->column + 1,
                     "malformed YAML: %s", parser->problem ? parser->problem : "unknown error");
}

/* Reads a whole file into a new NUL-terminated buffer. */
static tt_status read_file(const char *path, unsigned char **data, size_t *length, tt_diag *diag) {
  *data = NULL;
  *length = 0;
  FILE *file = fopen(path, "rb");
  if (file == NULL) {
    return tt_diag_set(diag, TT_ERR_IO, path, 0, 0, "cannot open the problem file: %s",
                       strerror(errno));
  }
  size_t capacity = 65536, used = 0;
  unsigned char *buffer = malloc(capacity + 1);
  while (buffer != NULL) {
    used += fread(buffer + used, 1, capacity - used, file);
    if (used < capacity) break;
    if (capacity >= ((size_t)1 << 30)) {
      free(buffer);
      fclose(file);
      return tt_diag_set(diag, TT_ERR_IO, path, 0, 0, "the problem file is larger than 1 GiB");
    }
    unsigned char *grown = realloc(buffer, 2 * capacity + 1);
    if (grown == NULL) {
      free(buffer);
      buffer = NULL;
      break;
    }
    buffer = grown;
    capacity *= 2;
  }
  const int failed = ferror(file);
  fclose(file);
  if (buffer == NULL) return tt_diag_set(diag, TT_ERR_NOMEM, path, 0, 0, "out of memory");
  if (failed) {
    free(buffer);
    return tt_diag_set(diag, TT_ERR_IO, path, 0, 0, "error reading the problem file");
  }
  buffer[used] = '\0';
  *data = buffer;
  *length = used;
  return TT_OK;
}

tt_status tt_problem_load(const char *path, tt_problem **out, tt_study *study, tt_diag *diag) {
  *out = NULL;
  tt_study loaded;
  tt_study_init(&loaded);
  unsigned char *data = NULL;
  size_t length = 0;
  tt_status read_status = read_file(path, &data, &length, diag);
  if (read_status != TT_OK) return read_status;
  tt_problem *problem = calloc(1, sizeof *problem);
  tt_diag local;
  tt_diag_init(&local);
  load_ctx ctx = {path, NULL, &local, &loaded};
  yaml_parser_t parser;
  yaml_document_t doc;
  int have_parser = 0, have_doc = 0;
  if (problem == NULL || (problem->path = strdup(path)) == NULL) {
    tt_diag_set(&local, TT_ERR_NOMEM, path, 0, 0, "out of memory");
  } else if (!yaml_parser_initialize(&parser)) {
    tt_diag_set(&local, TT_ERR_NOMEM, path, 0, 0, "out of memory starting the YAML parser");
  } else {
    have_parser = 1;
    tt_sha256_hex(data, length, problem->sha256);
    yaml_parser_set_input_string(&parser, data, length);
    if (!yaml_parser_load(&parser, &doc)) {
      syntax_error(&ctx, &parser);
    } else {
      have_doc = 1;
      ctx.doc = &doc;
      problem->primary_spec.material_index = -1;
      problem->secondary_spec.material_index = -1;
      problem->connector_spec.material_index = -1;
      problem->system.station_mass_kg = INFINITY;
      load_document(&ctx, problem);
      if (local.code == TT_OK) {
        /* A second document is not part of a problem. */
        yaml_document_t extra;
        if (!yaml_parser_load(&parser, &extra)) {
          syntax_error(&ctx, &parser);
        } else {
          yaml_node_t *extra_root = yaml_document_get_root_node(&extra);
          if (extra_root != NULL) {
            fail_at(&ctx, extra_root, TT_ERR_SCHEMA,
                    "a problem file holds one YAML document; remove the second ('---')");
          }
          yaml_document_delete(&extra);
        }
      }
    }
  }
  if (have_doc) yaml_document_delete(&doc);
  if (have_parser) yaml_parser_delete(&parser);
  free(data);
  if (local.code != TT_OK) {
    tt_problem_destroy(problem);
    if (diag != NULL && diag->code == TT_OK) *diag = local;
    return local.code;
  }
  *out = problem;
  if (study != NULL) *study = loaded;
  return TT_OK;
}
