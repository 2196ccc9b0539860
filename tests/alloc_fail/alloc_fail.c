/* alloc_fail.c: allocation-failure injection in the style of SQLite's
 * test builds, linked into the test program tether-allocfail (never into
 * tether).
 *
 * The program defines malloc, calloc, realloc and free, which replace the
 * C library's for every object of the process (glibc supports this; the
 * real allocator stays underneath, as __libc_malloc and friends).  An
 * allocation is *counted* when its immediate caller is tether's own code
 * (the program) or libyaml or NLopt, the libraries whose failure paths the
 * program must handle; everything else (the C library's internals, PLplot,
 * the OpenMP runtime, the dynamic loader) is passed through untouched and
 * never fails, because those libraries do not all survive a failed
 * allocation and they are not what is under test.
 *
 * Controlled by the environment, read once before main:
 *
 *   TETHER_ALLOC_FAIL=N      the N-th counted allocation returns NULL
 *                            (errno ENOMEM); 0 or unset: none fails
 *   TETHER_ALLOC_FAIL=N+     the N-th and every later one fails
 *   TETHER_ALLOC_FAIL=sweep  run the command once for every N, each in a
 *   TETHER_ALLOC_FAIL=sweep+ child forked before main, and check each run
 *                            (alloc_sweep.c; persistently with the +)
 *   TETHER_ALLOC_FAIL_LOG=F  append what happened to F:
 *                              "failed N SITE"   the allocation that failed
 *                              "unreached K"     N was beyond the K counted
 *                              "counted K"       the total, when none failed
 *                              "site SITE"       each distinct counted call
 *                                                site, when none failed
 *     where SITE is OBJECT+0xOFFSET, the caller's return address relative
 *     to the object it lies in (addr2line -e OBJECT turns it into a line).
 *
 * Leaks: every counted block is tracked until freed (by anyone).  If any
 * is still live when the process exits, the shim reports the first few on
 * stderr and ends the process with status 70 instead of the program's,
 * so a leak on any failure path fails the test.
 *
 * One leak is libyaml's own and is let pass, by its exact signature:
 * libyaml 0.2.5 (and its master of 2024) composes a sequence or mapping
 * node by allocating the node's item stack and then pushing the node onto
 * the document; when that push's realloc fails, the error path frees the
 * tag and anchor but not the item stack (yaml_parser_load_sequence and
 * _mapping in loader.c).  So a run whose only leaked block is the one
 * libyaml allocated by the counted allocation just before the failed one,
 * a realloc from libyaml, reports libyaml_leak instead of failing. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <link.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "alloc_fail.h"

/* The replacements must stay functions of their own: inlined into a
 * caller (link-time optimisation sees both), __builtin_return_address(0)
 * would name the caller's caller, and an allocation in an OpenMP-outlined
 * function would seem to come from the OpenMP runtime and go uncounted. */
#define NOT_INLINED __attribute__((noinline))

extern void *__libc_malloc(size_t size);
extern void *__libc_calloc(size_t count, size_t size);
extern void *__libc_realloc(void *block, size_t size);
extern void __libc_free(void *block);

enum { MAX_RANGES = 32, MAX_SITES = ALLOC_FAIL_MAX_SITES, LEAKS_SHOWN = 5 };

typedef struct {
  uintptr_t start, end;
} code_range;

typedef struct {
  uintptr_t block; /* 0: empty slot */
  size_t size;
  uintptr_t site;
  unsigned long serial; /* which counted allocation made it */
} live_block;

/* Test-build state: one process, set up once before main, guarded by the
 * lock afterwards. */
static pthread_mutex_t shim_lock = PTHREAD_MUTEX_INITIALIZER;
static int shim_ready;
static code_range counted_code[MAX_RANGES];
static size_t counted_code_count;
static unsigned long fail_at;   /* 0: none */
static int fail_persistently;
static unsigned long counted;   /* counted allocations so far */
static int failed_one;
static int failed_realloc;      /* the failed one was a realloc */
static uintptr_t failed_site;
static char log_path[4096];
static alloc_fail_outcome *outcome; /* shared with a sweep's driver */
static live_block *live;        /* open addressing, linear probing */
static size_t live_capacity, live_count;
static uintptr_t sites[MAX_SITES];
static size_t site_count;

