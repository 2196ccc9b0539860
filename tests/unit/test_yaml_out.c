/* test_yaml_out.c: the YAML writer (yaml_out.h), read back with libyaml's
 * parser.
 *
 * 1. Strings that YAML would take for something else (yes, null, 1e3,
 *    0x1, .inf, 12:30, ~), or that carry its syntax (": ", "# ", a
 *    leading "- ", quotes, brackets), leading and trailing spaces, line
 *    breaks, tabs, non-ASCII: each reads back as the same text, and as a
 *    quoted scalar where a plain one would be resolved as another type.
 * 2. Text that is not UTF-8 reads back with U+FFFD for its bad bytes.
 * 3. Numbers, whole numbers, booleans, nested mappings, flow lists and
 *    block lists of mappings read back as written; an empty string list
 *    is [].
 * 4. Errors: events out of order are TT_ERR_INVALID, a stream that cannot
 *    be written is TT_ERR_IO. */
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "check.h"
#include "utf8.h"
#include "yaml_out.h"

static const char *const tricky[] = {
    "yes", "no", "Yes", "NO", "on", "off", "y", "n", "true", "False", "null", "Null", "~", "",
    "1e3", "1.5", "-2", "+7", "0x1", "0o17", "017", "0b101", "1_000", ".inf", "-.inf", ".nan",
    ".5", "12:30", "190:20:30", "2001-12-14", "<<", "=", ": ", "a: b", "a #b", "# comment",
    "- item", "-", "?", "? x", "[1, 2]", "{a: 1}", "'single'", "\"double\"", "&anchor",
    "*alias", "!tag", "%directive", "@at", "`tick", "|", ">", " leading space",
    "trailing space ", "two\nlines", "ends with a newline\n", "\nstarts with one", "tab\there",
    "carriage\rreturn", "back\\slash", "Zugfestigkeit \xc3\xa4\xe2\x82\xac", "2.7.1",
    "kite-100kw", "problems/kite-100kw.yaml"};
#define TRICKY_COUNT (sizeof tricky / sizeof tricky[0])

/* Would a YAML 1.1 or 1.2 resolver read this plain scalar as something
 * other than a string?  (The cases of `tricky` that need quotes.) */
static int needs_quotes(const char *text) {
  static const char *const typed[] = {
      "yes", "no", "Yes", "NO", "on", "off", "y", "n", "true", "False", "null", "Null", "~", "",
      "1e3", "1.5", "-2", "+7", "0x1", "0o17", "017", "0b101", "1_000", ".inf", "-.inf",
      ".nan", ".5", "12:30", "190:20:30", "2001-12-14", "<<", "="};
  for (size_t i = 0; i < sizeof typed / sizeof typed[0]; ++i) {
    if (strcmp(text, typed[i]) == 0) return 1;
  }
  return 0;
}

/* Writes with `write` into memory; returns the text (caller frees). */
static char *written(void (*write)(tt_yaml_out *), tt_status *status) {
  char *text = NULL;
  size_t size = 0;
  FILE *stream = open_memstream(&text, &size);
  tt_yaml_out y;
  *status = tt_yaml_out_start(&y, stream);
  write(&y);
  const tt_status finished = tt_yaml_out_finish(&y);
  if (*status == TT_OK) *status = finished;
  fclose(stream);
  return text;
}

static int parse(const char *text, yaml_document_t *doc) {
  yaml_parser_t parser;
  yaml_parser_initialize(&parser);
  yaml_parser_set_input_string(&parser, (const unsigned char *)text, strlen(text));
  const int ok = yaml_parser_load(&parser, doc) && yaml_document_get_root_node(doc) != NULL;
  yaml_parser_delete(&parser);
  return ok;
}

/* The value node of `key` in mapping `map`, or NULL. */
static yaml_node_t *lookup(yaml_document_t *doc, yaml_node_t *map, const char *key) {
  if (map == NULL || map->type != YAML_MAPPING_NODE) return NULL;
  for (yaml_node_pair_t *pair = map->data.mapping.pairs.start; pair < map->data.mapping.pairs.top;
       ++pair) {
    yaml_node_t *k = yaml_document_get_node(doc, pair->key);
    if (k->type == YAML_SCALAR_NODE && strcmp((const char *)k->data.scalar.value, key) == 0) {
      return yaml_document_get_node(doc, pair->value);
    }
  }
  return NULL;
}

static const char *scalar_text(const yaml_node_t *node) {
  return node != NULL && node->type == YAML_SCALAR_NODE ? (const char *)node->data.scalar.value
                                                        : NULL;
}

