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

#endif
