/* yaml_out.h: YAML output through libyaml's emitter.
 *
 * A thin writer for the block mappings the tool prints and saves: one
 * "key: value" a line, nested mappings for grouped results, numbers in
 * shortest round-trip form (numfmt.h).  Errors are sticky: after the first
 * failure every call does nothing and tt_yaml_out_finish() reports it. */
#ifndef TT_YAML_OUT_H
#define TT_YAML_OUT_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <yaml.h>

#include "status.h"

typedef struct {
  yaml_emitter_t emitter;
  int failed;
  int started;
} tt_yaml_out;

/* Starts a document whose root is a block mapping, written to `stream`
 * (not closed by the writer).  Returns TT_OK or TT_ERR_NOMEM; after a
 * failure the other calls do nothing and tt_yaml_out_finish() reports
 * it, so a caller may check either. */
tt_status tt_yaml_out_start(tt_yaml_out *out, FILE *stream);

void tt_yaml_out_double(tt_yaml_out *out, const char *key, double value);
void tt_yaml_out_uint(tt_yaml_out *out, const char *key, uint64_t value);
void tt_yaml_out_string(tt_yaml_out *out, const char *key, const char *value);
void tt_yaml_out_bool(tt_yaml_out *out, const char *key, int value);

/* A plain scalar written as given (for example a signed integer). */
void tt_yaml_out_raw(tt_yaml_out *out, const char *key, const char *plain_text);

/* Opens a nested block mapping under `key`; close it with
 * tt_yaml_out_end_map(). */
void tt_yaml_out_begin_map(tt_yaml_out *out, const char *key);
void tt_yaml_out_end_map(tt_yaml_out *out);

/* `node` of the parsed document `doc` and everything below it under
 * `key`, each scalar, mapping and sequence in the style it was read in
 * (a document embedded in another: awesio.h). */
void tt_yaml_out_node(tt_yaml_out *out, const char *key, yaml_document_t *doc,
                      const yaml_node_t *node);

/* Opens a flow sequence of numbers under `key`. */
void tt_yaml_out_begin_list(tt_yaml_out *out, const char *key);
void tt_yaml_out_list_double(tt_yaml_out *out, double value);
void tt_yaml_out_end_list(tt_yaml_out *out);

/* A block sequence of mappings under `key`: begin it, then for each item
 * tt_yaml_out_begin_item() ... tt_yaml_out_end_map(), then
 * tt_yaml_out_end_list(). */
void tt_yaml_out_begin_block_list(tt_yaml_out *out, const char *key);
void tt_yaml_out_begin_item(tt_yaml_out *out);
/* The same item as a block mapping, for items of many keys. */
void tt_yaml_out_begin_block_item(tt_yaml_out *out);

/* A block sequence of strings under `key` (an empty one as []). */
void tt_yaml_out_string_list(tt_yaml_out *out, const char *key, const char *const *values,
                             size_t count);

/* Closes the root mapping and the document, flushes, and releases the
 * emitter.  Returns TT_OK, or what failed first: TT_ERR_IO (a write),
 * TT_ERR_NOMEM (memory), TT_ERR_INVALID (events out of order: a bug). */
tt_status tt_yaml_out_finish(tt_yaml_out *out);

#endif
