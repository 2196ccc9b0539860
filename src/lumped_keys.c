/* lumped_keys.c: the lumped: rows (lumped_keys.h).  One table with its own
 * struct, tt_lumped_options, so that it can move with the lumped model. */
#include "lumped_keys.h"

#include <stddef.h>

#define LUMPED_KEYS(X)                                                                       \
  X(LUMP_SEGMENTS, "segments_per_element", TT_KIND_INTEGER, 0, TT_LOWER_AT_LEAST, 1,         \
    TT_LUMPED_SEGMENTS_MAX, 0, TT_LUMPED_SEGMENTS_DEFAULT, "",                               \
    "k: springs per primary and per secondary of the lumped tether",                         \
    TT_STORED(TT_STORE_SIZE, tt_lumped_options, segments_per_element),                       \
    .phrase = "%s segment(s) per element")                                                   \
  X(LUMP_DAMPING, "damping_ratio", TT_KIND_NUMBER, 0, TT_LOWER_AT_LEAST, 0, 1, 0,            \
    TT_LUMPED_DAMPING_DEFAULT, "", "zeta: every segment's axial-mode damping ratio",         \
    TT_STORED(TT_STORE_DOUBLE, tt_lumped_options, damping_ratio),                            \
    .phrase = "damping ratio %s")                                                            \
  X(LUMP_TOLERANCE, "tolerance", TT_KIND_NUMBER, 0, TT_LOWER_AT_LEAST, 1e-12, 0.1, 0,        \
    TT_LUMPED_TOLERANCE_DEFAULT, "",                                                         \
    "the largest relative energy-balance residual of the lumped model's integration",       \
    TT_STORED(TT_STORE_DOUBLE, tt_lumped_options, tolerance), .phrase = "energy tolerance %s")
static const tt_key_spec lumped_rows[] = {LUMPED_KEYS(TT_KEY_ROW)};

const tt_key_table tt_lumped_keys = {
    "lumped",
    "Optional: the settings of the lumped-mass model (`--model lumped`, `design.truth_model: "
    "lumped`; README, Tether inertia).",
    lumped_rows, TT_KEY_COUNT(lumped_rows), 0};

/* The defaults are the rows' (declared in lumped.h). */
void tt_lumped_options_default(tt_lumped_options *options) {
  tt_schema_rows_defaults(tt_lumped_keys.rows, tt_lumped_keys.count, options);
}
