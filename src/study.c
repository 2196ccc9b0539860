/* study.c: the study's names and defaults. */
#include "study.h"

#include <string.h>

const char *tt_job_name(tt_job job) {
  switch (job) {
    case TT_JOB_OPTIMIZE: return "optimize";
    case TT_JOB_CAPACITY: return "capacity";
    case TT_JOB_SIMULATE: return "simulate";
    case TT_JOB_CRITICAL: return "critical";
    case TT_JOB_PARETO: return "pareto";
    case TT_JOB_REVIEW: return "review";
    case TT_JOB_RELIABILITY: return "reliability";
    case TT_JOB_NONE: break;
  }
  return "";
}

void tt_study_init(tt_study *study) {
  memset(study, 0, sizeof *study);
  tt_design_spec_defaults(&study->design);
  study->reliability.samples = TT_DEFAULT_RELIABILITY_SAMPLES;
  study->reliability.quantile = TT_DEFAULT_RELIABILITY_QUANTILE;
}
