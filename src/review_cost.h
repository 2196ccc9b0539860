/* review_cost.h: the review's system cost: the tailored design beside
 * the conventional tether at equal working load (system_cost.h, MODEL.md
 * section 15), its diameter, mass, energy to failure, critical velocity
 * and arrested snap energy by every model, drag and power loss, and
 * what tailoring buys and costs.  Part of the assessment
 * (review_assess.h): nothing here prints or writes. */
#ifndef TT_REVIEW_COST_H
#define TT_REVIEW_COST_H

#include "review_assess.h"
#include "status.h"

/* Fills r->cost from the assessed record (after the truth check of
 * review_assess.c: the design's critical velocity by the truth model is
 * the truth check's, not run again; only its arrested snap energy, a
 * response at that velocity, is new).  The conventional tether runs
 * every model afresh.  A model that cannot answer keeps its status in
 * its entry; nothing fails the whole.  Returns TT_OK or TT_ERR_NOMEM. */
tt_status tt_review_assess_cost(tt_review *r);

#endif
