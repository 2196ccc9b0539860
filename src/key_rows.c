/* key_rows.c: writing and documenting key rows (key_rows.h). */
#include "key_rows.h"

#include <inttypes.h>
#include <math.h>
#include <string.h>

#include "numfmt.h"

static const char *choice_name(const tt_key_spec *row, int value) {
  for (size_t i = 0; i < row->choice_count; ++i) {
    if (row->choices[i].value == value) return row->choices[i].name;
  }
  return "";
}

/* A whole-number row's name for `value` ("auto"), or NULL. */
static const char *named_value(const tt_key_spec *row, double value) {
  for (size_t i = 0; i < row->choice_count; ++i) {
    if ((double)row->choices[i].value == value) return row->choices[i].name;
  }
  return NULL;
}

/* Whether the row's value is its default (rows that can say so). */
static int at_default(const tt_key_spec *row, const unsigned char *field) {
  switch (row->store) {
    case TT_STORE_DOUBLE: return *(const double *)field == row->fallback;
    case TT_STORE_SIZE: return *(const size_t *)field == (size_t)row->fallback;
    case TT_STORE_UINT64: return *(const uint64_t *)field == (uint64_t)row->fallback;
    case TT_STORE_CHOICE: return *(const int *)field == (int)row->fallback;
    case TT_STORE_TEXT: {
      /* the first choice, or a free-text row's default_text */
      const char *fallback = row->choice_count > 0 ? row->choices[0].name : row->default_text;
      return fallback != NULL && strcmp((const char *)field, fallback) == 0;
    }
    case TT_STORE_NONE: break;
  }
  return 0;
}

void tt_key_rows_write_one(tt_yaml_out *y, const tt_key_spec *row, const void *base) {
  const unsigned char *bytes = base;
  const unsigned char *field = bytes + row->offset;
  if (row->store == TT_STORE_NONE) return;
  if (row->write == TT_WRITE_IF_GIVEN && !*(const int *)(bytes + row->given_offset)) return;
  if (row->write == TT_WRITE_UNLESS_DEFAULT && at_default(row, field)) return;
  switch (row->store) {
    case TT_STORE_DOUBLE: tt_yaml_out_double(y, row->key, *(const double *)field); break;
    case TT_STORE_SIZE:
      if (named_value(row, (double)*(const size_t *)field) != NULL) {
        tt_yaml_out_string(y, row->key, named_value(row, (double)*(const size_t *)field));
      } else {
        tt_yaml_out_uint(y, row->key, *(const size_t *)field);
      }
      break;
    case TT_STORE_UINT64: tt_yaml_out_uint(y, row->key, *(const uint64_t *)field); break;
    case TT_STORE_CHOICE:
      tt_yaml_out_string(y, row->key, choice_name(row, *(const int *)field));
      break;
    case TT_STORE_TEXT: tt_yaml_out_string(y, row->key, (const char *)field); break;
    case TT_STORE_NONE: break;
  }
}

void tt_key_rows_write(tt_yaml_out *y, const tt_key_spec *rows, size_t count, const void *base) {
  for (size_t i = 0; i < count; ++i) tt_key_rows_write_one(y, &rows[i], base);
}

void tt_key_rows_phrase(char *out, size_t size, const tt_key_spec *rows, size_t count,
                        const void *base) {
  const unsigned char *bytes = base;
  size_t used = 0;
  out[0] = '\0';
  for (size_t i = 0; i < count && used < size; ++i) {
    const tt_key_spec *row = &rows[i];
    if (row->phrase == NULL || row->store == TT_STORE_NONE) continue;
    const unsigned char *field = bytes + row->offset;
    char value[64];
    switch (row->store) {
      case TT_STORE_DOUBLE:
        snprintf(value, sizeof value, "%.*g", row->phrase_digits > 0 ? row->phrase_digits : 3,
                 *(const double *)field);
        break;
      case TT_STORE_SIZE:
        if (named_value(row, (double)*(const size_t *)field) != NULL) {
          snprintf(value, sizeof value, "%s", named_value(row, (double)*(const size_t *)field));
        } else {
          snprintf(value, sizeof value, "%zu", *(const size_t *)field);
        }
        break;
      case TT_STORE_UINT64:
        snprintf(value, sizeof value, "%" PRIu64, *(const uint64_t *)field);
        break;
      case TT_STORE_CHOICE:
        snprintf(value, sizeof value, "%s", choice_name(row, *(const int *)field));
        break;
      case TT_STORE_TEXT: snprintf(value, sizeof value, "%s", (const char *)field); break;
      case TT_STORE_NONE: value[0] = '\0'; break;
    }
    const char *mark = strstr(row->phrase, "%s");
    const int before = mark != NULL ? (int)(mark - row->phrase) : (int)strlen(row->phrase);
    const int written = snprintf(out + used, size - used, "%s%.*s%s%s", used ? ", " : "", before,
                                 row->phrase, mark != NULL ? value : "",
                                 mark != NULL ? mark + 2 : "");
    if (written < 0) break;
    used += (size_t)written;
  }
}

/* ---- the documentation ------------------------------------------------------ */

enum { TABLES_MAX = 64 };

typedef struct {
  const tt_key_table *tables[TABLES_MAX];
  size_t count;
} table_list;

static int listed(const table_list *list, const tt_key_table *table) {
  for (size_t i = 0; i < list->count; ++i) {
    if (list->tables[i] == table) return 1;
  }
  return 0;
}

/* Depth first, in the order of the rows: a section, then each section its
 * keys hold (a shared one once, where it first appears). */
