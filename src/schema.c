/* schema.c: the strict YAML walker (schema.h). */
#include "schema.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- walking context and errors ----------------------------------------- */


tt_mark tt_schema_mark(const yaml_node_t *node) {
  tt_mark mark = {node->start_mark.line + 1, node->start_mark.column + 1};
  return mark;
}

tt_status tt_schema_fail(tt_schema *ctx, const yaml_node_t *node, tt_status code,
                         const char *format, ...) {
  if (ctx->diag->code != TT_OK) return ctx->diag->code;
  char message[TT_DIAG_MESSAGE_SIZE];
  va_list args;
  va_start(args, format);
  vsnprintf(message, sizeof message, format, args);
  va_end(args);
  tt_mark mark = node != NULL ? tt_schema_mark(node) : (tt_mark){0, 0};
  return tt_diag_set(ctx->diag, code, ctx->path, mark.line, mark.column, "%s",
                     message);
}

const char *tt_schema_kind_name(const yaml_node_t *node) {
  switch (node->type) {
    case YAML_SCALAR_NODE: return "a scalar";
    case YAML_SEQUENCE_NODE: return "a sequence";
    case YAML_MAPPING_NODE: return "a mapping";
    default: return "an empty node";
  }
}

const char *tt_schema_text(const yaml_node_t *node) {
  return (const char *)node->data.scalar.value;
}

/* "system.airborne_mass" from a prefix and a key; prefix may be "". */
void tt_schema_join_key(char *out, size_t size, const char *prefix, const char *key) {
  if (prefix[0] == '\0') {
    snprintf(out, size, "%s", key);
  } else {
    snprintf(out, size, "%s.%s", prefix, key);
  }
}

void tt_schema_list_keys(char *out, size_t size, const tt_key_spec *specs, size_t count) {
  size_t used = 0;
  out[0] = '\0';
  for (size_t i = 0; i < count && used < size; ++i) {
    int written = snprintf(out + used, size - used, "%s%s", i ? ", " : "", specs[i].key);
    if (written < 0) break;
    used += (size_t)written;
  }
}

/* The edit distance (insertions, deletions, substitutions and swaps of
 * neighbours) between a and b, or more than `cap` once it exceeds it; for
 * the "did you mean" of an unknown key, so keys are short. */
static size_t edit_distance(const char *a, const char *b, size_t cap) {
  enum { MAX = 64 };
  const size_t n = strlen(a), m = strlen(b);
  if (n >= MAX || m >= MAX) return cap + 1;
  if ((n > m ? n - m : m - n) > cap) return cap + 1;
  size_t d[MAX + 1][MAX + 1];
  for (size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (size_t i = 1; i <= n; ++i) {
    for (size_t j = 1; j <= m; ++j) {
      size_t best = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
      if (d[i - 1][j] + 1 < best) best = d[i - 1][j] + 1;
      if (d[i][j - 1] + 1 < best) best = d[i][j - 1] + 1;
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] &&
          d[i - 2][j - 2] + 1 < best) {
        best = d[i - 2][j - 2] + 1;
      }
      d[i][j] = best;
    }
  }
  return d[n][m];
}

/* The key of the table nearest to `text` (within 2 edits, or a third of
 * its length for long keys), or NULL. */
static const char *nearest_key(const char *text, const tt_key_spec *specs, size_t count) {
  size_t cap = strlen(text) / 3;
  if (cap < 2) cap = 2;
  const char *best = NULL;
  size_t best_distance = cap + 1;
  for (size_t i = 0; i < count; ++i) {
    const size_t distance = edit_distance(text, specs[i].key, cap);
    if (distance < best_distance) {
      best_distance = distance;
      best = specs[i].key;
    }
  }
  return best;
}

/* Matches the keys of a mapping node against a table: fills found[i] with
 * the value node of specs[i] (NULL when absent).  Unknown keys, duplicate
 * keys, non-scalar keys, missing required keys and values of the wrong
 * node kind are errors. */
