/* farm.h: the MPI runner: a job's units spread over the ranks of an MPI
 * job (built with -DTETHER_MPI=ON only).
 *
 * Rank 0 owns every job: it announces the job to the other ranks (its
 * tt_units_header), hands out units as ranks become free (dynamic
 * scheduling, so units of unequal cost leave no rank idle; a rank holds
 * its next unit too while more units wait than there are ranks),
 * takes the results back and accepts them itself, in arrival order.  Rank
 * 0 computes units too, on a thread of its own, while its main thread
 * schedules; only the main thread calls MPI (MPI_THREAD_FUNNELED).  The
 * other ranks serve: for each job they rebuild its work from the header
 * (the caller's `open`), compute the units they are sent on their OpenMP
 * threads and send each result back, until rank 0 ends the farm.
 *
 * Waiting ranks poll with short sleeps rather than spin, so that a rank
 * idle while rank 0 optimizes takes no processor from it.
 *
 * A rank that dies takes the MPI job with it (the runtime ends every
 * rank); what rank 0 accepted and saved before survives.
 *
 * The caller initialises MPI (at least MPI_THREAD_FUNNELED) before
 * tt_farm_create and finalizes it after tt_farm_destroy.  Nothing here
 * prints or exits. */
#ifndef TT_FARM_H
#define TT_FARM_H

#include <stddef.h>

#include "status.h"
#include "units.h"

typedef struct tt_farm tt_farm;

/* A farm over MPI_COMM_WORLD.  Returns TT_OK or TT_ERR_NOMEM. */
tt_status tt_farm_create(tt_farm **out, tt_diag *diag);

int tt_farm_rank(const tt_farm *farm);
int tt_farm_size(const tt_farm *farm);

/* Rank 0: the runner that spreads units over every rank (units.h). */
const tt_unit_runner *tt_farm_runner(tt_farm *farm);

/* What a serving rank does with a job's header: build its work (work->user
 * then stays valid until `close`).  Returns TT_OK, or an error that every
 * unit of the job then reports back to rank 0. */
typedef tt_status (*tt_farm_open_fn)(void *user, const tt_units_header *header,
                                     tt_unit_work *work, tt_diag *diag);
typedef void (*tt_farm_close_fn)(void *user);

/* Ranks other than 0: serves jobs until rank 0 calls tt_farm_finish;
 * returns the exit code rank 0 passed there. */
int tt_farm_serve(tt_farm *farm, tt_farm_open_fn open, tt_farm_close_fn close, void *user);

/* Rank 0: ends every other rank's tt_farm_serve with `exit_code`. */
void tt_farm_finish(tt_farm *farm, int exit_code);

void tt_farm_destroy(tt_farm *farm);

#endif
