/* yaml_out.c: block-mapping writer over yaml_emitter_t. */
#include "yaml_out.h"

#include <inttypes.h>
#include <regex.h>
#include <stdlib.h>
#include <string.h>

#include "numfmt.h"
#include "utf8.h"

static void emit(tt_yaml_out *out, yaml_event_t *event) {
  if (out->failed) {
    yaml_event_delete(event);
    return;
  }
  if (!yaml_emitter_emit(&out->emitter, event)) out->failed = 1;
}

/* 1 when a YAML 1.1 or 1.2 reader would resolve `text`, written as a
 * plain scalar, as something other than a string: null, a boolean, a
 * number (any base, sexagesimal, .inf, .nan), a date, a merge key.
 * libyaml's emitter does not know these types and writes such a string
 * plain ("description: yes" reads back as true). */
static int resolves_as_non_string(const char *text) {
  static const char *const words[] = {
      "", "~", "null", "Null", "NULL", "true", "True", "TRUE", "false", "False", "FALSE",
      "yes", "Yes", "YES", "no", "No", "NO", "on", "On", "ON", "off", "Off", "OFF",
      "y", "Y", "n", "N", "<<", "="};
  for (size_t i = 0; i < sizeof words / sizeof words[0]; ++i) {
    if (strcmp(text, words[i]) == 0) return 1;
  }
  if (strchr("+-.0123456789", text[0]) == NULL) return 0;
  static const char number_or_date[] =
      "^([-+]?(0b[01_]+|0o?[0-7_]+|0x[0-9a-fA-F_]+|[0-9][0-9_]*(:[0-5]?[0-9])*(\\.[0-9_]*)?"
      "([eE][-+]?[0-9]+)?|\\.[0-9_]+([eE][-+]?[0-9]+)?|\\.(inf|Inf|INF|nan|NaN|NAN))"
      "|[0-9]{4}-[0-9]{1,2}-[0-9]{1,2}([Tt ].*)?)$";
  regex_t pattern;
  if (regcomp(&pattern, number_or_date, REG_EXTENDED | REG_NOSUB) != 0) return 1; /* quote */
  const int match = regexec(&pattern, text, 0, NULL, 0) == 0;
  regfree(&pattern);
  return match;
}

static void scalar(tt_yaml_out *out, const char *text, int plain) {
  yaml_event_t event;
  if (out->failed) return;
  /* libyaml refuses text that is not UTF-8 (a Latin-1 file name): its
   * bytes are written as U+FFFD rather than the file failing */
  char *repaired = NULL;
  if (!tt_utf8_valid(text)) {
    if ((repaired = tt_utf8_repaired(text)) == NULL) {
      out->failed = 1;
      return;
    }
    text = repaired;
  }
  /* a string YAML would read as another type is quoted (single quotes,
   * or double ones where the text needs escapes) */
  const yaml_scalar_style_t style = plain                           ? YAML_PLAIN_SCALAR_STYLE
                                    : resolves_as_non_string(text) ? YAML_SINGLE_QUOTED_SCALAR_STYLE
                                                                   : YAML_ANY_SCALAR_STYLE;
  const int made = yaml_scalar_event_initialize(&event, NULL, NULL, (yaml_char_t *)(uintptr_t)text,
                                                (int)strlen(text), 1, 1, style);
  free(repaired);
  if (!made) {
    out->failed = 1; /* the text is UTF-8 here: out of memory */
    return;
  }
  emit(out, &event);
}

tt_status tt_yaml_out_start(tt_yaml_out *out, FILE *stream) {
  out->failed = 0;
  out->started = 0;
  if (!yaml_emitter_initialize(&out->emitter)) {
    out->failed = 1; /* every later call does nothing */
    return TT_ERR_NOMEM;
  }
  out->started = 1;
  yaml_emitter_set_output_file(&out->emitter, stream);
  yaml_emitter_set_unicode(&out->emitter, 1);
  yaml_emitter_set_width(&out->emitter, -1);
  yaml_event_t event;
  yaml_stream_start_event_initialize(&event, YAML_UTF8_ENCODING);
  emit(out, &event);
  yaml_document_start_event_initialize(&event, NULL, NULL, NULL, 1);
  emit(out, &event);
  yaml_mapping_start_event_initialize(&event, NULL, NULL, 1, YAML_BLOCK_MAPPING_STYLE);
  emit(out, &event);
  return TT_OK;
}

void tt_yaml_out_double(tt_yaml_out *out, const char *key, double value) {
  char text[TT_NUMFMT_SIZE];
  scalar(out, key, 1);
  scalar(out, tt_numfmt_double(text, value), 1);
}

void tt_yaml_out_uint(tt_yaml_out *out, const char *key, uint64_t value) {
  char text[32];
  snprintf(text, sizeof text, "%" PRIu64, value);
  scalar(out, key, 1);
  scalar(out, text, 1);
}

void tt_yaml_out_string(tt_yaml_out *out, const char *key, const char *value) {
  scalar(out, key, 1);
  scalar(out, value, 0);
}

void tt_yaml_out_bool(tt_yaml_out *out, const char *key, int value) {
  scalar(out, key, 1);
  scalar(out, value ? "true" : "false", 1);
}

void tt_yaml_out_raw(tt_yaml_out *out, const char *key, const char *plain_text) {
  scalar(out, key, 1);
  scalar(out, plain_text, 1);
}