static int is_counted_object(const char *name) {
  if (name[0] == '\0') return 1; /* the program itself */
  return strstr(name, "libyaml") != NULL || strstr(name, "libnlopt") != NULL;
}

static int note_object(struct dl_phdr_info *info, size_t size, void *data) {
  (void)size;
  (void)data;
  if (!is_counted_object(info->dlpi_name)) return 0;
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr) *segment = &info->dlpi_phdr[i];
    if (segment->p_type != PT_LOAD || !(segment->p_flags & PF_X)) continue;
    if (counted_code_count == MAX_RANGES) return 1;
    const uintptr_t start = (uintptr_t)(info->dlpi_addr + segment->p_vaddr);
    counted_code[counted_code_count].start = start;
    counted_code[counted_code_count].end = start + segment->p_memsz;
    ++counted_code_count;
  }
  return 0;
}

static int is_counted_caller(uintptr_t caller) {
  for (size_t i = 0; i < counted_code_count; ++i) {
    if (caller >= counted_code[i].start && caller < counted_code[i].end) return 1;
  }
  return 0;
}

static size_t slot_of(uintptr_t block) {
  return (size_t)((block >> 4) * 0x9E3779B97F4A7C15u) & (live_capacity - 1);
}

static void live_insert_unlocked(uintptr_t block, size_t size, uintptr_t site, unsigned long serial);

static int live_grow_unlocked(void) {
  const size_t old_capacity = live_capacity;
  live_block *old = live;
  const size_t capacity = old_capacity ? 2 * old_capacity : 1024;
  live_block *grown = __libc_calloc(capacity, sizeof *grown);
  if (grown == NULL) return 0;
  live = grown;
  live_capacity = capacity;
  live_count = 0;
  for (size_t i = 0; i < old_capacity; ++i) {
    if (old[i].block) live_insert_unlocked(old[i].block, old[i].size, old[i].site, old[i].serial);
  }
  __libc_free(old);
  return 1;
}

static void live_insert_unlocked(uintptr_t block, size_t size, uintptr_t site, unsigned long serial) {
  if (2 * (live_count + 1) > live_capacity && !live_grow_unlocked()) abort();
  size_t slot = slot_of(block);
  while (live[slot].block) slot = (slot + 1) & (live_capacity - 1);
  live[slot] = (live_block){block, size, site, serial};
  ++live_count;
}

/* Removes a block if it is tracked (backward-shift deletion). */
static void live_remove_unlocked(uintptr_t block) {
  if (live_capacity == 0) return;
  size_t slot = slot_of(block);
  while (live[slot].block && live[slot].block != block) slot = (slot + 1) & (live_capacity - 1);
  if (!live[slot].block) return;
  --live_count;
  size_t hole = slot;
  for (size_t next = (hole + 1) & (live_capacity - 1); live[next].block;
       next = (next + 1) & (live_capacity - 1)) {
    const size_t home = slot_of(live[next].block);
    /* the entry may move into the hole if its home is not in (hole, next] */
    const int between = hole <= next ? (home > hole && home <= next) : (home > hole || home <= next);
    if (!between) {
      live[hole] = live[next];
      hole = next;
    }
  }
  live[hole].block = 0;
}

static void note_site_unlocked(uintptr_t site) {
  for (size_t i = 0; i < site_count; ++i) {
    if (sites[i] == site) return;
  }
  if (site_count < MAX_SITES) sites[site_count++] = site;
}

void alloc_fail_describe_site(uintptr_t site, char *text, size_t size) {
  Dl_info info;
  if (dladdr((void *)site, &info) && info.dli_fname != NULL) {
    snprintf(text, size, "%s+0x%lx", info.dli_fname,
             (unsigned long)(site - (uintptr_t)info.dli_fbase));
  } else {
    snprintf(text, size, "?+0x%lx", (unsigned long)site);
  }
}

