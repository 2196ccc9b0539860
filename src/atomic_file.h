/* atomic_file.h: output files that appear whole or not at all.
 *
 * Every result is written to a temporary file in the destination's folder
 * and renamed over the destination only when all of it was written and
 * closed without error, so an interrupted or failed run never leaves a
 * half-written file and never clobbers an earlier good one. */
#ifndef TT_ATOMIC_FILE_H
#define TT_ATOMIC_FILE_H

#include <stdio.h>

#include "status.h"

typedef struct {
  FILE *stream;       /* write here between open and commit/abort */
  char *final_path;
  char *temp_path;    /* NULL when writing directly (see tt_atomic_file_open) */
  int is_stdout;      /* "-": standard output, flushed but not closed */
} tt_atomic_file;

/* A target that exists and is not a regular file (a device such as
 * /dev/null or /dev/stdout, a FIFO, a socket) is written directly, never
 * renamed over; "-" is standard output.  Errors are still checked at
 * every write and at commit, but what a device received cannot be taken
 * back.  Otherwise: creates the temporary file for `path`.  Returns TT_OK, TT_ERR_IO (the
 * folder is missing or not writable: `diag` says which path and why) or
 * TT_ERR_NOMEM.  On error `file` holds nothing to release. */
tt_status tt_atomic_file_open(tt_atomic_file *file, const char *path, tt_diag *diag);

/* Flushes, checks, closes and renames into place.  Returns TT_OK or
 * TT_ERR_IO; on error the temporary file is removed and the destination is
 * untouched.  Either way `file` is released. */
tt_status tt_atomic_file_commit(tt_atomic_file *file, tt_diag *diag);

/* Ends a file whose content was written with status `filled`: commits it
 * when that is TT_OK, else aborts it and records in `diag` that the file
 * could not be written and why ("out of memory writing this file").
 * Returns TT_OK or the error. */
tt_status tt_atomic_file_finish(tt_atomic_file *file, tt_status filled, tt_diag *diag);

/* Closes and removes the temporary file; the destination is untouched.
 * Safe on a file that was never opened successfully. */
void tt_atomic_file_abort(tt_atomic_file *file);

/* Removes every temporary file this process has open (async-signal-safe:
 * for a signal handler, before the signal's default action ends the
 * process).  The temporary files are listed in the one process-wide
 * table of this module, because a handler has no other way to reach
 * them; opening and committing a file update it lock-free. */
void tt_atomic_file_remove_temporaries(void);

/* "FOLDER/NAME" (malloc'ed; NULL when out of memory). */
char *tt_path_join(const char *folder, const char *name);

/* Fills a stream with one file's content.  Returns TT_OK, or what kept it
 * from writing all of it (TT_ERR_NOMEM, TT_ERR_IO); errors of the stream
 * itself need not be returned: committing checks them. */
typedef tt_status (*tt_atomic_fill)(FILE *stream, const void *context);

/* Writes FOLDER/NAME whole or not at all: opens it (tt_atomic_file_open),
 * lets `fill` write it, commits, or aborts when `fill` failed.  Returns
 * TT_OK, TT_ERR_IO or TT_ERR_NOMEM with `diag` naming the file. */
tt_status tt_atomic_write(const char *folder, const char *name, tt_atomic_fill fill,
                          const void *context, tt_diag *diag);

/* Creates `path` and any missing parent folders (like mkdir -p).  Returns
 * TT_OK or TT_ERR_IO with the reason in `diag`. */
tt_status tt_make_directories(const char *path, tt_diag *diag);

#endif
