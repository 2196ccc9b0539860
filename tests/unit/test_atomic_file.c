/* test_atomic_file.c: files that appear whole or not at all
 * (atomic_file.h), in a fresh folder under /tmp.
 *
 * - a committed file has its content, mode 0644, and no temporary file
 *   is left beside it; it replaces an earlier file whole;
 * - a fill that fails, an abort, and a rename that fails leave the
 *   earlier file as it was (or no file) and no temporary file;
 * - a missing folder, a folder as the target, a full device: TT_ERR_IO
 *   with the path and the reason in the diagnostic;
 * - tt_atomic_file_remove_temporaries() removes an open file's temporary;
 * - tt_path_join() and tt_make_directories(). */
#include <dirent.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "atomic_file.h"
#include "check.h"

static char folder[64];

/* The names in `folder`, ", "-joined, sorted by readdir's order. */
static size_t entries(char *out, size_t size) {
  out[0] = '\0';
  size_t count = 0;
  DIR *dir = opendir(folder);
  if (dir == NULL) return 0;
  for (struct dirent *e; (e = readdir(dir)) != NULL;) {
    if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) continue;
    const size_t used = strlen(out);
    snprintf(out + used, size - used, "%s%s", count ? ", " : "", e->d_name);
    ++count;
  }
  closedir(dir);
  return count;
}

/* The content of a file (caller frees), NULL when it cannot be read. */
static char *content(const char *path) {
  FILE *f = fopen(path, "rb");
  if (f == NULL) return NULL;
  char *text = calloc(4096, 1);
  if (text != NULL) (void)fread(text, 1, 4095, f);
  fclose(f);
  return text;
}

static int has_content(const char *path, const char *expected) {
  char *text = content(path);
  const int same = text != NULL && strcmp(text, expected) == 0;
  free(text);
  return same;
}

/* Only `name` in the folder (no temporary file beside it); "" for none. */
static int only(const char *name) {
  char list[1024];
  const size_t count = entries(list, sizeof list);
  const int ok = name[0] == '\0' ? count == 0 : count == 1 && strcmp(list, name) == 0;
  if (!ok) printf("     the folder holds: %s\n", list);
  return ok;
}

typedef struct {
  const char *text;
  tt_status status;
} fill_context;

static tt_status fill(FILE *stream, const void *context) {
  const fill_context *c = context;
  fputs(c->text, stream);
  return c->status;
}

static void test_commit_and_replace(void) {
  tt_diag diag;
  tt_diag_init(&diag);
  char *path = tt_path_join(folder, "result.yaml");
  check_true(path != NULL && strlen(path) == strlen(folder) + strlen("/result.yaml") &&
                 strcmp(path + strlen(folder), "/result.yaml") == 0,
             "tt_path_join: FOLDER/NAME");
  const fill_context first = {"first: 1\n", TT_OK};
  check_true(tt_atomic_write(folder, "result.yaml", fill, &first, &diag) == TT_OK,
             "a file is written (%s)", diag.message);
  check_true(has_content(path, first.text) && only("result.yaml"),
             "it has its content and no temporary file is left");
  struct stat st;
  check_true(stat(path, &st) == 0 && (st.st_mode & 07777) == 0644,
             "its mode is 0644 (found %o), not mkstemp's 0600", (unsigned)(st.st_mode & 07777));
  const fill_context second = {"second: 2\nlonger: yes\n", TT_OK};
  check_true(tt_atomic_write(folder, "result.yaml", fill, &second, &diag) == TT_OK &&
                 has_content(path, second.text) && only("result.yaml"),
             "a second write replaces the file whole");

  /* a fill that fails after writing part of its content */
  const fill_context broken = {"partial", TT_ERR_IO};
  tt_status status = tt_atomic_write(folder, "result.yaml", fill, &broken, &diag);
  check_true(status == TT_ERR_IO && strstr(diag.message, "error writing this file") != NULL &&
                 strcmp(diag.file, path) == 0,
             "a failed fill is TT_ERR_IO naming the file (%s: %s)", diag.file, diag.message);
  check_true(has_content(path, second.text) && only("result.yaml"),
             "the earlier file is kept whole and the temporary removed");
  tt_diag_init(&diag);
  const fill_context no_memory = {"part", TT_ERR_NOMEM};
  status = tt_atomic_write(folder, "result.yaml", fill, &no_memory, &diag);
  check_true(status == TT_ERR_NOMEM && strstr(diag.message, "out of memory writing this file"),
             "a fill out of memory says so (%s)", diag.message);
  check_true(has_content(path, second.text) && only("result.yaml"), "the earlier file is kept");
  check_true(unlink(path) == 0, "clean up");
  free(path);
}

