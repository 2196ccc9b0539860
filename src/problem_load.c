/* problem_load.c: strict, table-driven loading of a problem file (libyaml).
 *
 * The file is parsed into a libyaml document, whose nodes keep their marks,
 * and walked against key tables (schema.h): the physical problem's
 * sections here (name, materials, system, tether with its elements and
 * scatter), the study's in study_load.c.  Unknown keys, duplicate keys,
 * wrong node kinds, missing required keys, numbers that are not plain
 * finite decimals or lie out of range, unknown materials and designs that
 * break the tailoring condition are all errors at the offending node.
 * Loading is all or nothing. */
#include "problem.h"
#include "snap.h"

#include <assert.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "model.h"
#include "path.h"
#include "problem_load.h"
#include "schema.h"
#include "study.h"
#include "study_load.h"
#include "system_cost.h"

/* ---- key tables ------------------------------------------------------- */

/* The retardation time's meaning, on a material and on an element given
 * directly. */
#define TAU_HELP                                                                              \
  "Kelvin-Voigt retardation time tau of the material damping, read by the lumped model "     \
  "only (a segment's dashpot tau EA / l, acting while it is taut; src/MODEL.md section 13); " \
  "0: undamped, the worst case."

/* Built bottom up: a mapping row names the table its value is walked by. */

#define MATERIAL_KEYS(X)                                                                    \
  X(MAT_MODULUS, "modulus", TT_KIND_NUMBER, 1, TT_LOWER_POSITIVE, 0, INFINITY, 0, 0, "Pa", \
    "Young's modulus E", TT_STORED(TT_STORE_DOUBLE, tt_material, modulus_Pa))              \
  X(MAT_STRENGTH, "strength", TT_KIND_NUMBER, 1, TT_LOWER_POSITIVE, 0, INFINITY, 0, 0, "Pa", \
    "tensile strength su", TT_STORED(TT_STORE_DOUBLE, tt_material, strength_Pa))           \
  X(MAT_DENSITY, "density", TT_KIND_NUMBER, 1, TT_LOWER_POSITIVE, 0, INFINITY, 0, 0,        \
    "kg/m^3", "density rho", TT_STORED(TT_STORE_DOUBLE, tt_material, density_kgpm3))        \
  X(MAT_TAU, "retardation_time", TT_KIND_NUMBER, 0, TT_LOWER_AT_LEAST, 0, 1, 0, 0, "s",        \
    TAU_HELP " With `retardation_time_band` and without this key: the band's low end (the "  \
    "conservative side).",                                                                   \
    TT_STORED(TT_STORE_DOUBLE, tt_material, retardation_time_s),                             \
    .write = TT_WRITE_UNLESS_DEFAULT, .default_text = "0 (undamped), or the band's low end")  \
  X(MAT_TAU_BAND, "retardation_time_band", TT_KIND_SEQUENCE, 0, TT_LOWER_NONE, 0, 0, 0, 0,    \
    "s",                                                                                     \
    "[low, high]: the literature's band of the retardation time, 0 <= low <= high <= 1 s; "  \
    "`retardation_time` must lie in it",                                                     \
    TT_NOT_STORED)                                                                           \
  X(MAT_DYNAMIC, "dynamic_modulus", TT_KIND_NUMBER, 0, TT_LOWER_POSITIVE, 0, INFINITY, 0, 0,   \
    "Pa",                                                                                    \
    "the dynamic (high-rate) Young's modulus; the lumped model's springs take it x area "    \
    "(the massless models and the capacity keep `modulus`)",                                  \
    TT_STORED(TT_STORE_DOUBLE, tt_material, dynamic_modulus_Pa),                             \
    .write = TT_WRITE_UNLESS_DEFAULT, .default_text = "none: `modulus`")
enum { MATERIAL_KEYS(TT_KEY_ID) };
static const tt_key_spec material_keys[] = {MATERIAL_KEYS(TT_KEY_ROW)};
const tt_key_table tt_material_keys = {
    "materials.<name>",
    "A named material; an element given by `material` + `area` takes EA = E A, breaking load "
    "su A and linear density rho A, and the material's damping (`retardation_time`) and "
    "dynamic axial rigidity (`dynamic_modulus` A).",
    material_keys, TT_KEY_COUNT(material_keys), 1};

/* system.airborne_name: a name for prose, Markdown and SVG (system.h). */
static tt_status check_airborne_name(tt_schema *ctx, const yaml_node_t *node, const char *where,
                                     const tt_key_spec *row, void *field) {
  const char *text = tt_schema_text(node);
  const size_t length = strlen(text);
  int clean = length > 0 && length < row->text_size && text[0] != ' ' && text[length - 1] != ' ';
  for (const char *p = text; clean && *p; ++p) {
    clean = (unsigned char)*p >= 0x20 && *p != 0x7f && strchr("<>&|\"\\", *p) == NULL;
  }
  if (!clean) {
    return tt_schema_fail(ctx, node, TT_ERR_RANGE,
                          "'%s' must be 1 to %zu bytes without control characters, leading or "
                          "trailing spaces or any of < > & | \" \\ (it is printed in messages, "
                          "Markdown and SVG): for example kite, aircraft, drone",
                          where, row->text_size - 1);
  }
  memcpy(field, text, length + 1);
  return TT_OK;
}

#define KITE_KEYS(X)                                                                          \
  X(KITE_AREA, "area", TT_KIND_NUMBER, 1, TT_LOWER_POSITIVE, 0, INFINITY, 0, 0, "m^2",          \
    "S: the kite's projected area, the reference area of its coefficients",                  \
    TT_STORED(TT_STORE_DOUBLE, tt_kite, area_m2))                                            \
  X(KITE_CL, "lift_coefficient", TT_KIND_NUMBER, 1, TT_LOWER_POSITIVE, 0, 10, 0, 0, "",         \
    "C_L: the kite's lift coefficient in crosswind flight", TT_STORED(TT_STORE_DOUBLE, tt_kite, \
                                                                   lift_coefficient))        \
  X(KITE_CD, "drag_coefficient", TT_KIND_NUMBER, 1, TT_LOWER_POSITIVE, 0, 10, 0, 0, "",         \
    "C_D,k: the kite's own drag coefficient (with its bridle and control unit, without the "  \
    "tether)",                                                                               \
    TT_STORED(TT_STORE_DOUBLE, tt_kite, drag_coefficient))                                   \
  X(KITE_CD_TETHER, "tether_drag_coefficient", TT_KIND_NUMBER, 0, TT_LOWER_POSITIVE, 0, 10, 0,  \
    TT_TETHER_DRAG_COEFFICIENT_DEFAULT, "",                                                  \
    "Cd_cyl: the drag coefficient of the tether in cross flow, on its diameter (1.0-1.2 for " \
    "a rope; the default is AWE-Power's value for pumping systems)",                         \
    TT_STORED(TT_STORE_DOUBLE, tt_kite, tether_drag_coefficient),                            \
    .write = TT_WRITE_UNLESS_DEFAULT)
