/* problem_load.h: the key rows of a problem file (tt_problem_load() itself
 * is declared in problem.h).
 *
 * tt_problem_keys is the top of the tree of key tables the loader walks:
 * every section's rows are reached from it through its mapping rows
 * (key_rows.h documents and walks them: `tether keys`,
 * problems/README.md, the keys_documented test). */
#ifndef TT_PROBLEM_LOAD_H
#define TT_PROBLEM_LOAD_H

#include "plausibility.h"
#include "schema.h"

struct tt_study_s;

/* tt_problem_load (problem.h), and the plausibility warnings
 * (plausibility.h) of what loaded into warnings[0 .. *count), at most
 * `max`: on success the whole problem's; on failure those of the
 * physical sections (materials, system, tether's elements) read whole
 * before the error, so that a modulus given in GPa is said before the
 * tailoring error it causes.  `warnings` and `count` may be NULL (none
 * wanted). */
tt_status tt_problem_load_warned(const char *path, tt_problem **out, struct tt_study_s *study,
                                 tt_diag *diag, tt_warning *warnings, size_t max,
                                 size_t *count);

/* A problem embedded in another YAML file (awesio.h): reads mapping
 * `root` of the document ctx->doc (ctx->path names the file) as a whole
 * problem file would be read, all or nothing, its study sections checked
 * and dropped.  On success TT_OK and a new problem in *out (owned by the
 * caller; its sha256 empty); otherwise *out is NULL and ctx->diag holds
 * the first error, at its place in that file. */
tt_status tt_problem_load_node(tt_schema *ctx, yaml_node_t *root, tt_problem **out);

/* The top level of a problem file: its own rows, then one mapping row for
 * every model's own section (model.h), built into `out` (which must not
 * move while out->table is used: it points into out->rows). */
typedef struct {
  tt_key_spec rows[TT_SCHEMA_MAX_KEYS];
  const struct tt_model_type *model[TT_SCHEMA_MAX_KEYS]; /* the model of a section row */
  tt_key_table table;
} tt_problem_key_table;
void tt_problem_keys(tt_problem_key_table *out);

/* Its sections' rows: materials.<name> (over a tt_material), system (a
 * tt_system), tether (its cells: a tt_chain), an element (area: over a
 * tt_element_spec, the rest over a tt_element), tether.scatter (a
 * tt_scatter) and a load case (a tt_load_case). */
extern const tt_key_table tt_material_keys, tt_system_keys, tt_tether_keys, tt_element_keys;
extern const tt_key_table tt_scatter_keys, tt_load_case_keys, tt_kite_keys;

/* The element rows: material and area (the material form), then
 * axial_rigidity, breaking_load, linear_density, retardation_time,
 * dynamic_axial_rigidity (the direct form), length. */
enum {
  TT_ELEMENT_KEY_MATERIAL = 0,
  TT_ELEMENT_KEY_AREA = 1,
  TT_ELEMENT_KEY_RIGIDITY = 2,
  TT_ELEMENT_KEY_DIRECT_LAST = 6,
  TT_ELEMENT_KEY_LENGTH = 7
};

#endif
