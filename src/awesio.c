/* awesio.c: the awesIO system file of a problem, and a problem from one
 * (MODEL.md section 16 gives every field's mapping and its reason).
 *
 * Export: the conventional equivalents (tt_awesio_tether_of) into the
 * schema's own fields, and the problem file itself (problem_write.h,
 * parsed back and replayed node by node: lossless, yaml_out.h) under
 * components.tethers[0].TT_AWESIO_EXTENSION.  Import: that key read by
 * the problem loader itself (problem_load.h), so that its errors point
 * into the awesIO file; without it, the conventional tether written as a
 * problem file in memory and loaded the same way.  The awesIO part is
 * walked by hand: an awesIO file has many keys this tool does not read,
 * which a reader ignores (the awesIO conventions). */
#include "awesio.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "chain.h"
#include "numfmt.h"
#include "problem_load.h"
#include "problem_write.h"
#include "schema.h"
#include "system_cost.h"
#include "yaml_out.h"

static const double pi = 3.14159265358979323846;

/* The largest stage threshold of `chain` (identical cells), the first
 * time it is reached, and the elongation there. */
static void ultimate_of(const tt_chain *chain, double *force_N, double *elongation_m) {
  *force_N = -1.0;
  *elongation_m = 0.0;
  for (size_t b = 0; b <= chain->cells; ++b) {
    tt_stage stage;
    tt_chain_stage(chain, NULL, b, &stage);
    if (stage.threshold_N > *force_N) {
      *force_N = stage.threshold_N;
      *elongation_m = stage.slack_offset_m + stage.threshold_N * stage.compliance_mpN;
    }
    if (stage.ends_with != TT_BREAK_PRIMARY) break;
  }
}

tt_status tt_awesio_tether_of(const tt_problem *problem, tt_awesio_tether *out, tt_diag *diag) {
  const tt_chain *chain = &problem->chain;
  tt_tether_cost cost;
  tt_cost_of_chain(problem, chain, (double)chain->cells, &cost);
  if (!cost.has_diameter) {
    return tt_diag_set(diag, TT_ERR_SCHEMA, problem->path, problem->tether_mark.line,
                       problem->tether_mark.column,
                       "an awesIO tether needs a diameter, and this tool knows one only for a "
                       "primary and a secondary given by material and area (their fibre "
                       "areas, src/MODEL.md section 15): give tether.primary and "
                       "tether.secondary as {material, area, length}");
  }
  const double circle_m2 = pi * cost.diameter_m * cost.diameter_m / 4.0;
  tt_stage first;
  tt_chain_stage(chain, NULL, 0, &first);
  double ultimate_N, elongation_m;
  ultimate_of(chain, &ultimate_N, &elongation_m);
  out->length_m = cost.length_m;
  out->diameter_m = cost.diameter_m;
  out->density_kgpm3 = cost.mass_per_length_kgpm / circle_m2;
  out->max_tether_force_N = problem->system.airborne_force_N;
  out->youngs_modulus_Pa = first.stiffness_Npm * cost.length_m / circle_m2;
  out->breaking_strength_N = ultimate_N;
  out->min_breaking_strength_N = first.threshold_N;
  out->breaking_strain = elongation_m / cost.length_m;
  out->drag_coefficient = problem->kite.present ? problem->kite.tether_drag_coefficient
                                                : TT_TETHER_DRAG_COEFFICIENT_DEFAULT;
  return TT_OK;
}

/* ---- export ------------------------------------------------------------ */

/* The problem's own file (no study sections), parsed into `doc`. */
static tt_status problem_document(const tt_problem *problem, yaml_document_t *doc) {
  char *text = NULL;
  size_t size = 0;
  FILE *memory = open_memstream(&text, &size);
  if (memory == NULL) return TT_ERR_NOMEM;
  tt_tether_values values;
  tt_tether_values_of(problem, &values);
  tt_status status = tt_problem_write(memory, problem, NULL, NULL, &values, NULL, 0);
  if (fclose(memory) != 0 && status == TT_OK) status = TT_ERR_NOMEM;
  if (status == TT_OK) {
    yaml_parser_t parser;
    if (!yaml_parser_initialize(&parser)) {
      status = TT_ERR_NOMEM;
    } else {
      yaml_parser_set_input_string(&parser, (const unsigned char *)text, size);
      /* what the writer wrote always parses: a failure is memory */
      if (!yaml_parser_load(&parser, doc)) status = TT_ERR_NOMEM;
      yaml_parser_delete(&parser);
    }
  }
  free(text);
  return status;
}

