/* optimize_profile.c: the profile over the whole cell counts and the
 * counts to refine (optimize_profile.h; the method in optimize.h). */
#include "optimize_profile.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static double entry_approx_value(const tt_opt_job *j, const tt_profile_entry *e) {
  return tt_opt_goal_value(j, &e->approx);
}

/* Whether candidate c improves on entry e by the approximate model (by
 * more than a relative 1e-12 when both are feasible). */
static int approx_improves(const tt_opt_job *j, const tt_profile_entry *c, const tt_profile_entry *e) {
  if (!tt_opt_better_by(j, c->approx_ok, c->approx_violation, entry_approx_value(j, c),
                        e->approx_ok, e->approx_violation, entry_approx_value(j, e))) {
    return 0;
  }
  if (c->approx_violation <= 0 && e->approx_violation <= 0) {
    const double a = entry_approx_value(j, c), b = entry_approx_value(j, e);
    return fabs(a - b) > 1e-12 * fabs(b);
  }
  return 1;
}

/* The ranking of the candidates: by the exact model where both were
 * evaluated by it, else by the approximate model. */
static int entry_better(const tt_opt_job *j, const tt_profile_entry *a, const tt_profile_entry *b) {
  if (a->exact_evaluated && b->exact_evaluated) {
    if (tt_opt_better_by(j, a->exact_ok, a->exact_violation, tt_opt_goal_value(j, &a->exact),
                         b->exact_ok, b->exact_violation, tt_opt_goal_value(j, &b->exact))) {
      return 1;
    }
    if (tt_opt_better_by(j, b->exact_ok, b->exact_violation, tt_opt_goal_value(j, &b->exact),
                         a->exact_ok, a->exact_violation, tt_opt_goal_value(j, &a->exact))) {
      return 0;
    }
  }
  return tt_opt_better_by(j, a->approx_ok, a->approx_violation, entry_approx_value(j, a),
                          b->approx_ok, b->approx_violation, entry_approx_value(j, b));
}

/* The local optimization at one whole cell count from x0 (physical), by
 * the approximate model; the best point found goes into `out`.  Returns 0
 * when no evaluation succeeded. */
static int solve_count(tt_opt_job *j, size_t cells, const double *x0, double step, tt_profile_entry *out) {
  double x[TT_VAR_COUNT];
  memcpy(x, x0, sizeof x);
  if (j->vars.cells_index < j->spec->variable_count) x[j->vars.cells_index] = (double)cells;
  tt_opt_choose_free(j, x, 1);
  tt_opt_stage_reset(j);
  tt_stop stop;
  const size_t budget = 60 * (j->vars.free_count + 2);
  tt_opt_run_stage(j, tt_opt_polish_algorithm(j->spec), budget, x, step, &stop);
  memset(out, 0, sizeof *out);
  out->cells = cells;
  if (!tt_opt_stage_best(j, out->x, &out->approx)) return 0;
  if (j->vars.cells_index < j->spec->variable_count) out->x[j->vars.cells_index] = (double)cells;
  out->approx_ok = 1;
  out->approx_violation = j->best.have_feasible ? tt_design_violation(j->spec, &out->approx)
                                           : j->best.least_violation;
  if (j->best.have_feasible && out->approx_violation > 0) out->approx_violation = 0;
  return 1;
}

/* Solves count `cells` from x0 and keeps the result in *e when it
 * improves on it (or *e is empty).  Returns 1 when it improved a filled
 * entry. */
static int solve_into(tt_opt_job *j, size_t cells, const double *x0, double step, tt_profile_entry *e) {
  tt_profile_entry c;
  if (!solve_count(j, cells, x0, step, &c)) return 0;
  const int was_filled = e->approx_ok;
  if (!was_filled || approx_improves(j, &c, e)) {
    *e = c;
    return was_filled;
  }
  return 0;
}

/* The k-th fixed start (k = 0: the centre of the box; then Halton points
 * in bases 2, 3, 5, ...), physical, cells left to the caller. */
static void fixed_start(const tt_opt_job *j, int k, double *x) {
  static const unsigned primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43};
  memcpy(x, j->vars.base_x, sizeof j->vars.base_x);
  size_t dim = 0;
  for (size_t v = 0; v < j->spec->variable_count; ++v) {
    if (v == j->vars.cells_index || j->vars.upper[v] <= j->vars.lower[v]) continue;
    double u = 0.5;
    if (k > 0) {
      /* the radical inverse of k in the base of this dimension */
      const unsigned base = primes[dim % (sizeof primes / sizeof *primes)];
      double f = 1.0, r = 0.0;
      for (unsigned i = (unsigned)k; i > 0; i /= base) {
        f /= base;
        r += f * (double)(i % base);
      }
      u = r;
    }
    x[v] = j->vars.lower[v] + u * (j->vars.upper[v] - j->vars.lower[v]);
    ++dim;
  }
}