tt_status tt_schema_match(tt_schema *ctx, const yaml_node_t *map, const char *prefix,
                            const tt_key_spec *specs, size_t count, yaml_node_t **found,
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
      return tt_schema_fail(ctx, key, TT_ERR_SCHEMA, "keys must be plain names, found %s",
                     tt_schema_kind_name(key));
    }
    size_t index = count;
    for (size_t i = 0; i < count; ++i) {
      if (strcmp(tt_schema_text(key), specs[i].key) == 0) index = i;
    }
    if (index == count) {
      char allowed[512], hint[96] = "";
      tt_schema_list_keys(allowed, sizeof allowed, specs, count);
      const char *near = nearest_key(tt_schema_text(key), specs, count);
      if (near != NULL) snprintf(hint, sizeof hint, " (did you mean '%s'?)", near);
      return tt_schema_fail(ctx, key, TT_ERR_SCHEMA, "unknown key '%s'%s%s%s; allowed: %s",
                     tt_schema_text(key), prefix[0] ? " in " : "", prefix, hint, allowed);
    }
    tt_schema_join_key(where, sizeof where, prefix, specs[index].key);
    if (found[index] != NULL) {
      tt_mark first = tt_schema_mark(found_keys ? found_keys[index] : found[index]);
      return tt_schema_fail(ctx, key, TT_ERR_SCHEMA,
                     "duplicate key '%s' (first given at line %zu); give each key once",
                     where, first.line);
    }
    found[index] = value;
    if (found_keys) found_keys[index] = key;
    const tt_value_kind kind = specs[index].kind;
    if (kind == TT_KIND_MAPPING && value->type != YAML_MAPPING_NODE) {
      return tt_schema_fail(ctx, value, TT_ERR_SCHEMA, "'%s' must be a mapping, found %s",
                     where, tt_schema_kind_name(value));
    }
    if (kind == TT_KIND_SEQUENCE && value->type != YAML_SEQUENCE_NODE) {
      return tt_schema_fail(ctx, value, TT_ERR_SCHEMA, "'%s' must be a sequence [a, b], found %s",
                     where, tt_schema_kind_name(value));
    }
    if (kind != TT_KIND_MAPPING && kind != TT_KIND_SEQUENCE && kind != TT_KIND_ANY &&
        value->type != YAML_SCALAR_NODE) {
      return tt_schema_fail(ctx, value, TT_ERR_SCHEMA, "'%s' must be %s, found %s", where,
                     kind == TT_KIND_STRING ? "a string" : "a number", tt_schema_kind_name(value));
    }
  }
  for (size_t i = 0; i < count; ++i) {
    if (specs[i].required && found[i] == NULL) {
      tt_schema_join_key(where, sizeof where, prefix, specs[i].key);
      return tt_schema_fail(ctx, map, TT_ERR_SCHEMA, "missing required key '%s'", where);
    }
  }
  return TT_OK;
}

/* ---- scalars ------------------------------------------------------------ */