/* A flow value given as YAML text (a constant of this file) under `key`. */
static void write_parsed(tt_yaml_out *y, const char *key, const char *text) {
  yaml_parser_t parser;
  yaml_document_t doc;
  if (!yaml_parser_initialize(&parser)) {
    y->failed = 1;
    return;
  }
  yaml_parser_set_input_string(&parser, (const unsigned char *)text, strlen(text));
  if (yaml_parser_load(&parser, &doc)) {
    tt_yaml_out_node(y, key, &doc, yaml_document_get_root_node(&doc));
    yaml_document_delete(&doc);
  } else {
    y->failed = 1;
  }
  yaml_parser_delete(&parser);
}

/* name, type, version and joints of a component. */
static void write_component(tt_yaml_out *y, const char *name, const char *type,
                            const char *joints) {
  tt_yaml_out_string(y, "name", name);
  tt_yaml_out_string(y, "type", type);
  tt_yaml_out_raw(y, "version", "1");
  if (joints != NULL) write_parsed(y, "joints", joints);
}

static void write_kite(tt_yaml_out *y, const tt_problem *problem) {
  const char *name = tt_system_airborne_name(&problem->system);
  tt_yaml_out_begin_block_list(y, "kites");
  tt_yaml_out_begin_block_item(y);
  write_component(y, name, "soft_kite_kcu", "{kcu_joint: {id: K1}}");
  tt_yaml_out_begin_map(y, "wing");
  write_component(y, name, "LEI_soft_kite", NULL);
  tt_yaml_out_begin_map(y, "structure");
  /* required by the schema: 0 when the problem has no system.kite */
  tt_yaml_out_double(y, "projected_surface_area", problem->kite.present ? problem->kite.area_m2 : 0);
  tt_yaml_out_double(y, "mass", problem->system.airborne_mass_kg);
  tt_yaml_out_end_map(y);
  tt_yaml_out_end_map(y);
  tt_yaml_out_end_map(y);
  tt_yaml_out_end_list(y);
}

static void write_tether(tt_yaml_out *y, const tt_problem *problem, const tt_awesio_tether *t,
                         yaml_document_t *design) {
  tt_yaml_out_begin_block_list(y, "tethers");
  tt_yaml_out_begin_block_item(y);
  write_component(y, problem->name, "non_conductive_tether",
                  "{upper_tether_joint: {id: T1}, lower_tether_joint: {id: T2}}");
  tt_yaml_out_begin_map(y, "aerodynamics");
  tt_yaml_out_double(y, "drag_coefficient", t->drag_coefficient);
  tt_yaml_out_end_map(y);
  tt_yaml_out_begin_map(y, "structure");
  tt_yaml_out_double(y, "length", t->length_m);
  tt_yaml_out_double(y, "diameter", t->diameter_m);
  tt_yaml_out_double(y, "density", t->density_kgpm3);
  tt_yaml_out_double(y, "max_tether_force", t->max_tether_force_N);
  tt_yaml_out_bool(y, "conductive", 0);
  tt_yaml_out_begin_map(y, "material");
  const tt_material *m = tt_problem_element_material(problem, &problem->primary_spec);
  tt_yaml_out_string(y, "type", m->name);
  tt_yaml_out_double(y, "youngs_modulus", t->youngs_modulus_Pa);
  tt_yaml_out_double(y, "breaking_strength", t->breaking_strength_N);
  tt_yaml_out_double(y, "min_breaking_strength", t->min_breaking_strength_N);
  tt_yaml_out_double(y, "breaking_strain", t->breaking_strain);
  tt_yaml_out_end_map(y);
  tt_yaml_out_end_map(y);
  tt_yaml_out_node(y, TT_AWESIO_EXTENSION, design, yaml_document_get_root_node(design));
  tt_yaml_out_end_map(y);
  tt_yaml_out_end_list(y);
}

static void write_station(tt_yaml_out *y, const tt_problem *problem) {
  tt_yaml_out_begin_map(y, "ground_station");
  write_component(y, "ground station", "pumping_ground_gen_station", "{drum_joint: {id: G1}}");
  tt_yaml_out_begin_map(y, "structure");
  /* a fixed anchor (.inf) as 0, the schema's examples' "not given" */
  const double mass = problem->system.station_mass_kg;
  tt_yaml_out_double(y, "mass", isinf(mass) ? 0 : mass);
  tt_yaml_out_end_map(y);
  tt_yaml_out_end_map(y);
}

