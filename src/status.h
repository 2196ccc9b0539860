/* status.h: the one list of status codes, and the diagnostic record that
 * carries an error's message and its place in an input file.
 *
 * Conventions: TT_OK is 0, errors are negative.  Bad input (TT_ERR_SYNTAX,
 * TT_ERR_SCHEMA, TT_ERR_RANGE, TT_ERR_TAILORING) is the user's to fix;
 * TT_ERR_BUDGET is a computation that did not converge or ran out of its
 * step or evaluation budget on valid input (a failed run, not bad input).  Outcomes of a computation
 * (a response that is arrested, an optimizer that stops at its evaluation
 * limit) are data in the result structs, never status codes.
 *
 * A tt_diag is owned by the caller.  The first error recorded wins: later
 * calls to tt_diag_set() on a record that already holds an error do
 * nothing, so the innermost, most specific message survives.  Recording an
 * error never allocates. */
#ifndef TT_STATUS_H
#define TT_STATUS_H

#include <stddef.h>

/* X-macro: code, value, short text.  Both the enum and tt_status_str() come
 * from this one list. */
#define TT_STATUS_LIST(X)                                                    \
  X(TT_OK, 0, "ok")                                                          \
  X(TT_ERR_NOMEM, -1, "out of memory")                                       \
  X(TT_ERR_IO, -2, "input/output error")                                     \
  X(TT_ERR_SYNTAX, -3, "malformed YAML")                                     \
  X(TT_ERR_SCHEMA, -4, "invalid problem file")                               \
  X(TT_ERR_RANGE, -5, "value out of range")                                  \
  X(TT_ERR_TAILORING, -6, "tailoring condition violated")                    \
  X(TT_ERR_INVALID, -7, "invalid argument")                                  \
  X(TT_ERR_NONFINITE, -8, "non-finite result")                               \
  X(TT_ERR_USAGE, -9, "usage error")                                         \
  X(TT_ERR_BUDGET, -10, "did not converge within its budget")

typedef enum {
#define TT_STATUS_ENUM(code, value, text) code = value,
  TT_STATUS_LIST(TT_STATUS_ENUM)
#undef TT_STATUS_ENUM
} tt_status;

/* Short, static, human-readable text for a status; "unknown status" for a
 * value not in the list. */
const char *tt_status_str(tt_status status);

/* A position in an input file, 1-based; line 0 when not from a file. */
typedef struct {
  size_t line;
  size_t column;
} tt_mark;

#define TT_DIAG_MESSAGE_SIZE 640
#define TT_DIAG_FILE_SIZE 512

typedef struct {
  tt_status code;                       /* TT_OK while no error is held */
  char message[TT_DIAG_MESSAGE_SIZE];   /* what is wrong and what is allowed */
  char file[TT_DIAG_FILE_SIZE];         /* input file, "" when none */
  size_t line;                          /* 1-based; 0 when unknown */
  size_t column;                        /* 1-based; 0 when unknown */
} tt_diag;

/* Clears a record to "no error". */
void tt_diag_init(tt_diag *diag);

/* Records an error unless one is already held (the first error wins).
 * `file` may be NULL; `line` and `column` are 1-based, 0 when unknown.
 * Returns `code` so callers can write `return tt_diag_set(...)`.  A NULL
 * `diag` is allowed and records nothing. */
tt_status tt_diag_set(tt_diag *diag, tt_status code, const char *file,
                      size_t line, size_t column, const char *format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 6, 7)))
#endif
    ;

#endif
