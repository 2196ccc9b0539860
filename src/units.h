/* units.h: a job split into units of work, each a pure function of its
 * index, and the runners that execute them.
 *
 * A sweep's points and a Monte Carlo's blocks of realisations are units:
 * unit i's result depends only on i and on the job (its problem, seed and
 * settings), never on where or when it ran.  A job is described twice:
 *
 *   tt_unit_work  what any process can do: compute unit i into a result of
 *                 `result_size` bytes (plain data, no pointers, so that it
 *                 can travel between processes of one build);
 *   tt_unit_sink  what the process that owns the job does with a result:
 *                 accept it (store it, save it to disk), in one thread at a
 *                 time, in the order results arrive.
 *
 * A runner hands the units out and brings the results back.  The local
 * runner (runner NULL) computes them in this process, `parallel` units at
 * once on OpenMP threads.  The MPI runner (farm.h, built with
 * -DTETHER_MPI=ON) sends them to the ranks of an MPI job, rank 0 included,
 * as each rank becomes free; the ranks other than 0 rebuild
 * the work from the job's tt_units_header.  Because results depend only on
 * their index, the owner's files are the same for any runner, rank count
 * and thread count.
 *
 * No global state; nothing here prints. */
#ifndef TT_UNITS_H
#define TT_UNITS_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>

#include "status.h"

/* What any process can do. */
typedef struct {
  size_t count;        /* units 0 .. count-1 */
  size_t result_size;  /* bytes of one unit's result */
  /* Computes unit `index` into `result` (result_size bytes, zeroed).
   * May run on any thread of any process, several at once. */
  tt_status (*compute)(void *user, size_t index, void *result, tt_diag *diag);
  void *user;
} tt_unit_work;

typedef struct {
  size_t done, total;  /* units accepted (this run), units to run */
  double elapsed_s;
} tt_units_progress;

/* How a run's units went, for the user judging its scaling (printed on
 * standard output, never written to a result file: they are timings). */
typedef struct {
  size_t units;             /* units computed and accepted */
  double compute_s;         /* their compute times, summed */
  double compute_max_s;     /* the longest one */
  double owner_s;           /* the owner's own time on them: handing out, messages, accepting */
  double idle_s;            /* time computing ranks waited for their next unit, summed */
} tt_units_stats;

/* What the owner does with results. */
typedef struct {
  /* Takes unit `index`'s result (one call at a time, on the owner's
   * process).  An error stops the run: no new unit is started. */
  tt_status (*accept)(void *user, size_t index, const void *result, tt_diag *diag);
  void *user;
  const unsigned char *todo;          /* [count]: 1 = run it; NULL: every unit */
  const volatile sig_atomic_t *stop;  /* may be NULL: checked before each unit */
  int parallel;                       /* local runner: units at once (>= 1) */
  void (*progress)(const tt_units_progress *, void *user); /* may be NULL */
  void *progress_user;
  tt_units_stats *stats;              /* may be NULL: filled by the run */
} tt_unit_sink;

/* What a process other than the owner needs to rebuild a job's work: the
 * problem file (which it loads itself, checked by its hash) and the job's
 * settings.  Plain data: it travels as bytes. */
typedef enum {
  TT_UNITS_PARETO_POINTS = 1,   /* the sweep of the problem's pareto: section */
  TT_UNITS_REALISATIONS = 2     /* Monte Carlo blocks of a given chain */
} tt_units_kind;

#define TT_UNITS_PATH_SIZE 4096

typedef struct {
  uint32_t kind;                        /* tt_units_kind */
  char problem_path[TT_UNITS_PATH_SIZE];
  char problem_sha256[65];
  int threads;                          /* OpenMP threads inside a unit */
  int resume;                           /* read saved units back */
  char folder[TT_UNITS_PATH_SIZE];      /* where units are saved ("" none) */
  /* realisations: the chain (the file's, or a design's), its reliability
   * section and the number of realisations */
  unsigned char payload[1024];
  size_t payload_size;
} tt_units_header;

/* Fills a header: the problem's and the folder's paths made absolute
 * (realpath), so that a rank started in another directory finds the same
 * files; `folder` may be NULL (none). */
void tt_units_header_init(tt_units_header *header, tt_units_kind kind, const char *problem_path,
                          const char *sha256, int threads, int resume, const char *folder);

/* A runner (farm.h builds the MPI one). */
typedef struct tt_unit_runner tt_unit_runner;
struct tt_unit_runner {
  tt_status (*run)(const tt_unit_runner *self, const tt_units_header *header,
                   const tt_unit_work *work, const tt_unit_sink *sink, tt_diag *diag);
  void *state;
  int processes;                        /* ranks that compute units */
};

/* Runs every unit of `work` that sink->todo asks for (all when NULL) and
 * passes each result to sink->accept.  Stops starting units after a stop
 * request, a failed unit or a failed accept; the units already running
 * finish and are accepted.  `runner` NULL: the local runner (header then
 * unused, may be NULL).  Returns TT_OK (also when stopped: the caller
 * sees which units were accepted), the first failed unit's or accept's
 * status with `diag` set, or TT_ERR_NOMEM. */
tt_status tt_units_run(const tt_unit_runner *runner, const tt_units_header *header,
                       const tt_unit_work *work, const tt_unit_sink *sink, tt_diag *diag);

/* Seconds on a monotonic clock (for elapsed times and rates). */
double tt_units_clock(void);

#endif
