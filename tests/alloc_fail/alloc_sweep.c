/* alloc_sweep.c: the driver of an allocation-failure sweep
 * (TETHER_ALLOC_FAIL=sweep, see alloc_fail.c).
 *
 * Before main, the driver forks a reference run in which nothing fails,
 * then one run for every n from 1 to the reference's count of counted
 * allocations, in which the n-th fails (and every later one with sweep+).
 * Each run starts from the same state of the output folder and is
 * checked:
 *
 *   - it ends by exit within the time limit, with status 0 or 1: no
 *     signal, no leak (the shim's status 70), no other status (an
 *     allocation that fails is no bad input: exit 2 is a defect);
 *   - a run that fails says "out of memory" on stderr;
 *   - a run that fails leaves every file of the folder either as it was
 *     before or as the reference run wrote it, with nothing else beside
 *     (no temporary file, no file cut short);
 *   - a run that succeeds although an allocation failed prints the
 *     reference's standard output and leaves the reference's folder.
 *
 * Runs go on side by side, each in a folder of its own: run k works in
 * /tmp/tether-allocfail.XXXXXX/slot-K, which holds its own copy of the
 * output folder, so the command's output paths must be relative (within
 * D) and its input paths absolute.
 *
 * Environment:
 *   TETHER_ALLOC_FAIL_DIR=D    the folder the command writes into, relative
 *                              to the working folder (its state there
 *                              before the sweep is each run's start); an
 *                              absolute D is used in place, one run at a
 *                              time
 *   TETHER_ALLOC_FAIL_KEEP=P   a path within D where a run may leave what
 *                              it saved for --resume (reliability blocks:
 *                              whole files by the atomic writer, read back
 *                              by tests/cli_reliability.sh), when it fails
 *                              or cannot remove them
 *   TETHER_ALLOC_FAIL_JOBS=J   runs at a time (default: the processors)
 *   TETHER_ALLOC_FAIL_TIMEOUT=S  seconds a run may take (default 120):
 *                              one that hangs is killed and reported
 *   TETHER_ALLOC_FAIL_SITES=F  write the distinct call sites that failed,
 *                              one OBJECT+0xOFFSET per line
 *   TETHER_ALLOC_FAIL_VOLATILE=K1,K2,...
 *                              standard-output keys whose lines (and the
 *                              lines nested under them) differ from run to
 *                              run, timings: left out of the comparison
 *
 * The verdict, with the counts the test quotes, goes to stderr. */
#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "alloc_fail.h"

enum { DEFECTS_SHOWN = 40, MESSAGES_SHOWN = 40, MAX_JOBS = 16 };

typedef struct {
  char *path;    /* relative to the folder */
  int is_folder;
  char *data;
  size_t size;
} entry;

typedef struct {
  entry *entries;
  size_t count, capacity;
} snapshot;

static void fail_setup(const char *what) {
  fprintf(stderr, "alloc-fail sweep: %s: %s\n", what, strerror(errno));
  _exit(3);
}

static char *read_whole(const char *path, size_t *size) {
  FILE *in = fopen(path, "rb");
  if (in == NULL) return NULL;
  size_t capacity = 4096, used = 0;
  char *data = malloc(capacity);
  for (size_t got; data != NULL && (got = fread(data + used, 1, capacity - used, in)) > 0;) {
    used += got;
    if (used == capacity) data = realloc(data, capacity *= 2);
  }
  fclose(in);
  if (data == NULL) fail_setup(path);
  *size = used;
  return data;
}

static void snapshot_add(snapshot *s, const char *path, int is_folder, char *data, size_t size) {
  if (s->count == s->capacity) {
    s->capacity = s->capacity ? 2 * s->capacity : 16;
    s->entries = realloc(s->entries, s->capacity * sizeof *s->entries);
    if (s->entries == NULL) fail_setup("snapshot");
  }
  s->entries[s->count++] = (entry){strdup(path), is_folder, data, size};
}

