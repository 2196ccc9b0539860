/* test_keys.c (ctest keys_documented): one description per key.
 *
 * Walks the key tables the loader reads (problem_load.h) and checks that
 * every key the loader accepts
 *  - has help text and appears, in its section, in the key reference
 *    that ends problems/README.md, which is what `tether keys` generates;
 *  - is given, with a value other than its default, by
 *    data/good/every-key.yaml (so that the next checks see it);
 *  - is written back by the optimum writer (tt_problem_write), with the
 *    same value, and the written file loads and writes back the same text;
 *    job: and pareto: alone are not written (an optimum and a Pareto point
 *    are one design each).
 * Also: the defaults the rows give agree with tt_design_spec_defaults()
 * and tt_study_init(), the choice rows' names with design.c's, and the
 * lumped rows' phrase with the review's settings line. */
#define _POSIX_C_SOURCE 200809L
#include <inttypes.h>
#include <stdlib.h>
#include <unistd.h>
#include <string.h>
#include <yaml.h>

#include "check.h"
#include "key_rows.h"
#include "lumped.h"
#include "model.h"
#include "problem.h"
#include "problem_load.h"
#include "problem_write.h"
#include "study.h"
#include "study_load.h"

#define EVERY_KEY "data/good/every-key.yaml"
#define DOCS "../problems/README.md"

/* ---- every row ------------------------------------------------------------- */

enum { ROWS_MAX = 256 };

typedef struct {
  const tt_key_table *table[ROWS_MAX];
  const tt_key_spec *row[ROWS_MAX];
  int in_input[ROWS_MAX], in_output[ROWS_MAX];
  size_t count;
} row_set;


/* The top level of a problem file, with every model's section (built once). */
static const tt_key_table *problem_keys(void) {
  static tt_problem_key_table top;
  static int built = 0;
  if (!built) tt_problem_keys(&top);
  built = 1;
  return &top.table;
}

/* The lumped model's rows, through its record. */
static const tt_key_table *lumped_keys(void) { return tt_model_find("lumped")->options->table; }

static int add_table(void *user, const tt_key_table *table) {
  row_set *set = user;
  for (size_t i = 0; i < table->count && set->count < ROWS_MAX; ++i) {
    set->table[set->count] = table;
    set->row[set->count] = &table->rows[i];
    set->count++;
  }
  return 0;
}

static size_t index_of(const row_set *set, const tt_key_spec *row) {
  for (size_t i = 0; i < set->count; ++i) {
    if (set->row[i] == row) return i;
  }
  return set->count;
}

static void row_path(char *out, size_t size, const row_set *set, size_t i) {
  const char *path = set->table[i]->path;
  snprintf(out, size, "%s%s%s", path, path[0] ? "." : "", set->row[i]->key);
}

/* ---- walking a document by the tables -------------------------------------- */

enum { LEAVES_MAX = 512 };

typedef struct {
  char path[LEAVES_MAX][160];
  char value[LEAVES_MAX][64];
  const tt_key_spec *row[LEAVES_MAX]; /* the row that reads it */
  size_t count;
} leaf_list;

static const tt_key_spec *find_row(const tt_key_table *table, const char *key) {
  for (size_t i = 0; i < table->count; ++i) {
    if (strcmp(table->rows[i].key, key) == 0) return &table->rows[i];
  }
  return NULL;
}

static void add_leaf(leaf_list *leaves, const char *path, const yaml_node_t *node,
                     const tt_key_spec *row) {
  if (leaves->count == LEAVES_MAX) return;
  leaves->row[leaves->count] = row;
  snprintf(leaves->path[leaves->count], sizeof leaves->path[0], "%s", path);
  snprintf(leaves->value[leaves->count], sizeof leaves->value[0], "%s",
           (const char *)node->data.scalar.value);
  leaves->count++;
}

/* Marks in `seen` every row a mapping gives and lists its scalars by
 * path ("materials.uhmwpe.modulus", "load_cases[1].name"). */
