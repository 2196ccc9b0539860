/* optimize_report.h: the files an optimization job leaves in its folder.
 *
 *   optimum.yaml   a complete problem file whose tether is the optimum
 *                  (with the design and reliability sections, without
 *                  job:), loadable by every command;
 *   optimize.yaml  objective by both models and their gap, every
 *                  constraint's value, limit, margin and whether it is
 *                  active, the variables, stop reasons, evaluations of each
 *                  model, run time, settings, tool and library versions,
 *                  the input's SHA-256;
 *   history.csv    one row per evaluation outside the profile scan:
 *                  evaluation,model, the variables, objective, each
 *                  constrained quantity, feasible;
 *   profile.csv    one row per whole cell count the profile scanned:
 *                  cells, the best objective at that count by the
 *                  approximate model and (where evaluated) the exact one,
 *                  each constrained quantity (exact where evaluated), the
 *                  other variables, feasible_approx, feasible_exact;
 *   optimize.md    the same for a human: design, constraint table, the
 *                  comparison with the starting design and with the
 *                  conventional equal-mass tether.
 * Each file is written whole or not at all (atomic_file.h). */
#ifndef TT_OPTIMIZE_REPORT_H
#define TT_OPTIMIZE_REPORT_H

#include "optimize.h"
#include "problem.h"
#include "study.h"

/* The sentence that says why the problem is infeasible and what would make
 * it feasible, from one relaxation of the result. */
void tt_optimize_relaxation_text(char *out, size_t size, const tt_design_spec *spec,
                                 const tt_relaxation *x);

/* Creates `folder` if needed and writes the five files into it.  Returns
 * TT_OK or TT_ERR_IO / TT_ERR_NOMEM with `diag` naming the file. */
tt_status tt_optimize_write(const tt_problem *problem, const tt_optimize_result *result,
                            const tt_reliability_spec *reliability, const char *folder,
                            tt_diag *diag);

/* ---- what a review shows of a job, in memory or read back from its files */

#define TT_OPTIMIZE_MESSAGES_MAX 8
#define TT_OPTIMIZE_MESSAGE_SIZE 512

/* optimize.yaml as a review reads it: the status, the messages that say
 * what would make the problem feasible (at most TT_OPTIMIZE_MESSAGES_MAX,
 * each cut to TT_OPTIMIZE_MESSAGE_SIZE - 1 bytes) and the start's
 * variables, by kind (start_known: the file gives a finite value). */
typedef struct {
  int has_status;
  char status[32];
  char messages[TT_OPTIMIZE_MESSAGES_MAX][TT_OPTIMIZE_MESSAGE_SIZE];
  size_t message_count;
  int start_known[TT_VAR_COUNT];
  double start[TT_VAR_COUNT];
} tt_optimize_summary;

/* The summary of `result` as its optimize.yaml says it (the same values:
 * the file's numbers are shortest round-trip). */
void tt_optimize_summary_of(const tt_optimize_result *result, tt_optimize_summary *out);

/* Reads an optimize.yaml.  A file that does not parse is an error
 * (TT_ERR_INVALID, TT_ERR_NOMEM, or the reader's TT_ERR_IO); missing keys
 * just leave their parts out. */
tt_status tt_optimize_summary_read(const char *path, tt_optimize_summary *out, tt_diag *diag);

/* One feasible count of profile.csv: the count, the best objective by the
 * approximate model and by the exact one (NaN: not evaluated). */
typedef struct {
  double cells, approx, exact;
} tt_profile_row;

/* profile.csv as a review reads it: the objective's name, every count
 * profiled (counts, their least and greatest), and the rows of the counts
 * feasible by the exact model where it was evaluated, else by the
 * approximate one (with an approximate objective), by ascending cells. */
typedef struct {
  char objective[48];
  size_t counts;
  double min_cells, max_cells;
  tt_profile_row *rows; /* owned */
  size_t row_count;
} tt_profile_table;

/* The table of `result`, as its profile.csv says it.  Returns TT_OK or
 * TT_ERR_NOMEM; release the table in every case. */
tt_status tt_profile_table_of(const tt_optimize_result *result, tt_profile_table *out);

/* Reads a profile.csv.  Returns TT_OK, TT_ERR_IO, TT_ERR_INVALID (not a
 * profile.csv header, a row of another width) or TT_ERR_NOMEM with `diag`
 * set; release the table in every case. */
tt_status tt_profile_table_read(const char *path, tt_profile_table *out, tt_diag *diag);
void tt_profile_table_release(tt_profile_table *table);

#endif
