/* schema.h: a generic strict walker of YAML documents (libyaml) against
 * key tables.
 *
 * A table row (tt_key_spec) gives a key, the kind of node its value must be,
 * whether it is required, its bounds, whether .inf is allowed, its default
 * and its unit; the "allowed: ..." text of every message is generated from
 * the same row, which also says where the value is stored in the
 * section's struct, when it is written back and what it means (its help
 * text): tt_schema_read_rows() reads a section into its struct, key_rows.h
 * writes the same rows back and documents them, so a key is described
 * once.  tt_schema_match() checks a mapping against a table
 * (unknown, duplicate and missing keys, wrong node kinds), the scalar
 * readers check numbers (plain decimals only, finite, within bounds).
 * Every error is set once, in the walker's diagnostic, at the offending
 * node's file:line:column; later calls keep the first.  Section loaders
 * (problem_load.c for the physical problem, study_load.c for the study)
 * are small functions over these tables. */
#ifndef TT_SCHEMA_H
#define TT_SCHEMA_H

#include <stddef.h>
#include <stdint.h>
#include <yaml.h>

#include "status.h"

typedef enum {
  TT_KIND_SEQUENCE, /* a flow or block sequence */
  TT_KIND_NUMBER,   /* a plain decimal scalar */
  TT_KIND_INTEGER,  /* a plain scalar of decimal digits */
  TT_KIND_STRING,   /* any scalar */
  TT_KIND_MAPPING,  /* a block or flow mapping, walked by its own table */
  TT_KIND_ANY       /* any node: the section loader looks at its kind */
} tt_value_kind;

typedef enum {
  TT_LOWER_NONE,     /* any finite value */
  TT_LOWER_POSITIVE, /* > min */
  TT_LOWER_AT_LEAST  /* >= min */
} tt_lower_bound;

/* Where the generic reader (tt_schema_read_rows) stores a row's value, at
 * `offset` into the section's struct, and how the writer (key_rows.h)
 * writes it back.  TT_STORE_NONE: the section loader reads and writes the
 * key itself (a mapping, a list, a name looked up elsewhere, a value
 * whose checks need other keys). */
typedef enum {
  TT_STORE_NONE = 0,
  TT_STORE_DOUBLE,  /* a number row into a double */
  TT_STORE_SIZE,    /* an integer row into a size_t */
  TT_STORE_UINT64,  /* an integer row into a uint64_t */
  TT_STORE_CHOICE,  /* a string row, one of `choices`, into an int (their value) */
  TT_STORE_TEXT     /* a string row into a char[text_size], checked by `check`; its
                       default the first choice, or without choices default_text */
} tt_store_kind;

/* When the writer writes a stored row. */
typedef enum {
  TT_WRITE_ALWAYS = 0,     /* every time */
  TT_WRITE_IF_GIVEN,       /* when the int at given_offset is set: the reader sets it to
                              whether the file gave the key */
  TT_WRITE_UNLESS_DEFAULT  /* when the value differs from the row's default */
} tt_write_rule;

/* One allowed value of a TT_STORE_CHOICE (or checked TT_STORE_TEXT) row:
 * its name, the int stored for it and a note for messages and the
 * documentation (may be NULL). */
typedef struct {
  const char *name;
  int value;
  const char *note;
} tt_key_choice;

struct tt_key_table;
struct tt_schema_s;

/* A row: one key of a section, described once.  The fields up to `unit`
 * check the value (and write the "allowed: ..." texts); `help` documents
 * it (`tether keys`, problems/README.md); the rest say where the value
 * is stored, when it is written back, and what a mapping row holds. */