/* Records every file and folder under root/relative (relative "" is root). */
static void snapshot_walk(snapshot *s, const char *root, const char *relative) {
  char folder[8192];
  snprintf(folder, sizeof folder, "%s%s%s", root, relative[0] ? "/" : "", relative);
  DIR *dir = opendir(folder);
  if (dir == NULL) fail_setup(folder);
  for (struct dirent *d; (d = readdir(dir)) != NULL;) {
    if (strcmp(d->d_name, ".") == 0 || strcmp(d->d_name, "..") == 0) continue;
    char path[8192], full[16384];
    snprintf(path, sizeof path, "%s%s%s", relative, relative[0] ? "/" : "", d->d_name);
    snprintf(full, sizeof full, "%s/%s", root, path);
    struct stat st;
    if (lstat(full, &st) != 0) fail_setup(full);
    if (S_ISDIR(st.st_mode)) {
      snapshot_add(s, path, 1, NULL, 0);
      snapshot_walk(s, root, path);
    } else {
      size_t size = 0;
      /* anything but a regular file is recorded as unreadable content */
      char *data = S_ISREG(st.st_mode) ? read_whole(full, &size) : strdup("\1not a regular file");
      if (!S_ISREG(st.st_mode)) size = strlen(data);
      snapshot_add(s, path, 0, data, size);
    }
  }
  closedir(dir);
}

static snapshot snapshot_take(const char *root) {
  snapshot s = {NULL, 0, 0};
  if (root != NULL) snapshot_walk(&s, root, "");
  return s;
}

static void snapshot_release(snapshot *s) {
  for (size_t i = 0; i < s->count; ++i) {
    free(s->entries[i].path);
    free(s->entries[i].data);
  }
  free(s->entries);
}

static const entry *snapshot_find(const snapshot *s, const char *path) {
  for (size_t i = 0; i < s->count; ++i) {
    if (strcmp(s->entries[i].path, path) == 0) return &s->entries[i];
  }
  return NULL;
}

static int same_entry(const entry *a, const entry *b) {
  return a != NULL && b != NULL && a->is_folder == b->is_folder && a->size == b->size &&
         (a->size == 0 || memcmp(a->data, b->data, a->size) == 0);
}

/* Creates path and its missing parents (mkdir -p). */
static void make_folders(const char *path) {
  char partial[8192];
  snprintf(partial, sizeof partial, "%s", path);
  for (char *p = partial + 1;; ++p) {
    if (*p != '/' && *p != '\0') continue;
    const char saved = *p;
    *p = '\0';
    if (mkdir(partial, 0755) != 0 && errno != EEXIST) fail_setup(partial);
    *p = saved;
    if (saved == '\0') return;
  }
}

/* Empties root, folders included. */
static void remove_contents(const char *root) {
  snapshot now = snapshot_take(root);
  for (size_t i = now.count; i-- > 0;) { /* children after their folder */
    char full[16384];
    snprintf(full, sizeof full, "%s/%s", root, now.entries[i].path);
    if ((now.entries[i].is_folder ? rmdir(full) : unlink(full)) != 0) fail_setup(full);
  }
  snapshot_release(&now);
}

static void restore(const char *root, const snapshot *s) {
  if (root == NULL) return;
  remove_contents(root);
  for (size_t i = 0; i < s->count; ++i) { /* folders come before their files */
    char full[16384];
    snprintf(full, sizeof full, "%s/%s", root, s->entries[i].path);
    if (s->entries[i].is_folder) {
      if (mkdir(full, 0755) != 0) fail_setup(full);
      continue;
    }
    FILE *out = fopen(full, "wb");
    if (out == NULL || fwrite(s->entries[i].data, 1, s->entries[i].size, out) != s->entries[i].size ||
        fclose(out) != 0) {
      fail_setup(full);
    }
  }
}

/* Checks the folder after a run: NULL when it is as it should be, else a
 * description of the first difference, into text. */
