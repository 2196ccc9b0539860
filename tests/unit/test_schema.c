/* test_schema.c: the strict YAML walker (schema.h) on a key table of its
 * own, over documents written here.
 *
 * - what it reads: plain decimals (exponents, signs, .inf where allowed),
 *   whole numbers, choices, texts, defaults of absent keys, "given" flags;
 * - what it rejects, each at the node's line:column with its message:
 *   quoted numbers, hex, NaN, .inf where not allowed, -.inf, a number a
 *   double cannot hold, values outside the bounds (inclusive or not),
 *   fractions, signs and overflow in whole numbers, unknown keys (with
 *   "did you mean"), duplicates, missing keys, wrong node kinds, nesting
 *   deeper than TT_SCHEMA_MAX_DEPTH;
 * - the texts it builds: bounds, key lists, joined keys, choices. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "check.h"
#include "schema.h"

typedef struct {
  double mass, ratio, limit;
  uint64_t seed;
  size_t cells, count;
  int mode;
  int has_ratio;
} section;

static const tt_key_choice modes[] = {{"slack", 0, "the default"}, {"tensioned", 1, NULL}};
static const tt_key_choice cell_names[] = {{"auto", 0, NULL}};

#define SECTION_KEYS(X)                                                                        \
  X(K_MASS, "mass", TT_KIND_NUMBER, 1, TT_LOWER_POSITIVE, 0, INFINITY, 1, 0, "kg", "",        \
    TT_STORED(TT_STORE_DOUBLE, section, mass))                                                 \
  X(K_RATIO, "ratio", TT_KIND_NUMBER, 0, TT_LOWER_AT_LEAST, 0, 1, 0, 0.25, "", "",           \
    TT_STORED(TT_STORE_DOUBLE, section, ratio), TT_GIVEN(section, has_ratio))                  \
  X(K_LIMIT, "limit", TT_KIND_NUMBER, 0, TT_LOWER_NONE, 0, INFINITY, 0, -1.5, "N", "",         \
    TT_STORED(TT_STORE_DOUBLE, section, limit))                                                \
  X(K_SEED, "seed", TT_KIND_INTEGER, 0, TT_LOWER_AT_LEAST, 0, 9007199254740992.0, 0, 7, "", "", \
    TT_STORED(TT_STORE_UINT64, section, seed))                                                 \
  X(K_CELLS, "cells", TT_KIND_INTEGER, 0, TT_LOWER_AT_LEAST, 1, 1000, 0, 10, "", "",          \
    TT_STORED(TT_STORE_SIZE, section, cells), TT_CHOICES(cell_names))                          \
  X(K_COUNT, "count", TT_KIND_INTEGER, 0, TT_LOWER_POSITIVE, 0, 50, 0, 3, "", "",             \
    TT_STORED(TT_STORE_SIZE, section, count))                                                  \
  X(K_MODE, "mode", TT_KIND_STRING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "", "",                     \
    TT_STORED(TT_STORE_CHOICE, section, mode), TT_CHOICES(modes))                              \
  X(K_EXTRA, "extra", TT_KIND_MAPPING, 0, TT_LOWER_NONE, 0, 0, 0, 0, "", "", TT_NOT_STORED)   \
  X(K_BAND, "band", TT_KIND_SEQUENCE, 0, TT_LOWER_NONE, 0, 0, 0, 0, "", "", TT_NOT_STORED)
enum { SECTION_KEYS(TT_KEY_ID) K_COUNT_ROWS };
static const tt_key_spec rows[] = {SECTION_KEYS(TT_KEY_ROW)};

typedef struct {
  tt_status status;
  tt_diag diag;
  section values;
  int band_found;
} outcome;

/* Walks the root mapping of `text` by the table into a section. */
static outcome read_text(const char *text) {
  outcome out;
  memset(&out, 0, sizeof out);
  tt_diag_init(&out.diag);
  memset(&out.values, 0x5a, sizeof out.values);
  yaml_parser_t parser;
  yaml_document_t doc;
  yaml_parser_initialize(&parser);
  yaml_parser_set_input_string(&parser, (const unsigned char *)text, strlen(text));
  tt_schema ctx = {"test.yaml", &doc, &out.diag};
  if (!yaml_parser_load(&parser, &doc)) {
    out.status = tt_schema_syntax_error(&ctx, &parser);
    yaml_parser_delete(&parser);
    return out;
  }
  yaml_parser_delete(&parser);
  yaml_node_t *root = yaml_document_get_root_node(&doc);
  yaml_node_t *found[K_COUNT_ROWS], *found_keys[K_COUNT_ROWS];
  out.status = tt_schema_read_rows(&ctx, root, "section", rows, K_COUNT_ROWS, &out.values, found,
                                   found_keys);
  out.band_found = out.status == TT_OK && found[K_BAND] != NULL;
  yaml_document_delete(&doc);
  return out;
}

