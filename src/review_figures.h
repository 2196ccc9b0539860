/* review_figures.h: the SVG figures of a design review, drawn from its
 * assessment (review_assess.h): quasi-static.svg, snap-velocity.svg (with
 * a snap velocity), snap-critical.svg, pareto-front.svg (with a Pareto
 * table), profile.svg (with feasible profile rows), reliability.svg and
 * fragility.svg (with a reliability section), lumped-response.svg (with
 * the truth model's response at the snap velocity), system-cost.svg (with
 * the power losses of a system.kite section).  Nothing here runs a model:
 * the curves are the record's. */
#ifndef TT_REVIEW_FIGURES_H
#define TT_REVIEW_FIGURES_H

#include "review_assess.h"
#include "status.h"

/* Writes every figure the record has into `folder` (which exists).
 * Returns TT_OK, or TT_ERR_IO / TT_ERR_NOMEM with `diag` set. */
tt_status tt_review_figures_write(const tt_review *review, const char *folder, tt_diag *diag);

#endif
