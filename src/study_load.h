/* study_load.h: loading the study sections of a problem file (design:,
 * pareto:, job:) over the walker of schema.h; called by tt_problem_load()
 * once the physical problem is loaded (the design's variables are checked
 * against the forms its elements were given in). */
#ifndef TT_STUDY_LOAD_H
#define TT_STUDY_LOAD_H

#include <yaml.h>

#include "problem.h"
#include "schema.h"
#include "status.h"
#include "study.h"

/* The key rows of the study's sections (schema.h, key_rows.h), reached
 * from the top of the problem file's (problem_load.h): design and its
 * optimizer, variables' bounds (over a tt_variable) and constraints (read
 * and written by their section's code), pareto, reliability and its
 * per-element Weibull moduli (over a tt_reliability_spec); the choices of
 * job:. */
extern const tt_key_table tt_design_keys, tt_optimizer_keys, tt_bound_keys, tt_constraint_keys;
extern const tt_key_table tt_pareto_keys, tt_reliability_keys, tt_reliability_modulus_keys;
#define TT_JOB_CHOICES 7
extern const tt_key_choice tt_job_choices[TT_JOB_CHOICES];

/* The rows of tt_design_keys a writer addresses: objective and truth_model. */
enum { TT_DESIGN_KEY_OBJECTIVE = 0, TT_DESIGN_KEY_TRUTH = 4 };

tt_status tt_study_load_design(tt_schema *ctx, yaml_node_t *map, const tt_problem *problem,
                               tt_study *study);
tt_status tt_study_load_pareto(tt_schema *ctx, yaml_node_t *map, tt_study *study);
tt_status tt_study_load_reliability(tt_schema *ctx, yaml_node_t *map, tt_study *study);
tt_status tt_study_load_job(tt_schema *ctx, yaml_node_t *node, tt_study *study);

/* The checks across sections: a maximised objective needs a limit, which a
 * constraint or the pareto sweep gives; a reliability objective or
 * constraint needs a reliability: section (and first_break_probability_max
 * a working_load).  Copies the reliability section into the design
 * section's. */
tt_status tt_study_check(tt_schema *ctx, tt_study *study);

#endif