static void log_line(const char *line) {
  if (log_path[0] == '\0') return;
  const int fd = open(log_path, O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return;
  const size_t length = strlen(line);
  if (write(fd, line, length) != (ssize_t)length) { /* the driver sees a short log */
  }
  close(fd);
}

/* Decides whether this counted allocation fails (1), and is the armed one
 * (2: to be logged once the lock is released, since naming its site takes
 * the dynamic loader's lock); the lock is held. */
static int should_fail_unlocked(uintptr_t site, int is_realloc) {
  ++counted;
  if (fail_at == 0) {
    note_site_unlocked(site);
    return 0;
  }
  if (counted < fail_at) return 0;
  if (counted > fail_at && !fail_persistently) return 0;
  if (counted == fail_at) {
    if (outcome != NULL) outcome->failed_site = site;
    failed_site = site;
    failed_realloc = is_realloc;
    failed_one = 1;
    return 2;
  }
  return 1;
}

/* Allocates (old == NULL) or reallocates old through the real allocator,
 * failing and tracking counted calls.  A block that moves or is freed by
 * realloc leaves the tracking whoever moves it. */
static void *shim_allocate(uintptr_t caller, void *old, size_t count, size_t size, int zeroed) {
  const int tracked = shim_ready && is_counted_caller(caller);
  if (!tracked) {
    if (old != NULL && shim_ready) {
      pthread_mutex_lock(&shim_lock);
      void *moved = __libc_realloc(old, size);
      if (moved != NULL || size == 0) live_remove_unlocked((uintptr_t)old);
      pthread_mutex_unlock(&shim_lock);
      return moved;
    }
    if (old != NULL) return __libc_realloc(old, size);
    return zeroed ? __libc_calloc(count, size) : __libc_malloc(size);
  }
  pthread_mutex_lock(&shim_lock);
  const int fails = should_fail_unlocked(caller, old != NULL);
  if (fails) {
    const unsigned long serial = counted;
    pthread_mutex_unlock(&shim_lock);
    if (fails == 2) {
      char text[4200], where[4096];
      alloc_fail_describe_site(caller, where, sizeof where);
      snprintf(text, sizeof text, "failed %lu %s\n", serial, where);
      log_line(text);
    }
    errno = ENOMEM;
    return NULL;
  }
  void *block;
  if (old != NULL) {
    block = __libc_realloc(old, size);
    if (block != NULL || size == 0) live_remove_unlocked((uintptr_t)old);
  } else {
    block = zeroed ? __libc_calloc(count, size) : __libc_malloc(size);
  }
  if (block != NULL) live_insert_unlocked((uintptr_t)block, zeroed ? count * size : size, caller, counted);
  pthread_mutex_unlock(&shim_lock);
  return block;
}

NOT_INLINED void *malloc(size_t size) {
  return shim_allocate((uintptr_t)__builtin_return_address(0), NULL, 1, size, 0);
}

NOT_INLINED void *calloc(size_t count, size_t size) {
  return shim_allocate((uintptr_t)__builtin_return_address(0), NULL, count, size, 1);
}

NOT_INLINED void *realloc(void *block, size_t size) {
  if (block == NULL) return shim_allocate((uintptr_t)__builtin_return_address(0), NULL, 1, size, 0);
  return shim_allocate((uintptr_t)__builtin_return_address(0), block, 1, size, 0);
}

NOT_INLINED void free(void *block) {
  if (block == NULL) return;
  if (shim_ready) {
    pthread_mutex_lock(&shim_lock);
    live_remove_unlocked((uintptr_t)block);
    pthread_mutex_unlock(&shim_lock);
  }
  __libc_free(block);
}

/* strdup and strndup in the C library allocate with the library as the
 * caller; these make the program's own calls count at their call site. */
static char *duplicate(uintptr_t caller, const char *text, size_t length) {
  char *copy = shim_allocate(caller, NULL, 1, length + 1, 0);
  if (copy == NULL) return NULL;
  memcpy(copy, text, length);
  copy[length] = '\0';
  return copy;
}

NOT_INLINED char *strdup(const char *text) {
  return duplicate((uintptr_t)__builtin_return_address(0), text, strlen(text));
}

NOT_INLINED char *strndup(const char *text, size_t limit) {
  return duplicate((uintptr_t)__builtin_return_address(0), text, strnlen(text, limit));
}

void alloc_fail_arm(unsigned long n, int persistently, alloc_fail_outcome *shared) {
  pthread_mutex_lock(&shim_lock);
  fail_at = n;
  fail_persistently = persistently;
  outcome = shared;
  shim_ready = 1;
  pthread_mutex_unlock(&shim_lock);
}

__attribute__((constructor)) static void shim_start(void) {
  const char *path = getenv("TETHER_ALLOC_FAIL_LOG");
  if (path != NULL) snprintf(log_path, sizeof log_path, "%s", path);
  dl_iterate_phdr(note_object, NULL);
  const char *setting = getenv("TETHER_ALLOC_FAIL");
  unsigned long n = 0;
  int persistently = 0;
  if (setting != NULL && strncmp(setting, "sweep", 5) == 0) {
    /* the driver forks the runs, each of which comes back here armed to
     * go on to main; the driver itself ends the process with its verdict */
    const int verdict = alloc_sweep_drive(setting[5] == '+');
    if (verdict >= 0) _exit(verdict);
    return;
  }
  if (setting != NULL && setting[0] != '\0') {
    char *end;
    n = strtoul(setting, &end, 10);
    persistently = *end == '+';
  }
  alloc_fail_arm(n, persistently, NULL);
}

static int in_libyaml(uintptr_t site) {
  Dl_info info;
  return dladdr((void *)site, &info) && info.dli_fname != NULL && strstr(info.dli_fname, "libyaml") != NULL;
}

/* The one leak libyaml makes itself (see the top of this file); called
 * once tracking is off, when the tables no longer change. */
static int is_libyaml_leak_unlocked(void) {
  if (live_count != 1 || !failed_one || !failed_realloc || !in_libyaml(failed_site)) return 0;
  for (size_t i = 0; i < live_capacity; ++i) {
    if (live[i].block) return live[i].serial + 1 == fail_at && in_libyaml(live[i].site);
  }
  return 0;
}

__attribute__((destructor)) static void shim_finish(void) {
  /* from here on nothing is tracked or locked: what follows may allocate
   * and free (stdio) without coming back into the tables */
  pthread_mutex_lock(&shim_lock);
  shim_ready = 0;
  pthread_mutex_unlock(&shim_lock);
  char text[4200], where[4096];
  if (fail_at == 0) {
    snprintf(text, sizeof text, "counted %lu\n", counted);
    log_line(text);
    for (size_t i = 0; i < site_count; ++i) {
      alloc_fail_describe_site(sites[i], where, sizeof where);
      snprintf(text, sizeof text, "site %s\n", where);
      log_line(text);
    }
  } else if (!failed_one) {
    snprintf(text, sizeof text, "unreached %lu\n", counted);
    log_line(text);
  }
  const int libyaml_leak = is_libyaml_leak_unlocked();
  if (outcome != NULL) {
    outcome->libyaml_leak = libyaml_leak;
    outcome->counted = counted;
    outcome->failed = failed_one;
    outcome->leaked_blocks = live_count;
    outcome->site_count = site_count;
    memcpy(outcome->sites, sites, site_count * sizeof sites[0]);
  }
  if (live_count > 0 && !libyaml_leak) {
    size_t bytes = 0, shown = 0;
    fprintf(stderr, "tether-allocfail: %zu blocks leaked\n", live_count);
    for (size_t i = 0; i < live_capacity; ++i) {
      if (!live[i].block) continue;
      bytes += live[i].size;
      if (shown++ < LEAKS_SHOWN) {
        alloc_fail_describe_site(live[i].site, where, sizeof where);
        fprintf(stderr, "tether-allocfail:   %zu bytes allocated at %s\n", live[i].size, where);
      }
    }
    fprintf(stderr, "tether-allocfail: %zu bytes in all\n", bytes);
    fflush(stderr);
    _exit(ALLOC_FAIL_LEAK_STATUS);
  }
}
