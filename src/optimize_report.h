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

#endif