enum { KITE_KEYS(TT_KEY_ID) };
static const tt_key_spec kite_keys[] = {KITE_KEYS(TT_KEY_ROW)};
const tt_key_table tt_kite_keys = {
    "system.kite",
    "Optional: the kite's aerodynamics, for what the tether's drag costs it in crosswind "
    "flight (the Loyd model, src/MODEL.md section 15): the tether adds 1/4 Cd_cyl d L / S to "
    "the kite's drag coefficient; `tether capacity` and every review then give its "
    "`power_loss`, and a design section may limit it (power_loss_max) or minimize it.",
    kite_keys, TT_KEY_COUNT(kite_keys), 0};

#define SYSTEM_KEYS(X)                                                                        \
  X(SYS_M, "airborne_mass", TT_KIND_NUMBER, 1, TT_LOWER_POSITIVE, 0, INFINITY, 0, 0, "kg",    \
    "m: the airborne mass (kite, aircraft)", TT_STORED(TT_STORE_DOUBLE, tt_system,           \
                                                       airborne_mass_kg))                    \
  X(SYS_NAME, "airborne_name", TT_KIND_STRING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "",                \
    "what the airborne mass is (\"kite\", \"aircraft\", \"drone\"): messages and reports "      \
    "name it so; 1 to 63 bytes, no control characters, no < > & | \" or \\",                   \
    TT_STORED(TT_STORE_TEXT, tt_system, airborne_name), .text_size = TT_AIRBORNE_NAME_SIZE,  \
    .write = TT_WRITE_UNLESS_DEFAULT, .default_text = TT_AIRBORNE_NAME_DEFAULT,              \
    .check = check_airborne_name)                                                            \
  X(SYS_MSTATION, "station_mass", TT_KIND_NUMBER, 1, TT_LOWER_POSITIVE, 0, INFINITY, 1, 0,    \
    "kg", "M: the station mass; .inf for a fixed anchor",                                    \
    TT_STORED(TT_STORE_DOUBLE, tt_system, station_mass_kg))                                  \
  X(SYS_F1, "airborne_force", TT_KIND_NUMBER, 0, TT_LOWER_AT_LEAST, 0, INFINITY, 0, 0, "N",   \
    "F1: steady traction on m, away from the station",                                       \
    TT_STORED(TT_STORE_DOUBLE, tt_system, airborne_force_N))                                 \
  X(SYS_F2, "station_force", TT_KIND_NUMBER, 0, TT_LOWER_AT_LEAST, 0, INFINITY, 0, 0, "N",    \
    "F2: steady brake on M, away from m", TT_STORED(TT_STORE_DOUBLE, tt_system,             \
                                                    station_force_N))                        \
  X(SYS_U0, "snap_velocity", TT_KIND_NUMBER, 0, TT_LOWER_POSITIVE, 0, INFINITY, 0, 0, "m/s",  \
    "u0: the snap velocity of m relative to M, with the tether just taut; needed by "        \
    "`simulate` (or its --velocity)",                                                        \
    TT_STORED(TT_STORE_DOUBLE, tt_system, snap_velocity_mps),                                \
    TT_GIVEN(tt_system, has_snap_velocity))                                                  \
  X(SYS_V0, "station_velocity", TT_KIND_NUMBER, 0, TT_LOWER_NONE, 0, INFINITY, 0, 0, "m/s",   \
    "V0: the station's velocity at the start",                                               \
    TT_STORED(TT_STORE_DOUBLE, tt_system, station_velocity_mps))                             \
  X(SYS_RISE, "force_rise_time", TT_KIND_NUMBER, 0, TT_LOWER_AT_LEAST, 0, INFINITY, 0, 0, "s", \
    "the steady forces rise linearly from 0 over this time; 0: a step at t = 0.  Only the "  \
    "lumped model ramps the forces: the massless models (exact, approx) take the step.  "    \
    "Load cases take the system's",                                                          \
    TT_STORED(TT_STORE_DOUBLE, tt_system, force_rise_time_s),                                \
    .write = TT_WRITE_UNLESS_DEFAULT)                                                        \
  X(SYS_KITE, "kite", TT_KIND_MAPPING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "",                      \
    "the kite's aerodynamics, for the tether's drag and power loss", .table = &tt_kite_keys)
enum { SYSTEM_KEYS(TT_KEY_ID) };
static const tt_key_spec system_keys[] = {SYSTEM_KEYS(TT_KEY_ROW)};
const tt_key_table tt_system_keys = {
    "system", "Required: the two masses, the steady forces and the snap (src/MODEL.md section 1).",
    system_keys, TT_KEY_COUNT(system_keys), 0};

/* An element's values go to its tt_element; its area, to its
 * tt_element_spec (load_element). */
#define FORM_DEFAULT "none: needed by its form"
#define ELEMENT_KEYS(X)                                                                       \
  X(EL_MATERIAL, "material", TT_KIND_STRING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "",                \
    "a name under `materials`; with `area`, instead of the three direct values",             \
    TT_NOT_STORED)                                                                           \
  X(EL_AREA, "area", TT_KIND_NUMBER, 0, TT_LOWER_POSITIVE, 0, INFINITY, 0, 0, "m^2",          \
    "cross-section of an element given by `material`",                                       \
    TT_STORED(TT_STORE_DOUBLE, tt_element_spec, area_m2), .default_text = FORM_DEFAULT)                                    \
  X(EL_RIGIDITY, "axial_rigidity", TT_KIND_NUMBER, 0, TT_LOWER_POSITIVE, 0, INFINITY, 0, 0,   \
    "N", "EA, given directly (with breaking_load)",                                          \
    TT_STORED(TT_STORE_DOUBLE, tt_element, axial_rigidity_N), .default_text = FORM_DEFAULT)                                \
  X(EL_LOAD, "breaking_load", TT_KIND_NUMBER, 0, TT_LOWER_POSITIVE, 0, INFINITY, 0, 0, "N",   \
    "the breaking load, given directly (with axial_rigidity)",                               \
    TT_STORED(TT_STORE_DOUBLE, tt_element, breaking_load_N), .default_text = FORM_DEFAULT)                                 \
  X(EL_DENSITY, "linear_density", TT_KIND_NUMBER, 0, TT_LOWER_AT_LEAST, 0, INFINITY, 0, 0,    \
    "kg/m", "mass per length, given directly (optional, with axial_rigidity)",               \
    TT_STORED(TT_STORE_DOUBLE, tt_element, linear_density_kgpm))                             \
  X(EL_TAU, "retardation_time", TT_KIND_NUMBER, 0, TT_LOWER_AT_LEAST, 0, 1, 0, 0, "s",         \
    TAU_HELP " Given directly (with axial_rigidity); an element made of a material takes "  \
    "the material's.",                                                                       \
    TT_STORED(TT_STORE_DOUBLE, tt_element, retardation_time_s),                              \
    .write = TT_WRITE_UNLESS_DEFAULT)                                                        \
  X(EL_DYNAMIC, "dynamic_axial_rigidity", TT_KIND_NUMBER, 0, TT_LOWER_POSITIVE, 0, INFINITY, 0, \
    0, "N",                                                                                  \
    "the dynamic (high-rate) EA the lumped model's springs take, given directly (with "     \
    "axial_rigidity); an element made of a material takes its dynamic_modulus x area",     \
    TT_STORED(TT_STORE_DOUBLE, tt_element, dynamic_axial_rigidity_N),                        \
    .write = TT_WRITE_UNLESS_DEFAULT, .default_text = "none: `axial_rigidity`")              \
  X(EL_LENGTH, "length", TT_KIND_NUMBER, 1, TT_LOWER_POSITIVE, 0, INFINITY, 0, 0, "m",        \
    "unstretched length (a connector's may be 0)",                                           \
    TT_STORED(TT_STORE_DOUBLE, tt_element, length_m))