tt_status tt_awesio_write(FILE *stream, const tt_problem *problem) {
  tt_awesio_tether t;
  if (tt_awesio_tether_of(problem, &t, NULL) != TT_OK) return TT_ERR_INVALID;
  yaml_document_t design;
  tt_status status = problem_document(problem, &design);
  if (status != TT_OK) return status;
  tt_yaml_out y;
  if (tt_yaml_out_start(&y, stream) != TT_OK) {
    yaml_document_delete(&design);
    return TT_ERR_NOMEM;
  }
  tt_yaml_out_begin_map(&y, "metadata");
  tt_yaml_out_string(&y, "name", problem->name);
  tt_yaml_out_string(&y, "description",
                     problem->description != NULL ? problem->description : problem->name);
  tt_yaml_out_string(&y, "note",
                     "Written by `tether awesio export`. The tether is tailored: its structure "
                     "holds the equivalent conventional properties, components.tethers[0]."
                     TT_AWESIO_EXTENSION " the whole problem as a tether problem file "
                     "(src/MODEL.md section 16 of the tether tool). The kite, wing and "
                     "ground-station types are placeholders; a projected_surface_area or a "
                     "ground-station mass of 0 means not given.");
  tt_yaml_out_string(&y, "awesIO_version", TT_AWESIO_VERSION);
  tt_yaml_out_string(&y, "schema", "system_schema.yml");
  tt_yaml_out_end_map(&y);
  tt_yaml_out_begin_map(&y, "assembly");
  write_parsed(&y, "connectivity matrix", "[[K1, T1], [T2, G1]]");
  tt_yaml_out_end_map(&y);
  tt_yaml_out_begin_map(&y, "components");
  write_kite(&y, problem);
  write_tether(&y, problem, &t, &design);
  write_station(&y, problem);
  tt_yaml_out_end_map(&y);
  status = tt_yaml_out_finish(&y);
  yaml_document_delete(&design);
  return status;
}

/* ---- import ------------------------------------------------------------ */

/* The value of `key` in mapping `map`, or NULL. */
static yaml_node_t *member(tt_schema *ctx, const yaml_node_t *map, const char *key) {
  for (yaml_node_pair_t *pair = map->data.mapping.pairs.start; pair < map->data.mapping.pairs.top;
       ++pair) {
    const yaml_node_t *k = yaml_document_get_node(ctx->doc, pair->key);
    if (k->type == YAML_SCALAR_NODE && strcmp(tt_schema_text(k), key) == 0) {
      return yaml_document_get_node(ctx->doc, pair->value);
    }
  }
  return NULL;
}

static const char *kind_word(yaml_node_type_t type) {
  return type == YAML_MAPPING_NODE ? "a mapping" : type == YAML_SEQUENCE_NODE ? "a list" : "a scalar";
}

/* The value of `key` of mapping `map` (`where` names the mapping), which
 * must be there (when `required`) and of node kind `type`; *out NULL when
 * it is optional and absent. */
static tt_status child(tt_schema *ctx, const yaml_node_t *map, const char *where, const char *key,
                       int required, yaml_node_type_t type, yaml_node_t **out) {
  *out = member(ctx, map, key);
  if (*out == NULL) {
    if (!required) return TT_OK;
    return tt_schema_fail(ctx, map, TT_ERR_SCHEMA,
                          "'%s%s%s' is missing: an awesIO system file (schema system_schema.yml) "
                          "needs it here for `tether awesio import` (src/MODEL.md section 16)",
                          where, where[0] ? "." : "", key);
  }
  if ((*out)->type != type) {
    return tt_schema_fail(ctx, *out, TT_ERR_SCHEMA, "'%s%s%s' must be %s, found %s", where,
                          where[0] ? "." : "", key, kind_word(type), tt_schema_kind_name(*out));
  }
  return TT_OK;
}

/* A number `key` of mapping `map`: finite, > 0 (`positive`) or >= 0;
 * *out unchanged when optional and absent (*given says which). */