typedef struct tt_key_spec {
  const char *key;
  tt_value_kind kind;
  int required;
  tt_lower_bound lower;
  double min;          /* lower bound, per `lower` */
  double max;          /* inclusive upper bound, or INFINITY */
  int allow_infinity;  /* +inf (".inf") is a valid value */
  double fallback;     /* default when optional and absent (a choice: its value) */
  const char *unit;    /* for messages: "kg", "N", ... ("" when none) */
  const char *help;    /* what the key means, for the documentation */
  /* storage */
  tt_store_kind store;
  size_t offset;       /* of the value in the section's struct */
  size_t text_size;    /* TT_STORE_TEXT: the char array's size */
  tt_write_rule write;
  size_t given_offset; /* TT_WRITE_IF_GIVEN: of the int "the file gave it" */
  const tt_key_choice *choices; /* TT_STORE_CHOICE / TT_STORE_TEXT: the allowed values */
  size_t choice_count;
  /* TT_STORE_TEXT: checks the value (choices as the allowed names) and copies it into
   * `field` (a char[text_size]); TT_STORE_CHOICE: checks it and stores the int of its
   * choice in `field` (its own message for a name not among the choices); or sets the
   * walker's error */
  tt_status (*check)(struct tt_schema_s *ctx, const yaml_node_t *node, const char *where,
                     const struct tt_key_spec *row, void *field);
  const char *phrase;  /* for prose (tt_key_rows_phrase): "damping ratio %s"; may be NULL */
  int phrase_digits;   /* significant digits of a number in the phrase (0: 3) */
  const char *default_text; /* the default in words where it is not `fallback` ("the
                               system's"), for the documentation; may be NULL */
  /* a mapping (or list, or TT_KIND_ANY) row: the table its value is walked by */
  const struct tt_key_table *table;
} tt_key_spec;

/* A section's rows: where they sit in the file (for the documentation,
 * "tether.scatter", "materials.<name>", "load_cases[]") and what the
 * section is.  `named`: the section is a mapping of names of the user's
 * choosing (materials, design variables), each walked by `rows`. */
typedef struct tt_key_table {
  const char *path;
  const char *help;
  const tt_key_spec *rows;
  size_t count;
  int named;
} tt_key_table;

/* A key table and the enum of its row indices, written once:
 *   #define SYSTEM_KEYS(X) X(SYS_M, "airborne_mass", TT_KIND_NUMBER, 1, ..., "kg",
 *                            "help", TT_STORED(TT_STORE_DOUBLE, tt_system, airborne_mass_kg)) ...
 *   enum { SYSTEM_KEYS(TT_KEY_ID) };
 *   static const tt_key_spec system_keys[] = {SYSTEM_KEYS(TT_KEY_ROW)};
 * A row's fields after the id are those of tt_key_spec up to `help`, in its
 * order, then designated initializers of the rest (TT_STORED(), .write =,
 * .table = ..., or TT_NOT_STORED). */
#define TT_KEY_ID(id, ...) id,
#define TT_KEY_ROW(id, key, kind, required, lower, min, max, allow_infinity, fallback, unit, \
                   help, ...)                                                              \
  {key, kind, required, lower, min, max, allow_infinity, fallback, unit, help, __VA_ARGS__},
#define TT_STORED(store_kind, type, member) .store = store_kind, .offset = offsetof(type, member)
#define TT_NOT_STORED .store = TT_STORE_NONE
#define TT_GIVEN(type, member) .write = TT_WRITE_IF_GIVEN, .given_offset = offsetof(type, member)
#define TT_CHOICES(list) .choices = list, .choice_count = sizeof(list) / sizeof((list)[0])

/* The number of rows of a key table. */
#define TT_KEY_COUNT(table) (sizeof(table) / sizeof((table)[0]))

/* The most keys one mapping's table may have. */
#define TT_SCHEMA_MAX_KEYS 24

/* One document being walked. */
typedef struct tt_schema_s {
  const char *path;         /* for messages */
  yaml_document_t *doc;
  tt_diag *diag;            /* the first error */
} tt_schema;

/* The 1-based line and column of a node. */
tt_mark tt_schema_mark(const yaml_node_t *node);

