/* optimize_recheck.h: steps 3a and 3b of the optimization job for a design
 * for reliability: the polish of the optimum on the larger polish sample,
 * and its re-check on the section's own samples with the back-off of a
 * sampled constraint the re-check violates (the method in optimize.h;
 * internal to optimize*.c). */
#ifndef TT_OPTIMIZE_RECHECK_H
#define TT_OPTIMIZE_RECHECK_H

#include "optimize_job.h"

/* Step 3a: the local polish of result->optimum at its count on the
 * polish sample; the optimum is then assessed on that sample. */
void tt_opt_sampled_polish(tt_opt_job *j);

/* Step 3b: result->optimum re-checked on the full sample (result->sampling
 * says how it went) and, while that violates a sampled constraint,
 * polished on the polish sample with that constraint's limit backed off. */
void tt_opt_sampled_recheck(tt_opt_job *j);

#endif