static int profile_reserve(tt_opt_profile *p, size_t count) {
  if (count <= p->capacity) return 1;
  size_t grown = p->capacity ? p->capacity : 64;
  while (grown < count) grown *= 2;
  tt_profile_entry *e = realloc(p->entries, grown * sizeof *e);
  if (e == NULL) return 0;
  memset(e + p->capacity, 0, (grown - p->capacity) * sizeof *e);
  p->entries = e;
  p->capacity = grown;
  return 1;
}

/* Profiles the counts of p->entries[first .. first + n) (their cells set,
 * ascending): anchors from the fixed starts, then sweeps up and down with
 * warm starts until a sweep improves nothing.  Returns the sweeps run. */
static size_t profile_counts(tt_opt_job *j, tt_opt_profile *p, size_t first, size_t n) {
  tt_profile_entry *e = p->entries + first;
  const size_t anchors = n < TT_PROFILE_ANCHORS ? n : TT_PROFILE_ANCHORS;
  for (size_t a = 0; a < anchors && !j->stopped; ++a) {
    const size_t i = anchors > 1 ? (size_t)llround((double)a * (double)(n - 1) / (double)(anchors - 1)) : 0;
    for (int k = 0; k < TT_PROFILE_STARTS && !j->stopped; ++k) {
      double x[TT_VAR_COUNT];
      fixed_start(j, k, x);
      solve_into(j, e[i].cells, x, 0.0, &e[i]);
    }
    j->progress.counts_done += 1;
  }
  size_t sweeps = 0;
  int improved = 1;
  for (int pass = 0; pass < 8 && !j->stopped && (pass < 2 || improved); ++pass) {
    improved = 0;
    ++sweeps;
    if (pass % 2 == 0) {
      for (size_t i = 1; i < n && !j->stopped; ++i) {
        if (!e[i - 1].approx_ok) continue;
        const int was = e[i].approx_ok;
        improved |= solve_into(j, e[i].cells, e[i - 1].x, 0.02, &e[i]);
        if (!was && e[i].approx_ok) j->progress.counts_done += 1;
      }
    } else {
      for (size_t i = n - 1; i-- > 0 && !j->stopped;) {
        if (!e[i + 1].approx_ok) continue;
        const int was = e[i].approx_ok;
        improved |= solve_into(j, e[i].cells, e[i + 1].x, 0.02, &e[i]);
        if (!was && e[i].approx_ok) j->progress.counts_done += 1;
      }
    }
  }
  return sweeps;
}

/* The relaxation of the grid interval [a, b] (cells real within it),
 * warm-started from both ends; its best point by the approximate model. */
static int relax_interval(tt_opt_job *j, const tt_profile_entry *a, const tt_profile_entry *b,
                          tt_profile_entry *out) {
  const size_t k = j->vars.cells_index;
  j->vars.lower[k] = (double)a->cells;
  j->vars.upper[k] = (double)b->cells;
  int have = 0;
  const tt_profile_entry *ends[2] = {a, b};
  for (int s = 0; s < 2 && !j->stopped; ++s) {
    if (!ends[s]->approx_ok) continue;
    tt_opt_choose_free(j, ends[s]->x, 0);
    tt_opt_stage_reset(j);
    double x[TT_VAR_COUNT];
    memcpy(x, ends[s]->x, sizeof x);
    tt_stop stop;
    tt_opt_run_stage(j, TT_ALGORITHM_LN_COBYLA, 60 * (j->vars.free_count + 2), x, 0.02, &stop);
    tt_profile_entry c;
    memset(&c, 0, sizeof c);
    if (!tt_opt_stage_best(j, c.x, &c.approx)) continue;
    c.approx_ok = 1;
    c.approx_violation = j->best.have_feasible ? fmin(0.0, tt_design_violation(j->spec, &c.approx))
                                          : j->best.least_violation;
    if (!have || approx_improves(j, &c, out)) *out = c;
    have = 1;
  }
  tt_opt_reset_bounds(j);
  return have;
}

static int compare_cells(const void *a, const void *b) {
  const tt_profile_entry *x = a, *y = b;
  return x->cells < y->cells ? -1 : x->cells > y->cells;
}

