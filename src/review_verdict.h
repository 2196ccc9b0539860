/* review_verdict.h: the review's one verdict.  Every requirement the
 * design is held to becomes one check (tt_review_check, review_assess.h),
 * each naming the model that judged it:
 *
 *   - the optimization job's status, and every constraint of the design
 *     section (the exact model; a job steered by the truth model judges
 *     its velocity constraints by the truth model; the first-break
 *     probability in closed form);
 *   - the system's snap and every load case, by the exact model and by
 *     the truth model at every damping setting (review_truth.h): arrested
 *     (its critical velocity above its snap velocity by more than the
 *     model's own resolution), and with max_broken_primaries at most that
 *     many primaries broken;
 *   - the Monte Carlo's arrest probabilities against
 *     reliability.arrest_probability_min (the whole 95 % interval), and
 *     warnings where the file sets no limit.
 *
 * The verdict is FAIL when any check fails, NOT ESTABLISHED when none
 * fails but one could not be decided, else PASS (warnings pass, shown).
 * Pure: no model runs here. */
#ifndef TT_REVIEW_VERDICT_H
#define TT_REVIEW_VERDICT_H

#include "review_assess.h"
#include "status.h"

/* Without a limit in the file, a first-break probability at the working
 * load above this is a warning. */
#define TT_VERDICT_FIRST_BREAK_WARN 0.1
/* Without reliability.arrest_probability_min, an arrest probability below
 * this is a warning. */
#define TT_VERDICT_ARREST_WARN 0.99

/* A margin smaller than this (relative) is shown as "at the limit": the
 * optimizer's active constraints, met to its tolerance. */
#define TT_VERDICT_AT_LIMIT 1e-6

/* Fills r->verdict from the assessed record.  Returns TT_OK or
 * TT_ERR_NOMEM. */
tt_status tt_review_judge(tt_review *r);
void tt_review_verdict_release(tt_review_verdict *verdict);

/* "FAIL", "NOT ESTABLISHED", "warning", "pass" (a check's status). */
const char *tt_check_status_str(tt_check_status status);
/* "FAIL", "NOT ESTABLISHED", "PASS" (the verdict's). */
const char *tt_verdict_str(tt_check_status overall);

#endif
