/* job.h: the jobs of a problem file as library calls: what `tether
 * optimize`, `tether pareto`, `tether review` and `tether run` do, apart
 * from parsing options, showing progress and printing summaries (the
 * CLI's part).
 *
 *   tt_job_optimize  runs the optimization job and writes its files;
 *   tt_job_pareto    runs the sweep, writes its tables and names the point
 *                    a review of it shows (its best within the file's own
 *                    limit);
 *   tt_job_review    loads a problem file (with its study) and writes its
 *                    design review, with the profile.csv beside an
 *                    optimum.yaml by default.
 * A job that a review follows (`tether run`) hands its results to it in
 * memory (tt_job_handoff): the same numbers as the files it wrote, which
 * a review on its own reads back (optimize_report.h, pareto_report.h).
 * Nothing here prints or exits. */
#ifndef TT_JOB_H
#define TT_JOB_H

#include "optimize.h"
#include "optimize_report.h"
#include "pareto.h"
#include "pareto_report.h"
#include "plausibility.h"
#include "problem.h"
#include "review.h"
#include "status.h"
#include "study.h"

/* What a job hands to the review of its design, in memory: what its
 * optimize.yaml and profile.csv say (has_job), or its pareto.csv
 * (has_pareto).  Zero it before a job fills it; release it in every case. */
typedef struct {
  int has_job;
  tt_optimize_summary job;
  tt_profile_table profile;
  int has_pareto;
  tt_pareto_table pareto;
} tt_job_handoff;

void tt_job_handoff_release(tt_job_handoff *handoff);

/* Runs the optimization of `problem` over `study`'s design into `folder`
 * (optimum.yaml, optimize.yaml, history.csv, profile.csv, optimize.md),
 * and with `handoff` non-NULL fills its job and profile.  Returns TT_OK
 * when the files are written (whatever the run's status:
 * result->run.status says it), else an error with `diag` set; release
 * the result in every case. */
tt_status tt_job_optimize(const tt_problem *problem, const tt_study *study, const char *folder,
                          const tt_optimize_options *options, tt_optimize_result *result,
                          tt_job_handoff *handoff, tt_diag *diag);

/* Runs the sweep of `study` on `problem` into options->folder and writes
 * its tables, and with `handoff` non-NULL fills its pareto table.
 * *chosen (malloc'ed, may be NULL: no exported point meets the file's
 * limit) is the point file a review of the sweep shows.  Returns TT_OK or
 * an error with `diag` set; release the result and free *chosen in every
 * case. */
tt_status tt_job_pareto(const tt_problem *problem, const tt_study *study,
                        const tt_pareto_options *options, tt_pareto_result *result,
                        char **chosen, tt_job_handoff *handoff, tt_diag *diag);

typedef struct {
  const char *folder;      /* NULL: results/<name>/review */
  const char *pareto_csv;  /* NULL: results/<name>/pareto.csv when the file sweeps and it exists */
  const char *profile_csv; /* NULL: the profile.csv beside an optimum.yaml, if any */
  const char *date;        /* NULL: no date line */
  const tt_job_handoff *handoff; /* NULL, or the job's results in memory: its parts are
                                  * shown instead of reading the files named above */
} tt_job_review_options;

/* What a review wrote, for the caller to report. */
typedef struct {
  int loaded;              /* the file loaded (an error after that is the review's) */
  char folder[4096];
  char pareto_csv[4096];   /* "" when none */
  char profile_csv[4096];  /* "" when none */
  tt_review_summary verdict; /* the review's verdict (written reviews only) */
  /* the file's plausibility warnings (plausibility.h), also when it did not
   * load (those of what loaded before the error), for the caller to say
   * before any error */
  tt_warning warnings[TT_WARNINGS_MAX];
  size_t warning_count;
} tt_job_review_result;

/* Loads `file` and writes its review.  Returns TT_OK, or the loader's or
 * the review's error with `diag` set. */
tt_status tt_job_review(const char *file, const tt_job_review_options *options,
                        tt_job_review_result *result, tt_diag *diag);

#endif
