/* key_rows.h: the key rows of schema.h written back and documented.
 *
 * A section's rows (tt_key_spec) say where each value is stored; the
 * loader reads them with tt_schema_read_rows(), and these functions walk
 * the same rows to write the values back as YAML (optimum.yaml, a Pareto
 * point, the settings blocks of optimize.yaml), as prose for a report, and
 * as the Markdown reference of the problem file (`tether keys`,
 * problems/README.md).  Rows without storage are left to the section's
 * own writer. */
#ifndef TT_KEY_ROWS_H
#define TT_KEY_ROWS_H

#include <stddef.h>
#include <stdio.h>

#include "schema.h"
#include "yaml_out.h"

/* Writes every stored row of `rows`, in table order, with its value in the
 * struct at `base`, as "key: value" (per its write rule). */
void tt_key_rows_write(tt_yaml_out *y, const tt_key_spec *rows, size_t count, const void *base);

/* The same for one row. */
void tt_key_rows_write_one(tt_yaml_out *y, const tt_key_spec *row, const void *base);

/* The phrases of the rows that have one, joined by ", ", each with its
 * value for "%s" (numbers to the row's phrase_digits, default 3
 * significant digits; whole numbers in full; a choice by name): "1
 * segment(s) per element, damping ratio 0.02, energy tolerance 0.0001".
 * For a report's settings line. */
void tt_key_rows_phrase(char *out, size_t size, const tt_key_spec *rows, size_t count,
                        const void *base);

/* Writes the Markdown reference of the tables reachable from `top` (each
 * once, in the order the file's keys name them): a heading per section, its
 * help, and a table of its keys with type, whether required, what is
 * allowed, default, unit and help.  Returns 0, or -1 when writing failed. */
int tt_key_rows_markdown(FILE *stream, const tt_key_table *top);

/* Calls `visit` for every table reachable from `top`, each once, in the
 * order tt_key_rows_markdown() documents them (for tests); stops early
 * and returns 1 when `visit` returns nonzero. */
int tt_key_rows_walk(const tt_key_table *top, int (*visit)(void *user, const tt_key_table *table),
                     void *user);

#endif