static void test_reads(void) {
  outcome o = read_text("mass: 1.25e3\nratio: 1\nlimit: -2\nseed: 9007199254740992\n"
                        "cells: +12\ncount: 50\nmode: tensioned\nband: [1, 2]\nextra: {a: 1}\n");
  check_true(o.status == TT_OK, "every key given reads (%s)", o.diag.message);
  check_true(o.values.mass == 1250 && o.values.ratio == 1 && o.values.limit == -2,
             "numbers: exponent, an inclusive upper bound, a negative value");
  check_true(o.values.seed == UINT64_C(9007199254740992) && o.values.cells == 12 &&
                 o.values.count == 50,
             "whole numbers: 2^53, a plus sign, the bound itself");
  check_true(o.values.mode == 1 && o.values.has_ratio == 1 && o.band_found,
             "a choice's value, the given flag, a sequence found");
  o = read_text("mass: .inf\n");
  check_true(o.status == TT_OK && isinf(o.values.mass) && o.values.ratio == 0.25 &&
                 o.values.limit == -1.5 && o.values.seed == 7 && o.values.cells == 10 &&
                 o.values.count == 3 && o.values.mode == 0 && o.values.has_ratio == 0,
             ".inf where allowed; every absent key takes its default");
  o = read_text("mass: 5\ncells: auto\n");
  check_true(o.status == TT_OK && o.values.cells == 0, "a whole number's named value");
  o = read_text("mass: 0.5\nratio: 0\nlimit: .5\n");
  check_true(o.status == TT_OK && o.values.ratio == 0 && o.values.limit == 0.5,
             "an inclusive lower bound; a leading point");
}

/* Reading `text` fails with `code` at line:column, its message holding
 * `words`. */
static void expect_error(const char *text, tt_status code, size_t line, size_t column,
                         const char *words) {
  const outcome o = read_text(text);
  /* the label: the document's last line, the one that matters */
  const char *last = text;
  for (const char *p = text; p[0] != '\0' && p[1] != '\0'; ++p) {
    if (p[0] == '\n') last = p + 1;
  }
  check_true(o.status == code && o.diag.code == code && o.diag.line == line &&
                 o.diag.column == column && strstr(o.diag.message, words) != NULL &&
                 strcmp(o.diag.file, "test.yaml") == 0,
             "rejects %-24.*s -> %s:%zu:%zu: %s", (int)strcspn(last, "\n"), last, o.diag.file,
             o.diag.line, o.diag.column, o.diag.message);
}

static void test_rejects(void) {
  expect_error("mass: \"5\"\n", TT_ERR_RANGE, 1, 7, "remove the quotes");
  expect_error("mass: 0x10\n", TT_ERR_RANGE, 1, 7, "must be a number (a finite number > 0 kg");
  expect_error("mass: .nan\n", TT_ERR_RANGE, 1, 7, "'section.mass' is .nan");
  expect_error("mass: -.inf\n", TT_ERR_RANGE, 1, 7, "must be a finite number > 0 kg, or .inf");
  expect_error("mass: 1e400\n", TT_ERR_RANGE, 1, 7, "which a double cannot hold");
  expect_error("mass: 0\n", TT_ERR_RANGE, 1, 7, "'section.mass' is 0: must be");
  expect_error("mass: 1,5\n", TT_ERR_RANGE, 1, 7, "found '1,5'");
  expect_error("mass: 1e\n", TT_ERR_RANGE, 1, 7, "found '1e'");
  expect_error("mass: 1\nratio: 1.0000001\n", TT_ERR_RANGE, 2, 8, "must be >= 0 and <= 1");
  expect_error("mass: 1\nratio: .inf\n", TT_ERR_RANGE, 2, 8, "is .inf");
  expect_error("mass: 1\nratio: -1e-300\n", TT_ERR_RANGE, 2, 8, "is -1e-300");
  expect_error("mass: 1\nseed: 9007199254740993\n", TT_ERR_RANGE, 2, 7,
               "must be a whole number >= 0 and <= 9007199254740992");
  expect_error("mass: 1\nseed: 99999999999999999999\n", TT_ERR_RANGE, 2, 7, "is 99999999999999999999");
  expect_error("mass: 1\nseed: -1\n", TT_ERR_RANGE, 2, 7, "must be a whole number");
  expect_error("mass: 1\ncells: 2.0\n", TT_ERR_RANGE, 2, 8, "found '2.0'");
  expect_error("mass: 1\ncells: 0\n", TT_ERR_RANGE, 2, 8, ">= 1 and <= 1000");
  expect_error("mass: 1\ncells: '5'\n", TT_ERR_RANGE, 2, 8, "must be a whole number");
  expect_error("mass: 1\ncells: 'auto'\n", TT_ERR_RANGE, 2, 8, "found 'auto'");
  expect_error("mass: 1\ncount: 0\n", TT_ERR_RANGE, 2, 8, "must be a whole number > 0");
  expect_error("mass: 1\nmode: taut\n", TT_ERR_SCHEMA, 2, 7,
               "'section.mode' is 'taut'; allowed: slack (the default), tensioned");
  expect_error("mass: 1\nmas: 2\n", TT_ERR_SCHEMA, 2, 1,
               "unknown key 'mas' in section (did you mean 'mass'?); allowed: mass, ratio, limit");
  expect_error("mass: 1\nzzzzzz: 2\n", TT_ERR_SCHEMA, 2, 1, "unknown key 'zzzzzz' in section;");
  expect_error("mass: 1\nratio: 0.5\nmass: 2\n", TT_ERR_SCHEMA, 3, 1,
               "duplicate key 'section.mass' (first given at line 1)");
  expect_error("ratio: 0.5\n", TT_ERR_SCHEMA, 1, 1, "missing required key 'section.mass'");
  expect_error("mass: [1, 2]\n", TT_ERR_SCHEMA, 1, 7, "'section.mass' must be a number, found a sequence");
  expect_error("mass: 1\nextra: 5\n", TT_ERR_SCHEMA, 2, 8, "'section.extra' must be a mapping, found a scalar");
  expect_error("mass: 1\nband: {a: 1}\n", TT_ERR_SCHEMA, 2, 7, "must be a sequence [a, b], found a mapping");
  expect_error("mass: 1\nmode: {a: b}\n", TT_ERR_SCHEMA, 2, 7, "must be a string, found a mapping");
  expect_error("mass: 1\n[a]: 2\n", TT_ERR_SCHEMA, 2, 1, "keys must be plain names, found a sequence");
  expect_error("mass: 1\nratio: [\n", TT_ERR_SYNTAX, 3, 1, "malformed YAML");
}