static void walk(yaml_document_t *doc, const yaml_node_t *map, const tt_key_table *table,
                 const char *prefix, row_set *set, int *seen, leaf_list *leaves) {
  for (yaml_node_pair_t *pair = map->data.mapping.pairs.start; pair < map->data.mapping.pairs.top;
       ++pair) {
    const yaml_node_t *key = yaml_document_get_node(doc, pair->key);
    const yaml_node_t *value = yaml_document_get_node(doc, pair->value);
    const char *name = (const char *)key->data.scalar.value;
    char path[160];
    snprintf(path, sizeof path, "%s%s%s", prefix, prefix[0] ? "." : "", name);
    const tt_key_spec *row = find_row(table, name);
    if (!check_true(row != NULL, "%s is a key of its table", path)) continue;
    const size_t i = index_of(set, row);
    if (i < set->count) seen[i] = 1;
    const tt_key_table *sub = row->table;
    if (value->type == YAML_SCALAR_NODE) {
      add_leaf(leaves, path, value, row);
    } else if (value->type == YAML_SEQUENCE_NODE) {
      size_t n = 0;
      for (yaml_node_item_t *item = value->data.sequence.items.start;
           item < value->data.sequence.items.top; ++item) {
        const yaml_node_t *element = yaml_document_get_node(doc, *item);
        char item_path[160];
        const int w = snprintf(item_path, sizeof item_path, "%s[%zu]", path, ++n);
        if (!check_true(w > 0 && (size_t)w < sizeof item_path, "%s: a path that fits", path)) break;
        if (element->type == YAML_MAPPING_NODE && sub != NULL) {
          walk(doc, element, sub, item_path, set, seen, leaves);
        } else if (element->type == YAML_SCALAR_NODE) {
          add_leaf(leaves, item_path, element, row);
        }
      }
    } else if (value->type == YAML_MAPPING_NODE && sub != NULL) {
      if (sub->named) {
        for (yaml_node_pair_t *p = value->data.mapping.pairs.start;
             p < value->data.mapping.pairs.top; ++p) {
          const yaml_node_t *k = yaml_document_get_node(doc, p->key);
          const yaml_node_t *v = yaml_document_get_node(doc, p->value);
          char named[160];
          const int w =
              snprintf(named, sizeof named, "%s.%s", path, (const char *)k->data.scalar.value);
          if (!check_true(w > 0 && (size_t)w < sizeof named, "%s: a path that fits", path)) break;
          if (v->type == YAML_MAPPING_NODE) walk(doc, v, sub, named, set, seen, leaves);
        }
      } else {
        walk(doc, value, sub, path, set, seen, leaves);
      }
    }
  }
}

/* Parses `text` and walks it; returns 0 when it is not one YAML mapping. */
static int walk_text(const char *text, size_t length, row_set *set, int *seen, leaf_list *leaves) {
  yaml_parser_t parser;
  yaml_document_t doc;
  if (!yaml_parser_initialize(&parser)) return 0;
  yaml_parser_set_input_string(&parser, (const unsigned char *)text, length);
  int ok = yaml_parser_load(&parser, &doc);
  if (ok) {
    const yaml_node_t *root = yaml_document_get_root_node(&doc);
    ok = root != NULL && root->type == YAML_MAPPING_NODE;
    if (ok) walk(&doc, root, problem_keys(), "", set, seen, leaves);
    yaml_document_delete(&doc);
  }
  yaml_parser_delete(&parser);
  return ok;
}

static char *read_all(const char *path, size_t *length) {
  FILE *f = fopen(path, "rb");
  if (f == NULL) return NULL;
  size_t capacity = 1 << 16, used = 0;
  char *text = malloc(capacity + 1);
  while (text != NULL) {
    used += fread(text + used, 1, capacity - used, f);
    if (used < capacity) break;
    char *grown = realloc(text, 2 * capacity + 1);
    if (grown == NULL) {
      free(text);
      text = NULL;
      break;
    }
    text = grown;
    capacity *= 2;
  }
  fclose(f);
  if (text != NULL) text[used] = '\0';
  *length = used;
  return text;
}

/* The whole of what a stream received. */
static char *stream_text(FILE *f, size_t *length) {
  fflush(f);
  const long size = ftell(f);
  if (size < 0) return NULL;
  rewind(f);
  char *text = malloc((size_t)size + 1);
  if (text == NULL) return NULL;
  *length = fread(text, 1, (size_t)size, f);
  text[*length] = '\0';
  return text;
}

/* Keys the optimum writer leaves out, on purpose: a written problem is one
 * design, not a job or a sweep. */
static int exempt(const char *path) {
  return strcmp(path, "job") == 0 || strncmp(path, "pareto", 6) == 0;
}

/* ---- the checks -------------------------------------------------------------- */