static const char *check_folder(const char *root, const snapshot *before, const snapshot *after,
                                int succeeded, const char *keep, char *text, size_t size) {
  if (root == NULL) return NULL;
  snapshot now = snapshot_take(root);
  const char *problem = NULL;
  for (size_t i = 0; i < now.count && problem == NULL; ++i) {
    const entry *e = &now.entries[i];
    const entry *was = snapshot_find(before, e->path), *reference = snapshot_find(after, e->path);
    if (same_entry(e, reference)) continue;
    if (!succeeded && same_entry(e, was)) continue;
    if (keep != NULL && strncmp(e->path, keep, strlen(keep)) == 0) continue;
    snprintf(text, size, "%s %s", e->path,
             reference == NULL && was == NULL ? "is a stray file"
             : succeeded                       ? "differs from the reference run's"
                                               : "is neither the previous file nor the reference's");
    problem = text;
  }
  /* a file of the reference (or the previous one) the run lost */
  const snapshot *kept = succeeded ? after : before;
  for (size_t i = 0; i < kept->count && problem == NULL; ++i) {
    const char *path = kept->entries[i].path;
    if (snapshot_find(&now, path) == NULL && (succeeded || snapshot_find(after, path) != NULL)) {
      snprintf(text, size, "%s is missing", path);
      problem = text;
    }
  }
  snapshot_release(&now);
  return problem;
}

static size_t indentation(const char *line, size_t length) {
  size_t spaces = 0;
  while (spaces < length && line[spaces] == ' ') ++spaces;
  return spaces;
}

/* Whether a line of standard output is "KEY: ..." (indented or not) for a
 * KEY of the comma-separated list. */
static int is_volatile(const char *line, size_t length, const char *keys) {
  const size_t spaces = indentation(line, length);
  line += spaces;
  length -= spaces;
  for (const char *k = keys; k != NULL && *k != '\0';) {
    const char *comma = strchr(k, ',');
    const size_t key = comma ? (size_t)(comma - k) : strlen(k);
    if (key > 0 && length > key && memcmp(line, k, key) == 0 && line[key] == ':') return 1;
    k = comma ? comma + 1 : NULL;
  }
  return 0;
}

/* Standard output without its volatile lines and what they hold, in
 * place; returns the new size. */
static size_t drop_volatile(char *text, size_t size, const char *keys) {
  size_t kept = 0, dropping_under = SIZE_MAX; /* the indentation of a dropped key */
  for (size_t start = 0; start < size;) {
    const char *end = memchr(text + start, '\n', size - start);
    const size_t length = end ? (size_t)(end - (text + start)) + 1 : size - start;
    const size_t spaces = indentation(text + start, length);
    if (dropping_under != SIZE_MAX && spaces <= dropping_under) dropping_under = SIZE_MAX;
    if (dropping_under == SIZE_MAX && is_volatile(text + start, length, keys)) dropping_under = spaces;
    if (dropping_under == SIZE_MAX) {
      memmove(text + kept, text + start, length);
      kept += length;
    }
    start += length;
  }
  return kept;
}

/* The first line of stderr that says "error", or the first line. */
static void first_message(const char *err, size_t size, char *line, size_t line_size) {
  const char *start = err, *hit = NULL;
  for (const char *p = err; p < err + size;) {
    const char *end = memchr(p, '\n', (size_t)(err + size - p));
    if (end == NULL) end = err + size;
    if (hit == NULL && memmem(p, (size_t)(end - p), "error", 5) != NULL) hit = p;
    p = end + 1;
  }
  if (hit != NULL) start = hit;
  size_t length = 0;
  while (start + length < err + size && start[length] != '\n' && length + 1 < line_size) ++length;
  memcpy(line, start, length);
  line[length] = '\0';
}

typedef struct {
  char text[400];
  unsigned long first_n, runs;
} message_tally;

/* One run in flight: its own working folder (scratch/slot-K, holding its
 * copy of the output folder), its output files and its outcome. */
typedef struct {
  char dir[96], out_path[128], err_path[128];
  char folder[8192];            /* the output folder of this slot's runs */
  pid_t pid;                    /* 0: idle */
  unsigned long n;
  alloc_fail_outcome *outcome;  /* shared with the run */
} slot;

/* What the sweep found. */
typedef struct {
  const char *volatile_keys;
  const char *keep; /* TETHER_ALLOC_FAIL_KEEP */
  const snapshot *before, *after;
  const char *reference_out;
  size_t reference_out_size;
  unsigned long total, exits[3], defects, libyaml_leaks;
  uintptr_t failed_sites[ALLOC_FAIL_MAX_SITES];
  size_t failed_site_count;
  message_tally messages[MESSAGES_SHOWN];
  size_t message_count;
} sweep;