static tt_status number(tt_schema *ctx, const yaml_node_t *map, const char *where, const char *key,
                        int required, int positive, const char *unit, double *out, int *given) {
  yaml_node_t *node;
  if (given != NULL) *given = 0;
  if (child(ctx, map, where, key, required, YAML_SCALAR_NODE, &node) != TT_OK) return ctx->diag->code;
  if (node == NULL) return TT_OK;
  char path[256];
  snprintf(path, sizeof path, "%s.%s", where, key);
  const tt_key_spec spec = {key, TT_KIND_NUMBER, required,
                            positive ? TT_LOWER_POSITIVE : TT_LOWER_AT_LEAST, 0, INFINITY, 0, 0,
                            unit, "", TT_NOT_STORED};
  if (tt_schema_number(ctx, node, path, &spec, out) != TT_OK) return ctx->diag->code;
  if (given != NULL) *given = 1;
  return TT_OK;
}

/* The one element of list `key` of `map`, a mapping. */
static tt_status only_item(tt_schema *ctx, const yaml_node_t *map, const char *key,
                           yaml_node_t **out) {
  yaml_node_t *list;
  if (child(ctx, map, "components", key, 1, YAML_SEQUENCE_NODE, &list) != TT_OK) {
    return ctx->diag->code;
  }
  const long count = (long)(list->data.sequence.items.top - list->data.sequence.items.start);
  if (count != 1) {
    return tt_schema_fail(ctx, list, TT_ERR_SCHEMA,
                          "'components.%s' holds %ld items: this tool models one kite on one "
                          "tether between two masses (src/MODEL.md section 1)",
                          key, count);
  }
  *out = yaml_document_get_node(ctx->doc, list->data.sequence.items.start[0]);
  if ((*out)->type != YAML_MAPPING_NODE) {
    return tt_schema_fail(ctx, *out, TT_ERR_SCHEMA, "'components.%s[0]' must be a mapping, found %s",
                          key, tt_schema_kind_name(*out));
  }
  return TT_OK;
}

/* What the conventional tether's problem is made of. */
typedef struct {
  char name[101], material[65];
  const char *description;
  double length_m, diameter_m, density_kgpm3, force_N, modulus_Pa, breaking_N;
  double airborne_mass_kg, station_mass_kg;
} conventional_input;

/* `text` as a name of letters, digits, '-', '_' (others as '-'), at most
 * size - 1 bytes, `fallback` when nothing is left. */
static void plain_name(char *out, size_t size, const char *text, const char *fallback) {
  size_t n = 0;
  for (const char *p = text; p != NULL && *p && n + 1 < size; ++p) {
    const char c = *p;
    const int ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                   c == '_';
    if (ok || (n > 0 && out[n - 1] != '-')) out[n++] = ok ? c : '-';
  }
  while (n > 0 && out[n - 1] == '-') --n;
  out[n] = '\0';
  if (n == 0) snprintf(out, size, "%s", fallback);
}

/* The airborne mass: the kite's wing, bridle and control system. */
static tt_status read_kite(tt_schema *ctx, const yaml_node_t *components, conventional_input *in) {
  yaml_node_t *kite, *wing, *structure;
  if (only_item(ctx, components, "kites", &kite) != TT_OK ||
      child(ctx, kite, "components.kites[0]", "wing", 1, YAML_MAPPING_NODE, &wing) != TT_OK ||
      child(ctx, wing, "components.kites[0].wing", "structure", 1, YAML_MAPPING_NODE,
            &structure) != TT_OK ||
      number(ctx, structure, "components.kites[0].wing.structure", "mass", 1, 0, "kg",
             &in->airborne_mass_kg, NULL) != TT_OK) {
    return ctx->diag->code;
  }
  const char *parts[] = {"bridle", "control_system"};
  for (size_t i = 0; i < 2; ++i) {
    yaml_node_t *part, *part_structure;
    char where[96];
    snprintf(where, sizeof where, "components.kites[0].%s", parts[i]);
    double mass = 0;
    if (child(ctx, kite, "components.kites[0]", parts[i], 0, YAML_MAPPING_NODE, &part) != TT_OK ||
        (part != NULL &&
         (child(ctx, part, where, "structure", 1, YAML_MAPPING_NODE, &part_structure) != TT_OK ||
          number(ctx, part_structure, strcat(where, ".structure"), "mass", 1, 0, "kg", &mass,
                 NULL) != TT_OK))) {
      return ctx->diag->code;
    }
    in->airborne_mass_kg += mass;
  }
  if (!(in->airborne_mass_kg > 0)) {
    return tt_schema_fail(ctx, structure, TT_ERR_RANGE,
                          "the kite's mass (wing, bridle and control system together) is 0: "
                          "the airborne mass must be > 0 kg");
  }
  return TT_OK;
}