void tt_yaml_out_begin_map(tt_yaml_out *out, const char *key) {
  yaml_event_t event;
  scalar(out, key, 1);
  yaml_mapping_start_event_initialize(&event, NULL, NULL, 1, YAML_BLOCK_MAPPING_STYLE);
  emit(out, &event);
}

/* One node of `doc` and all below it, each scalar in the style it was
 * read in. */
static void replay(tt_yaml_out *out, yaml_document_t *doc, const yaml_node_t *node) {
  yaml_event_t event;
  if (out->failed || node == NULL) return;
  int made = 0;
  if (node->type == YAML_SCALAR_NODE) {
    made = yaml_scalar_event_initialize(&event, NULL, NULL, node->data.scalar.value,
                                        (int)node->data.scalar.length, 1, 1,
                                        node->data.scalar.style);
    if (made) emit(out, &event);
  } else if (node->type == YAML_SEQUENCE_NODE) {
    made = yaml_sequence_start_event_initialize(&event, NULL, NULL, 1, node->data.sequence.style);
    if (made) emit(out, &event);
    for (yaml_node_item_t *item = node->data.sequence.items.start;
         made && item < node->data.sequence.items.top; ++item) {
      replay(out, doc, yaml_document_get_node(doc, *item));
    }
    if (made && (made = yaml_sequence_end_event_initialize(&event))) emit(out, &event);
  } else if (node->type == YAML_MAPPING_NODE) {
    made = yaml_mapping_start_event_initialize(&event, NULL, NULL, 1, node->data.mapping.style);
    if (made) emit(out, &event);
    for (yaml_node_pair_t *pair = node->data.mapping.pairs.start;
         made && pair < node->data.mapping.pairs.top; ++pair) {
      replay(out, doc, yaml_document_get_node(doc, pair->key));
      replay(out, doc, yaml_document_get_node(doc, pair->value));
    }
    if (made && (made = yaml_mapping_end_event_initialize(&event))) emit(out, &event);
  }
  if (!made) out->failed = 1;
}

void tt_yaml_out_node(tt_yaml_out *out, const char *key, yaml_document_t *doc,
                      const yaml_node_t *node) {
  scalar(out, key, 1);
  replay(out, doc, node);
}

void tt_yaml_out_end_map(tt_yaml_out *out) {
  yaml_event_t event;
  yaml_mapping_end_event_initialize(&event);
  emit(out, &event);
}

/* `key`, then the start of a sequence of `style` under it. */
static void sequence_start(tt_yaml_out *out, const char *key, yaml_sequence_style_t style) {
  yaml_event_t event;
  scalar(out, key, 1);
  yaml_sequence_start_event_initialize(&event, NULL, NULL, 1, style);
  emit(out, &event);
}

void tt_yaml_out_begin_list(tt_yaml_out *out, const char *key) {
  sequence_start(out, key, YAML_FLOW_SEQUENCE_STYLE);
}

void tt_yaml_out_list_double(tt_yaml_out *out, double value) {
  char text[TT_NUMFMT_SIZE];
  scalar(out, tt_numfmt_double(text, value), 1);
}

void tt_yaml_out_end_list(tt_yaml_out *out) {
  yaml_event_t event;
  yaml_sequence_end_event_initialize(&event);
  emit(out, &event);
}

void tt_yaml_out_begin_block_list(tt_yaml_out *out, const char *key) {
  sequence_start(out, key, YAML_BLOCK_SEQUENCE_STYLE);
}

void tt_yaml_out_begin_item(tt_yaml_out *out) {
  yaml_event_t event;
  yaml_mapping_start_event_initialize(&event, NULL, NULL, 1, YAML_FLOW_MAPPING_STYLE);
  emit(out, &event);
}

void tt_yaml_out_begin_block_item(tt_yaml_out *out) {
  yaml_event_t event;
  yaml_mapping_start_event_initialize(&event, NULL, NULL, 1, YAML_BLOCK_MAPPING_STYLE);
  emit(out, &event);
}

void tt_yaml_out_string_list(tt_yaml_out *out, const char *key, const char *const *values,
                             size_t count) {
  sequence_start(out, key, count ? YAML_BLOCK_SEQUENCE_STYLE : YAML_FLOW_SEQUENCE_STYLE);
  for (size_t i = 0; i < count; ++i) scalar(out, values[i], 0);
  tt_yaml_out_end_list(out);
}

tt_status tt_yaml_out_finish(tt_yaml_out *out) {
  if (!out->started) return TT_ERR_NOMEM;
  yaml_event_t event;
  yaml_mapping_end_event_initialize(&event);
  emit(out, &event);
  yaml_document_end_event_initialize(&event, 1);
  emit(out, &event);
  yaml_stream_end_event_initialize(&event);
  emit(out, &event);
  if (!out->failed && !yaml_emitter_flush(&out->emitter)) out->failed = 1;
  /* an event that could not be made (out of memory) leaves no error in
   * the emitter */
  const yaml_error_type_t error = out->emitter.error;
  yaml_emitter_delete(&out->emitter);
  out->started = 0;
  if (!out->failed) return TT_OK;
  if (error == YAML_WRITER_ERROR) return TT_ERR_IO;
  return error == YAML_EMITTER_ERROR ? TT_ERR_INVALID : TT_ERR_NOMEM;
}