enum { ELEMENT_KEYS(TT_KEY_ID) };
_Static_assert((int)EL_MATERIAL == (int)TT_ELEMENT_KEY_MATERIAL && (int)EL_AREA == (int)TT_ELEMENT_KEY_AREA &&
                   (int)EL_RIGIDITY == (int)TT_ELEMENT_KEY_RIGIDITY &&
                   (int)EL_DYNAMIC == (int)TT_ELEMENT_KEY_DIRECT_LAST &&
                   (int)EL_LENGTH == (int)TT_ELEMENT_KEY_LENGTH,
               "problem_load.h names the element rows");
static const tt_key_spec element_keys[] = {ELEMENT_KEYS(TT_KEY_ROW)};
const tt_key_table tt_element_keys = {
    "tether.primary, tether.secondary, tether.connector",
    "An element: either `material` + `area`, or `axial_rigidity` + `breaking_load` (+ "
    "`linear_density`, default 0, `retardation_time` and `dynamic_axial_rigidity`); mixing "
    "the two forms is an error.  `length` is required: > 0, or >= 0 for a connector.",
    element_keys, TT_KEY_COUNT(element_keys), 0};

#define SCATTER_KEYS(X)                                                                        \
  X(SC_MODULUS, "weibull_modulus", TT_KIND_NUMBER, 1, TT_LOWER_POSITIVE, 0, 1000, 0, 0, "",    \
    "the Weibull shape of every primary's and secondary's strength factor (mean 1)",          \
    TT_STORED(TT_STORE_DOUBLE, tt_scatter, weibull_modulus), .phrase = "Weibull modulus %s",  \
    .phrase_digits = 6)                                                                       \
  X(SC_SEED, "seed", TT_KIND_INTEGER, 1, TT_LOWER_AT_LEAST, 0, 9007199254740992.0, 0, 0, "",   \
    "the draws' seed (xoshiro256**: cell 0's primary, cell 0's secondary, ...)",              \
    TT_STORED(TT_STORE_UINT64, tt_scatter, seed), .phrase = "seed %s")
enum { SCATTER_KEYS(TT_KEY_ID) };
static const tt_key_spec scatter_keys[] = {SCATTER_KEYS(TT_KEY_ROW)};
const tt_key_table tt_scatter_keys = {
    "tether.scatter",
    "Optional: strength scatter of this one tether, one realisation (src/MODEL.md section 10).",
    scatter_keys, TT_KEY_COUNT(scatter_keys), 0};

#define TETHER_KEYS(X)                                                                        \
  X(TET_CELLS, "cells", TT_KIND_INTEGER, 1, TT_LOWER_AT_LEAST, 1, TT_CELLS_MAX, 0, 0, "",     \
    "n: cells in series", TT_STORED(TT_STORE_SIZE, tt_chain, cells))                         \
  X(TET_PRIMARY, "primary", TT_KIND_MAPPING, 1, TT_LOWER_NONE, 0, 0, 0, 0, "",                \
    "the primary of every cell", .table = &tt_element_keys)                                    \
  X(TET_SECONDARY, "secondary", TT_KIND_MAPPING, 1, TT_LOWER_NONE, 0, 0, 0, 0, "",            \
    "the secondary of every cell, longer than the primary", .table = &tt_element_keys)         \
  X(TET_CONNECTOR, "connector", TT_KIND_MAPPING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "",            \
    "the n + 1 connectors; without it they are rigid, unbreakable, massless and of zero "    \
    "length",                                                                                \
    .table = &tt_element_keys)                                                                 \
  X(TET_SCATTER, "scatter", TT_KIND_MAPPING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "",                \
    "strength scatter of this tether", .table = &tt_scatter_keys)                              \
  X(TET_PACKING, "packing_factor", TT_KIND_NUMBER, 0, TT_LOWER_POSITIVE, 0, 1, 0,              \
    TT_PACKING_FACTOR_DEFAULT, "",                                                           \
    "the rope's fibre area over the area of its circle: the diameter of the tailored "       \
    "cross-section is sqrt(4 (primary.area + secondary.area) / (pi packing_factor)); the "   \
    "default is a braided UHMWPE rope's, 724/975 (src/MODEL.md section 15)",                  \
    TT_NOT_STORED)
enum { TETHER_KEYS(TT_KEY_ID) };
static const tt_key_spec tether_keys[] = {TETHER_KEYS(TT_KEY_ROW)};
const tt_key_table tt_tether_keys = {
    "tether",
    "Required: the tailored tether (src/MODEL.md section 2); it must meet the tailoring "
    "condition D = secondary.length - primary.length > Pp / kp.",
    tether_keys, TT_KEY_COUNT(tether_keys), 0};

static const tt_key_choice initial_states[] = {
    {"slack", 0, "just taut at the snap velocity"},
    {"tensioned", 1, "in the steady forces' equilibrium, the snap velocity on top"},
};

#define CASE_KEYS(X)                                                                          \
  X(CASE_NAME, "name", TT_KIND_STRING, 1, TT_LOWER_NONE, 0, 0, 0, 0, "",                      \
    "1 to 64 letters, digits, '-', '_' or '.', unique", TT_NOT_STORED)                       \
  X(CASE_U0, "snap_velocity", TT_KIND_NUMBER, 1, TT_LOWER_AT_LEAST, 0, INFINITY, 0, 0, "m/s", \
    "the case's snap velocity (> 0 for a slack start)",                                      \
    TT_STORED(TT_STORE_DOUBLE, tt_load_case, snap_velocity_mps))                             \
  X(CASE_F1, "airborne_force", TT_KIND_NUMBER, 0, TT_LOWER_AT_LEAST, 0, INFINITY, 0, 0, "N",  \
    "the case's traction on m (default: the system's)",                                      \
    TT_STORED(TT_STORE_DOUBLE, tt_load_case, airborne_force_N),                              \
    TT_GIVEN(tt_load_case, has_airborne_force), .default_text = "the system's")                                              \
  X(CASE_F2, "station_force", TT_KIND_NUMBER, 0, TT_LOWER_AT_LEAST, 0, INFINITY, 0, 0, "N",   \
    "the case's brake on M (default: the system's)",                                         \
    TT_STORED(TT_STORE_DOUBLE, tt_load_case, station_force_N),                               \
    TT_GIVEN(tt_load_case, has_station_force), .default_text = "the system's")                                               \
  X(CASE_STATE, "initial_state", TT_KIND_STRING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "",            \
    "how the snap starts (a tensioned case needs steady forces below the first break)",      \
    TT_STORED(TT_STORE_CHOICE, tt_load_case, tensioned), TT_CHOICES(initial_states))        \
  X(CASE_MAX_BROKEN, "max_broken_primaries", TT_KIND_INTEGER, 0, TT_LOWER_AT_LEAST, 0,        \
    TT_CELLS_MAX, 0, 0, "",                                                                  \
    "the most primaries a survived snap of this case may break, by every model the review "  \
    "runs (0: no damage); a requirement of the review's verdict",                            \
    TT_STORED(TT_STORE_SIZE, tt_load_case, max_broken_primaries),                            \
    TT_GIVEN(tt_load_case, has_max_broken_primaries), .default_text = "none: any damage a survived snap leaves passes (the review warns)")
