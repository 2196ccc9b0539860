/* farm.c: a job's units over the ranks of an MPI job (farm.h). */
#include "farm.h"

#include <mpi.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* Messages.  Rank 0 sends JOB (a tt_units_header), UNIT (a uint64 index),
 * END (the job is over) and QUIT (an int exit code); a serving rank sends
 * RESULT (a result_head, then the unit's result bytes). */
enum { TAG_JOB = 1, TAG_UNIT, TAG_END, TAG_QUIT, TAG_RESULT };

typedef struct {
  uint64_t index;
  int32_t status;
  double compute_s;   /* how long the unit took */
  double idle_s;      /* how long the rank waited for it */
  tt_diag diag;
} result_head;

struct tt_farm {
  MPI_Comm comm;
  int rank, size;
  tt_unit_runner runner;
};

/* ---- waiting without spinning ------------------------------------------------------ */

/* Sleeps a little longer each time nothing happened: 20 us doubling to
 * `cap_us`; reset after something did. */
typedef struct {
  long us;
  long cap_us;
} backoff;

static void backoff_reset(backoff *b) { b->us = 20; }

static void backoff_wait(backoff *b) {
  struct timespec pause = {0, b->us * 1000};
  nanosleep(&pause, NULL);
  if (b->us < b->cap_us) b->us *= 2;
  if (b->us > b->cap_us) b->us = b->cap_us;
}

/* ---- rank 0's own compute thread ---------------------------------------------------- */

/* A rank holds at most two units: the one it computes and the next, so
 * that it never waits for a message between them.  It takes a second one
 * only while more units wait than there are ranks: at the end of a job no
 * rank keeps a unit another, idle rank could run. */
#define HOLD 2

typedef enum { SLOT_EMPTY, SLOT_QUEUED, SLOT_COMPUTING, SLOT_FINISHED } slot_state;

typedef struct {
  slot_state state;
  size_t index, order;      /* order: the units run in the order given */
  tt_status status;
  tt_diag diag;
  unsigned char *result;
  double compute_s;
} local_slot;

typedef struct {
  pthread_t thread;
  pthread_mutex_t lock;
  pthread_cond_t wake;
  const tt_unit_work *work;
  int quit;
  local_slot slot[HOLD];
  size_t given;             /* units given so far (the next order) */
  double idle_s;            /* time the thread waited with nothing to compute */
} local_worker;

static local_slot *queued_slot(local_worker *w) {
  local_slot *first = NULL;
  for (int k = 0; k < HOLD; ++k) {
    local_slot *s = &w->slot[k];
    if (s->state == SLOT_QUEUED && (first == NULL || s->order < first->order)) first = s;
  }
  return first;
}

static void *local_main(void *arg) {
  local_worker *w = arg;
  pthread_mutex_lock(&w->lock);
  for (;;) {
    local_slot *s = queued_slot(w);
    if (s == NULL && !w->quit) {
      const double t0 = tt_units_clock();
      while ((s = queued_slot(w)) == NULL && !w->quit) pthread_cond_wait(&w->wake, &w->lock);
      if (!w->quit) w->idle_s += tt_units_clock() - t0;
    }
    if (w->quit) break;
    s->state = SLOT_COMPUTING;
    const size_t index = s->index;
    unsigned char *result = s->result;
    pthread_mutex_unlock(&w->lock);
    tt_diag diag;
    tt_diag_init(&diag);
    memset(result, 0, w->work->result_size);
    const double t0 = tt_units_clock();
    const tt_status status = w->work->compute(w->work->user, index, result, &diag);
    const double t1 = tt_units_clock();
    pthread_mutex_lock(&w->lock);
    s->compute_s = t1 - t0;
    s->status = status;
    s->diag = diag;
    s->state = SLOT_FINISHED;
  }
  pthread_mutex_unlock(&w->lock);
  return NULL;
}

/* Queues a unit for the thread; returns 0 when it holds HOLD already. */
static int local_give(local_worker *w, size_t index) {
  int given = 0;
  pthread_mutex_lock(&w->lock);
  for (int k = 0; k < HOLD && !given; ++k) {
    local_slot *s = &w->slot[k];
    if (s->state != SLOT_EMPTY) continue;
    s->state = SLOT_QUEUED;
    s->index = index;
    s->order = w->given++;
    given = 1;
  }
  if (given) pthread_cond_signal(&w->wake);
  pthread_mutex_unlock(&w->lock);
  return given;
}

/* A finished slot (its result stays put until local_release), or NULL. */
static local_slot *local_finished(local_worker *w) {
  local_slot *found = NULL;
  pthread_mutex_lock(&w->lock);
  for (int k = 0; k < HOLD && found == NULL; ++k) {
    if (w->slot[k].state == SLOT_FINISHED) found = &w->slot[k];
  }
  pthread_mutex_unlock(&w->lock);
  return found;
}

static void local_release(local_worker *w, local_slot *s) {
  pthread_mutex_lock(&w->lock);
  s->state = SLOT_EMPTY;
  pthread_mutex_unlock(&w->lock);
}

/* ---- rank 0: the scheduler ------------------------------------------------------------ */

typedef struct {
  const tt_unit_work *work;
  const tt_unit_sink *sink;
  size_t next;            /* the next unit to look at */
  size_t accepted, total;
  int stopping;
  tt_diag first_error;
  double started;
  tt_units_stats stats;
} schedule;

static int next_unit(schedule *s, size_t *index) {
  if (s->stopping) return 0;
  if (s->sink->stop != NULL && *s->sink->stop) {
    s->stopping = 1;
    return 0;
  }
  while (s->next < s->work->count && s->sink->todo != NULL && !s->sink->todo[s->next]) ++s->next;
  if (s->next >= s->work->count) return 0;
  *index = s->next++;
  return 1;
}

static void take_result(schedule *s, size_t index, tt_status status,
                        const tt_diag *diag, const void *result, double compute_s) {
  const double t0 = tt_units_clock();
  s->stats.units += 1;
  s->stats.compute_s += compute_s;
  if (compute_s > s->stats.compute_max_s) s->stats.compute_max_s = compute_s;
  tt_diag local = *diag;
  if (status == TT_OK) status = s->sink->accept(s->sink->user, index, result, &local);
  if (status != TT_OK && s->first_error.code == TT_OK) {
    s->first_error = local;
    if (s->first_error.code == TT_OK) s->first_error.code = status;
  }
  if (status != TT_OK) s->stopping = 1;
  s->accepted += 1;
  if (s->sink->progress != NULL) {
    const tt_units_progress p = {s->accepted, s->total, tt_units_clock() - s->started};
    s->sink->progress(&p, s->sink->progress_user);
  }
  s->stats.owner_s += tt_units_clock() - t0;
}

/* Units not yet handed out (an upper bound: the todo list is scanned as
 * units are taken). */
static size_t units_waiting(const schedule *s) {
  return s->stopping ? 0 : s->work->count - s->next;
}

static tt_status farm_run(const tt_unit_runner *self, const tt_units_header *header,
                          const tt_unit_work *work, const tt_unit_sink *sink, tt_diag *diag) {
  tt_farm *farm = self->state;
  schedule s = {work, sink, 0, 0, 0, 0, {0}, tt_units_clock(), {0, 0, 0, 0, 0}};
  tt_diag_init(&s.first_error);
  for (size_t i = 0; i < work->count; ++i) s.total += sink->todo == NULL || sink->todo[i] ? 1u : 0u;
  const int workers = farm->size - 1;
  const size_t message_size = sizeof(result_head) + work->result_size;
  unsigned char *message = malloc(message_size);
  int *held = calloc((size_t)farm->size, sizeof *held); /* units each rank holds */
  /* a unit's message is sent without waiting (MPI_Isend): rank 0 never
   * blocks in a send to a rank that is itself sending a result.  A
   * request completes once its rank received the unit, which it has done
   * by the time the unit's result arrives: it is waited for then. */
  const size_t slots = (size_t)farm->size * HOLD;
  uint64_t *unit_value = calloc(slots, sizeof *unit_value);
  MPI_Request *unit_request = malloc(slots * sizeof *unit_request);
  unsigned char *unit_used = calloc(slots, 1);
  local_worker local;
  memset(&local, 0, sizeof local);
  local.work = work;
  int buffers = 1;
  for (int k = 0; k < HOLD; ++k) {
    local.slot[k].result = malloc(work->result_size > 0 ? work->result_size : 1);
    if (local.slot[k].result == NULL) buffers = 0;
  }
  if (message == NULL || held == NULL || !buffers || unit_value == NULL || unit_request == NULL ||
      unit_used == NULL) {
    free(message);
    free(held);
    free(unit_value);
    free(unit_request);
    free(unit_used);
    for (int k = 0; k < HOLD; ++k) free(local.slot[k].result);
    return tt_diag_set(diag, TT_ERR_NOMEM, "", 0, 0, "out of memory for the units' messages");
  }
  for (size_t k = 0; k < slots; ++k) unit_request[k] = MPI_REQUEST_NULL;
  pthread_mutex_init(&local.lock, NULL);
  pthread_cond_init(&local.wake, NULL);
  const int threaded = pthread_create(&local.thread, NULL, local_main, &local) == 0;

  double t0 = tt_units_clock();
  for (int w = 1; w <= workers; ++w) {
    MPI_Send(header, (int)sizeof *header, MPI_BYTE, w, TAG_JOB, farm->comm);
  }
  s.stats.owner_s += tt_units_clock() - t0;
  const size_t ranks = (size_t)farm->size;
  size_t outstanding = 0; /* units held by the other ranks */
  backoff wait = {20, 200};
  for (;;) {
    /* hand out: one unit to every rank that holds none, a second while
     * more units wait than there are ranks */
    size_t index;
    for (int depth = 1; depth <= HOLD; ++depth) {
      if (depth > 1 && units_waiting(&s) <= ranks) break;
      if (threaded && held[0] < depth && next_unit(&s, &index)) {
        if (local_give(&local, index)) {
          held[0] += 1;
        }
      }
      for (int w = 1; w <= workers; ++w) {
        if (held[w] >= depth) continue;
        if (depth > 1 && units_waiting(&s) <= ranks) break;
        if (!next_unit(&s, &index)) continue;
        size_t k = (size_t)w * HOLD;
        while (unit_used[k]) ++k; /* held[w] < HOLD: a slot is free */
        unit_value[k] = index;
        unit_used[k] = 1;
        t0 = tt_units_clock();
        MPI_Isend(&unit_value[k], 1, MPI_UINT64_T, w, TAG_UNIT, farm->comm, &unit_request[k]);
        s.stats.owner_s += tt_units_clock() - t0;
        held[w] += 1;
        ++outstanding;
      }
    }
    if (outstanding == 0 && held[0] == 0) break;
    int progressed = 0, arrived = 0;
    MPI_Status status;
    t0 = tt_units_clock();
    if (outstanding > 0) MPI_Iprobe(MPI_ANY_SOURCE, TAG_RESULT, farm->comm, &arrived, &status);
    if (arrived) {
      const int from = status.MPI_SOURCE;
      MPI_Recv(message, (int)message_size, MPI_BYTE, from, TAG_RESULT, farm->comm,
               MPI_STATUS_IGNORE);
      s.stats.owner_s += tt_units_clock() - t0;
      result_head head;
      memcpy(&head, message, sizeof head);
      --outstanding;
      held[from] -= 1;
      for (size_t k = (size_t)from * HOLD; k < (size_t)from * HOLD + HOLD; ++k) {
        if (unit_used[k] && unit_value[k] == head.index) {
          MPI_Wait(&unit_request[k], MPI_STATUS_IGNORE);
          unit_used[k] = 0;
          break;
        }
      }
      s.stats.idle_s += head.idle_s;
      take_result(&s, (size_t)head.index, (tt_status)head.status, &head.diag,
                  message + sizeof head, head.compute_s);
      progressed = 1;
    }
    local_slot *done;
    while ((done = local_finished(&local)) != NULL) {
      take_result(&s, done->index, done->status, &done->diag, done->result,
                  done->compute_s);
      local_release(&local, done);
      held[0] -= 1;
      progressed = 1;
    }
    if (progressed) {
      backoff_reset(&wait);
    } else {
      backoff_wait(&wait);
    }
  }
  /* no rank computed anything when the local thread could not start and
   * there are no others: say so rather than report an empty success */
  if (!threaded && workers == 0 && s.total > 0 && s.first_error.code == TT_OK) {
    tt_diag_set(&s.first_error, TT_ERR_NOMEM, "", 0, 0, "cannot start a thread to compute units");
  }
  t0 = tt_units_clock();
  for (int w = 1; w <= workers; ++w) MPI_Send(NULL, 0, MPI_BYTE, w, TAG_END, farm->comm);
  s.stats.owner_s += tt_units_clock() - t0;
  if (threaded) {
    pthread_mutex_lock(&local.lock);
    local.quit = 1;
    pthread_cond_signal(&local.wake);
    pthread_mutex_unlock(&local.lock);
    pthread_join(local.thread, NULL);
    s.stats.idle_s += local.idle_s;
  }
  pthread_cond_destroy(&local.wake);
  pthread_mutex_destroy(&local.lock);
  for (int k = 0; k < HOLD; ++k) free(local.slot[k].result);
  free(message);
  free(held);
  free(unit_value);
  free(unit_request);
  free(unit_used);
  if (sink->stats != NULL) *sink->stats = s.stats;
  if (s.first_error.code != TT_OK) {
    if (diag != NULL && diag->code == TT_OK) *diag = s.first_error;
    return s.first_error.code;
  }
  return TT_OK;
}

/* ---- the other ranks ---------------------------------------------------------------- */

int tt_farm_serve(tt_farm *farm, tt_farm_open_fn open, tt_farm_close_fn close, void *user) {
  tt_units_header *header = malloc(sizeof *header);
  unsigned char *message = NULL;
  size_t message_size = 0;
  tt_unit_work work;
  memset(&work, 0, sizeof work);
  tt_status opened = TT_ERR_INVALID;
  tt_diag open_diag;
  memset(&open_diag, 0, sizeof open_diag); /* all of it travels to rank 0 */
  tt_diag_init(&open_diag);
  int in_job = 0, exit_code = 0;
  backoff wait = {20, 1000};
  double free_since = tt_units_clock(); /* when this rank last became free */
  for (;;) {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(0, MPI_ANY_TAG, farm->comm, &arrived, &status);
    if (!arrived) {
      backoff_wait(&wait);
      continue;
    }
    backoff_reset(&wait);
    if (status.MPI_TAG == TAG_QUIT) {
      int code = 0;
      MPI_Recv(&code, 1, MPI_INT, 0, TAG_QUIT, farm->comm, MPI_STATUS_IGNORE);
      exit_code = code;
      break;
    }
    if (status.MPI_TAG == TAG_JOB) {
      if (header == NULL) {
        /* cannot hold the header: every unit reports the shortage */
        char scratch[sizeof(tt_units_header)];
        MPI_Recv(scratch, (int)sizeof scratch, MPI_BYTE, 0, TAG_JOB, farm->comm,
                 MPI_STATUS_IGNORE);
        opened = tt_diag_set(&open_diag, TT_ERR_NOMEM, "", 0, 0, "out of memory on a rank");
      } else {
        MPI_Recv(header, (int)sizeof *header, MPI_BYTE, 0, TAG_JOB, farm->comm,
                 MPI_STATUS_IGNORE);
        tt_diag_init(&open_diag);
        memset(&work, 0, sizeof work);
        opened = open(user, header, &work, &open_diag);
      }
      free_since = tt_units_clock(); /* waiting between jobs is not idling on units */
      in_job = 1;
      const size_t need = sizeof(result_head) + (opened == TT_OK ? work.result_size : 0);
      if (need > message_size) {
        unsigned char *grown = realloc(message, need);
        if (grown != NULL) {
          message = grown;
          message_size = need;
        } else if (opened == TT_OK) {
          opened = tt_diag_set(&open_diag, TT_ERR_NOMEM, "", 0, 0, "out of memory on a rank");
        }
      }
      continue;
    }
    if (status.MPI_TAG == TAG_UNIT) {
      uint64_t unit = 0;
      MPI_Recv(&unit, 1, MPI_UINT64_T, 0, TAG_UNIT, farm->comm, MPI_STATUS_IGNORE);
      result_head head;
      memset(&head, 0, sizeof head);
      head.index = unit;
      const double t0 = tt_units_clock();
      head.idle_s = t0 - free_since;
      tt_diag_init(&head.diag);
      size_t size = sizeof head;
      if (in_job && opened == TT_OK && message != NULL) {
        memset(message + sizeof head, 0, work.result_size);
        head.status = work.compute(work.user, (size_t)unit, message + sizeof head, &head.diag);
        head.compute_s = tt_units_clock() - t0;
        size += work.result_size;
      } else {
        head.status = opened != TT_OK ? opened : TT_ERR_INVALID;
        head.diag = open_diag;
        if (head.diag.code == TT_OK) {
          tt_diag_set(&head.diag, head.status, "", 0, 0, "a rank could not set up the job");
        }
        size = sizeof head; /* rank 0 reads no result after an error */
      }
      if (message != NULL) {
        memcpy(message, &head, sizeof head);
        MPI_Send(message, (int)size, MPI_BYTE, 0, TAG_RESULT, farm->comm);
      } else {
        MPI_Send(&head, (int)sizeof head, MPI_BYTE, 0, TAG_RESULT, farm->comm);
      }
      free_since = tt_units_clock();
      continue;
    }
    if (status.MPI_TAG == TAG_END) {
      MPI_Recv(NULL, 0, MPI_BYTE, 0, TAG_END, farm->comm, MPI_STATUS_IGNORE);
      if (in_job && opened == TT_OK && close != NULL) close(user);
      in_job = 0;
      opened = TT_ERR_INVALID;
      continue;
    }
    /* an unknown tag: take it off the queue */
    MPI_Recv(NULL, 0, MPI_BYTE, 0, status.MPI_TAG, farm->comm, MPI_STATUS_IGNORE);
  }
  if (in_job && opened == TT_OK && close != NULL) close(user);
  free(message);
  free(header);
  return exit_code;
}

/* ---- the farm ------------------------------------------------------------------------- */

tt_status tt_farm_create(tt_farm **out, tt_diag *diag) {
  *out = NULL;
  tt_farm *farm = calloc(1, sizeof *farm);
  if (farm == NULL) return tt_diag_set(diag, TT_ERR_NOMEM, "", 0, 0, "out of memory");
  MPI_Comm_dup(MPI_COMM_WORLD, &farm->comm);
  MPI_Comm_rank(farm->comm, &farm->rank);
  MPI_Comm_size(farm->comm, &farm->size);
  farm->runner.run = farm_run;
  farm->runner.state = farm;
  farm->runner.processes = farm->size;
  *out = farm;
  return TT_OK;
}

int tt_farm_rank(const tt_farm *farm) { return farm->rank; }

int tt_farm_size(const tt_farm *farm) { return farm->size; }

const tt_unit_runner *tt_farm_runner(tt_farm *farm) { return &farm->runner; }

void tt_farm_finish(tt_farm *farm, int exit_code) {
  if (farm->rank != 0) return;
  for (int w = 1; w < farm->size; ++w) MPI_Send(&exit_code, 1, MPI_INT, w, TAG_QUIT, farm->comm);
}

void tt_farm_destroy(tt_farm *farm) {
  if (farm == NULL) return;
  MPI_Comm_free(&farm->comm);
  free(farm);
}
