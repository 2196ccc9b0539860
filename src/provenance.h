/* provenance.h: where a result came from, written into every result file:
 * the optimizer settings, the tool's and libraries' versions, the input
 * file and its SHA-256. */
#ifndef TT_PROVENANCE_H
#define TT_PROVENANCE_H

#include "design.h"
#include "problem.h"
#include "run.h"
#include "yaml_out.h"

/* Writes algorithm, local_algorithm, max_evaluations, relative_tolerance,
 * seed and feasibility_tolerance of `spec` (its optimizer rows but
 * recheck_tolerance), then tool_version, nlopt_version, libyaml_version,
 * input and input_sha256 of `problem`, into the current mapping. */
void tt_provenance_write(tt_yaml_out *y, const tt_design_spec *spec, const tt_problem *problem);

/* Writes the stop_reason mapping (global, local, integer, exact_polish)
 * and the evaluations mapping (total, approx, exact, failed) of one
 * optimization run into the current mapping. */
void tt_provenance_write_run(tt_yaml_out *y, const tt_run_summary *run);

#endif
