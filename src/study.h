/* study.h: what a problem file asks to be done with its physical problem:
 * the design space and optimizer settings (design:), a Pareto sweep
 * (pareto:) and the job `tether run` does (job:).  The jobs see the study;
 * the models see only the physical problem (problem.h).  Plain data,
 * filled by tt_problem_load(). */
#ifndef TT_STUDY_H
#define TT_STUDY_H

#include <stdint.h>

#include "design.h"
#include "status.h"

/* What `tether run` does with a file (the `job:` key). */
typedef enum {
  TT_JOB_NONE = 0,
  TT_JOB_OPTIMIZE,
  TT_JOB_CAPACITY,
  TT_JOB_SIMULATE,
  TT_JOB_CRITICAL,
  TT_JOB_PARETO,
  TT_JOB_REVIEW,
  TT_JOB_RELIABILITY
} tt_job;

/* The key of a job ("optimize", ...; "" for none). */
const char *tt_job_name(tt_job job);

typedef struct tt_study_s {
  tt_design_spec design; /* design.present: the file has a design: section */
  tt_mark design_mark;
  tt_pareto_spec pareto; /* pareto.present: the file has a pareto: section */
  tt_mark pareto_mark;
  tt_reliability_spec reliability; /* reliability.present: the file has a reliability: section */
  tt_job job;
  tt_mark job_mark;
} tt_study;

#define TT_DEFAULT_RELIABILITY_SAMPLES 10000
#define TT_DEFAULT_RELIABILITY_QUANTILE 0.05

/* An empty study: no design (its defaults filled), no sweep, no job. */
void tt_study_init(tt_study *study);

#endif
