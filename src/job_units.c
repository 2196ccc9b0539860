/* job_units.c: a serving rank's jobs, rebuilt from their headers
 * (job_units.h). */
#include "job_units.h"

#include <stdio.h>
#include <string.h>

void tt_job_units_init(tt_job_units *units) {
  memset(units, 0, sizeof *units);
  tt_study_init(&units->study);
}

static tt_status load_named(tt_job_units *units, const tt_units_header *header, tt_diag *diag) {
  if (units->problem != NULL && strcmp(units->path, header->problem_path) == 0 &&
      strcmp(units->problem->sha256, header->problem_sha256) == 0) {
    return TT_OK;
  }
  tt_problem_destroy(units->problem);
  units->problem = NULL;
  tt_study_init(&units->study);
  const tt_status status = tt_problem_load(header->problem_path, &units->problem, &units->study,
                                           diag);
  if (status != TT_OK) return status;
  snprintf(units->path, sizeof units->path, "%s", header->problem_path);
  if (strcmp(units->problem->sha256, header->problem_sha256) != 0) {
    return tt_diag_set(diag, TT_ERR_INVALID, header->problem_path, 0, 0,
                       "the file changed while the job ran (sha256 %s, rank 0 read %s): every "
                       "rank must read the same file",
                       units->problem->sha256, header->problem_sha256);
  }
  return TT_OK;
}

tt_status tt_job_units_open(void *user, const tt_units_header *header, tt_unit_work *work,
                            tt_diag *diag) {
  tt_job_units *units = user;
  tt_status status = load_named(units, header, diag);
  if (status != TT_OK) return status;
  snprintf(units->folder, sizeof units->folder, "%s", header->folder);
  const char *folder = units->folder[0] != '\0' ? units->folder : NULL;
  switch ((tt_units_kind)header->kind) {
    case TT_UNITS_PARETO_POINTS:
      if (!units->study.pareto.present || !units->study.design.present || folder == NULL) break;
      units->pareto = (tt_pareto_job){units->problem, &units->study, folder, header->resume, NULL,
                                      header->threads};
      tt_pareto_work(&units->pareto, work);
      return TT_OK;
    case TT_UNITS_REALISATIONS: {
      tt_realisation_job *job = &units->realisations;
      memset(job, 0, sizeof *job);
      if (!tt_realisation_payload_read(header, job)) break;
      job->system = &units->problem->system;
      job->threads = header->threads;
      job->resume = header->resume;
      job->folder = folder;
      job->sha256 = units->problem->sha256;
      job->problem = units->problem;
      tt_realisation_work(job, work);
      return TT_OK;
    }
  }
  return tt_diag_set(diag, TT_ERR_INVALID, header->problem_path, 0, 0,
                     "a job this rank cannot rebuild (kind %u): every rank must run the same "
                     "build of tether", (unsigned)header->kind);
}

void tt_job_units_close(void *user) { (void)user; }

void tt_job_units_release(tt_job_units *units) {
  tt_problem_destroy(units->problem);
  units->problem = NULL;
}
