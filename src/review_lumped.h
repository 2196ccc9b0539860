/* review_lumped.h: the lumped-mass response a design review draws
 * (lumped-response.svg): the tension at both ends of the tether against
 * time at the snap velocity, and the tension envelope along the tether
 * (every element's largest tension over that response, with its breaking
 * load), by the truth model (the lumped-mass model) at the discretisation
 * its own response chooses.  Nothing here prints or writes files. */
#ifndef TT_REVIEW_LUMPED_H
#define TT_REVIEW_LUMPED_H

#include <stddef.h>

#include "model.h"
#include "problem.h"
#include "snap.h"
#include "status.h"
#include "strength.h"

typedef struct {
  int present;               /* 1: sampled (the other fields hold) */
  double velocity_mps;       /* the snap velocity */
  tt_snap_summary summary;   /* of the sampled response */
  /* the ends' tension [kN] against time [s] */
  double *time_s, *airborne_kN, *station_kN;
  size_t count, capacity;
  /* the envelope, by element: primaries by cell from the airborne end,
   * then secondaries; distances from the airborne end [m], tensions [kN] */
  size_t elements;
  double *top_m, *bottom_m, *peak_kN, *load_kN;
  int *secondary;
} tt_review_lumped_response;

/* Samples the response of `problem`'s chain with `strengths` (may be
 * NULL) under its system at `velocity_mps` by the model `truth` with the
 * problem's settings of it, 600 times over `span_s` (the response's end
 * time, from the truth check; 1 s when not positive) and at every event,
 * when it has an envelope (model.h: a tether with inertia; for any other,
 * or no velocity, nothing is sampled and present stays 0).  Returns TT_OK
 * (present 1, or 0 where the model could not answer within its budget)
 * or TT_ERR_NOMEM; release `out` in every case. */
tt_status tt_review_lumped_sample(const tt_problem *problem, const tt_strengths *strengths,
                                  const tt_model_type *truth, double velocity_mps, double span_s,
                                  tt_review_lumped_response *out);
void tt_review_lumped_release(tt_review_lumped_response *response);

#endif
