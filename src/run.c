/* run.c: the name tables of run summaries (run.h). */
#include "run.h"

#include <nlopt.h>
#include <string.h>

static const char *const status_names[] = {
#define NAME(id, name) [id] = name,
    TT_RUN_STATUS_TABLE(NAME)
#undef NAME
};

const char *tt_run_status_name(tt_run_status status) {
  return status >= 0 && status < TT_RUN_STATUS_COUNT ? status_names[status] : "unknown";
}

int tt_run_status_from_name(const char *name, tt_run_status *status) {
  for (int k = 0; k < TT_RUN_STATUS_COUNT; ++k) {
    if (strcmp(name, status_names[k]) == 0) {
      *status = (tt_run_status)k;
      return 1;
    }
  }
  return 0;
}

static const char *const stop_names[] = {
#define NAME(id, name) [id - TT_STOP_TOOL_BASE] = name,
    TT_STOP_TABLE(NAME)
#undef NAME
};

const char *tt_stop_name(tt_stop stop) {
  if (stop >= TT_STOP_TOOL_BASE && stop < TT_STOP_TOOL_END) return stop_names[stop - TT_STOP_TOOL_BASE];
  const char *name = nlopt_result_to_string((nlopt_result)stop);
  return name != NULL ? name : "unknown";
}

int tt_stop_from_name(const char *name, tt_stop *stop) {
  for (int k = TT_STOP_TOOL_BASE; k < TT_STOP_TOOL_END; ++k) {
    if (strcmp(name, stop_names[k - TT_STOP_TOOL_BASE]) == 0) {
      *stop = k;
      return 1;
    }
  }
  /* NLopt's names; nlopt_result_from_string answers FAILURE for unknown
   * ones, so the name must round-trip */
  const nlopt_result r = nlopt_result_from_string(name);
  const char *back = nlopt_result_to_string(r);
  if (back != NULL && strcmp(back, name) == 0) {
    *stop = (tt_stop)r;
    return 1;
  }
  return 0;
}

static const char *const stage_keys[TT_STAGE_COUNT] = {"global", "local", "integer",
                                                       "exact_polish"};

const char *tt_run_stage_key(tt_run_stage stage) { return stage_keys[stage]; }

void tt_run_summary_init(tt_run_summary *run) {
  memset(run, 0, sizeof *run);
  run->status = TT_RUN_NOT_RUN;
  for (int s = 0; s < TT_STAGE_COUNT; ++s) run->stop[s] = TT_STOP_NOT_RUN;
}