/* The conventional tether's structure and material. */
static tt_status read_structure(tt_schema *ctx, const yaml_node_t *tether, conventional_input *in) {
  static const char where[] = "components.tethers[0].structure";
  yaml_node_t *structure, *material, *type;
  if (child(ctx, tether, "components.tethers[0]", "structure", 1, YAML_MAPPING_NODE, &structure) !=
          TT_OK ||
      number(ctx, structure, where, "length", 1, 1, "m", &in->length_m, NULL) != TT_OK ||
      number(ctx, structure, where, "diameter", 1, 1, "m", &in->diameter_m, NULL) != TT_OK ||
      number(ctx, structure, where, "density", 1, 1, "kg/m^3", &in->density_kgpm3, NULL) != TT_OK ||
      number(ctx, structure, where, "max_tether_force", 1, 0, "N", &in->force_N, NULL) != TT_OK ||
      child(ctx, structure, where, "material", 1, YAML_MAPPING_NODE, &material) != TT_OK ||
      number(ctx, material, "components.tethers[0].structure.material", "youngs_modulus", 1, 1, "Pa",
             &in->modulus_Pa, NULL) != TT_OK ||
      child(ctx, material, "components.tethers[0].structure.material", "type", 0, YAML_SCALAR_NODE,
            &type) != TT_OK) {
    return ctx->diag->code;
  }
  plain_name(in->material, sizeof in->material, type != NULL ? tt_schema_text(type) : NULL, "rope");
  /* the rope breaks at its guaranteed minimum, else at its breaking strength */
  int minimum = 0, typical = 0;
  if (number(ctx, material, "components.tethers[0].structure.material", "min_breaking_strength", 0,
             1, "N", &in->breaking_N, &minimum) != TT_OK ||
      (!minimum && number(ctx, material, "components.tethers[0].structure.material",
                          "breaking_strength", 0, 1, "N", &in->breaking_N, &typical) != TT_OK)) {
    return ctx->diag->code;
  }
  if (!minimum && !typical) {
    return tt_schema_fail(ctx, material, TT_ERR_SCHEMA,
                          "'components.tethers[0].structure.material' gives neither "
                          "min_breaking_strength nor breaking_strength: the tether's breaking "
                          "load is needed (src/MODEL.md section 16)");
  }
  return TT_OK;
}

/* The conventional tether as a problem file (MODEL.md section 16): one
 * cell, the rope's fibres as the primary, a token secondary of twice the
 * primary's stretch at break in slack. */
static tt_status conventional_text(const conventional_input *in, char **text, size_t *size) {
  FILE *memory = open_memstream(text, size);
  if (memory == NULL) return TT_ERR_NOMEM;
  const double phi = TT_PACKING_FACTOR_DEFAULT;
  const double circle_m2 = pi * in->diameter_m * in->diameter_m / 4.0;
  const double fibre_m2 = phi * circle_m2;
  const double strain = in->breaking_N / (in->modulus_Pa * circle_m2);
  tt_yaml_out y;
  tt_yaml_out_start(&y, memory);
  tt_yaml_out_string(&y, "name", in->name);
  if (in->description != NULL) tt_yaml_out_string(&y, "description", in->description);
  tt_yaml_out_begin_map(&y, "materials");
  tt_yaml_out_begin_map(&y, in->material);
  tt_yaml_out_double(&y, "modulus", in->modulus_Pa / phi);
  tt_yaml_out_double(&y, "strength", in->breaking_N / fibre_m2);
  tt_yaml_out_double(&y, "density", in->density_kgpm3 / phi);
  tt_yaml_out_end_map(&y);
  tt_yaml_out_end_map(&y);
  tt_yaml_out_begin_map(&y, "system");
  tt_yaml_out_double(&y, "airborne_mass", in->airborne_mass_kg);
  tt_yaml_out_string(&y, "airborne_name", "kite");
  tt_yaml_out_double(&y, "station_mass", in->station_mass_kg);
  tt_yaml_out_double(&y, "airborne_force", in->force_N);
  tt_yaml_out_double(&y, "station_force", 0);
  tt_yaml_out_end_map(&y);
  tt_yaml_out_begin_map(&y, "tether");
  tt_yaml_out_uint(&y, "cells", 1);
  tt_yaml_out_begin_map(&y, "primary");
  tt_yaml_out_string(&y, "material", in->material);
  tt_yaml_out_double(&y, "area", fibre_m2);
  tt_yaml_out_double(&y, "length", in->length_m);
  tt_yaml_out_end_map(&y);
  tt_yaml_out_begin_map(&y, "secondary");
  tt_yaml_out_string(&y, "material", in->material);
  tt_yaml_out_double(&y, "area", TT_AWESIO_TOKEN_SECONDARY * fibre_m2);
  tt_yaml_out_double(&y, "length", in->length_m * (1.0 + 2.0 * strain));
  tt_yaml_out_end_map(&y);
  tt_yaml_out_end_map(&y);
  tt_status status = tt_yaml_out_finish(&y);
  if (fclose(memory) != 0 && status == TT_OK) status = TT_ERR_NOMEM;
  return status;
}