enum { CASE_KEYS(TT_KEY_ID) };
static const tt_key_spec case_keys[] = {CASE_KEYS(TT_KEY_ROW)};
const tt_key_table tt_load_case_keys = {
    "load_cases[]", "A scenario a review asks about (src/MODEL.md section 12); 1 to 64 of them.",
    case_keys, TT_KEY_COUNT(case_keys), 0};

#define TOP_KEYS(X)                                                                           \
  X(TOP_NAME, "name", TT_KIND_STRING, 1, TT_LOWER_NONE, 0, 0, 0, 0, "",                       \
    "1 to 100 letters, digits, '-', '_' or '.', not starting with '.' or '-'; results go to " \
    "`results/<name>/`",                                                                       \
    TT_NOT_STORED)                                                                           \
  X(TOP_DESCRIPTION, "description", TT_KIND_STRING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "",         \
    "free text", TT_NOT_STORED)                                                              \
  X(TOP_MATERIALS, "materials", TT_KIND_MAPPING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "",            \
    "named materials", .table = &tt_material_keys)                                             \
  X(TOP_SYSTEM, "system", TT_KIND_MAPPING, 1, TT_LOWER_NONE, 0, 0, 0, 0, "",                  \
    "the two-mass system", .table = &tt_system_keys)                                           \
  X(TOP_TETHER, "tether", TT_KIND_MAPPING, 1, TT_LOWER_NONE, 0, 0, 0, 0, "",                  \
    "the tailored tether", .table = &tt_tether_keys)                                           \
  X(TOP_DESIGN, "design", TT_KIND_MAPPING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "",                  \
    "the design space and optimizer settings (src/MODEL.md section 6)",                        \
    .table = &tt_design_keys)                                                                \
  X(TOP_PARETO, "pareto", TT_KIND_MAPPING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "",                  \
    "a Pareto sweep; needs design (src/MODEL.md section 7)", .table = &tt_pareto_keys)        \
  X(TOP_RELIABILITY, "reliability", TT_KIND_MAPPING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "",        \
    "strength scatter as a design criterion (src/MODEL.md sections 10 and 11)",   \
    .table = &tt_reliability_keys)                                                           \
  X(TOP_LOAD_CASES, "load_cases", TT_KIND_SEQUENCE, 0, TT_LOWER_NONE, 0, 0, 0, 0, "",         \
    "a list of scenarios", .table = &tt_load_case_keys)                                             \
  X(TOP_JOB, "job", TT_KIND_STRING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "",                         \
    "what `tether run` does: optimize (needs design), pareto (needs pareto), review, "       \
    "capacity, simulate, critical, reliability (needs reliability); not written into an "    \
    "optimum or a point file",                                                               \
    TT_NOT_STORED, TT_CHOICES(tt_job_choices))
enum { TOP_KEYS(TT_KEY_ID) };
static const tt_key_spec top_keys[] = {TOP_KEYS(TT_KEY_ROW)};

void tt_problem_keys(tt_problem_key_table *out) {
  size_t count = TT_KEY_COUNT(top_keys);
  memcpy(out->rows, top_keys, sizeof top_keys);
  /* then every model's own section (model.h), read by its rows */
  for (size_t i = 0; tt_model_types[i] != NULL; ++i) {
    const tt_model_options_type *o = tt_model_types[i]->options;
    if (o == NULL) continue;
    assert(count < TT_SCHEMA_MAX_KEYS);
    const tt_key_spec row = {o->table->path, TT_KIND_MAPPING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "",
                             o->summary, .table = o->table};
    out->model[count] = tt_model_types[i];
    out->rows[count++] = row;
  }
  const tt_key_table table = {"", "A problem file is one YAML document, a mapping of these keys.",
                              out->rows, count, 0};
  out->table = table;
}

/* ---- sections ----------------------------------------------------------- */

static tt_status load_name(tt_schema *ctx, yaml_node_t *node, tt_problem *problem) {
  const char *text = tt_schema_text(node);
  size_t length = strlen(text);
  int ok = length > 0 && length <= 100 && text[0] != '.' && text[0] != '-';
  for (const char *p = text; ok && *p; ++p) {
    const char c = *p;
    ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         c == '-' || c == '_' || c == '.';
  }
  if (!ok) {
    return tt_schema_fail(ctx, node, TT_ERR_RANGE,
                   "'name' is '%s': it names the folder results/<name>/, so it must be "
                   "1 to 100 letters, digits, '-', '_' or '.', not starting with '.' or '-'",
                   text);
  }
  return tt_schema_copy_string(ctx, node, &problem->name);
}

/* A material's retardation_time_band: [low, high], each a retardation
 * time (its row's bounds), low <= high; the retardation time must lie in
 * it, and is its low end when the file gives none (`tau` NULL). */
static tt_status load_retardation_band(tt_schema *ctx, yaml_node_t *band, yaml_node_t *tau,
                                       const char *prefix, tt_material *material) {
  if (band == NULL) return TT_OK;
  char where[200];
  tt_schema_join_key(where, sizeof where, prefix, material_keys[MAT_TAU_BAND].key);
  const size_t items = (size_t)(band->data.sequence.items.top - band->data.sequence.items.start);
  if (items != 2) {
    return tt_schema_fail(ctx, band, TT_ERR_RANGE,
                          "'%s' has %zu items: give two, [low, high] [s], 0 <= low <= high", where,
                          items);
  }
  tt_key_spec bound = material_keys[MAT_TAU];
  bound.required = 1;
  double *limits = material->retardation_time_band_s;
  const char *text[2];
  for (size_t i = 0; i < 2; ++i) {
    yaml_node_t *item = yaml_document_get_node(ctx->doc, band->data.sequence.items.start[i]);
    if (item->type != YAML_SCALAR_NODE) {
      return tt_schema_fail(ctx, item, TT_ERR_SCHEMA, "'%s' items must be numbers, found %s",
                            where, tt_schema_kind_name(item));
    }
    text[i] = tt_schema_text(item);
    if (tt_schema_number(ctx, item, where, &bound, &limits[i]) != TT_OK) return ctx->diag->code;
  }
  if (!(limits[0] <= limits[1])) {
    return tt_schema_fail(ctx, band, TT_ERR_RANGE,
                          "'%s' is [%s, %s]: give it as [low, high], low <= high", where,
                          text[0], text[1]);
  }
  material->has_retardation_time_band = 1;
  if (tau == NULL) {
    material->retardation_time_s = limits[0]; /* the conservative side */
  } else if (!(material->retardation_time_s >= limits[0] &&
               material->retardation_time_s <= limits[1])) {
    return tt_schema_fail(ctx, tau, TT_ERR_RANGE,
                          "'%s.retardation_time' is %s s, outside its retardation_time_band "
                          "[%s, %s] s: give a retardation time within the band, or widen "
                          "the band to the source's",
                          prefix, tt_schema_text(tau), text[0], text[1]);
  }
  return TT_OK;
}

