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