static void check_help_and_docs(const row_set *set) {
  size_t length = 0;
  char *docs = read_all(DOCS, &length);
  if (!check_true(docs != NULL, "%s can be read", DOCS)) return;
  FILE *generated = tmpfile();
  size_t generated_length = 0;
  char *fresh = NULL;
  if (generated != NULL && tt_key_rows_markdown(generated, problem_keys()) == 0) {
    fresh = stream_text(generated, &generated_length);
  }
  /* the file is the guide `tether keys` prints, then the generated key
   * reference (problem_file_docs checks the whole against `tether keys`) */
  const int ends_with_reference =
      fresh != NULL && generated_length < length &&
      memcmp(fresh, docs + (length - generated_length), generated_length) == 0;
  check_true(ends_with_reference,
             "%s ends with the key reference the loader's rows give now (regenerate it: "
             "./build/tether keys > problems/README.md)",
             DOCS);
  const char *reference = ends_with_reference ? docs + (length - generated_length) : docs;
  for (size_t i = 0; i < set->count; ++i) {
    char path[160];
    row_path(path, sizeof path, set, i);
    const tt_key_spec *row = set->row[i];
    check_true(row->help != NULL && row->help[0] != '\0', "%s has help text", path);
    /* its row in its own section of the documentation */
    char heading[200], line[200];
    const char *table_path = set->table[i]->path;
    snprintf(heading, sizeof heading, "\n## `%s`\n", table_path[0] ? table_path : "(top level)");
    snprintf(line, sizeof line, "\n| `%s` |", row->key);
    const char *section = strstr(reference, heading);
    const char *next = section != NULL ? strstr(section + 1, "\n## ") : NULL;
    const char *found = section != NULL ? strstr(section, line) : NULL;
    check_true(found != NULL && (next == NULL || found < next), "%s is documented in %s", path,
               DOCS);
  }
  free(fresh);
  if (generated != NULL) fclose(generated);
  free(docs);
}

/* A value other than the row's default (stored rows, where there is one). */
static int is_default(const tt_key_spec *row, const char *text) {
  if (row->required) return 0;
  switch (row->store) {
    case TT_STORE_DOUBLE:
    case TT_STORE_SIZE:
    case TT_STORE_UINT64: return row->write != TT_WRITE_IF_GIVEN && strtod(text, NULL) == row->fallback;
    case TT_STORE_CHOICE:
      for (size_t i = 0; i < row->choice_count; ++i) {
        if (row->choices[i].value == (int)row->fallback) return strcmp(text, row->choices[i].name) == 0;
      }
      return 0;
    case TT_STORE_TEXT: {
      const char *fallback = row->choice_count > 0 ? row->choices[0].name : row->default_text;
      return fallback != NULL && strcmp(text, fallback) == 0;
    }
    case TT_STORE_NONE: break;
  }
  return 0;
}

static int same_value(const char *a, const char *b) {
  char *end_a = NULL, *end_b = NULL;
  const double x = strtod(a, &end_a), y = strtod(b, &end_b);
  if (end_a != a && *end_a == '\0' && end_b != b && *end_b == '\0') return x == y;
  return strcmp(a, b) == 0;
}

static char *write_problem(const tt_problem *problem, const tt_study *study, size_t *length) {
  FILE *f = tmpfile();
  if (f == NULL) return NULL;
  tt_tether_values values;
  tt_tether_values_of(problem, &values);
  char *text = NULL;
  if (tt_problem_write(f, problem, &study->design, &study->reliability, &values, NULL, 0) ==
      TT_OK) {
    text = stream_text(f, length);
  }
  fclose(f);
  return text;
}