static tt_status load_materials(tt_schema *ctx, yaml_node_t *map, tt_problem *problem) {
  const size_t count = (size_t)(map->data.mapping.pairs.top - map->data.mapping.pairs.start);
  if (count == 0) return TT_OK;
  problem->materials = calloc(count, sizeof *problem->materials);
  if (problem->materials == NULL) return tt_schema_fail(ctx, map, TT_ERR_NOMEM, "out of memory");
  for (size_t i = 0; i < count; ++i) {
    yaml_node_pair_t *pair = &map->data.mapping.pairs.start[i];
    yaml_node_t *key = yaml_document_get_node(ctx->doc, pair->key);
    yaml_node_t *value = yaml_document_get_node(ctx->doc, pair->value);
    if (key->type != YAML_SCALAR_NODE || tt_schema_text(key)[0] == '\0') {
      return tt_schema_fail(ctx, key, TT_ERR_SCHEMA, "material names must be non-empty strings");
    }
    for (size_t j = 0; j < i; ++j) {
      if (strcmp(problem->materials[j].name, tt_schema_text(key)) == 0) {
        return tt_schema_fail(ctx, key, TT_ERR_SCHEMA,
                       "duplicate material '%s' (first given at line %zu); give each "
                       "material once",
                       tt_schema_text(key), problem->materials[j].mark.line);
      }
    }
    tt_material *material = &problem->materials[i];
    material->mark = tt_schema_mark(key);
    if (tt_schema_copy_string(ctx, key, &material->name) != TT_OK) return ctx->diag->code;
    problem->material_count = i + 1;
    char prefix[160];
    snprintf(prefix, sizeof prefix, "materials.%s", material->name);
    if (value->type != YAML_MAPPING_NODE) {
      return tt_schema_fail(ctx, value, TT_ERR_SCHEMA,
                     "'%s' must be a mapping {modulus, strength, density}, found %s",
                     prefix, tt_schema_kind_name(value));
    }
    yaml_node_t *found[TT_SCHEMA_MAX_KEYS];
    if (tt_schema_read_rows(ctx, value, prefix, material_keys, TT_KEY_COUNT(material_keys),
                            material, found, NULL) != TT_OK ||
        load_retardation_band(ctx, found[MAT_TAU_BAND], found[MAT_TAU], prefix, material) !=
            TT_OK) {
      return ctx->diag->code;
    }
  }
  return TT_OK;
}

static tt_status load_system(tt_schema *ctx, yaml_node_t *map, tt_problem *problem) {
  yaml_node_t *found[TT_SCHEMA_MAX_KEYS];
  tt_system *s = &problem->system;
  const char *prefix = "system";
  problem->system_mark = tt_schema_mark(map);
  /* has_snap_velocity: whether the file gives snap_velocity (its row's TT_GIVEN) */
  if (tt_schema_read_rows(ctx, map, prefix, system_keys, TT_KEY_COUNT(system_keys), s, found,
                          NULL) != TT_OK) {
    return ctx->diag->code;
  }
  if (found[SYS_KITE] == NULL) return TT_OK;
  yaml_node_t *kite[TT_SCHEMA_MAX_KEYS];
  problem->kite.present = 1;
  problem->kite.mark = tt_schema_mark(found[SYS_KITE]);
  return tt_schema_read_rows(ctx, found[SYS_KITE], "system.kite", kite_keys,
                             TT_KEY_COUNT(kite_keys), &problem->kite, kite, NULL);
}


/* The load_cases: list (problem.h), checked against the tether once it is
 * loaded: a tensioned case needs the steady forces below the first
 * break. */
static tt_status load_cases(tt_schema *ctx, yaml_node_t *list, tt_problem *problem) {
  const size_t count = (size_t)(list->data.sequence.items.top - list->data.sequence.items.start);
  if (count == 0 || count > TT_LOAD_CASES_MAX) {
    return tt_schema_fail(ctx, list, TT_ERR_RANGE,
                          "'load_cases' has %zu cases: give 1 to %d, each {name, snap_velocity, "
                          "airborne_force, station_force, initial_state}",
                          count, TT_LOAD_CASES_MAX);
  }
  problem->load_cases = calloc(count, sizeof *problem->load_cases);
  if (problem->load_cases == NULL) return tt_schema_fail(ctx, list, TT_ERR_NOMEM, "out of memory");
  for (size_t i = 0; i < count; ++i) {
    yaml_node_t *item = yaml_document_get_node(ctx->doc, list->data.sequence.items.start[i]);
    char prefix[48];
    snprintf(prefix, sizeof prefix, "load_cases[%zu]", i + 1);
    if (item->type != YAML_MAPPING_NODE) {
      return tt_schema_fail(ctx, item, TT_ERR_SCHEMA,
                            "'%s' must be a mapping {name, snap_velocity, ...}, found %s", prefix,
                            tt_schema_kind_name(item));
    }
    tt_load_case *c = &problem->load_cases[i];
    yaml_node_t *found[TT_SCHEMA_MAX_KEYS];
    c->mark = tt_schema_mark(item);
    /* the numbers first (rows up to initial_state; the name is checked here), the
     * initial state after the name */
    if (tt_schema_match(ctx, item, prefix, case_keys, TT_KEY_COUNT(case_keys), found, NULL) !=
        TT_OK) {
      return ctx->diag->code;
    }
    for (size_t k = 0; k < CASE_STATE; ++k) {
      if (tt_schema_read_row(ctx, found[k], prefix, &case_keys[k], c) != TT_OK) {
        return ctx->diag->code;
      }
    }
    const char *name = tt_schema_text(found[CASE_NAME]);
    const size_t length = strlen(name);
    int ok = length > 0 && length <= TT_LOAD_CASE_NAME_MAX;
    for (const char *q = name; ok && *q; ++q) {
      ok = (*q >= 'a' && *q <= 'z') || (*q >= 'A' && *q <= 'Z') || (*q >= '0' && *q <= '9') ||
           *q == '-' || *q == '_' || *q == '.';
    }
    if (!ok) {
      return tt_schema_fail(ctx, found[CASE_NAME], TT_ERR_RANGE,
                            "'%s.name' is '%s': it must be 1 to %d letters, digits, '-', '_' or "
                            "'.'",
                            prefix, name, TT_LOAD_CASE_NAME_MAX);
    }
    for (size_t j = 0; j < i; ++j) {
      if (strcmp(problem->load_cases[j].name, name) == 0) {
        return tt_schema_fail(ctx, found[CASE_NAME], TT_ERR_SCHEMA,
                              "load case '%s' is given twice (first at line %zu): give each "
                              "case its own name",
                              name, problem->load_cases[j].mark.line);
      }
    }
    memcpy(c->name, name, length + 1);
    if (tt_schema_read_row(ctx, found[CASE_STATE], prefix, &case_keys[CASE_STATE], c) != TT_OK ||
        tt_schema_read_row(ctx, found[CASE_MAX_BROKEN], prefix, &case_keys[CASE_MAX_BROKEN], c) !=
            TT_OK) {
      return ctx->diag->code;
    }
    if (!c->tensioned && !(c->snap_velocity_mps > 0)) {
      return tt_schema_fail(ctx, found[CASE_U0], TT_ERR_RANGE,
                            "'%s.snap_velocity' is 0: a slack start needs a snap velocity > 0 "
                            "(a tensioned one may start at rest)",
                            prefix);
    }
    problem->load_case_count = i + 1;
    if (c->tensioned) {
      tt_system system;
      tt_load_case_system(problem, c, &system);
      int equilibrium;
      tt_snap_equilibrium(&problem->chain, NULL, &system, &equilibrium);
      if (!equilibrium) {
        return tt_schema_fail(ctx, found[CASE_STATE], TT_ERR_RANGE,
                              "load case '%s' is tensioned, but its steady forces (effective "
                              "force %.6g N) reach the first primary's breaking load (%.6g N): "
                              "there is no equilibrium to start from; lower the forces or use "
                              "initial_state: slack",
                              c->name, tt_system_effective_force(&system),
                              problem->chain.primary.breaking_load_N);
      }
    }
  }
  return TT_OK;
}