/* `text` with its line breaks and tabs as \n, \r, \t, for a one-line label. */
static const char *label(const char *text, char *out, size_t size) {
  size_t n = 0;
  for (const char *p = text; *p && n + 3 < size; ++p) {
    const char *escape = *p == '\n' ? "\\n" : *p == '\r' ? "\\r" : *p == '\t' ? "\\t" : NULL;
    if (escape != NULL) {
      out[n++] = escape[0];
      out[n++] = escape[1];
    } else {
      out[n++] = *p;
    }
  }
  out[n] = '\0';
  return out;
}

static void write_tricky(tt_yaml_out *y) {
  char key[32];
  for (size_t i = 0; i < TRICKY_COUNT; ++i) {
    snprintf(key, sizeof key, "s%zu", i);
    tt_yaml_out_string(y, key, tricky[i]);
  }
  tt_yaml_out_string(y, "latin1", "caf\xe9 \xff");
  tt_yaml_out_string_list(y, "list", tricky, TRICKY_COUNT);
}

static void test_strings(void) {
  tt_status status;
  char *text = written(write_tricky, &status);
  yaml_document_t doc;
  if (!check_true(status == TT_OK && text != NULL && parse(text, &doc),
                  "the strings' document is written and parses")) {
    free(text);
    return;
  }
  yaml_node_t *root = yaml_document_get_root_node(&doc);
  yaml_node_t *list = lookup(&doc, root, "list");
  const int list_ok = list != NULL && list->type == YAML_SEQUENCE_NODE &&
                      list->data.sequence.items.top - list->data.sequence.items.start ==
                          (long)TRICKY_COUNT;
  check_true(list_ok, "the string list has its %zu items", TRICKY_COUNT);
  char key[32], shown[96];
  for (size_t i = 0; i < TRICKY_COUNT; ++i) {
    snprintf(key, sizeof key, "s%zu", i);
    label(tricky[i], shown, sizeof shown);
    const yaml_node_t *value = lookup(&doc, root, key);
    const yaml_node_t *item =
        list_ok ? yaml_document_get_node(&doc, list->data.sequence.items.start[i]) : NULL;
    const char *back = scalar_text(value);
    const int quoted = value != NULL && value->data.scalar.style != YAML_PLAIN_SCALAR_STYLE;
    check_true(back != NULL && strcmp(back, tricky[i]) == 0 && (quoted || !needs_quotes(tricky[i])),
               "string \"%s\" reads back as itself%s", shown,
               needs_quotes(tricky[i]) ? ", quoted" : "");
    const char *item_back = scalar_text(item);
    const int item_quoted = item != NULL && item->data.scalar.style != YAML_PLAIN_SCALAR_STYLE;
    check_true(item_back != NULL && strcmp(item_back, tricky[i]) == 0 &&
                   (item_quoted || !needs_quotes(tricky[i])),
               "list item \"%s\" reads back as itself", shown);
  }
  const char *latin1 = scalar_text(lookup(&doc, root, "latin1"));
  check_true(latin1 != NULL && strcmp(latin1, "caf" TT_UTF8_REPLACEMENT " " TT_UTF8_REPLACEMENT) == 0,
             "bytes that are not UTF-8 read back as U+FFFD");
  yaml_document_delete(&doc);
  free(text);
}

static void write_values(tt_yaml_out *y) {
  tt_yaml_out_double(y, "tenth", 0.1);
  tt_yaml_out_double(y, "third", 1.0 / 3.0);
  tt_yaml_out_double(y, "tiny", 5e-324);
  tt_yaml_out_double(y, "infinite", -HUGE_VAL);
  tt_yaml_out_uint(y, "big", UINT64_MAX);
  tt_yaml_out_bool(y, "yes_flag", 1);
  tt_yaml_out_bool(y, "no_flag", 0);
  tt_yaml_out_raw(y, "signed", "-42");
  tt_yaml_out_begin_map(y, "nested");
  tt_yaml_out_double(y, "inner", 2.5e-7);
  tt_yaml_out_begin_map(y, "deeper");
  tt_yaml_out_string(y, "name", "null");
  tt_yaml_out_end_map(y);
  tt_yaml_out_end_map(y);
  tt_yaml_out_begin_list(y, "band");
  tt_yaml_out_list_double(y, 1e-6);
  tt_yaml_out_list_double(y, 0.30000000000000004);
  tt_yaml_out_end_list(y);
  tt_yaml_out_begin_block_list(y, "cases");
  for (int k = 0; k < 2; ++k) {
    tt_yaml_out_begin_item(y);
    tt_yaml_out_string(y, "name", k ? "gust" : "yes");
    tt_yaml_out_double(y, "velocity", 10.0 + k);
    tt_yaml_out_end_map(y);
  }
  tt_yaml_out_end_list(y);
  tt_yaml_out_string_list(y, "warnings", NULL, 0);
}

