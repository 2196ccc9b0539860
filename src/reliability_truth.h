/* reliability_truth.h: one realisation of the Monte Carlo judged by a
 * truth model (reliability.model: lumped; internal to reliability.c).
 *
 * The realisation is drawn and walked by the exact model as
 * tt_sample_realise() does (energy to failure, elongation, first break,
 * progression, tailoring); then the truth model, prepared for that
 * realisation's strengths (one prepared model per call, so concurrent
 * calls share nothing), finds:
 *  - the critical velocity under the system (the snap just taut): the
 *    lowest failing snap its search finds (MODEL.md section 13), which
 *    replaces the walk's; the system's snap is arrested when its velocity
 *    lies below it;
 *  - for every load case its own critical velocity (its forces and start;
 *    a slack case with the system's forces reuses the system's), and the
 *    case is arrested when its snap velocity lies below it.  A tensioned
 *    case without an equilibrium (the steady forces alone break the
 *    weakest primary) is failed.
 * A single response at the case's snap velocity would be cheaper, but the
 * outcome of a tether with inertia need not be monotone in the velocity:
 * a snap may be arrested above a slower one that fails, and the verdict
 * here is the one `tether critical --model lumped` gives (velocity margin
 * above 1). */
#ifndef TT_RELIABILITY_TRUTH_H
#define TT_RELIABILITY_TRUTH_H

#include <stddef.h>

#include "reliability.h"
#include "status.h"

/* Realisation `index` of `job` (job->spec.model non-NULL, job->problem
 * set) into `out`, its cases_failed bits for job->problem's load cases.
 * Returns TT_OK, TT_ERR_NOMEM, TT_ERR_RANGE (the drawn chain does not suit
 * the model), TT_ERR_BUDGET (a critical velocity not found within the
 * model's budget) or TT_ERR_NONFINITE; `out` is then incomplete. */
tt_status tt_reliability_truth_realise(const tt_realisation_job *job, size_t index,
                                       tt_realisation *out);

#endif