static void check_written_back(row_set *set) {
  static leaf_list input, output;
  size_t length = 0;
  char *text = read_all(EVERY_KEY, &length);
  if (!check_true(text != NULL && walk_text(text, length, set, set->in_input, &input),
                  "%s parses", EVERY_KEY)) {
    free(text);
    return;
  }
  free(text);
  for (size_t i = 0; i < set->count; ++i) {
    char path[160];
    row_path(path, sizeof path, set, i);
    check_true(set->in_input[i], "%s gives %s (add it, with a value other than its default)",
               EVERY_KEY, path);
  }
  for (size_t k = 0; k < input.count; ++k) {
    check_true(!is_default(input.row[k], input.value[k]), "%s: %s is not its default",
               input.path[k], input.value[k]);
  }

  tt_problem *problem = NULL;
  tt_study study;
  tt_diag diag;
  tt_diag_init(&diag);
  if (!check_true(tt_problem_load(EVERY_KEY, &problem, &study, &diag) == TT_OK, "%s loads (%s)",
                  EVERY_KEY, diag.message)) {
    return;
  }
  size_t written_length = 0;
  char *written = write_problem(problem, &study, &written_length);
  if (!check_true(written != NULL && walk_text(written, written_length, set, set->in_output, &output),
                  "the optimum writer writes it")) {
    free(written);
    tt_problem_destroy(problem);
    return;
  }
  for (size_t i = 0; i < set->count; ++i) {
    char path[160];
    row_path(path, sizeof path, set, i);
    if (exempt(path)) {
      check_true(!set->in_output[i], "%s is not written (one design, not a job or a sweep)", path);
    } else {
      check_true(set->in_output[i], "%s is written back by the optimum writer", path);
    }
  }
  for (size_t k = 0; k < input.count; ++k) {
    if (exempt(input.path[k])) continue;
    size_t j = 0;
    while (j < output.count && strcmp(output.path[j], input.path[k]) != 0) ++j;
    check_true(j < output.count && same_value(input.value[k], output.value[j]),
               "%s: written back %s, given %s", input.path[k], j < output.count ? output.value[j] : "nothing",
               input.value[k]);
  }

  /* the written file loads, and writes back the same text */
  char again_path[] = "/tmp/tether-every-key-XXXXXX";
  const int fd = mkstemp(again_path);
  FILE *f = fd >= 0 ? fdopen(fd, "wb") : NULL;
  if (f != NULL) {
    fwrite(written, 1, written_length, f);
    fclose(f);
  }
  tt_problem *reloaded = NULL;
  tt_study restudy;
  tt_diag_init(&diag);
  if (check_true(tt_problem_load(again_path, &reloaded, &restudy, &diag) == TT_OK,
                 "the written file loads (%s)", diag.message)) {
    size_t again_length = 0;
    char *again = write_problem(reloaded, &restudy, &again_length);
    check_true(again != NULL && again_length == written_length &&
                   memcmp(again, written, written_length) == 0,
               "the reloaded problem writes back the same text");
    free(again);
    tt_problem_destroy(reloaded);
  }
  remove(again_path);
  free(written);
  tt_problem_destroy(problem);
}

/* The bytes of a stored row's field in two structs are the same. */
static int same_field(const tt_key_spec *row, const void *a, const void *b) {
  size_t size = 0;
  switch (row->store) {
    case TT_STORE_DOUBLE: size = sizeof(double); break;
    case TT_STORE_SIZE: size = sizeof(size_t); break;
    case TT_STORE_UINT64: size = sizeof(uint64_t); break;
    case TT_STORE_CHOICE: size = sizeof(int); break;
    case TT_STORE_TEXT: return strcmp((const char *)a + row->offset, (const char *)b + row->offset) == 0;
    case TT_STORE_NONE: return 1;
  }
  return memcmp((const char *)a + row->offset, (const char *)b + row->offset, size) == 0;
}

static void check_defaults_agree(const char *what, const tt_key_table *table, const void *defaults,
                                 void *copy) {
  tt_schema_rows_defaults(table->rows, table->count, copy);
  for (size_t i = 0; i < table->count; ++i) {
    const tt_key_spec *row = &table->rows[i];
    if (row->required || row->store == TT_STORE_NONE) continue;
    check_true(same_field(row, defaults, copy), "%s.%s: the row's default is %s's", table->path,
               row->key, what);
  }
}

static void check_defaults(void) {
  tt_study study, copy;
  tt_study_init(&study);
  copy = study;
  check_defaults_agree("tt_design_spec_defaults", &tt_optimizer_keys, &study.design, &copy.design);
  check_defaults_agree("tt_study_init", &tt_reliability_keys, &study.reliability,
                       &copy.reliability);
  tt_lumped_options lumped, lumped_copy;
  tt_lumped_options_default(&lumped);
  memset(&lumped_copy, 0xff, sizeof lumped_copy);
  check_defaults_agree("tt_lumped_options_default", lumped_keys(), &lumped, &lumped_copy);
}

/* A key naming a judging model documents, in table order, every model of
 * the table with the reference or the truth role. */
static void check_judges(const char *key, const tt_key_spec *row) {
  if (!check_true(row != NULL, "%s has a row", key)) return;
  size_t judges = 0;
  for (size_t i = 0; tt_model_types[i] != NULL; ++i) {
    const tt_model_type *m = tt_model_types[i];
    if (!(m->roles & (TT_ROLE_REFERENCE | TT_ROLE_TRUTH))) continue;
    check_true(judges < row->choice_count && strcmp(row->choices[judges].name, m->name) == 0,
               "%s documents the %s (%s)", key, m->title, m->name);
    judges += 1;
  }
  check_true(judges == row->choice_count, "%s documents %zu models, the table has %zu", key,
             row->choice_count, judges);
}