/* Loads the conventional tether's problem text; its errors (numbers
 * valid on their own that make no valid problem together) at `at`. */
static tt_status load_conventional(tt_schema *ctx, const yaml_node_t *at,
                                   const conventional_input *in, tt_problem **out) {
  char *text = NULL;
  size_t size = 0;
  tt_status status = conventional_text(in, &text, &size);
  yaml_parser_t parser;
  yaml_document_t doc;
  if (status == TT_OK && !yaml_parser_initialize(&parser)) status = TT_ERR_NOMEM;
  if (status != TT_OK) {
    free(text);
    return tt_schema_fail(ctx, at, status, "out of memory building the problem");
  }
  yaml_parser_set_input_string(&parser, (const unsigned char *)text, size);
  if (!yaml_parser_load(&parser, &doc)) {
    status = tt_schema_fail(ctx, at, TT_ERR_NOMEM, "out of memory building the problem");
  } else {
    tt_diag inner;
    tt_diag_init(&inner);
    tt_schema built = {ctx->path, &doc, &inner};
    status = tt_problem_load_node(&built, yaml_document_get_root_node(&doc), out);
    if (status != TT_OK) {
      tt_schema_fail(ctx, at, status,
                     "this conventional tether makes no valid tether problem (src/MODEL.md "
                     "section 16): %s",
                     inner.message);
    }
    yaml_document_delete(&doc);
  }
  yaml_parser_delete(&parser);
  free(text);
  return status;
}

/* The conventional tether of the file into a one-cell problem. */
static tt_status read_conventional(tt_schema *ctx, const yaml_node_t *metadata, const yaml_node_t *components,
                                   const yaml_node_t *tether, tt_problem **out) {
  conventional_input in = {.station_mass_kg = 0};
  yaml_node_t *station, *structure = NULL, *name, *description;
  if (child(ctx, metadata, "metadata", "name", 0, YAML_SCALAR_NODE, &name) != TT_OK ||
      child(ctx, metadata, "metadata", "description", 0, YAML_SCALAR_NODE, &description) != TT_OK ||
      read_structure(ctx, tether, &in) != TT_OK || read_kite(ctx, components, &in) != TT_OK ||
      child(ctx, components, "components", "ground_station", 1, YAML_MAPPING_NODE, &station) !=
          TT_OK ||
      child(ctx, station, "components.ground_station", "structure", 0, YAML_MAPPING_NODE,
            &structure) != TT_OK ||
      (structure != NULL && number(ctx, structure, "components.ground_station.structure", "mass", 0,
                                   0, "kg", &in.station_mass_kg, NULL) != TT_OK)) {
    return ctx->diag->code;
  }
  /* 0 (the schema's examples' "not given") is a fixed anchor */
  if (in.station_mass_kg == 0) in.station_mass_kg = INFINITY;
  plain_name(in.name, sizeof in.name, name != NULL ? tt_schema_text(name) : NULL, "awesio");
  in.description = description != NULL ? tt_schema_text(description) : NULL;
  return load_conventional(ctx, member(ctx, tether, "structure"), &in, out);
}

/* The tether of a parsed awesIO system file, and whether it has the
 * extension (*extension, NULL without). */