static int has_text(yaml_document_t *doc, yaml_node_t *node, const char *expected) {
  const char *text = scalar_text(node);
  (void)doc;
  return text != NULL && strcmp(text, expected) == 0;
}

static void test_values(void) {
  tt_status status;
  char *text = written(write_values, &status);
  yaml_document_t doc;
  if (!check_true(status == TT_OK && text != NULL && parse(text, &doc),
                  "the values' document is written and parses")) {
    free(text);
    return;
  }
  yaml_node_t *root = yaml_document_get_root_node(&doc);
  check_true(has_text(&doc, lookup(&doc, root, "tenth"), "0.1"), "0.1");
  check_true(has_text(&doc, lookup(&doc, root, "third"), "0.3333333333333333"), "1/3 in 16 digits");
  check_true(has_text(&doc, lookup(&doc, root, "tiny"), "5e-324"), "the least subnormal");
  check_true(has_text(&doc, lookup(&doc, root, "infinite"), "-.inf"), "-.inf");
  check_true(has_text(&doc, lookup(&doc, root, "big"), "18446744073709551615"), "UINT64_MAX");
  check_true(has_text(&doc, lookup(&doc, root, "yes_flag"), "true") &&
                 has_text(&doc, lookup(&doc, root, "no_flag"), "false"),
             "booleans as true and false");
  yaml_node_t *signed_node = lookup(&doc, root, "signed");
  check_true(has_text(&doc, signed_node, "-42") &&
                 signed_node->data.scalar.style == YAML_PLAIN_SCALAR_STYLE,
             "a raw value is a plain scalar");
  yaml_node_t *nested = lookup(&doc, root, "nested");
  check_true(has_text(&doc, lookup(&doc, nested, "inner"), "2.5e-07"), "a nested number");
  check_true(has_text(&doc, lookup(&doc, lookup(&doc, nested, "deeper"), "name"), "null"),
             "a mapping two levels down");
  yaml_node_t *band = lookup(&doc, root, "band");
  check_true(band != NULL && band->type == YAML_SEQUENCE_NODE &&
                 band->data.sequence.style == YAML_FLOW_SEQUENCE_STYLE &&
                 band->data.sequence.items.top - band->data.sequence.items.start == 2 &&
                 has_text(&doc, yaml_document_get_node(&doc, band->data.sequence.items.start[1]),
                          "0.30000000000000004"),
             "a flow list of numbers");
  yaml_node_t *cases = lookup(&doc, root, "cases");
  const int two_items = cases != NULL && cases->type == YAML_SEQUENCE_NODE &&
                        cases->data.sequence.items.top - cases->data.sequence.items.start == 2;
  check_true(two_items, "a block list of two mappings");
  if (two_items) {
    yaml_node_t *second = yaml_document_get_node(&doc, cases->data.sequence.items.start[1]);
    yaml_node_t *first = yaml_document_get_node(&doc, cases->data.sequence.items.start[0]);
    check_true(has_text(&doc, lookup(&doc, first, "name"), "yes") &&
                   has_text(&doc, lookup(&doc, second, "name"), "gust") &&
                   has_text(&doc, lookup(&doc, second, "velocity"), "11"),
               "the items' keys");
  }
  yaml_node_t *warnings = lookup(&doc, root, "warnings");
  check_true(warnings != NULL && warnings->type == YAML_SEQUENCE_NODE &&
                 warnings->data.sequence.items.top == warnings->data.sequence.items.start &&
                 strstr(text, "warnings: []") != NULL,
             "an empty string list is []");
  yaml_document_delete(&doc);
  free(text);
}

static void write_out_of_order(tt_yaml_out *y) {
  tt_yaml_out_end_list(y); /* no list is open */
  tt_yaml_out_double(y, "after", 1);
}

static void write_many(tt_yaml_out *y) {
  for (int i = 0; i < 2000; ++i) tt_yaml_out_double(y, "value", i + 0.5);
}

static void test_errors(void) {
  tt_status status;
  char *text = written(write_out_of_order, &status);
  check_true(status == TT_ERR_INVALID, "events out of order: TT_ERR_INVALID (%d)", (int)status);
  free(text);
  FILE *full = fopen("/dev/full", "w");
  if (full == NULL) {
    check_true(1, "/dev/full missing: the write error is not checked");
    return;
  }
  tt_yaml_out y;
  status = tt_yaml_out_start(&y, full);
  write_many(&y);
  const tt_status finished = tt_yaml_out_finish(&y);
  check_true(status == TT_OK && finished == TT_ERR_IO, "a full device: TT_ERR_IO (%d)",
             (int)finished);
  fclose(full);
}

int main(void) {
  test_strings();
  test_values();
  test_errors();
  return check_report();
}
