/* optimize_profile.h: step 1 of the optimization job, the profile over
 * the whole cell counts, and the choice of the counts step 2 refines
 * (the method in optimize.h; internal to optimize*.c). */
#ifndef TT_OPTIMIZE_PROFILE_H
#define TT_OPTIMIZE_PROFILE_H

#include <stddef.h>

#include "optimize.h"
#include "optimize_job.h"

typedef struct {
  tt_profile_entry *entries;
  size_t count, capacity;
} tt_opt_profile;

/* The profile over the counts [nmin, nmax] by the approximate model
 * (every count, or the grid and bracket beyond TT_PROFILE_FULL counts; a
 * sampled goal's grid and bisection), then the exact model's view of its
 * points.  Returns 0 when memory ran out (p then holds what it has: free
 * p->entries). */
int tt_opt_profile_build(tt_opt_job *j, size_t nmin, size_t nmax, tt_opt_profile *p);

/* The counts to refine (at most TT_CANDIDATES indices into p->entries):
 * the best entry, then the best other local optima of the profile (an
 * entry no worse than either neighbour).  Returns how many. */
size_t tt_opt_pick_candidates(const tt_opt_job *j, const tt_opt_profile *p, size_t *out);

#endif