static tt_status find_tether(tt_schema *ctx, yaml_node_t *root, yaml_node_t **metadata,
                             yaml_node_t **components, yaml_node_t **tether,
                             yaml_node_t **extension) {
  if (root == NULL) {
    return tt_diag_set(ctx->diag, TT_ERR_SCHEMA, ctx->path, 1, 1,
                       "the file is empty: an awesIO system file has metadata, assembly and "
                       "components");
  }
  if (root->type != YAML_MAPPING_NODE) {
    return tt_schema_fail(ctx, root, TT_ERR_SCHEMA,
                          "an awesIO system file is a mapping (metadata, assembly, components), "
                          "found %s", tt_schema_kind_name(root));
  }
  yaml_node_t *schema, *type, *old;
  if (child(ctx, root, "", "metadata", 1, YAML_MAPPING_NODE, metadata) != TT_OK ||
      child(ctx, *metadata, "metadata", "schema", 1, YAML_SCALAR_NODE, &schema) != TT_OK) {
    return ctx->diag->code;
  }
  if (strcmp(tt_schema_text(schema), "system_schema.yml") != 0) {
    return tt_schema_fail(ctx, schema, TT_ERR_SCHEMA,
                          "'metadata.schema' is '%s': `tether awesio import` reads an awesIO "
                          "system file (system_schema.yml)", tt_schema_text(schema));
  }
  if (child(ctx, root, "", "components", 1, YAML_MAPPING_NODE, components) != TT_OK) {
    return ctx->diag->code;
  }
  if ((old = member(ctx, *components, "tether")) != NULL && member(ctx, *components, "tethers") == NULL) {
    return tt_schema_fail(ctx, old, TT_ERR_SCHEMA,
                          "'components.tether' is the older awesIO shape: the schema this tool "
                          "reads (tests/data/awesio/) lists tethers under components.tethers, "
                          "a list, and kites under components.kites");
  }
  if (only_item(ctx, *components, "tethers", tether) != TT_OK ||
      child(ctx, *tether, "components.tethers[0]", "type", 1, YAML_SCALAR_NODE, &type) != TT_OK) {
    return ctx->diag->code;
  }
  if (strcmp(tt_schema_text(type), "non_conductive_tether") != 0 &&
      strcmp(tt_schema_text(type), "conductive_tether") != 0) {
    return tt_schema_fail(ctx, type, TT_ERR_SCHEMA,
                          "'components.tethers[0].type' is '%s'; allowed: non_conductive_tether, "
                          "conductive_tether", tt_schema_text(type));
  }
  return child(ctx, *tether, "components.tethers[0]", TT_AWESIO_EXTENSION, 0, YAML_MAPPING_NODE,
               extension);
}

/* The problem of parsed document ctx->doc. */
static tt_status read_document(tt_schema *ctx, tt_problem **out, int *exact) {
  yaml_node_t *root = yaml_document_get_root_node(ctx->doc);
  yaml_node_t *metadata, *components, *tether, *extension;
  if (find_tether(ctx, root, &metadata, &components, &tether, &extension) != TT_OK) {
    return ctx->diag->code;
  }
  *exact = extension != NULL;
  if (extension != NULL) return tt_problem_load_node(ctx, extension, out);
  return read_conventional(ctx, metadata, components, tether, out);
}

tt_status tt_awesio_read(const char *path, tt_problem **out, int *exact, tt_diag *diag) {
  *out = NULL;
  *exact = 0;
  /* said as the awesIO file it is, not as the problem file the reader names */
  FILE *probe = fopen(path, "rb");
  if (probe == NULL) {
    return tt_diag_set(diag, TT_ERR_IO, path, 0, 0, "cannot open the awesIO file: %s",
                       strerror(errno));
  }
  fclose(probe);
  unsigned char *data = NULL;
  size_t length = 0;
  tt_status status = tt_schema_read_file(path, &data, &length, diag);
  if (status != TT_OK) return status;
  tt_schema ctx = {path, NULL, diag};
  yaml_parser_t parser;
  yaml_document_t doc;
  if (!yaml_parser_initialize(&parser)) {
    free(data);
    return tt_diag_set(diag, TT_ERR_NOMEM, path, 0, 0, "out of memory starting the YAML parser");
  }
  yaml_parser_set_input_string(&parser, data, length);
  if (tt_schema_check_depth(&ctx, data, length) != TT_OK) {
    status = diag->code;
  } else if (!yaml_parser_load(&parser, &doc)) {
    status = tt_schema_syntax_error(&ctx, &parser);
  } else {
    ctx.doc = &doc;
    status = read_document(&ctx, out, exact);
    yaml_document_delete(&doc);
  }
  yaml_parser_delete(&parser);
  free(data);
  return status;
}