static void test_abort_and_signal_cleanup(void) {
  tt_diag diag;
  tt_diag_init(&diag);
  char *path = tt_path_join(folder, "aborted.csv");
  tt_atomic_file file;
  check_true(tt_atomic_file_open(&file, path, &diag) == TT_OK && file.stream != NULL &&
                 file.temp_path != NULL && !file.is_stdout,
             "a regular target is written through a temporary file");
  fputs("t_s\n0\n", file.stream);
  fflush(file.stream);
  char list[1024];
  check_true(entries(list, sizeof list) == 1 && strncmp(list, "aborted.csv.tmp.", 16) == 0,
             "while it is written only its temporary exists (%s)", list);
  tt_atomic_file_abort(&file);
  check_true(only("") && file.stream == NULL && file.temp_path == NULL,
             "an abort removes the temporary and creates nothing");
  tt_atomic_file_abort(&file);
  check_true(1, "a second abort is harmless");

  check_true(tt_atomic_file_open(&file, path, &diag) == TT_OK, "open again");
  fputs("half", file.stream);
  tt_atomic_file_remove_temporaries();
  check_true(only(""), "tt_atomic_file_remove_temporaries removes the open file's temporary");
  tt_atomic_file_abort(&file);
  free(path);
}

static void test_errors(void) {
  tt_diag diag;
  tt_diag_init(&diag);
  char *missing = tt_path_join(folder, "no-such-folder/out.yaml");
  tt_atomic_file file;
  tt_status status = tt_atomic_file_open(&file, missing, &diag);
  check_true(status == TT_ERR_IO && strstr(diag.message, "does not exist") != NULL &&
                 strstr(diag.message, "no-such-folder") != NULL && file.stream == NULL,
             "a missing folder: TT_ERR_IO naming it (%s)", diag.message);
  free(missing);

  tt_diag_init(&diag);
  status = tt_atomic_file_open(&file, folder, &diag);
  check_true(status == TT_ERR_IO && strstr(diag.message, strerror(EISDIR)) != NULL,
             "a folder as the target: TT_ERR_IO (%s)", diag.message);

  /* the rename fails: the destination became a folder that is not empty */
  tt_diag_init(&diag);
  char *target = tt_path_join(folder, "target");
  char *inside = tt_path_join(target, "inside");
  status = tt_atomic_file_open(&file, target, &diag);
  check_true(status == TT_OK && mkdir(target, 0755) == 0 && mkdir(inside, 0755) == 0,
             "a destination that turns into a folder while it is written");
  fputs("content", file.stream);
  status = tt_atomic_file_commit(&file, &diag);
  check_true(status == TT_ERR_IO && strstr(diag.message, "error writing this file") != NULL,
             "a failed rename is TT_ERR_IO (%s)", diag.message);
  check_true(only("target") && file.stream == NULL && file.temp_path == NULL,
             "the temporary is removed and the file released");
  rmdir(inside);
  rmdir(target);
  free(inside);
  free(target);

  /* a device is written in place, and its write errors still count */
  tt_diag_init(&diag);
  status = tt_atomic_file_open(&file, "/dev/full", &diag);
  if (status == TT_OK) {
    check_true(file.temp_path == NULL, "a device is written directly, never renamed over");
    for (int i = 0; i < 10000; ++i) fputs("0123456789", file.stream);
    status = tt_atomic_file_commit(&file, &diag);
    check_true(status == TT_ERR_IO && strstr(diag.message, strerror(ENOSPC)) != NULL,
               "a full device: TT_ERR_IO at commit (%s)", diag.message);
  }
  tt_diag_init(&diag);
  check_true(tt_atomic_file_commit(&file, &diag) == TT_ERR_IO, "committing a closed file fails");
}

static void test_make_directories(void) {
  tt_diag diag;
  tt_diag_init(&diag);
  char *deep = tt_path_join(folder, "a/b/c");
  struct stat st;
  check_true(tt_make_directories(deep, &diag) == TT_OK && stat(deep, &st) == 0 &&
                 S_ISDIR(st.st_mode),
             "tt_make_directories makes every missing parent (%s)", diag.message);
  check_true(tt_make_directories(deep, &diag) == TT_OK, "and succeeds when they exist");
  char *file_path = tt_path_join(folder, "a/plain");
  FILE *f = fopen(file_path, "w");
  if (f != NULL) fclose(f);
  char *through_file = tt_path_join(file_path, "sub");
  tt_status status = tt_make_directories(through_file, &diag);
  check_true(status == TT_ERR_IO && strstr(diag.message, "cannot create folder") != NULL,
             "a path through a regular file: TT_ERR_IO (%s)", diag.message);
  tt_diag_init(&diag);
  check_true(tt_make_directories("", &diag) == TT_ERR_IO, "the empty path: TT_ERR_IO (%s)",
             diag.message);
  unlink(file_path);
  char *b = tt_path_join(folder, "a/b");
  char *a = tt_path_join(folder, "a");
  rmdir(deep);
  rmdir(b);
  rmdir(a);
  free(a);
  free(b);
  free(through_file);
  free(file_path);
  free(deep);
}

int main(void) {
  snprintf(folder, sizeof folder, "/tmp/tether-test-atomic-XXXXXX");
  if (mkdtemp(folder) == NULL) {
    printf("cannot make a folder under /tmp\n");
    return 1;
  }
  umask(077); /* the mode of a result must not depend on the umask */
  test_commit_and_replace();
  test_abort_and_signal_cleanup();
  test_errors();
  test_make_directories();
  check_true(rmdir(folder) == 0, "the test folder is left empty");
  return check_report();
}