/* Starts run n in slot s; returns 1 in the run itself (armed, in its
 * folder, its output redirected, to go on to main), 0 in the driver. */
static int start_run(slot *s, unsigned long n, int persistently, int in_slot_dir, unsigned timeout) {
  memset(s->outcome, 0, sizeof *s->outcome);
  s->n = n;
  fflush(NULL);
  const pid_t child = fork();
  if (child < 0) fail_setup("fork");
  if (child == 0) {
    if (in_slot_dir && chdir(s->dir) != 0) _exit(3);
    const int out = open(s->out_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(s->err_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0 || dup2(out, 1) < 0 || dup2(err, 2) < 0) _exit(3);
    close(out);
    close(err);
    alarm(timeout); /* SIGALRM's default action ends a run that hangs */
    alloc_fail_arm(n, persistently, s->outcome);
    return 1;
  }
  s->pid = child;
  return 0;
}

static void note_message(sweep *w, unsigned long n, const char *err, size_t err_size) {
  char line[400];
  first_message(err, err_size, line, sizeof line);
  size_t i = 0;
  while (i < w->message_count && strcmp(w->messages[i].text, line) != 0) ++i;
  if (i < w->message_count) {
    ++w->messages[i].runs;
    if (n < w->messages[i].first_n) w->messages[i].first_n = n;
  } else if (w->message_count < MESSAGES_SHOWN) {
    snprintf(w->messages[i].text, sizeof w->messages[i].text, "%s", line);
    w->messages[i].first_n = n;
    w->messages[i].runs = 1;
    ++w->message_count;
  }
}

/* Checks the run that ended in slot s with waitpid status `status`. */
static void check_run(sweep *w, const slot *s, int status, const char *folder) {
  const alloc_fail_outcome *outcome = s->outcome;
  size_t out_size = 0, err_size = 0;
  char *out = read_whole(s->out_path, &out_size);
  out_size = drop_volatile(out, out_size, w->volatile_keys);
  char *err = read_whole(s->err_path, &err_size);
  char detail[9000], where[4096];
  const char *defect = NULL;
  const int exited = WIFEXITED(status), code = exited ? WEXITSTATUS(status) : -1;
  if (!exited) {
    snprintf(detail, sizeof detail, "killed by signal %d%s", WTERMSIG(status),
             WTERMSIG(status) == SIGALRM ? " (it ran out of time: a hang?)" : "");
    defect = detail;
  } else if (code == ALLOC_FAIL_LEAK_STATUS) {
    snprintf(detail, sizeof detail, "leaked %zu blocks", outcome->leaked_blocks);
    defect = detail;
  } else if (code > 1) {
    snprintf(detail, sizeof detail, "exit status %d%s", code, code == 2 ? " (bad input) for a failed allocation" : "");
    defect = detail;
  } else if (!outcome->failed) {
    snprintf(detail, sizeof detail, "made only %lu counted allocations (the reference %lu)",
             outcome->counted, w->total);
    defect = detail;
  } else if (code != 0 && memmem(err, err_size, "out of memory", 13) == NULL) {
    snprintf(detail, sizeof detail, "exit %d without saying 'out of memory'", code);
    defect = detail;
  } else if (code == 0 && (out_size != w->reference_out_size ||
                           memcmp(out, w->reference_out, out_size) != 0)) {
    snprintf(detail, sizeof detail, "succeeded with other standard output");
    defect = detail;
  } else {
    defect = check_folder(folder, w->before, w->after, code == 0, w->keep, detail, sizeof detail);
  }
  if (exited && code <= 2) ++w->exits[code];
  if (outcome->libyaml_leak) ++w->libyaml_leaks;
  if (outcome->failed) {
    size_t i = 0;
    while (i < w->failed_site_count && w->failed_sites[i] != outcome->failed_site) ++i;
    if (i == w->failed_site_count && i < ALLOC_FAIL_MAX_SITES) {
      w->failed_sites[w->failed_site_count++] = outcome->failed_site;
    }
  }
  if (code == 1 || code == 2) note_message(w, s->n, err, err_size);
  if (defect != NULL) {
    if (w->defects < DEFECTS_SHOWN) {
      alloc_fail_describe_site(outcome->failed_site, where, sizeof where);
      fprintf(stderr, "alloc-fail sweep: DEFECT at n=%lu (allocation at %s): %s\n", s->n, where, defect);
      if (err_size > 0) fprintf(stderr, "    stderr: %.*s\n", (int)(err_size < 600 ? err_size : 600), err);
    }
    ++w->defects;
  }
  free(out);
  free(err);
}

static void report(const sweep *w, int persistently, size_t jobs, size_t reached_sites,
                   const char *sites_path, double seconds) {
  size_t in_program = 0, elsewhere = 0;
  FILE *sites = sites_path ? fopen(sites_path, "w") : NULL;
  for (size_t i = 0; i < w->failed_site_count; ++i) {
    char where[4096];
    alloc_fail_describe_site(w->failed_sites[i], where, sizeof where);
    if (strstr(where, "tether-allocfail+") != NULL) {
      ++in_program;
    } else {
      ++elsewhere;
    }
    if (sites != NULL) fprintf(sites, "%s\n", where);
  }
  if (sites != NULL) fclose(sites);
  fprintf(stderr, "alloc-fail sweep%s: %lu counted allocations, %zu distinct sites reached\n",
          persistently ? " (persistent)" : "", w->total, reached_sites);
  fprintf(stderr, "alloc-fail sweep: %lu runs: %lu exit 1, %lu exit 2, %lu exit 0 with the reference's output\n",
          w->total, w->exits[1], w->exits[2], w->exits[0]);
  fprintf(stderr, "alloc-fail sweep: sites failed: %zu (tether %zu, libyaml and NLopt %zu)\n",
          w->failed_site_count, in_program, elsewhere);
  if (w->libyaml_leaks > 0) {
    fprintf(stderr, "alloc-fail sweep: %lu runs with libyaml's own leak of a node's item stack\n",
            w->libyaml_leaks);
  }
  for (size_t i = 0; i < w->message_count; ++i) {
    fprintf(stderr, "alloc-fail sweep:   %5lu runs from n=%-6lu %s\n", w->messages[i].runs,
            w->messages[i].first_n, w->messages[i].text);
  }
  fprintf(stderr, "alloc-fail sweep: %lu defects, %.1f s on %zu processes\n", w->defects, seconds, jobs);
}

/* the longest a sweep goes without a progress line [s] */
#define PROGRESS_SECONDS 20.0

static size_t jobs_wanted(const char *folder) {
  /* an absolute output folder is shared: one run at a time */
  if (folder != NULL && folder[0] == '/') return 1;
  const char *setting = getenv("TETHER_ALLOC_FAIL_JOBS");
  long jobs = setting != NULL ? strtol(setting, NULL, 10) : sysconf(_SC_NPROCESSORS_ONLN);
  if (jobs < 1) jobs = 1;
  return jobs > MAX_JOBS ? MAX_JOBS : (size_t)jobs;
}

int alloc_sweep_drive(int persistently) {
  const char *folder = getenv("TETHER_ALLOC_FAIL_DIR");
  const char *sites_path = getenv("TETHER_ALLOC_FAIL_SITES");
  const size_t jobs = jobs_wanted(folder);
  const char *timeout_setting = getenv("TETHER_ALLOC_FAIL_TIMEOUT");
  const unsigned timeout = timeout_setting != NULL ? (unsigned)strtoul(timeout_setting, NULL, 10) : 120u;
  const int in_slot_dir = folder == NULL || folder[0] != '/';
  char scratch[] = "/tmp/tether-allocfail.XXXXXX";
  if (mkdtemp(scratch) == NULL) fail_setup("mkdtemp");
  alloc_fail_outcome *outcomes = mmap(NULL, jobs * sizeof *outcomes, PROT_READ | PROT_WRITE,
                                      MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (outcomes == MAP_FAILED) fail_setup("mmap");
  static slot slots[MAX_JOBS];
  static sweep w;
  const snapshot before = snapshot_take(folder);
  for (size_t k = 0; k < jobs; ++k) {
    slot *s = &slots[k];
    snprintf(s->dir, sizeof s->dir, "%s/slot-%zu", scratch, k);
    snprintf(s->out_path, sizeof s->out_path, "%s/stdout", s->dir);
    snprintf(s->err_path, sizeof s->err_path, "%s/stderr", s->dir);
    s->outcome = &outcomes[k];
    if (mkdir(s->dir, 0755) != 0) fail_setup(s->dir);
    s->folder[0] = '\0';
    if (folder != NULL) {
      if (in_slot_dir) {
        snprintf(s->folder, sizeof s->folder, "%s/%s", s->dir, folder);
        make_folders(s->folder);
      } else {
        snprintf(s->folder, sizeof s->folder, "%s", folder);
      }
    }
  }
  struct timespec started, ended;
  clock_gettime(CLOCK_MONOTONIC, &started);

  slot *first = &slots[0];
  const char *first_folder = folder != NULL ? first->folder : NULL;
  restore(first_folder, &before);
  if (start_run(first, 0, 0, in_slot_dir, timeout)) return -1;
  int status;
  while (waitpid(first->pid, &status, 0) < 0) {
    if (errno != EINTR) fail_setup("waitpid");
  }
  first->pid = 0;
  size_t reference_out_size = 0, err_size = 0;
  char *reference_out = read_whole(first->out_path, &reference_out_size);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    char *err = read_whole(first->err_path, &err_size);
    fprintf(stderr, "alloc-fail sweep: the reference run failed (status 0x%x):\n%.*s", status,
            (int)err_size, err);
    return 1;
  }
  const snapshot after = snapshot_take(first_folder);
  w.volatile_keys = getenv("TETHER_ALLOC_FAIL_VOLATILE");
  w.keep = getenv("TETHER_ALLOC_FAIL_KEEP");
  w.reference_out_size = drop_volatile(reference_out, reference_out_size, w.volatile_keys);
  w.reference_out = reference_out;
  w.before = &before;
  w.after = &after;
  w.total = first->outcome->counted;
  const size_t reached_sites = first->outcome->site_count;

  unsigned long next = 1;
  size_t busy = 0;
  /* TETHER_ALLOC_FAIL_PROGRESS: a file (the test's own standard output,
   * /dev/fd/3) that gets a line at least every PROGRESS_SECONDS, so a long
   * sweep is seen to move */
  const char *progress_path = getenv("TETHER_ALLOC_FAIL_PROGRESS");
  FILE *progress = progress_path != NULL ? fopen(progress_path, "a") : NULL;
  double last_progress = 0;
  while (next <= w.total || busy > 0) {
    if (progress != NULL) {
      struct timespec now;
      clock_gettime(CLOCK_MONOTONIC, &now);
      const double elapsed = (double)(now.tv_sec - started.tv_sec) + 1e-9 * (double)(now.tv_nsec - started.tv_nsec);
      if (elapsed - last_progress >= PROGRESS_SECONDS) {
        fprintf(progress, "     ... %lu of %lu runs, %lu defects, %.0f s\n", next - 1, w.total,
                w.defects, elapsed);
        fflush(progress);
        last_progress = elapsed;
      }
    }
    for (size_t k = 0; k < jobs && next <= w.total; ++k) {
      slot *s = &slots[k];
      if (s->pid != 0) continue;
      restore(folder != NULL ? s->folder : NULL, &before);
      if (start_run(s, next++, persistently, in_slot_dir, timeout)) return -1;
      ++busy;
    }
    const pid_t ended_pid = waitpid(-1, &status, 0);
    if (ended_pid < 0) {
      if (errno == EINTR) continue;
      fail_setup("waitpid");
    }
    for (size_t k = 0; k < jobs; ++k) {
      slot *s = &slots[k];
      if (s->pid != ended_pid) continue;
      check_run(&w, s, status, folder != NULL ? s->folder : NULL);
      s->pid = 0;
      --busy;
    }
  }
  if (progress != NULL) fclose(progress);
  clock_gettime(CLOCK_MONOTONIC, &ended);
  report(&w, persistently, jobs, reached_sites, sites_path,
         (double)(ended.tv_sec - started.tv_sec) + 1e-9 * (double)(ended.tv_nsec - started.tv_nsec));
  remove_contents(scratch);
  if (rmdir(scratch) != 0) fprintf(stderr, "alloc-fail sweep: could not remove %s\n", scratch);
  return w.defects == 0 ? 0 : 1;
}
