/* lumped_keys.h: the lumped: section of a problem file, the lumped-mass
 * model's settings (lumped.h, MODEL.md section 13), as key rows over
 * tt_lumped_options: read by the loader, written back by the optimum
 * writer and optimize.yaml's lumped_recheck:, phrased by the review, and
 * the source of tt_lumped_options_default(). */
#ifndef TT_LUMPED_KEYS_H
#define TT_LUMPED_KEYS_H

#include "lumped.h"
#include "schema.h"

/* The section (path "lumped"), its rows over a tt_lumped_options. */
extern const tt_key_table tt_lumped_keys;

#endif