static void check_choice_names(void) {
  const tt_key_spec *objective = &tt_design_keys.rows[TT_DESIGN_KEY_OBJECTIVE];
  check_true(objective->choice_count == TT_OBJECTIVE_COUNT, "every objective is a choice");
  for (size_t i = 0; i < objective->choice_count; ++i) {
    const tt_key_choice *c = &objective->choices[i];
    check_true(strcmp(c->name, tt_objective_name((tt_objective)c->value)) == 0 &&
                   strcmp(c->note, tt_objective_minimised((tt_objective)c->value) ? "minimise"
                                                                                 : "maximise") == 0,
               "objective choice %s", c->name);
  }
  const tt_key_spec *minimize = find_row(&tt_pareto_keys, "minimize");
  const tt_key_spec *maximize = find_row(&tt_pareto_keys, "maximize");
  for (size_t i = 0; minimize != NULL && i < minimize->choice_count; ++i) {
    const tt_key_choice *c = &minimize->choices[i];
    check_true(strcmp(c->name, tt_sweep_name((tt_sweep_quantity)c->value)) == 0,
               "pareto.minimize choice %s", c->name);
  }
  for (size_t i = 0; maximize != NULL && i < maximize->choice_count; ++i) {
    const tt_key_choice *c = &maximize->choices[i];
    check_true(strcmp(c->name, tt_objective_name((tt_objective)c->value)) == 0,
               "pareto.maximize choice %s", c->name);
  }
  /* design.truth_model and reliability.model document the models of the
   * table that may judge */
  check_judges("design.truth_model", &tt_design_keys.rows[TT_DESIGN_KEY_TRUTH]);
  check_judges("reliability.model", find_row(&tt_reliability_keys, "model"));
  for (size_t i = 0; i < TT_JOB_CHOICES; ++i) {
    check_true(strcmp(tt_job_choices[i].name, tt_job_name((tt_job)tt_job_choices[i].value)) == 0,
               "job choice %s", tt_job_choices[i].name);
  }
}

/* The review's settings line (review.c) from the lumped rows, the same text
 * it prints today. */
static void check_phrase(void) {
  tt_lumped_options options[2];
  tt_lumped_options_default(&options[0]);
  options[1] = (tt_lumped_options){.segments_per_element = 4, .damping_ratio = 0.025,
                                   .tolerance = 1.5e-5,
                                   .initial_velocity = TT_LUMPED_VELOCITY_REST};
  const char *segments[2] = {"auto", "4"}, *starts[2] = {"linear", "rest"};
  for (int i = 0; i < 2; ++i) {
    char phrase[256], expected[256];
    tt_key_rows_phrase(phrase, sizeof phrase, lumped_keys()->rows, lumped_keys()->count,
                       &options[i]);
    snprintf(expected, sizeof expected,
             "%s segment(s) per element, numerical damping ratio %.3g, energy tolerance %.3g, "
             "%s initial velocity",
             segments[i], options[i].damping_ratio, options[i].tolerance, starts[i]);
    check_true(strcmp(phrase, expected) == 0, "lumped settings phrase '%s' (the review's '%s')",
               phrase, expected);
  }
  const tt_scatter scatter = {.enabled = 1, .weibull_modulus = 12.345678, .seed = 9007199254740992u};
  char phrase[256], expected[256];
  tt_key_rows_phrase(phrase, sizeof phrase, tt_scatter_keys.rows, tt_scatter_keys.count, &scatter);
  snprintf(expected, sizeof expected, "Weibull modulus %.6g, seed %llu", scatter.weibull_modulus,
           (unsigned long long)scatter.seed);
  check_true(strcmp(phrase, expected) == 0, "scatter settings phrase '%s' (the review's '%s')",
             phrase, expected);
}

int main(void) {
  static row_set set;
  tt_key_rows_walk(problem_keys(), add_table, &set);
  check_true(set.count > 50 && set.count < ROWS_MAX, "%zu keys in the tables", set.count);
  check_help_and_docs(&set);
  check_written_back(&set);
  check_defaults();
  check_choice_names();
  check_phrase();
  return check_report();
}