static tt_status load_element(tt_schema *ctx, yaml_node_t *map, const char *prefix,
                              int is_connector, tt_problem *problem, tt_element *element,
                              tt_element_spec *spec) {
  yaml_node_t *found[TT_SCHEMA_MAX_KEYS];
  yaml_node_t *keys[TT_SCHEMA_MAX_KEYS];
  spec->present = 1;
  spec->material_index = -1;
  spec->mark = tt_schema_mark(map);
  if (tt_schema_match(ctx, map, prefix, element_keys, TT_KEY_COUNT(element_keys), found, keys) != TT_OK) {
    return ctx->diag->code;
  }
  tt_key_spec length_spec = element_keys[EL_LENGTH];
  if (is_connector) length_spec.lower = TT_LOWER_AT_LEAST;
  if (tt_schema_read_row(ctx, found[EL_LENGTH], prefix, &length_spec, element) != TT_OK) {
    return ctx->diag->code;
  }
  spec->length_mark = tt_schema_mark(found[EL_LENGTH]);

  const int by_material = found[EL_MATERIAL] != NULL || found[EL_AREA] != NULL;
  const int direct = found[EL_RIGIDITY] != NULL || found[EL_LOAD] != NULL ||
                     found[EL_DENSITY] != NULL;
  if (by_material && direct) {
    const int first_direct = found[EL_RIGIDITY] ? EL_RIGIDITY
                             : found[EL_LOAD]   ? EL_LOAD
                                                : EL_DENSITY;
    return tt_schema_fail(ctx, keys[first_direct], TT_ERR_SCHEMA,
                   "'%s' mixes the two element forms: give either material + area, or "
                   "axial_rigidity + breaking_load (+ linear_density), not both",
                   prefix);
  }
  if (by_material) {
    const int on_material = found[EL_TAU] ? EL_TAU : found[EL_DYNAMIC] ? EL_DYNAMIC : -1;
    if (on_material >= 0 && found[EL_MATERIAL] != NULL) {
      return tt_schema_fail(ctx, keys[on_material], TT_ERR_SCHEMA,
                            "'%s.%s' is given on an element made of material '%s': give it on "
                            "the material (materials.%s.%s)",
                            prefix, element_keys[on_material].key, tt_schema_text(found[EL_MATERIAL]),
                            tt_schema_text(found[EL_MATERIAL]),
                            on_material == EL_TAU ? "retardation_time" : "dynamic_modulus");
    }
    if (found[EL_MATERIAL] == NULL || found[EL_AREA] == NULL) {
      return tt_schema_fail(ctx, map, TT_ERR_SCHEMA, "'%s' gives %s without %s: a material element "
                     "needs both material and area [m^2]",
                     prefix, found[EL_AREA] ? "area" : "material",
                     found[EL_AREA] ? "material" : "area");
    }
    const char *name = tt_schema_text(found[EL_MATERIAL]);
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
      return tt_schema_fail(ctx, found[EL_MATERIAL], TT_ERR_SCHEMA,
                     "'%s.material' names unknown material '%s'; defined materials: %s",
                     prefix, name, defined);
    }
    if (tt_schema_read_row(ctx, found[EL_AREA], prefix, &element_keys[EL_AREA], spec) != TT_OK) {
      return ctx->diag->code;
    }
    const tt_material *m = &problem->materials[spec->material_index];
    tt_material_element(m, spec->area_m2, element);
    const int dynamic_ok = m->dynamic_modulus_Pa == 0 ||
                           (isfinite(element->dynamic_axial_rigidity_N) &&
                            element->dynamic_axial_rigidity_N > 0);
    if (!(isfinite(element->axial_rigidity_N) && isfinite(element->breaking_load_N) &&
          element->axial_rigidity_N > 0 && element->breaking_load_N > 0 && dynamic_ok)) {
      return tt_schema_fail(ctx, found[EL_AREA], TT_ERR_RANGE,
                     "'%s.area' with material '%s' gives a rigidity, dynamic rigidity or "
                     "breaking load that is not a finite positive number",
                     prefix, name);
    }
    return TT_OK;
  }
  if (found[EL_RIGIDITY] == NULL || found[EL_LOAD] == NULL) {
    return tt_schema_fail(ctx, map, TT_ERR_SCHEMA,
                   "'%s' must give either material + area [m^2], or axial_rigidity [N] + "
                   "breaking_load [N] (+ optional linear_density [kg/m])",
                   prefix);
  }
  for (int k = EL_RIGIDITY; k <= EL_DYNAMIC; ++k) {
    if (tt_schema_read_row(ctx, found[k], prefix, &element_keys[k], element) != TT_OK) {
      return ctx->diag->code;
    }
  }
  return TT_OK;
}


/* A model's own section (model.h): read by the model's rows. */
static tt_status load_model_section(tt_schema *ctx, yaml_node_t *map, const tt_model_type *type,
                                    tt_problem *problem) {
  const int i = tt_model_index(type);
  assert(i >= 0);
  if (tt_model_options_load(ctx, map, type, problem->models.options[i].bytes) != TT_OK) {
    return ctx->diag->code;
  }
  problem->models.present[i] = 1;
  problem->models.mark[i] = tt_schema_mark(map);
  return TT_OK;
}