/* The whole profile over [nmin, nmax] (see optimize.h). */
static int build_profile(tt_opt_job *j, size_t nmin, size_t nmax, tt_opt_profile *p) {
  const size_t total = nmax - nmin + 1;
  j->result->profile_total = total;
  j->progress.stage = "profile";
  if (total <= TT_PROFILE_FULL) {
    if (!profile_reserve(p, total)) return 0;
    for (size_t i = 0; i < total; ++i) p->entries[i].cells = nmin + i;
    p->count = total;
    j->progress.counts_total = total;
    j->result->profile_sweeps = profile_counts(j, p, 0, total);
    return 1;
  }
  /* an even grid, then the intervals whose relaxation beats the best count */
  j->result->profile_bracketed = 1;
  const size_t grid = TT_PROFILE_FULL;
  if (!profile_reserve(p, grid)) return 0;
  for (size_t i = 0; i < grid; ++i) {
    p->entries[i].cells = nmin + (size_t)llround((double)i * (double)(total - 1) / (double)(grid - 1));
  }
  p->count = grid;
  j->progress.counts_total = grid;
  j->result->profile_sweeps = profile_counts(j, p, 0, grid);
  size_t best = 0;
  for (size_t i = 1; i < grid; ++i) {
    if (approx_improves(j, &p->entries[i], &p->entries[best])) best = i;
  }
  /* the relaxed optimum of every interval */
  tt_profile_entry *relaxed = calloc(grid - 1, sizeof *relaxed);
  if (relaxed == NULL) return 0;
  for (size_t i = 0; i + 1 < grid && !j->stopped; ++i) {
    relax_interval(j, &p->entries[i], &p->entries[i + 1], &relaxed[i]);
  }
  /* scan the intervals that could hold a better count, best first */
  for (;;) {
    size_t pick = grid;
    for (size_t i = 0; i + 1 < grid; ++i) {
      if (!relaxed[i].approx_ok || p->entries[i + 1].cells - p->entries[i].cells < 2) continue;
      if (!approx_improves(j, &relaxed[i], &p->entries[best])) continue;
      if (pick == grid || approx_improves(j, &relaxed[i], &relaxed[pick])) pick = i;
    }
    if (pick == grid || j->stopped) break;
    relaxed[pick].approx_ok = 0; /* scanned */
    const size_t a = p->entries[pick].cells, b = p->entries[pick + 1].cells;
    const size_t inner = b - a - 1, at = p->count;
    if (!profile_reserve(p, at + inner)) {
      free(relaxed);
      return 0;
    }
    /* the scan of (a, b): warm starts from both ends */
    tt_profile_entry left = p->entries[pick], right = p->entries[pick + 1];
    for (size_t i = 0; i < inner; ++i) {
      memset(&p->entries[at + i], 0, sizeof p->entries[at + i]);
      p->entries[at + i].cells = a + 1 + i;
    }
    p->count = at + inner;
    j->progress.counts_total += inner;
    for (size_t i = 0; i < inner && !j->stopped; ++i) {
      solve_into(j, a + 1 + i, i == 0 ? left.x : p->entries[at + i - 1].x, 0.02,
                 &p->entries[at + i]);
      j->progress.counts_done += 1;
    }
    for (size_t i = inner; i-- > 0 && !j->stopped;) {
      solve_into(j, a + 1 + i, i + 1 == inner ? right.x : p->entries[at + i + 1].x, 0.02,
                 &p->entries[at + i]);
    }
    for (size_t i = at; i < p->count; ++i) {
      if (approx_improves(j, &p->entries[i], &p->entries[best])) best = i;
    }
  }
  free(relaxed);
  qsort(p->entries, p->count, sizeof *p->entries, compare_cells);
  return 1;
}

/* The profile of a sampled goal (see optimize.h): at most TT_SAMPLED_GRID
 * counts on an even grid, profiled as above, then the gaps either side of
 * the best count halved, warm-started from both ends, until the best
 * count's neighbours are the next whole counts. */