static void add(table_list *list, const tt_key_table *table) {
  if (listed(list, table) || list->count == TABLES_MAX) return;
  list->tables[list->count++] = table;
  for (size_t i = 0; i < table->count; ++i) {
    if (table->rows[i].table != NULL) add(list, table->rows[i].table);
  }
}

static void collect(table_list *list, const tt_key_table *top) {
  list->count = 0;
  add(list, top);
}

int tt_key_rows_walk(const tt_key_table *top, int (*visit)(void *user, const tt_key_table *table),
                     void *user) {
  table_list list;
  collect(&list, top);
  for (size_t i = 0; i < list.count; ++i) {
    if (visit(user, list.tables[i])) return 1;
  }
  return 0;
}

static const char *type_name(const tt_key_spec *row) {
  switch (row->kind) {
    case TT_KIND_SEQUENCE: return "list";
    case TT_KIND_NUMBER: return "number";
    case TT_KIND_INTEGER: return row->choice_count > 0 ? "whole number or name" : "whole number";
    case TT_KIND_STRING: return row->choice_count > 0 ? "name" : "string";
    case TT_KIND_MAPPING: return "mapping";
    case TT_KIND_ANY: return row->table != NULL ? "number or mapping" : "any";
  }
  return "";
}

/* A table cell's text: '|' would end the cell. */
static void cell(FILE *f, const char *text) {
  fputc(' ', f);
  for (const char *p = text; *p; ++p) {
    if (*p == '|') fputc('\\', f);
    fputc(*p, f);
  }
  fputs(" |", f);
}

static void allowed_text(char *out, size_t size, const tt_key_spec *row) {
  out[0] = '\0';
  if (row->choice_count > 0 && row->kind == TT_KIND_INTEGER) {
    /* named values, or a whole number within the bounds */
    char names[256], bounds[160];
    tt_schema_list_choices(names, sizeof names, row);
    tt_schema_describe_bounds(bounds, sizeof bounds, row);
    snprintf(out, size, "%s, or a whole number %s", names, bounds);
  } else if (row->choice_count > 0) {
    tt_schema_list_choices(out, size, row);
  } else if (row->kind == TT_KIND_NUMBER || row->kind == TT_KIND_INTEGER ||
             (row->kind == TT_KIND_ANY && row->max > row->min)) {
    tt_schema_describe_bounds(out, size, row);
  } else if (row->table != NULL) {
    snprintf(out, size, "see `%s`", row->table->path);
  }
}

static void default_text(char *out, size_t size, const tt_key_spec *row) {
  out[0] = '\0';
  if (row->required) return;
  if (row->default_text != NULL) {
    snprintf(out, size, "%s", row->default_text);
    return;
  }
  char number[TT_NUMFMT_SIZE];
  switch (row->store) {
    case TT_STORE_DOUBLE:
    case TT_STORE_SIZE:
    case TT_STORE_UINT64:
      if (row->write == TT_WRITE_IF_GIVEN) {
        snprintf(out, size, "none");
      } else if (named_value(row, row->fallback) != NULL) {
        snprintf(out, size, "%s", named_value(row, row->fallback));
      } else {
        snprintf(out, size, "%s", isinf(row->fallback) ? ".inf"
                                                       : tt_numfmt_double(number, row->fallback));
      }
      break;
    case TT_STORE_CHOICE: snprintf(out, size, "%s", choice_name(row, (int)row->fallback)); break;
    case TT_STORE_TEXT:
      if (row->choice_count > 0) snprintf(out, size, "%s", row->choices[0].name);
      break;
    case TT_STORE_NONE:
      /* a number the section loader reads: off unless given, or its default */
      if (row->kind == TT_KIND_NUMBER && !isnan(row->fallback)) {
        snprintf(out, size, "%s", tt_numfmt_double(number, row->fallback));
      } else {
        snprintf(out, size, row->kind == TT_KIND_NUMBER ? "off" : "none");
      }
      break;
  }
}

int tt_key_rows_markdown(FILE *f, const tt_key_table *top) {
  table_list list;
  collect(&list, top);
  fputs("# Problem-file keys\n\n"
        "Generated by `tether keys` from the key rows the loader reads (src/schema.h);\n"
        "do not edit: `ctest -R problem_file_docs` checks that this file matches them.\n"
        "Paths join keys with `.`; `<name>` is a name of the file's choosing, `[]` an\n"
        "item of a list.  Numbers are plain decimals; `.inf` only where allowed says so.\n",
        f);
  for (size_t t = 0; t < list.count; ++t) {
    const tt_key_table *table = list.tables[t];
    fprintf(f, "\n## `%s`\n\n%s\n\n", table->path[0] ? table->path : "(top level)", table->help);
    fputs("| key | type | required | allowed | default | unit | help |\n"
          "| --- | --- | --- | --- | --- | --- | --- |\n",
          f);
    for (size_t i = 0; i < table->count; ++i) {
      const tt_key_spec *row = &table->rows[i];
      char key[128], allowed[512], fallback[64];
      snprintf(key, sizeof key, "`%s`", row->key);
      allowed_text(allowed, sizeof allowed, row);
      default_text(fallback, sizeof fallback, row);
      fputc('|', f);
      cell(f, key);
      cell(f, type_name(row));
      cell(f, row->required ? "yes" : "no");
      cell(f, allowed);
      cell(f, fallback);
      cell(f, row->unit);
      cell(f, row->help != NULL ? row->help : "");
      fputc('\n', f);
    }
  }
  return ferror(f) ? -1 : 0;
}