static tt_status load_scatter(tt_schema *ctx, yaml_node_t *map, tt_problem *problem) {
  yaml_node_t *found[TT_SCHEMA_MAX_KEYS];
  const char *prefix = "tether.scatter";
  problem->scatter_mark = tt_schema_mark(map);
  if (tt_schema_read_rows(ctx, map, prefix, scatter_keys, TT_KEY_COUNT(scatter_keys),
                          &problem->scatter, found, NULL) != TT_OK) {
    return ctx->diag->code;
  }
  problem->scatter.enabled = 1;
  return TT_OK;
}

static tt_status check_tailoring(tt_schema *ctx, const tt_problem *problem) {
  const tt_chain *chain = &problem->chain;
  const double margin = tt_chain_tailoring_margin(chain, chain->primary.breaking_load_N);
  if (margin > 0) return TT_OK;
  const double stretch = chain->primary.breaking_load_N * chain->primary.length_m /
                         chain->primary.axial_rigidity_N;
  tt_mark mark = problem->secondary_spec.length_mark;
  /* a primary that stretches far past any fibre's breaking strain: the
   * advice to lengthen the secondary would hide a unit slip */
  const double strain = stretch / chain->primary.length_m;
  char slip[256] = "";
  if (strain > TT_PLAUSIBLE_BREAKING_STRAIN_MAX) {
    snprintf(slip, sizeof slip,
             "; but the primary breaks at a strain of %.3g %%, where tether fibres break at "
             "2-6 %%: check its modulus or axial_rigidity and its strength or breaking_load "
             "for a unit slip first",
             100 * strain);
  }
  return tt_diag_set(
      ctx->diag, TT_ERR_TAILORING, ctx->path, mark.line, mark.column,
      "not a tailored tether: the secondary's slack D = secondary.length - "
      "primary.length = %.6g m must exceed the primary's elongation at break "
      "Pp/kp = %.6g m, or the secondary takes load before its primary breaks "
      "(short by %.6g m); make tether.secondary.length greater than %.6g m, or "
      "use a stiffer or weaker primary%s",
      tt_chain_slack(chain), stretch, -margin, chain->primary.length_m + stretch, slip);
}

/* Every quantity the commands derive from the tether must be a finite
 * number although each input is in range on its own (a connector length
 * of 1e307 overflows the length, a strength of 3e-296 underflows the
 * conventional energy to 0): otherwise the file is refused here, at the
 * tether, naming the keys involved, so that `check`, `capacity` and every
 * other command agree. */
static tt_status check_derived(tt_schema *ctx, yaml_node_t *map, const tt_problem *problem) {
  const tt_chain *chain = &problem->chain;
  const double length = tt_chain_length(chain), mass = tt_chain_mass(chain);
  if (!isfinite(length)) {
    return tt_schema_fail(ctx, map, TT_ERR_RANGE,
                          "the tether's length, cells x primary length + (cells + 1) x connector "
                          "length, is not a representable number: reduce tether.cells, "
                          "tether.primary.length or tether.connector.length");
  }
  if (!isfinite(mass)) {
    return tt_schema_fail(ctx, map, TT_ERR_RANGE,
                          "the tether's mass (linear densities x lengths) is not a representable "
                          "number: check the elements' areas, densities and lengths");
  }
  tt_capacity capacity;
  if (tt_chain_capacity(chain, NULL, &capacity) != TT_OK ||
      !isfinite(capacity.energy_to_failure_J) || !isfinite(capacity.elongation_at_failure_m)) {
    return tt_schema_fail(ctx, map, TT_ERR_RANGE,
                          "the tether's energy to failure (breaking loads x elongations) is not a "
                          "representable number: check the elements' breaking loads, stiffnesses "
                          "and lengths");
  }
  const tt_material *m = tt_problem_element_material(problem, &problem->primary_spec);
  if (m != NULL) {
    const double conventional =
        tt_conventional_energy(m->modulus_Pa, m->strength_Pa, m->density_kgpm3, mass);
    if (!isfinite(conventional) || !(conventional > 0) ||
        !isfinite(capacity.energy_to_failure_J / conventional)) {
      return tt_schema_fail(ctx, map, TT_ERR_RANGE,
                            "the conventional tether's energy (strength^2 x mass / (2 modulus x "
                            "density) of the primary's material) or the gain over it is not a "
                            "representable number: check the material's strength, modulus and "
                            "density");
    }
  }
  return TT_OK;
}

/* `parts` gains TT_WARN_TETHER once the elements are read, before the
 * tailoring and derived checks that may refuse them. */
static tt_status load_tether(tt_schema *ctx, yaml_node_t *map, tt_problem *problem,
                             unsigned *parts) {
  yaml_node_t *found[TT_SCHEMA_MAX_KEYS];
  problem->tether_mark = tt_schema_mark(map);
  tt_chain *chain = &problem->chain;
  if (tt_schema_read_rows(ctx, map, "tether", tether_keys, TT_KEY_COUNT(tether_keys), chain,
                          found, NULL) != TT_OK) {
    return ctx->diag->code;
  }
  problem->cells_mark = tt_schema_mark(found[TET_CELLS]);
  tt_key_spec packing = tether_keys[TET_PACKING];
  packing.store = TT_STORE_DOUBLE;
  packing.offset = offsetof(tt_problem, packing_factor);
  if (tt_schema_read_row(ctx, found[TET_PACKING], "tether", &packing, problem) != TT_OK) {
    return ctx->diag->code;
  }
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
  *parts |= TT_WARN_TETHER;
  if (check_tailoring(ctx, problem) != TT_OK) return ctx->diag->code;
  tt_diag local;
  tt_diag_init(&local);
  if (tt_chain_validate(chain, &local) != TT_OK) {
    return tt_schema_fail(ctx, map, local.code, "%s", local.message);
  }
  return check_derived(ctx, map, problem);
}


/* What the study asks of the system cost (MODEL.md section 15): the
 * power loss (objective, power_loss_max, a sweep of it) needs a
 * system.kite section, it and diameter_max need the primary's and the
 * secondary's fibre areas (both given by material + area). */
static tt_status check_cost_needs(tt_schema *ctx, const tt_problem *problem,
                                  const tt_study *study) {
  if (study == NULL) return TT_OK;
  const tt_design_spec *d = &study->design;
  const char *what = NULL;
  tt_mark at = {0, 0};
  int power = 0;
  if (d->present && d->objective == TT_OBJECTIVE_POWER_LOSS) {
    what = "design.objective: power_loss", at = d->objective_mark, power = 1;
  } else if (d->present && d->enabled[TT_CON_POWER_LOSS_MAX]) {
    what = "design.constraints.power_loss_max", at = d->constraint_mark[TT_CON_POWER_LOSS_MAX];
    power = 1;
  } else if (study->pareto.present && study->pareto.minimize == TT_SWEEP_POWER_LOSS) {
    what = "pareto.minimize: power_loss", at = study->pareto_mark, power = 1;
  } else if (d->present && d->enabled[TT_CON_DIAMETER_MAX]) {
    what = "design.constraints.diameter_max", at = d->constraint_mark[TT_CON_DIAMETER_MAX];
  }
  if (what == NULL) return TT_OK;
  if (power && !problem->kite.present) {
    return tt_diag_set(ctx->diag, TT_ERR_SCHEMA, ctx->path, at.line, at.column,
                       "'%s' needs the kite's aerodynamics: add system.kite {area, "
                       "lift_coefficient, drag_coefficient} (src/MODEL.md section 15)",
                       what);
  }
  if (problem->primary_spec.material_index < 0 || problem->secondary_spec.material_index < 0) {
    return tt_diag_set(ctx->diag, TT_ERR_SCHEMA, ctx->path, at.line, at.column,
                       "'%s' needs the tether's diameter, which needs the fibre areas: give "
                       "tether.primary and tether.secondary as material + area",
                       what);
  }
  return TT_OK;
}

