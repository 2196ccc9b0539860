/* run.h: how one optimization run went, as every result file reports it:
 * its status, the stop reason of each stage, and the evaluations of each
 * model.  One type for the optimization job, for every Pareto point and
 * for the provenance writers and readers; every enum has one name table. */
#ifndef TT_RUN_H
#define TT_RUN_H

#include <stddef.h>

/* How a run ended, written once: X(id, name). */
#define TT_RUN_STATUS_TABLE(X)              \
  X(TT_RUN_NOT_RUN, "not run")              \
  X(TT_RUN_OPTIMIZED, "optimized")          \
  X(TT_RUN_INFEASIBLE, "infeasible")        \
  X(TT_RUN_INTERRUPTED, "interrupted")

typedef enum {
#define TT_RUN_STATUS_ID(id, name) id,
  TT_RUN_STATUS_TABLE(TT_RUN_STATUS_ID)
#undef TT_RUN_STATUS_ID
  TT_RUN_STATUS_COUNT
} tt_run_status;

/* "optimized", ...; and back (returns 0 for an unknown name). */
const char *tt_run_status_name(tt_run_status status);
int tt_run_status_from_name(const char *name, tt_run_status *status);

/* Why a stage stopped: one of NLopt's results (nlopt_result, named by
 * NLopt's own table: "SUCCESS", "XTOL_REACHED", "MAXEVAL_REACHED", ...)
 * or one of the tool's own, written once here: X(id, name). */
#define TT_STOP_TABLE(X)                              \
  X(TT_STOP_NOT_RUN, "not run")                       \
  X(TT_STOP_NONE, "none")                             \
  X(TT_STOP_NOT_NEEDED, "not needed")                 \
  X(TT_STOP_NOTHING_TO_VARY, "nothing to vary")       \
  X(TT_STOP_SKIPPED, "skipped (interrupted)")         \
  X(TT_STOP_INTERRUPTED, "FORCED_STOP (interrupted)") \
  X(TT_STOP_PROFILED, "whole counts profiled")        \
  X(TT_STOP_BRACKETED, "whole counts bracketed")      \
  X(TT_STOP_NO_ALGORITHM, "algorithm not available")

/* The tool's codes start above every NLopt result. */
enum {
  TT_STOP_TOOL_BASE = 1000,
#define TT_STOP_ID(id, name) id,
  TT_STOP_TOOL_FIRST = TT_STOP_TOOL_BASE - 1,
  TT_STOP_TABLE(TT_STOP_ID)
#undef TT_STOP_ID
  TT_STOP_TOOL_END
};

/* An nlopt_result value, or a TT_STOP_ code. */
typedef int tt_stop;

/* The name of a stop reason; and back (returns 0 for an unknown name). */
const char *tt_stop_name(tt_stop stop);
int tt_stop_from_name(const char *name, tt_stop *stop);

/* Stages of the optimization job, in the order of result files. */
typedef enum {
  TT_STAGE_GLOBAL,        /* the global algorithm at the best counts */
  TT_STAGE_LOCAL,         /* the local polish */
  TT_STAGE_INTEGER,       /* the cell count: the profile */
  TT_STAGE_EXACT_POLISH,  /* the polish with the exact model */
  TT_STAGE_COUNT
} tt_run_stage;

/* The key of a stage in result files: "global", "local", "integer",
 * "exact_polish". */
const char *tt_run_stage_key(tt_run_stage stage);

typedef struct {
  tt_run_status status;
  int exact_polished;           /* the exact re-check failed and the exact polish ran */
  tt_stop stop[TT_STAGE_COUNT]; /* why each stage stopped */
  size_t evaluations;           /* of both models */
  size_t approx_evaluations, exact_evaluations, failed_evaluations;
} tt_run_summary;

/* A summary of a run that has not run: status not run, every stage not run. */
void tt_run_summary_init(tt_run_summary *run);

#endif