static int build_profile_sampled(tt_opt_job *j, size_t nmin, size_t nmax, tt_opt_profile *p) {
  const size_t total = nmax - nmin + 1;
  const size_t grid = total < TT_SAMPLED_GRID ? total : TT_SAMPLED_GRID;
  j->result->profile_total = total;
  j->result->profile_sampled = 1;
  j->progress.stage = "profile";
  if (!profile_reserve(p, grid)) return 0;
  for (size_t i = 0; i < grid; ++i) {
    p->entries[i].cells =
        grid > 1 ? nmin + (size_t)llround((double)i * (double)(total - 1) / (double)(grid - 1))
                 : nmin;
  }
  p->count = grid;
  j->progress.counts_total = grid;
  j->result->profile_sweeps = profile_counts(j, p, 0, grid);
  while (!j->stopped) {
    size_t best = 0;
    for (size_t i = 1; i < p->count; ++i) {
      if (approx_improves(j, &p->entries[i], &p->entries[best])) best = i;
    }
    if (!p->entries[best].approx_ok) break;
    /* the counts halfway to either neighbour, with the ends to start from */
    size_t mids[2], added = 0;
    double from[2][2][TT_VAR_COUNT];
    for (int side = 0; side < 2; ++side) {
      if ((side == 0 && best == 0) || (side == 1 && best + 1 == p->count)) continue;
      const tt_profile_entry *a = &p->entries[best], *b = &p->entries[side ? best + 1 : best - 1];
      const size_t gap = a->cells > b->cells ? a->cells - b->cells : b->cells - a->cells;
      if (gap < 2) continue;
      mids[added] = (a->cells + b->cells) / 2;
      memcpy(from[added][0], a->x, sizeof from[0][0]);
      memcpy(from[added][1], b->approx_ok ? b->x : a->x, sizeof from[0][0]);
      ++added;
    }
    if (added == 0) break;
    if (!profile_reserve(p, p->count + added)) return 0;
    for (size_t k = 0; k < added && !j->stopped; ++k) {
      tt_profile_entry *e = &p->entries[p->count++];
      memset(e, 0, sizeof *e);
      e->cells = mids[k];
      j->progress.counts_total += 1;
      solve_into(j, mids[k], from[k][0], 0.02, e);
      solve_into(j, mids[k], from[k][1], 0.02, e);
      j->progress.counts_done += 1;
    }
    qsort(p->entries, p->count, sizeof *p->entries, compare_cells);
  }
  return 1;
}

/* The exact model's view of the profile points (see optimize.h). */
static void profile_exact(tt_opt_job *j, tt_opt_profile *p) {
  double cost = 0;
  for (size_t i = 0; i < p->count; ++i) cost += (double)p->entries[i].cells;
  size_t *order = NULL;
  size_t chosen = p->count;
  if (cost > TT_PROFILE_EXACT_CELLS) {
    /* only the best TT_PROFILE_EXACT_TOP by the approximate model */
    order = malloc(p->count * sizeof *order);
    if (order == NULL) return;
    for (size_t i = 0; i < p->count; ++i) order[i] = i;
    chosen = p->count < TT_PROFILE_EXACT_TOP ? p->count : TT_PROFILE_EXACT_TOP;
    for (size_t a = 0; a < chosen; ++a) {
      size_t best = a;
      for (size_t b = a + 1; b < p->count; ++b) {
        if (approx_improves(j, &p->entries[order[b]], &p->entries[order[best]])) best = b;
      }
      const size_t t = order[a];
      order[a] = order[best];
      order[best] = t;
    }
  }
  for (size_t k = 0; k < chosen && !j->stopped; ++k) {
    tt_profile_entry *e = &p->entries[order != NULL ? order[k] : k];
    if (!e->approx_ok) continue;
    double g[TT_CON_COUNT];
    e->exact_evaluated = 1;
    e->exact_ok = tt_opt_evaluate(j, tt_design_model(j->spec, TT_ROLE_REFERENCE), e->x, &e->exact, g);
    e->exact_violation = e->exact_ok ? tt_opt_violation(j, g) : 1.0;
    if (tt_opt_stop_requested(j)) j->stopped = 1;
  }
  free(order);
}

int tt_opt_profile_build(tt_opt_job *j, size_t nmin, size_t nmax, tt_opt_profile *p) {
  const int built = j->sampling ? build_profile_sampled(j, nmin, nmax, p)
                                : build_profile(j, nmin, nmax, p);
  if (built) profile_exact(j, p);
  return built;
}

/* The counts to refine: the best entry, then the best other local optima
 * of the profile (an entry no worse than either neighbour). */
size_t tt_opt_pick_candidates(const tt_opt_job *j, const tt_opt_profile *p, size_t *out) {
  size_t n = 0;
  while (n < TT_CANDIDATES) {
    size_t pick = p->count;
    for (size_t i = 0; i < p->count; ++i) {
      const tt_profile_entry *e = &p->entries[i];
      if (!e->approx_ok) continue;
      int taken = 0;
      for (size_t k = 0; k < n; ++k) taken |= out[k] == i;
      if (taken) continue;
      if (n > 0) {
        const int left_better = i > 0 && p->entries[i - 1].approx_ok &&
                                entry_better(j, &p->entries[i - 1], e);
        const int right_better = i + 1 < p->count && p->entries[i + 1].approx_ok &&
                                 entry_better(j, &p->entries[i + 1], e);
        if (left_better || right_better) continue;
      }
      if (pick == p->count || entry_better(j, e, &p->entries[pick])) pick = i;
    }
    if (pick == p->count) break;
    out[n++] = pick;
  }
  return n;
}
