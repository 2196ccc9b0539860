/* review_truth.h: the review's truth check of every case at every damping
 * setting: the system's snap and each load case by the truth model (the
 * lumped-mass model, with the tether's inertia), its critical velocity
 * and its response at the case's snap velocity, at the file's retardation
 * times and at both ends of the materials' damping bands (MODEL.md
 * section 13: the band is what the literature supports; the verdict rests
 * on the worst end).  Part of the assessment (review_assess.h): nothing
 * here prints or writes. */
#ifndef TT_REVIEW_TRUTH_H
#define TT_REVIEW_TRUTH_H

#include "review_assess.h"
#include "status.h"

/* Fills r->damping and r->damping_count from the assessed record (after
 * the file-setting truth check of review_assess.c, whose answers it
 * reuses for the file's damping).  A tether without mass has no truth
 * check (damping_count 0); a truth model that cannot answer a case
 * leaves it unanswered with the reason in its setting.  Returns TT_OK or
 * TT_ERR_NOMEM. */
tt_status tt_review_assess_truth(tt_review *r);

#endif
