/* job_units.h: what a rank other than 0 of an MPI job does with a job's
 * header: load the problem file it names (checked against rank 0's by its
 * sha256) and rebuild the job's units of work (units.h), a Pareto sweep's
 * points or a Monte Carlo's blocks, exactly as rank 0 built them.
 *
 * A tt_job_units is the serving rank's state: the loaded problem (kept
 * from one job to the next while the file stays the same) and the current
 * job.  Nothing here prints or exits. */
#ifndef TT_JOB_UNITS_H
#define TT_JOB_UNITS_H

#include "pareto.h"
#include "problem.h"
#include "reliability.h"
#include "status.h"
#include "study.h"
#include "units.h"

typedef struct {
  tt_problem *problem;          /* NULL until a job names one */
  tt_study study;
  char path[TT_UNITS_PATH_SIZE];
  char folder[TT_UNITS_PATH_SIZE];
  tt_pareto_job pareto;
  tt_realisation_job realisations;
} tt_job_units;

void tt_job_units_init(tt_job_units *units);

/* Builds `work` for `header` (a tt_farm_open_fn: `user` is the
 * tt_job_units).  Returns TT_OK, the loader's error, TT_ERR_INVALID (the
 * file changed since rank 0 read it, or an unknown kind of job) with
 * `diag` set. */
tt_status tt_job_units_open(void *user, const tt_units_header *header, tt_unit_work *work,
                            tt_diag *diag);

/* Ends the current job (a tt_farm_close_fn); the problem is kept. */
void tt_job_units_close(void *user);

/* Releases everything. */
void tt_job_units_release(tt_job_units *units);

#endif
