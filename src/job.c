/* job.c: the jobs of a problem file (job.h). */
#include "job.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "problem_load.h"
#include "review.h"

void tt_job_handoff_release(tt_job_handoff *handoff) {
  tt_profile_table_release(&handoff->profile);
  tt_pareto_table_release(&handoff->pareto);
  memset(handoff, 0, sizeof *handoff);
}

tt_status tt_job_optimize(const tt_problem *problem, const tt_study *study, const char *folder,
                          const tt_optimize_options *options, tt_optimize_result *result,
                          tt_job_handoff *handoff, tt_diag *diag) {
  tt_status status = tt_optimize_run(problem, &study->design, options, result, diag);
  if (status == TT_OK) status = tt_optimize_write(problem, result, &study->reliability, folder, diag);
  if (status == TT_OK && handoff != NULL) {
    tt_optimize_summary_of(result, &handoff->job);
    handoff->has_job = 1;
    if ((status = tt_profile_table_of(result, &handoff->profile)) != TT_OK) {
      status = tt_diag_set(diag, status, problem->path, 0, 0, "out of memory");
    }
  }
  return status;
}

tt_status tt_job_pareto(const tt_problem *problem, const tt_study *study,
                        const tt_pareto_options *options, tt_pareto_result *result,
                        char **chosen, tt_job_handoff *handoff, tt_diag *diag) {
  *chosen = NULL;
  tt_status status = tt_pareto_run(problem, study, options, result, diag);
  if (status == TT_OK) status = tt_pareto_write(problem, study, result, options->folder, diag);
  if (status == TT_OK) {
    const size_t pick = tt_pareto_choose(study, result);
    if (pick < result->count) {
      *chosen = tt_pareto_point_path(options->folder, pick, result->count, ".yaml");
      if (*chosen == NULL) status = tt_diag_set(diag, TT_ERR_NOMEM, problem->path, 0, 0, "out of memory");
    }
  }
  if (status == TT_OK && handoff != NULL) {
    handoff->has_pareto = 1;
    if ((status = tt_pareto_table_of(study, result, &handoff->pareto)) != TT_OK) {
      status = tt_diag_set(diag, status, problem->path, 0, 0, "out of memory");
    }
  }
  return status;
}

/* dir/<other> for `file` = dir/<name>, when it exists. */
static int beside(const char *file, const char *name, const char *other, char *out, size_t size) {
  const char *slash = strrchr(file, '/');
  const char *base = slash != NULL ? slash + 1 : file;
  if (strcmp(base, name) != 0) return 0;
  const int w = snprintf(out, size, "%.*s%s", (int)(base - file), file, other);
  return w > 0 && (size_t)w < size && access(out, R_OK) == 0;
}

/* dir/profile.csv when `file` is dir/optimum.yaml and it exists. */
static int profile_beside(const char *file, char *out, size_t size) {
  return beside(file, "optimum.yaml", "profile.csv", out, size);
}

/* The tables a review shows beside its problem: the job's in memory, or
 * read back from their files. */
typedef struct {
  tt_pareto_table pareto;
  tt_profile_table profile;
  tt_optimize_summary job;
  char job_name[4096];
} review_tables;

/* Names the tables (result->pareto_csv, result->profile_csv, the
 * optimize.yaml beside the profile) and fills `inputs` with them: a
 * handoff's in memory, the rest read from their files. */
static tt_status gather_tables(const char *file, const tt_problem *problem, const tt_study *study,
                               const tt_job_review_options *options, tt_job_review_result *result,
                               review_tables *t, tt_review_inputs *inputs, tt_diag *diag) {
  const tt_job_handoff *handoff = options->handoff;
  const int pareto_given = handoff != NULL && handoff->has_pareto;
  const int job_given = handoff != NULL && handoff->has_job;
  if (options->pareto_csv != NULL) {
    snprintf(result->pareto_csv, sizeof result->pareto_csv, "%s", options->pareto_csv);
  } else if (!pareto_given && study->pareto.present) {
    snprintf(result->pareto_csv, sizeof result->pareto_csv, "results/%s/pareto.csv", problem->name);
    if (access(result->pareto_csv, R_OK) != 0) result->pareto_csv[0] = '\0';
  }
  if (options->profile_csv != NULL) {
    snprintf(result->profile_csv, sizeof result->profile_csv, "%s", options->profile_csv);
  } else if (job_given || !profile_beside(file, result->profile_csv, sizeof result->profile_csv)) {
    result->profile_csv[0] = '\0';
  }
  const int job_beside = result->profile_csv[0] &&
                         beside(result->profile_csv, "profile.csv", "optimize.yaml", t->job_name,
                                sizeof t->job_name);
  if (!job_beside) t->job_name[0] = '\0';
  tt_status status = TT_OK;
  if (job_given) {
    inputs->job = &handoff->job;
    inputs->profile = &handoff->profile;
  } else if (job_beside &&
             (status = tt_optimize_summary_read(t->job_name, &t->job, diag)) == TT_OK) {
    inputs->job = &t->job;
  }
  if (status == TT_OK && pareto_given) {
    inputs->pareto = &handoff->pareto;
  } else if (status == TT_OK && result->pareto_csv[0] &&
             (status = tt_pareto_table_read(result->pareto_csv, &t->pareto, diag)) == TT_OK) {
    inputs->pareto = &t->pareto;
  }
  if (status == TT_OK && !job_given && result->profile_csv[0] &&
      (status = tt_profile_table_read(result->profile_csv, &t->profile, diag)) == TT_OK) {
    inputs->profile = &t->profile;
  }
  inputs->profile_name = result->profile_csv;
  inputs->job_name = t->job_name[0] ? t->job_name : NULL;
  return status;
}

tt_status tt_job_review(const char *file, const tt_job_review_options *options,
                        tt_job_review_result *result, tt_diag *diag) {
  memset(result, 0, sizeof *result);
  tt_problem *problem = NULL;
  tt_study study;
  tt_status status = tt_problem_load_warned(file, &problem, &study, diag, result->warnings,
                                            TT_WARNINGS_MAX, &result->warning_count);
  if (status != TT_OK) return status;
  result->loaded = 1;
  int w = options->folder != NULL
              ? snprintf(result->folder, sizeof result->folder, "%s", options->folder)
              : snprintf(result->folder, sizeof result->folder, "results/%s/review", problem->name);
  if (w < 0 || (size_t)w >= sizeof result->folder) {
    tt_problem_destroy(problem);
    return tt_diag_set(diag, TT_ERR_INVALID, file, 0, 0, "the review folder's path is too long");
  }
  review_tables tables;
  memset(&tables, 0, sizeof tables);
  tt_review_options review = {result->folder, options->date, {0}, &result->verdict};
  review.inputs.design = &study.design;
  review.inputs.reliability = &study.reliability;
  status = gather_tables(file, problem, &study, options, result, &tables, &review.inputs, diag);
  if (status == TT_OK) status = tt_review_write(problem, &review, diag);
  tt_pareto_table_release(&tables.pareto);
  tt_profile_table_release(&tables.profile);
  tt_problem_destroy(problem);
  return status;
}