/* Sets the walker's error at `node` (unless one is set) and returns it. */
tt_status tt_schema_fail(tt_schema *ctx, const yaml_node_t *node, tt_status code,
                         const char *format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* "a scalar", "a mapping", ... */
const char *tt_schema_kind_name(const yaml_node_t *node);

/* The text of a scalar node. */
const char *tt_schema_text(const yaml_node_t *node);

/* "system.airborne_mass" from a prefix (may be "") and a key. */
void tt_schema_join_key(char *out, size_t size, const char *prefix, const char *key);

/* The keys of a table joined by ", ". */
void tt_schema_list_keys(char *out, size_t size, const tt_key_spec *specs, size_t count);

/* What a row allows, e.g. "a finite number > 0 kg, or .inf". */
void tt_schema_describe_bounds(char *out, size_t size, const tt_key_spec *spec);

/* Matches the keys of mapping `map` against `specs`: found[i] is the value
 * node of specs[i] (NULL when absent), found_keys[i] its key node (may be
 * NULL).  Unknown keys, duplicate keys, non-scalar keys, missing required
 * keys and values of the wrong node kind are errors. */
tt_status tt_schema_match(tt_schema *ctx, const yaml_node_t *map, const char *prefix,
                          const tt_key_spec *specs, size_t count, yaml_node_t **found,
                          yaml_node_t **found_keys);

/* A plain decimal number [+-]digits[.digits][e[+-]digits] within the row's
 * bounds (or .inf when the row allows it); `where` names it in messages. */
tt_status tt_schema_number(tt_schema *ctx, const yaml_node_t *node, const char *where,
                           const tt_key_spec *spec, double *out);

/* A plain whole number within the row's bounds. */
tt_status tt_schema_integer(tt_schema *ctx, const yaml_node_t *node, const char *where,
                            const tt_key_spec *spec, uint64_t *out);

/* An optional number: the row's default when `node` is NULL. */
tt_status tt_schema_read_number(tt_schema *ctx, yaml_node_t *node, const char *prefix,
                                const tt_key_spec *spec, double *out);

/* Sets every stored row of `rows` that is optional to its default (a
 * choice: its value), in the struct at `base`. */
void tt_schema_rows_defaults(const tt_key_spec *rows, size_t count, void *base);

/* Reads one stored row's value from `node` into the struct at `base`: its
 * default when `node` is NULL (and the row optional); for a
 * TT_WRITE_IF_GIVEN row also whether it was given.  Errors as
 * tt_schema_number() / tt_schema_integer(), a choice's "'where' is 'x';
 * allowed: a (note), b" at the node.  A row without storage: nothing. */
tt_status tt_schema_read_row(tt_schema *ctx, const yaml_node_t *node, const char *prefix,
                             const tt_key_spec *row, void *base);

/* Matches mapping `map` against `rows` (tt_schema_match(), found[] and
 * found_keys[] as there; found_keys may be NULL) and reads every stored
 * row, in table order, into the struct at `base` (tt_schema_read_row);
 * rows without storage are left to the section loader. */
tt_status tt_schema_read_rows(tt_schema *ctx, const yaml_node_t *map, const char *prefix,
                              const tt_key_spec *rows, size_t count, void *base,
                              yaml_node_t **found, yaml_node_t **found_keys);

/* "a (note), b (note)": the names of a row's choices, for messages. */
void tt_schema_list_choices(char *out, size_t size, const tt_key_spec *row);

/* A copy of a scalar's text (owned by the caller). */
tt_status tt_schema_copy_string(tt_schema *ctx, const yaml_node_t *node, char **out);

/* Reads a whole file (at most TT_SCHEMA_MAX_BYTES) into a new buffer. */
tt_status tt_schema_read_file(const char *path, unsigned char **data, size_t *length,
                              tt_diag *diag);

/* The limits every input read by the loader is held to: its size and how
 * deep mappings and lists may nest. */
#define TT_SCHEMA_MAX_BYTES ((size_t)16 << 20)
#define TT_SCHEMA_MAX_DEPTH 64

/* Walks the YAML events of data[length] once (linear time) and fails, at
 * the node where it happens, when mappings and lists nest deeper than
 * TT_SCHEMA_MAX_DEPTH: before the loader builds the document.  A syntax
 * error is left to the loader.  Returns TT_OK, TT_ERR_SCHEMA or
 * TT_ERR_NOMEM with ctx->diag set. */
tt_status tt_schema_check_depth(tt_schema *ctx, const unsigned char *data, size_t length);

/* Whether a failed libyaml parse ran out of memory rather than met bad
 * YAML (some of libyaml's failed allocations, such as a tag's copy, leave
 * no error set at all). */
int tt_schema_parser_out_of_memory(const yaml_parser_t *parser);

/* Sets the walker's error from a libyaml parser failure (TT_ERR_SYNTAX or
 * TT_ERR_NOMEM, at the parser's mark). */
tt_status tt_schema_syntax_error(tt_schema *ctx, const yaml_parser_t *parser);

#endif
