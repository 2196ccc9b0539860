/* job.c: the jobs of a problem file (job.h). */
#include "job.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "optimize_report.h"
#include "pareto_report.h"
#include "review.h"

tt_status tt_job_optimize(const tt_problem *problem, const tt_study *study, const char *folder,
                          const tt_optimize_options *options, tt_optimize_result *result,
                          tt_diag *diag) {
  tt_status status = tt_optimize_run(problem, &study->design, options, result, diag);
  if (status == TT_OK) status = tt_optimize_write(problem, result, &study->reliability, folder, diag);
  return status;
}

tt_status tt_job_pareto(const tt_problem *problem, const tt_study *study,
                        const tt_pareto_options *options, tt_pareto_result *result,
                        char **chosen, tt_diag *diag) {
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

tt_status tt_job_review(const char *file, const tt_job_review_options *options,
                        tt_job_review_result *result, tt_diag *diag) {
  memset(result, 0, sizeof *result);
  tt_problem *problem = NULL;
  tt_study study;
  tt_status status = tt_problem_load(file, &problem, &study, diag);
  if (status != TT_OK) return status;
  result->loaded = 1;
  int w = options->folder != NULL
              ? snprintf(result->folder, sizeof result->folder, "%s", options->folder)
              : snprintf(result->folder, sizeof result->folder, "results/%s/review", problem->name);
  if (w < 0 || (size_t)w >= sizeof result->folder) {
    tt_problem_destroy(problem);
    return tt_diag_set(diag, TT_ERR_INVALID, file, 0, 0, "the review folder's path is too long");
  }
  if (options->pareto_csv != NULL) {
    snprintf(result->pareto_csv, sizeof result->pareto_csv, "%s", options->pareto_csv);
  } else if (study.pareto.present) {
    snprintf(result->pareto_csv, sizeof result->pareto_csv, "results/%s/pareto.csv", problem->name);
    if (access(result->pareto_csv, R_OK) != 0) result->pareto_csv[0] = '\0';
  }
  if (options->profile_csv != NULL) {
    snprintf(result->profile_csv, sizeof result->profile_csv, "%s", options->profile_csv);
  } else if (!profile_beside(file, result->profile_csv, sizeof result->profile_csv)) {
    result->profile_csv[0] = '\0';
  }
  char optimize_yaml[4096];
  const int has_job = result->profile_csv[0] &&
                      beside(result->profile_csv, "profile.csv", "optimize.yaml", optimize_yaml,
                             sizeof optimize_yaml);
  tt_review_options review = {result->folder, options->date,
                              result->pareto_csv[0] ? result->pareto_csv : NULL,
                              result->profile_csv[0] ? result->profile_csv : NULL,
                              has_job ? optimize_yaml : NULL, &study.design,
                              &study.reliability};
  status = tt_review_write(problem, &review, diag);
  tt_problem_destroy(problem);
  return status;
}
