/* atomic_file.c: write to a temporary file, then rename into place. */
#define _POSIX_C_SOURCE 200809L
#include "atomic_file.h"

#include <errno.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* The temporary files open now, for tt_atomic_file_remove_temporaries:
 * a slot holds a path while its file is being written (more files at
 * once than slots are simply not listed). */
#define TEMPORARY_SLOTS 64
static _Atomic(char *) temporaries[TEMPORARY_SLOTS];

static void list_temporary(char *path) {
  for (int k = 0; k < TEMPORARY_SLOTS; ++k) {
    char *expected = NULL;
    if (atomic_compare_exchange_strong(&temporaries[k], &expected, path)) return;
  }
}

static void unlist_temporary(const char *path) {
  for (int k = 0; k < TEMPORARY_SLOTS; ++k) {
    char *expected = (char *)(uintptr_t)path;
    if (atomic_compare_exchange_strong(&temporaries[k], &expected, NULL)) return;
  }
}

void tt_atomic_file_remove_temporaries(void) {
  for (int k = 0; k < TEMPORARY_SLOTS; ++k) {
    char *path = atomic_load(&temporaries[k]);
    if (path != NULL) unlink(path);
  }
}

static void release(tt_atomic_file *file) {
  if (file->temp_path != NULL) unlist_temporary(file->temp_path);
  free(file->final_path);
  free(file->temp_path);
  file->final_path = NULL;
  file->temp_path = NULL;
  file->stream = NULL;
  file->is_stdout = 0;
}

/* Opens a target that is not a regular file (or "-") for writing in
 * place: 1 when `path` is one (file->stream then set, or NULL on error),
 * 0 for a regular file or a path that does not exist yet. */
static int open_direct(tt_atomic_file *file, const char *path) {
  if (strcmp(path, "-") == 0) {
    file->stream = stdout;
    file->is_stdout = 1;
    return 1;
  }
  struct stat st;
  if (stat(path, &st) != 0 || S_ISREG(st.st_mode)) return 0;
  if (S_ISDIR(st.st_mode)) {
    errno = EISDIR;
    return 1;
  }
  file->stream = fopen(path, "w");
  return 1;
}

tt_status tt_atomic_file_open(tt_atomic_file *file, const char *path, tt_diag *diag) {
  file->stream = NULL;
  file->is_stdout = 0;
  file->final_path = strdup(path);
  const size_t size = strlen(path) + sizeof ".tmp.XXXXXX";
  file->temp_path = malloc(size);
  if (file->final_path == NULL || file->temp_path == NULL) {
    release(file);
    return tt_diag_set(diag, TT_ERR_NOMEM, path, 0, 0, "out of memory");
  }
  if (open_direct(file, path)) {
    free(file->temp_path);
    file->temp_path = NULL;
    if (file->stream == NULL) {
      const int err = errno;
      release(file);
      return tt_diag_set(diag, TT_ERR_IO, path, 0, 0, "cannot write this file: %s",
                         strerror(err));
    }
    return TT_OK;
  }
  snprintf(file->temp_path, size, "%s.tmp.XXXXXX", path);
  int fd = mkstemp(file->temp_path);
  if (fd < 0) {
    int err = errno;
    release(file);
    if (err == ENOENT) {
      /* the usual slip: an output path into a folder not made yet */
      const char *slash = strrchr(path, '/');
      return tt_diag_set(diag, TT_ERR_IO, path, 0, 0,
                         "cannot write this file: its folder %.*s does not exist; create it "
                         "first (mkdir -p) or choose another path",
                         slash != NULL ? (int)(slash - path) : 1, slash != NULL ? path : ".");
    }
    return tt_diag_set(diag, TT_ERR_IO, path, 0, 0, "cannot write this file: %s",
                       strerror(err));
  }
  list_temporary(file->temp_path);
  (void)fchmod(fd, 0644);
  file->stream = fdopen(fd, "w");
  if (file->stream == NULL) {
    int err = errno;
    close(fd);
    unlink(file->temp_path);
    release(file);
    return tt_diag_set(diag, TT_ERR_IO, path, 0, 0, "cannot write this file: %s",
                       strerror(err));
  }
  return TT_OK;
}

tt_status tt_atomic_file_commit(tt_atomic_file *file, tt_diag *diag) {
  if (file->stream == NULL) {
    release(file);
    return tt_diag_set(diag, TT_ERR_IO, NULL, 0, 0, "output file was not open");
  }
  int failed = fflush(file->stream) != 0 || ferror(file->stream);
  int err = errno;
  if (!file->is_stdout && fclose(file->stream) != 0 && !failed) {
    failed = 1;
    err = errno;
  }
  file->stream = NULL;
  /* a direct target (no temporary file) is written in place */
  if (!failed && file->temp_path != NULL && rename(file->temp_path, file->final_path) != 0) {
    failed = 1;
    err = errno;
  }
  tt_status status = TT_OK;
  if (failed) {
    if (file->temp_path != NULL) unlink(file->temp_path);
    status = tt_diag_set(diag, TT_ERR_IO, file->final_path, 0, 0,
                         "error writing this file: %s", strerror(err));
  }
  release(file);
  return status;
}

char *tt_path_join(const char *folder, const char *name) {
  const size_t size = strlen(folder) + strlen(name) + 2;
  char *path = malloc(size);
  if (path != NULL) snprintf(path, size, "%s/%s", folder, name);
  return path;
}

tt_status tt_atomic_write(const char *folder, const char *name, tt_atomic_fill fill,
                          const void *context, tt_diag *diag) {
  char *path = tt_path_join(folder, name);
  if (path == NULL) return tt_diag_set(diag, TT_ERR_NOMEM, folder, 0, 0, "out of memory");
  tt_atomic_file out;
  tt_status status = tt_atomic_file_open(&out, path, diag);
  if (status == TT_OK) status = tt_atomic_file_finish(&out, fill(out.stream, context), diag);
  free(path);
  return status;
}

tt_status tt_atomic_file_finish(tt_atomic_file *file, tt_status filled, tt_diag *diag) {
  if (filled == TT_OK) return tt_atomic_file_commit(file, diag);
  tt_diag_set(diag, filled, file->final_path, 0, 0, "%s writing this file",
              filled == TT_ERR_NOMEM ? "out of memory" : "error");
  tt_atomic_file_abort(file);
  return filled;
}

void tt_atomic_file_abort(tt_atomic_file *file) {
  if (file->stream != NULL && !file->is_stdout) fclose(file->stream);
  if (file->temp_path != NULL) unlink(file->temp_path);
  release(file);
}

tt_status tt_make_directories(const char *path, tt_diag *diag) {
  char *copy = strdup(path);
  if (copy == NULL) return tt_diag_set(diag, TT_ERR_NOMEM, path, 0, 0, "out of memory");
  tt_status status = TT_OK;
  /* (from the second byte: a leading '/' is the root, not a folder to
   * make; the empty path has none, and fails at its end) */
  for (char *p = copy[0] != '\0' ? copy + 1 : copy;; ++p) {
    if (*p == '/' || *p == '\0') {
      const char saved = *p;
      *p = '\0';
      if (mkdir(copy, 0755) != 0 && errno != EEXIST) {
        status = tt_diag_set(diag, TT_ERR_IO, path, 0, 0, "cannot create folder %s: %s",
                             copy, strerror(errno));
        break;
      }
      *p = saved;
      if (saved == '\0') break;
    }
  }
  free(copy);
  return status;
}
