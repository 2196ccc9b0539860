/* pareto_report.h: the tables of a Pareto sweep.
 *
 *   pareto.csv           one row per exported (non-dominated, feasible)
 *                        point, by the minimised quantity: point, the
 *                        minimised and maximised quantities by the exact
 *                        model, the maximised one by the approximate model
 *                        (<name>_approx) and the gap, every design variable,
 *                        every constrained quantity, energy_gain against the
 *                        conventional equal-mass tether, feasible;
 *   pareto.md            the same table for a human, with the method;
 *   pareto.yaml          the same data with provenance (tool and library
 *                        versions, input and its SHA-256, seed) and every
 *                        point's stop reasons and evaluations;
 *   pareto-rejected.csv  dominated, repeated, infeasible and unfinished
 *                        points with the reason.
 * The point files (pareto/point-NN.yaml) are written by the sweep itself.
 * Nothing here depends on timing or thread count: the files of a sweep are
 * the same however it was run.  Each is written whole or not at all. */
#ifndef TT_PARETO_REPORT_H
#define TT_PARETO_REPORT_H

#include "pareto.h"
#include "problem.h"

/* Writes the four tables into `folder`.  Returns TT_OK or TT_ERR_IO /
 * TT_ERR_NOMEM with `diag` naming the file. */
tt_status tt_pareto_write(const tt_problem *problem, const tt_study *study,
                          const tt_pareto_result *result,
                          const char *folder, tt_diag *diag);

/* ---- what a review shows of a sweep, in memory or read back from pareto.csv */

/* One exported point: its number, the minimized quantity, the maximized
 * one by the exact and the approximate model, the marginal gain against
 * the point before (NaN for the first). */
typedef struct {
  double point, minimized, maximized, maximized_approx, marginal;
} tt_pareto_row;

/* pareto.csv as a review reads it: the quantities' names and the points
 * whose three values are finite. */
typedef struct {
  char minimized[32], maximized[32];
  tt_pareto_row *rows; /* owned */
  size_t row_count;
  /* What the sweep established below its lightest point: the highest
   * swept limit below it at which no design met the constraints (status
   * infeasible; NaN: none), and the lowest limit swept among the points
   * not on the front (NaN: none, or not known). */
  double infeasible_limit, lowest_rejected_limit;
  /* The problem file's own limit on the minimized quantity as it states
   * it (its design: section's; NaN: it sets none, or not known: a table
   * read back from pareto.csv, whose review has that file itself). */
  double file_limit;
} tt_pareto_table;

/* The table of a sweep, as its pareto.csv says it.  Returns TT_OK or
 * TT_ERR_NOMEM; release the table in every case. */
tt_status tt_pareto_table_of(const tt_study *study, const tt_pareto_result *result,
                             tt_pareto_table *out);

/* Reads a pareto.csv, and the pareto-rejected.csv beside it where there
 * is one (for infeasible_limit and lowest_rejected_limit; NaN without
 * it).  Returns TT_OK, TT_ERR_IO, TT_ERR_INVALID (not a
 * pareto.csv header) or TT_ERR_NOMEM with `diag` set; release the table
 * in every case. */
tt_status tt_pareto_table_read(const char *path, tt_pareto_table *out, tt_diag *diag);
void tt_pareto_table_release(tt_pareto_table *table);

#endif