/* ---- the document ------------------------------------------------------- */

/* `parts` (plausibility.h) gains each physical section the problem holds
 * whole, for the warnings of a file that fails further on. */
static tt_status load_document(tt_schema *ctx, yaml_node_t *root, tt_problem *problem,
                               tt_study *study, unsigned *parts) {
  if (root == NULL) {
    return tt_diag_set(ctx->diag, TT_ERR_SCHEMA, ctx->path, 1, 1,
                       "the file is empty: a problem needs at least name, system and tether");
  }
  if (root->type != YAML_MAPPING_NODE) {
    return tt_schema_fail(ctx, root, TT_ERR_SCHEMA,
                   "a problem file must be a mapping of keys (name, system, tether, ...), "
                   "found %s",
                   tt_schema_kind_name(root));
  }
  /* the top level: the keys above, then every model's own section */
  tt_problem_key_table top;
  tt_problem_keys(&top);
  yaml_node_t *found[TT_SCHEMA_MAX_KEYS];
  if (tt_schema_match(ctx, root, "", top.rows, top.table.count, found, NULL) != TT_OK ||
      load_name(ctx, found[TOP_NAME], problem) != TT_OK) {
    return ctx->diag->code;
  }
  if (found[TOP_DESCRIPTION] != NULL &&
      tt_schema_copy_string(ctx, found[TOP_DESCRIPTION], &problem->description) != TT_OK) {
    return ctx->diag->code;
  }
  if (found[TOP_MATERIALS] != NULL && load_materials(ctx, found[TOP_MATERIALS], problem) != TT_OK) {
    return ctx->diag->code;
  }
  *parts |= TT_WARN_MATERIALS;
  if (load_system(ctx, found[TOP_SYSTEM], problem) != TT_OK) return ctx->diag->code;
  *parts |= TT_WARN_SYSTEM;
  if (load_tether(ctx, found[TOP_TETHER], problem, parts) != TT_OK) return ctx->diag->code;
  tt_model_settings_init(&problem->models);
  for (size_t k = TT_KEY_COUNT(top_keys); k < top.table.count; ++k) {
    if (found[k] != NULL && load_model_section(ctx, found[k], top.model[k], problem) != TT_OK) {
      return ctx->diag->code;
    }
  }
  if (found[TOP_LOAD_CASES] != NULL && load_cases(ctx, found[TOP_LOAD_CASES], problem) != TT_OK) {
    return ctx->diag->code;
  }
  if ((found[TOP_DESIGN] != NULL &&
       tt_study_load_design(ctx, found[TOP_DESIGN], problem, study) != TT_OK) ||
      (found[TOP_PARETO] != NULL && tt_study_load_pareto(ctx, found[TOP_PARETO], study) != TT_OK) ||
      (found[TOP_RELIABILITY] != NULL &&
       tt_study_load_reliability(ctx, found[TOP_RELIABILITY], study) != TT_OK) ||
      tt_study_check(ctx, study) != TT_OK || check_cost_needs(ctx, problem, study) != TT_OK ||
      (found[TOP_JOB] != NULL && tt_study_load_job(ctx, found[TOP_JOB], study) != TT_OK)) {
    return ctx->diag->code;
  }
  return TT_OK;
}

/* What a problem holds before its file is read. */
static void problem_defaults(tt_problem *problem) {
  problem->primary_spec.material_index = -1;
  problem->secondary_spec.material_index = -1;
  problem->connector_spec.material_index = -1;
  problem->system.station_mass_kg = INFINITY;
}

tt_status tt_problem_load_node(tt_schema *ctx, yaml_node_t *root, tt_problem **out) {
  *out = NULL;
  tt_problem *problem = calloc(1, sizeof *problem);
  if (problem == NULL || (problem->path = strdup(ctx->path)) == NULL) {
    free(problem);
    return tt_diag_set(ctx->diag, TT_ERR_NOMEM, ctx->path, 0, 0, "out of memory");
  }
  problem_defaults(problem);
  tt_study study;
  tt_study_init(&study);
  unsigned parts = 0;
  if (load_document(ctx, root, problem, &study, &parts) != TT_OK) {
    tt_problem_destroy(problem);
    return ctx->diag->code;
  }
  *out = problem;
  return TT_OK;
}

tt_status tt_problem_load(const char *path, tt_problem **out, tt_study *study, tt_diag *diag) {
  return tt_problem_load_warned(path, out, study, diag, NULL, 0, NULL);
}

tt_status tt_problem_load_warned(const char *path, tt_problem **out, tt_study *study,
                                 tt_diag *diag, tt_warning *warnings, size_t max,
                                 size_t *count) {
  *out = NULL;
  if (count != NULL) *count = 0;
  unsigned parts = 0;
  tt_study loaded;
  tt_study_init(&loaded);
  unsigned char *data = NULL;
  size_t length = 0;
  tt_status read_status = tt_schema_read_file(path, &data, &length, diag);
  if (read_status != TT_OK) return read_status;
  tt_problem *problem = calloc(1, sizeof *problem);
  tt_diag local;
  tt_diag_init(&local);
  tt_schema ctx = {path, NULL, &local};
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
    if (tt_schema_check_depth(&ctx, data, length) != TT_OK) {
      /* too deep to build: said where */
    } else if (!yaml_parser_load(&parser, &doc)) {
      tt_schema_syntax_error(&ctx, &parser);
    } else {
      have_doc = 1;
      ctx.doc = &doc;
      problem_defaults(problem);
      load_document(&ctx, yaml_document_get_root_node(&doc), problem, &loaded, &parts);
      if (local.code == TT_OK) {
        /* A second document is not part of a problem. */
        yaml_document_t extra;
        if (!yaml_parser_load(&parser, &extra)) {
          tt_schema_syntax_error(&ctx, &parser);
        } else {
          yaml_node_t *extra_root = yaml_document_get_root_node(&extra);
          if (extra_root != NULL) {
            tt_schema_fail(&ctx, extra_root, TT_ERR_SCHEMA,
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
  if (warnings != NULL && count != NULL && problem != NULL) {
    /* what loaded, whole: a unit slip there may explain the error */
    *count = tt_problem_warnings_of(problem, local.code == TT_OK ? TT_WARN_ALL : parts, warnings,
                                    max);
  }
  if (local.code != TT_OK) {
    tt_problem_destroy(problem);
    if (diag != NULL && diag->code == TT_OK) *diag = local;
    return local.code;
  }
  *out = problem;
  if (study != NULL) *study = loaded;
  return TT_OK;
}