static int tt_schema_is_plain(const yaml_node_t *node) {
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

void tt_schema_describe_bounds(char *out, size_t size, const tt_key_spec *spec) {
  const char *unit = spec->unit;
  const char *space = unit[0] ? " " : "";
  char lower[64] = "";
  if (spec->lower == TT_LOWER_POSITIVE) snprintf(lower, sizeof lower, "> %g%s%s", spec->min, space, unit);
  if (spec->lower == TT_LOWER_AT_LEAST) snprintf(lower, sizeof lower, ">= %g%s%s", spec->min, space, unit);
  if (isinf(spec->max)) {
    snprintf(out, size, "a finite number%s%s%s", lower[0] ? " " : "", lower,
             spec->allow_infinity ? ", or .inf" : "");
  } else if (spec->kind == TT_KIND_INTEGER) {
    /* whole numbers: the bound written out, not rounded */
    snprintf(out, size, "%s%s<= %.0f", lower, lower[0] ? " and " : "", spec->max);
  } else if (lower[0]) {
    snprintf(out, size, "%s and <= %g%s%s", lower, spec->max, space, unit);
  } else {
    snprintf(out, size, "<= %g%s%s", spec->max, space, unit);
  }
}

static tt_status check_bounds(tt_schema *ctx, const yaml_node_t *node, const char *where,
                              const tt_key_spec *spec, double value) {
  int ok = 1;
  if (spec->lower == TT_LOWER_POSITIVE && !(value > spec->min)) ok = 0;
  if (spec->lower == TT_LOWER_AT_LEAST && !(value >= spec->min)) ok = 0;
  if (value > spec->max && !(isinf(value) && spec->allow_infinity)) ok = 0;
  if (!ok) {
    char allowed[160];
    tt_schema_describe_bounds(allowed, sizeof allowed, spec);
    return tt_schema_fail(ctx, node, TT_ERR_RANGE, "'%s' is %s: must be %s", where,
                   tt_schema_text(node), allowed);
  }
  return TT_OK;
}

/* 1 when `text` is all of a plain decimal number,
 * [+-]digits[.digits][e[+-]digits]. */
static int is_decimal_text(const char *text) {
  int digits = 0;
  for (const char *p = text; *p; ++p) {
    if (*p >= '0' && *p <= '9') {
      digits = 1;
    } else if (strchr("+-.eE", *p) == NULL) {
      return 0;
    }
  }
  char *end = NULL;
  if (digits) (void)strtod(text, &end);
  return digits && end != text && *end == '\0';
}

/* A plain decimal number: [+-]digits[.digits][e[+-]digits], or .inf when
 * the spec allows it. */
tt_status tt_schema_number(tt_schema *ctx, const yaml_node_t *node, const char *where,
                              const tt_key_spec *spec, double *out) {
  const char *text = tt_schema_text(node);
  char allowed[160];
  tt_schema_describe_bounds(allowed, sizeof allowed, spec);
  if (!tt_schema_is_plain(node)) {
    /* the quotes are the fix only when what they hold is a number */
    return tt_schema_fail(ctx, node, TT_ERR_RANGE,
                          "'%s' must be a number (%s), found the quoted string \"%s\"%s", where,
                          allowed, text, is_decimal_text(text) ? "; remove the quotes" : "");
  }
  int sign;
  if (is_yaml_infinity(text, &sign) || is_yaml_nan(text)) {
    if (spec->allow_infinity && sign > 0 && !is_yaml_nan(text)) {
      *out = INFINITY;
      return TT_OK;
    }
    return tt_schema_fail(ctx, node, TT_ERR_RANGE, "'%s' is %s: must be %s", where, text, allowed);
  }
  if (!is_decimal_text(text)) {
    return tt_schema_fail(ctx, node, TT_ERR_RANGE, "'%s' must be a number (%s), found '%s'",
                   where, allowed, text);
  }
  errno = 0;
  const double value = strtod(text, NULL);
  if (errno == ERANGE || !isfinite(value)) {
    return tt_schema_fail(ctx, node, TT_ERR_RANGE,
                   "'%s' is %s, which a double cannot hold: must be %s", where, text,
                   allowed);
  }
  if (check_bounds(ctx, node, where, spec, value) != TT_OK) return ctx->diag->code;
  *out = value;
  return TT_OK;
}

tt_status tt_schema_integer(tt_schema *ctx, const yaml_node_t *node, const char *where,
                               const tt_key_spec *spec, uint64_t *out) {
  const char *text = tt_schema_text(node);
  char allowed[160];
  tt_schema_describe_bounds(allowed, sizeof allowed, spec);
  const char *p = text;
  if (*p == '+') ++p;
  int ok = tt_schema_is_plain(node) && *p != '\0';
  for (const char *q = p; ok && *q; ++q) {
    if (*q < '0' || *q > '9') ok = 0;
  }
  if (!ok) {
    return tt_schema_fail(ctx, node, TT_ERR_RANGE, "'%s' must be a whole number (%s), found '%s'",
                   where, allowed, text);
  }
  errno = 0;
  unsigned long long value = strtoull(p, NULL, 10);
  /* compare as whole numbers: 2^53 + 1 must not round to the bound */
  const unsigned long long max = spec->max >= 18446744073709551615.0
                                     ? ~0ULL
                                     : (unsigned long long)spec->max;
  if (errno == ERANGE || value > max ||
      (spec->lower == TT_LOWER_AT_LEAST && (double)value < spec->min) ||
      (spec->lower == TT_LOWER_POSITIVE && !((double)value > spec->min))) {
    return tt_schema_fail(ctx, node, TT_ERR_RANGE, "'%s' is %s: must be a whole number %s",
                   where, text, allowed);
  }
  *out = (uint64_t)value;
  return TT_OK;
}

/* Reads an optional number: the default when the node is absent. */
tt_status tt_schema_read_number(tt_schema *ctx, yaml_node_t *node, const char *prefix,
                             const tt_key_spec *spec, double *out) {
  if (node == NULL) {
    *out = spec->fallback;
    return TT_OK;
  }
  char where[256];
  tt_schema_join_key(where, sizeof where, prefix, spec->key);
  return tt_schema_number(ctx, node, where, spec, out);
}

/* ---- stored rows ---------------------------------------------------------- */

void tt_schema_list_choices(char *out, size_t size, const tt_key_spec *row) {
  size_t used = 0;
  out[0] = '\0';
  for (size_t i = 0; i < row->choice_count && used < size; ++i) {
    const tt_key_choice *c = &row->choices[i];
    int written = c->note != NULL
                      ? snprintf(out + used, size - used, "%s%s (%s)", i ? ", " : "", c->name, c->note)
                      : snprintf(out + used, size - used, "%s%s", i ? ", " : "", c->name);
    if (written < 0) break;
    used += (size_t)written;
  }
}

void tt_schema_rows_defaults(const tt_key_spec *rows, size_t count, void *base) {
  unsigned char *bytes = base;
  for (size_t i = 0; i < count; ++i) {
    const tt_key_spec *row = &rows[i];
    if (row->required) continue;
    void *field = bytes + row->offset;
    switch (row->store) {
      case TT_STORE_DOUBLE: *(double *)field = row->fallback; break;
      case TT_STORE_SIZE: *(size_t *)field = (size_t)row->fallback; break;
      case TT_STORE_UINT64: *(uint64_t *)field = (uint64_t)row->fallback; break;
      case TT_STORE_CHOICE: *(int *)field = (int)row->fallback; break;
      case TT_STORE_TEXT:
        /* the first choice is the default */
        if (row->choice_count > 0) {
          snprintf(field, row->text_size, "%s", row->choices[0].name);
        } else {
          /* free text: its default_text, or empty */
          snprintf(field, row->text_size, "%s", row->default_text != NULL ? row->default_text : "");
        }
        break;
      case TT_STORE_NONE: break;
    }
    if (row->write == TT_WRITE_IF_GIVEN) *(int *)(bytes + row->given_offset) = 0;
  }
}

static tt_status read_choice(tt_schema *ctx, const yaml_node_t *node, const char *where,
                             const tt_key_spec *row, int *out) {
  const char *text = tt_schema_text(node);
  for (size_t i = 0; i < row->choice_count; ++i) {
    if (strcmp(text, row->choices[i].name) == 0) {
      *out = row->choices[i].value;
      return TT_OK;
    }
  }
  char allowed[512];
  tt_schema_list_choices(allowed, sizeof allowed, row);
  return tt_schema_fail(ctx, node, TT_ERR_SCHEMA, "'%s' is '%s'; allowed: %s", where, text,
                        allowed);
}

tt_status tt_schema_read_row(tt_schema *ctx, const yaml_node_t *node, const char *prefix,
                             const tt_key_spec *row, void *base) {
  unsigned char *bytes = base;
  void *field = bytes + row->offset;
  if (row->store == TT_STORE_NONE) return TT_OK;
  if (row->write == TT_WRITE_IF_GIVEN) *(int *)(bytes + row->given_offset) = node != NULL;
  if (node == NULL) {
    if (!row->required) tt_schema_rows_defaults(row, 1, base);
    return TT_OK;
  }
  char where[256];
  tt_schema_join_key(where, sizeof where, prefix, row->key);
  switch (row->store) {
    case TT_STORE_DOUBLE: return tt_schema_number(ctx, node, where, row, field);
    case TT_STORE_SIZE:
    case TT_STORE_UINT64: {
      /* a whole-number row may also take named values ("auto") */
      for (size_t i = 0; i < row->choice_count; ++i) {
        if (tt_schema_is_plain(node) && strcmp(tt_schema_text(node), row->choices[i].name) == 0) {
          if (row->store == TT_STORE_SIZE) {
            *(size_t *)field = (size_t)row->choices[i].value;
          } else {
            *(uint64_t *)field = (uint64_t)row->choices[i].value;
          }
          return TT_OK;
        }
      }
      uint64_t value = 0;
      if (tt_schema_integer(ctx, node, where, row, &value) != TT_OK) return ctx->diag->code;
      if (row->store == TT_STORE_SIZE) {
        *(size_t *)field = (size_t)value;
      } else {
        *(uint64_t *)field = value;
      }
      return TT_OK;
    }
    case TT_STORE_CHOICE:
      if (row->check != NULL) return row->check(ctx, node, where, row, field);
      return read_choice(ctx, node, where, row, field);
    case TT_STORE_TEXT:
      if (row->check != NULL) return row->check(ctx, node, where, row, field);
      snprintf(field, row->text_size, "%s", tt_schema_text(node));
      return TT_OK;
    case TT_STORE_NONE: break;
  }
  return TT_OK;
}

tt_status tt_schema_read_rows(tt_schema *ctx, const yaml_node_t *map, const char *prefix,
                              const tt_key_spec *rows, size_t count, void *base,
                              yaml_node_t **found, yaml_node_t **found_keys) {
  if (tt_schema_match(ctx, map, prefix, rows, count, found, found_keys) != TT_OK) {
    return ctx->diag->code;
  }
  for (size_t i = 0; i < count; ++i) {
    if (tt_schema_read_row(ctx, found[i], prefix, &rows[i], base) != TT_OK) return ctx->diag->code;
  }
  return TT_OK;
}

tt_status tt_schema_copy_string(tt_schema *ctx, const yaml_node_t *node, char **out) {
  *out = strdup(tt_schema_text(node));
  if (*out == NULL) return tt_schema_fail(ctx, node, TT_ERR_NOMEM, "out of memory");
  return TT_OK;
}


int tt_schema_parser_out_of_memory(const yaml_parser_t *parser) {
  return parser->error == YAML_MEMORY_ERROR || parser->error == YAML_NO_ERROR;
}

tt_status tt_schema_syntax_error(tt_schema *ctx, const yaml_parser_t *parser) {
  const yaml_mark_t *mark = &parser->problem_mark;
  if (tt_schema_parser_out_of_memory(parser)) {
    /* not the file's fault: libyaml ran out of memory reading it */
    return tt_diag_set(ctx->diag, TT_ERR_NOMEM, ctx->path, 0, 0, "out of memory reading the YAML");
  }
  if (parser->context != NULL) {
    return tt_diag_set(ctx->diag, TT_ERR_SYNTAX, ctx->path, mark->line + 1, mark->column + 1,
                       "malformed YAML: %s %s (line %zu)", parser->problem,
                       parser->context, parser->context_mark.line + 1);
  }
  return tt_diag_set(ctx->diag, TT_ERR_SYNTAX, ctx->path, mark->line + 1, mark->column + 1,
                     "malformed YAML: %s", parser->problem ? parser->problem : "unknown error");
}

/* Reads a whole file into a new NUL-terminated buffer, at most
 * TT_SCHEMA_MAX_BYTES of it: a larger input (or an endless one, such as
 * /dev/zero) is refused where the limit is reached, before it is held. */
tt_status tt_schema_read_file(const char *path, unsigned char **data, size_t *length, tt_diag *diag) {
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
    if (used > TT_SCHEMA_MAX_BYTES) {
      /* where the limit was passed, for the message */
      size_t line = 1, column = 1;
      for (size_t i = 0; i < TT_SCHEMA_MAX_BYTES; ++i) {
        if (buffer[i] == '\n') {
          ++line;
          column = 1;
        } else {
          ++column;
        }
      }
      free(buffer);
      fclose(file);
      return tt_diag_set(diag, TT_ERR_IO, path, line, column,
                         "the file is larger than %d MiB, the limit for a problem file: a "
                         "problem file is a few kB of YAML",
                         (int)(TT_SCHEMA_MAX_BYTES >> 20));
    }
    const size_t grown_size = 2 * capacity < TT_SCHEMA_MAX_BYTES + 1 ? 2 * capacity
                                                                     : TT_SCHEMA_MAX_BYTES + 1;
    unsigned char *grown = realloc(buffer, grown_size + 1);
    if (grown == NULL) {
      free(buffer);
      buffer = NULL;
      break;
    }
    buffer = grown;
    capacity = grown_size;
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

tt_status tt_schema_check_depth(tt_schema *ctx, const unsigned char *data, size_t length) {
  yaml_parser_t parser;
  if (!yaml_parser_initialize(&parser)) {
    return tt_diag_set(ctx->diag, TT_ERR_NOMEM, ctx->path, 0, 0, "out of memory");
  }
  yaml_parser_set_input_string(&parser, data, length);
  tt_status status = TT_OK;
  size_t depth = 0;
  for (;;) {
    yaml_event_t event;
    if (!yaml_parser_parse(&parser, &event)) {
      /* the loader reports a syntax error; memory running out is said here */
      if (tt_schema_parser_out_of_memory(&parser)) status = tt_schema_syntax_error(ctx, &parser);
      break;
    }
    const yaml_event_type_t type = event.type;
    if (type == YAML_MAPPING_START_EVENT || type == YAML_SEQUENCE_START_EVENT) {
      if (++depth > TT_SCHEMA_MAX_DEPTH) {
        status = tt_diag_set(ctx->diag, TT_ERR_SCHEMA, ctx->path, event.start_mark.line + 1,
                             event.start_mark.column + 1,
                             "mappings and lists nest deeper than %d levels here, the limit for "
                             "a problem file (its own sections nest 4 deep)",
                             TT_SCHEMA_MAX_DEPTH);
      }
    } else if (type == YAML_MAPPING_END_EVENT || type == YAML_SEQUENCE_END_EVENT) {
      if (depth > 0) --depth;
    }
    yaml_event_delete(&event);
    if (status != TT_OK || type == YAML_STREAM_END_EVENT) break;
  }
  yaml_parser_delete(&parser);
  return status;
}