static tt_status depth_of(size_t levels, tt_diag *diag) {
  char *text = malloc(2 * levels + 1);
  for (size_t i = 0; i < levels; ++i) text[i] = '[';
  for (size_t i = 0; i < levels; ++i) text[levels + i] = ']';
  text[2 * levels] = '\0';
  tt_diag_init(diag);
  tt_schema ctx = {"deep.yaml", NULL, diag};
  const tt_status status = tt_schema_check_depth(&ctx, (const unsigned char *)text, 2 * levels);
  free(text);
  return status;
}

static void test_depth(void) {
  tt_diag diag;
  check_true(depth_of(TT_SCHEMA_MAX_DEPTH, &diag) == TT_OK, "nesting %d deep is allowed",
             TT_SCHEMA_MAX_DEPTH);
  const tt_status status = depth_of(TT_SCHEMA_MAX_DEPTH + 1, &diag);
  check_true(status == TT_ERR_SCHEMA && diag.line == 1 && diag.column == TT_SCHEMA_MAX_DEPTH + 1 &&
                 strstr(diag.message, "nest deeper than 64 levels") != NULL,
             "nesting %d deep fails at the node that passes the limit (%zu:%zu: %s)",
             TT_SCHEMA_MAX_DEPTH + 1, diag.line, diag.column, diag.message);
  check_true(depth_of(100000, &diag) == TT_ERR_SCHEMA, "100000 levels fail before any is held");
}

static void test_texts(void) {
  char out[256];
  tt_schema_describe_bounds(out, sizeof out, &rows[K_MASS]);
  check_true(strcmp(out, "a finite number > 0 kg, or .inf") == 0, "bounds of mass: %s", out);
  tt_schema_describe_bounds(out, sizeof out, &rows[K_RATIO]);
  check_true(strcmp(out, ">= 0 and <= 1") == 0, "bounds of ratio: %s", out);
  tt_schema_describe_bounds(out, sizeof out, &rows[K_LIMIT]);
  check_true(strcmp(out, "a finite number") == 0, "bounds of limit: %s", out);
  tt_schema_describe_bounds(out, sizeof out, &rows[K_SEED]);
  check_true(strcmp(out, ">= 0 and <= 9007199254740992") == 0, "bounds of seed: %s", out);
  tt_schema_list_keys(out, sizeof out, rows, 3);
  check_true(strcmp(out, "mass, ratio, limit") == 0, "key list: %s", out);
  char small[8];
  tt_schema_list_keys(small, sizeof small, rows, K_COUNT_ROWS);
  check_true(strcmp(small, "mass, r") == 0, "a key list cut to its buffer: '%s'", small);
  tt_schema_join_key(out, sizeof out, "", "mass");
  check_true(strcmp(out, "mass") == 0, "a key without prefix");
  tt_schema_join_key(out, sizeof out, "system.x", "mass");
  check_true(strcmp(out, "system.x.mass") == 0, "a key with prefix: %s", out);
  tt_schema_list_choices(out, sizeof out, &rows[K_MODE]);
  check_true(strcmp(out, "slack (the default), tensioned") == 0, "choices: %s", out);
}

int main(void) {
  test_reads();
  test_rejects();
  test_depth();
  test_texts();
  return check_report();
}
