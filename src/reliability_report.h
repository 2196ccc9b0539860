/* reliability_report.h: the files of a reliability run.
 *
 *   reliability.csv   one row per realisation: index, energy_to_failure,
 *                     elongation_at_failure, first_break_force,
 *                     critical_velocity, outcome at the snap velocity
 *                     (arrested, failed, or empty without one),
 *                     full_progression, failure_stage (primaries broken at
 *                     complete failure), failed_by (primary, secondary,
 *                     connector), tailored; with a truth model
 *                     (reliability.model) its two columns are named
 *                     critical_velocity_<model> and outcome_<model>, and
 *                     one column per load case follows, <case>_<model>:
 *                     arrested or failed;
 *   reliability.yaml  the summary (the keys tether reliability prints),
 *                     with the section's settings and the provenance.
 * Both written whole or not at all; no timings in them. */
#ifndef TT_RELIABILITY_REPORT_H
#define TT_RELIABILITY_REPORT_H

#include "problem.h"
#include "reliability.h"
#include "status.h"
#include "study.h"
#include "yaml_out.h"

/* Writes the summary keys into the current mapping: samples, seed,
 * quantile, model (with a truth model also its settings and model_note:
 * which quantities are whose), the four distributions {mean, median,
 * quantile, quantile_low, quantile_high}, full_progression_probability
 * and arrest_probability {value, low, high}, untailored_probability, with
 * a truth model load_cases: {<case>: {arrest_probability, low, high}},
 * first_break_probability (closed form, with a working load).  `problem`
 * is the run's (its settings and load case names). */
void tt_reliability_write_summary(tt_yaml_out *y, const tt_problem *problem,
                                  const tt_reliability_result *result);

/* Creates `folder` and writes the two files.  Returns TT_OK or an error
 * with `diag` naming the file. */
tt_status tt_reliability_write(const tt_problem *problem, const tt_study *study,
                               const tt_reliability_result *result, const char *folder,
                               tt_diag *diag);

#endif
