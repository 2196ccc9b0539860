/* lumped.c: the lumped-mass tether (lumped.h, MODEL.md section 13). */
#include "lumped.h"

#include <assert.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "model.h"
#include "schema.h"
#include "system.h"

typedef enum { ROLE_PRIMARY = 0, ROLE_SECONDARY = 1 } element_role;

/* One spring of k per element. */
typedef struct {
  uint32_t upper, lower;  /* node indices; upper is nearer the airborne end */
  uint32_t element;
  double rest_m;          /* unstretched length / k */
  double stiffness_Npm;   /* k / compliance; 0 while inactive or broken */
  double load_N;          /* the tension that ends the element */
  double dashpot_Nspm;    /* the material's: tau K (tau of the element and its connector shares) */
} segment;

/* A cell's primary or secondary, each in series with the connector
 * halves at its ends (MODEL.md section 13). */
typedef struct {
  element_role role;
  size_t first, count;    /* its segments */
  size_t partner;         /* the cell's other element */
  size_t inner;           /* its first inner node (k > 1): k - 1 consecutive nodes */
  int fails;              /* reaching load_N is complete failure (a secondary, a connector) */
} element;

struct tt_lumped {
  tt_lumped_options options;
  size_t cells;
  size_t nodes, segments, elements;
  size_t top, bottom;       /* the airborne and the station node */
  size_t path_segments;     /* the primary path: segments 0 .. path_segments - 1, top down */
  double length_m;          /* L */
  double tether_mass_kg;
  double transit_s;         /* tt_chain_transit_time */
  int material_damping;     /* some segment has a material dashpot */
  double *node_mass_kg;     /* the tether's share of every node */
  double *position_m;       /* just taut, the station node at 0 */
  segment *segs;
  element *elems;
};

void tt_lumped_destroy(tt_lumped *lumped) {
  if (lumped == NULL) return;
  free(lumped->node_mass_kg);
  free(lumped->position_m);
  free(lumped->segs);
  free(lumped->elems);
  free(lumped);
}

/* The compliance of an element's springs: l / EA at its dynamic axial
 * rigidity where one is given. */
static double dynamic_compliance(const tt_element *e) {
  const double ea = e->dynamic_axial_rigidity_N > 0 ? e->dynamic_axial_rigidity_N
                                                    : e->axial_rigidity_N;
  return e->length_m / ea;
}

/* The retardation time of two Kelvin-Voigt springs in series (an element
 * and its connector shares): at low frequency their compliance is
 * c1 (1 - i w tau1) + c2 (1 - i w tau2), a Kelvin-Voigt spring of the
 * compliance-weighted tau (MODEL.md section 13). */
static double series_retardation(double c1, double tau1, double c2, double tau2) {
  const double c = c1 + c2;
  return c > 0 ? (c1 * tau1 + c2 * tau2) / c : 0.0;
}

/* The most nodes a lumped tether may have (memory: about 100 bytes each). */
#define LUMPED_NODES_MAX 50000000.0

/* Builder state: appends an element of k segments between two nodes. */
typedef struct {
  tt_lumped *l;
  size_t next_node, next_segment, next_element;
} builder;

static size_t new_node(builder *b, double position_m) {
  const size_t i = b->next_node++;
  b->l->position_m[i] = position_m;
  b->l->node_mass_kg[i] = 0.0;
  return i;
}

/* An element of `rest` length and `compliance` (its own and its connector
 * shares) and `mass` from node `upper` (at pu) down to node `lower` (at pl;
 * created when lower is SIZE_MAX), with k - 1 inner nodes evenly spaced.
 * Returns the lower node. */
static size_t add_element(builder *b, element_role role, double rest, double compliance,
                          double tau, double mass, double load_N, int fails, size_t upper,
                          double pu, size_t lower, double pl) {
  tt_lumped *l = b->l;
  const size_t k = l->options.segments_per_element;
  element *el = &l->elems[b->next_element];
  el->role = role;
  el->first = b->next_segment;
  el->count = k;
  el->fails = fails;
  el->inner = b->next_node;
  size_t above = upper;
  for (size_t j = 0; j < k; ++j) {
    size_t below;
    if (j + 1 < k) {
      below = new_node(b, pu - (pu - pl) * (double)(j + 1) / (double)k);
    } else {
      below = lower != SIZE_MAX ? lower : new_node(b, pl);
    }
    segment *s = &l->segs[b->next_segment++];
    s->upper = (uint32_t)above;
    s->lower = (uint32_t)below;
    s->element = (uint32_t)b->next_element;
    s->rest_m = rest / (double)k;
    s->stiffness_Npm = (double)k / compliance;
    s->load_N = load_N;
    s->dashpot_Nspm = tau * s->stiffness_Npm;
    l->node_mass_kg[above] += 0.5 * mass / (double)k;
    l->node_mass_kg[below] += 0.5 * mass / (double)k;
    above = below;
  }
  b->next_element += 1;
  return above;
}

tt_status tt_lumped_create(const tt_chain *chain, const tt_strengths *strengths,
                           const tt_lumped_options *options, tt_lumped **out, tt_diag *diag) {
  assert(chain != NULL && options != NULL && out != NULL);
  *out = NULL;
  const size_t n = chain->cells, k = options->segments_per_element;
  const int conn = chain->has_connector;
  if (k < 1 || k > TT_LUMPED_SEGMENTS_MAX) {
    return tt_diag_set(diag, TT_ERR_RANGE, NULL, 0, 0,
                       "lumped.segments_per_element %zu: must be 1 to %d", k,
                       TT_LUMPED_SEGMENTS_MAX);
  }
  if (!(chain->primary.linear_density_kgpm > 0 && chain->secondary.linear_density_kgpm > 0)) {
    return tt_diag_set(diag, TT_ERR_RANGE, NULL, 0, 0,
                       "the lumped model needs the primaries' and secondaries' mass: give "
                       "them a material, or a linear_density > 0");
  }
  const double joints = (double)n + 1.0;
  const double elements = 2.0 * (double)n;
  const double nodes = joints + elements * (double)(k - 1);
  if (nodes > LUMPED_NODES_MAX) {
    return tt_diag_set(diag, TT_ERR_RANGE, NULL, 0, 0,
                       "the lumped tether would have %.3g nodes; at most %.3g (fewer "
                       "lumped.segments_per_element)",
                       nodes, LUMPED_NODES_MAX);
  }
  tt_lumped *l = calloc(1, sizeof *l);
  if (l == NULL) return tt_diag_set(diag, TT_ERR_NOMEM, NULL, 0, 0, "out of memory");
  l->options = *options;
  l->cells = n;
  l->nodes = (size_t)nodes;
  l->elements = (size_t)elements;
  l->segments = l->elements * k;
  l->node_mass_kg = malloc(l->nodes * sizeof *l->node_mass_kg);
  l->position_m = malloc(l->nodes * sizeof *l->position_m);
  l->segs = malloc(l->segments * sizeof *l->segs);
  l->elems = malloc(l->elements * sizeof *l->elems);
  if (!l->node_mass_kg || !l->position_m || !l->segs || !l->elems) {
    tt_lumped_destroy(l);
    return tt_diag_set(diag, TT_ERR_NOMEM, NULL, 0, 0, "out of memory");
  }
  /* the breaking loads in physical cell order */
  double *primary_load = NULL, *secondary_load = NULL;
  if (strengths != NULL) {
    primary_load = malloc(2 * n * sizeof *primary_load);
    if (primary_load == NULL) {
      tt_lumped_destroy(l);
      return tt_diag_set(diag, TT_ERR_NOMEM, NULL, 0, 0, "out of memory");
    }
    secondary_load = primary_load + n;
    for (size_t i = 0; i < n; ++i) {
      primary_load[strengths->cell[i]] = strengths->primary_N[i];
      secondary_load[strengths->cell[i]] = strengths->secondary_N[i];
    }
  }
  l->length_m = tt_chain_length(chain);
  l->tether_mass_kg = tt_chain_mass(chain);
  l->transit_s = tt_chain_transit_time(chain);
  /* Two passes: the primaries first (segments 0 .. path - 1, top down,
   * so that the tensioned start can walk them), then the secondaries
   * between the same joints.  A connector's mass sits at its joint; its
   * compliance and length go half to the cell on either side (all of it
   * to the one cell beside an end connector). */
  builder b = {l, 0, 0, 0};
  size_t *cell_top = malloc(2 * n * sizeof *cell_top);
  if (cell_top == NULL) {
    free(primary_load);
    tt_lumped_destroy(l);
    return tt_diag_set(diag, TT_ERR_NOMEM, NULL, 0, 0, "out of memory");
  }
  size_t *cell_bottom = cell_top + n;
  const tt_element *pe = &chain->primary, *se = &chain->secondary, *ce = &chain->connector;
  const double lc = conn ? ce->length_m : 0.0;
  const double cc = conn ? dynamic_compliance(ce) : 0.0;
  const double tc = conn ? ce->retardation_time_s : 0.0;
  const double mc = conn ? ce->linear_density_kgpm * ce->length_m : 0.0;
  const double pc = conn ? ce->breaking_load_N : (double)INFINITY;
  const double cp = dynamic_compliance(pe), cs = dynamic_compliance(se);
  double y = l->length_m;
  size_t node = new_node(&b, y);
  l->top = node;
  l->node_mass_kg[node] += mc;
  for (size_t i = 0; i < n; ++i) {
    const double share = (i == 0 ? 1.0 : 0.5) + (i + 1 == n ? 1.0 : 0.5);
    const double rest = pe->length_m + share * lc;
    const double load = primary_load ? primary_load[i] : pe->breaking_load_N;
    cell_top[i] = node;
    /* a connector at most as strong as the primary fails first (a tie too) */
    node = add_element(&b, ROLE_PRIMARY, rest, cp + share * cc,
                       series_retardation(cp, pe->retardation_time_s, share * cc, tc),
                       pe->linear_density_kgpm * pe->length_m, pc <= load ? pc : load,
                       pc <= load, node, y, SIZE_MAX, y - rest);
    y -= rest;
    l->node_mass_kg[node] += mc;
    cell_bottom[i] = node;
  }
  l->bottom = node;
  l->position_m[node] = 0.0;
  l->path_segments = b.next_segment;
  for (size_t i = 0; i < n; ++i) {
    const double share = (i == 0 ? 1.0 : 0.5) + (i + 1 == n ? 1.0 : 0.5);
    const double load = secondary_load ? secondary_load[i] : se->breaking_load_N;
    add_element(&b, ROLE_SECONDARY, se->length_m + share * lc, cs + share * cc,
                series_retardation(cs, se->retardation_time_s, share * cc, tc),
                se->linear_density_kgpm * se->length_m, pc < load ? pc : load, 1, cell_top[i],
                l->position_m[cell_top[i]], cell_bottom[i], l->position_m[cell_bottom[i]]);
    l->elems[i].partner = n + i;
    l->elems[n + i].partner = i;
  }
  for (size_t j = 0; j < l->segments; ++j) {
    if (l->segs[j].dashpot_Nspm > 0) l->material_damping = 1;
  }
  free(cell_top);
  free(primary_load);
  *out = l;
  return TT_OK;
}

/* ---- the response ---------------------------------------------------------- */

/* Per-response data: node masses with the end masses, dashpots, state. */
typedef struct {
  const tt_lumped *l;
  size_t nodes, segments;
  double *inv_mass;   /* 0 for a fixed station */
  double *mass;
  double *mass0, *inv_mass0; /* every node with its own mass only */
  double *scratch;
  double *damping0;   /* per segment [N s/m], as built */
  double *damping;    /* the run's: 0 while inactive or broken */
  double *spring_N;   /* per segment, forces()' spring tension (-1: slack) */
  segment *seg;       /* the run's own copy: a broken element's have stiffness 0 */
  double *x, *v, *a, *xn, *vn, *an;
  double force_top, force_bottom; /* steady forces: F1 up, -F2 down (0 for an anchor) */
  double rise_s;      /* the forces rise linearly over it (0: a step) */
  double force_scale; /* the forces' share at the time forces() evaluates: min(1, t / rise_s) */
  /* Implicit dashpots (MODEL.md section 13): the loaded path from the
   * top node down, its nodes and segments, and the solver's rows. */
  int implicit;       /* the dashpots are integrated implicitly */
  int anchored;
  size_t path_count;  /* segments on the path; path_count + 1 nodes */
  size_t *path_node, *path_seg;
  double *path_mass, *path_inv_mass, *path_v; /* by path node: its mass, its reciprocal, the velocity being solved */
  double *path_damping, *path_rest, *path_load; /* by path segment: its dashpot, rest length, load */
  int path_contiguous;        /* path node i is node i (no riding node has left its primary) */
  double path_rate_bound;     /* Gershgorin's bound on M^-1 C with every path dashpot acting, halved */
  double *row_diag, *row_off, *row_rhs, *seg_coef;
  /* the rows factored from both ends towards row_middle (MODEL.md
   * section 13): reciprocal pivots and elimination weights, the upper
   * half's from the top down, the lower half's from the bottom up */
  double *row_pivot, *row_weight;
  double middle_weight;  /* the lower half's weight at row_middle */
  size_t row_middle;
  double *factored_coef; /* the dashpots the rows were factored for */
  double factored_h;     /* and the step (0: not factored) */
  double *block;
  size_t *index_block;
} run_state;

static void run_free(run_state *r) {
  free(r->block);
  free(r->index_block);
}

static tt_status run_alloc(run_state *r, const tt_lumped *l) {
  r->l = l;
  r->nodes = l->nodes;
  r->segments = l->segments;
  r->block = malloc((22 * l->nodes + 5 * l->segments) * sizeof(double));
  r->index_block = malloc((l->nodes + l->segments) * sizeof(size_t));
  if (r->block == NULL || r->index_block == NULL) {
    run_free(r);
    return TT_ERR_NOMEM;
  }
  r->path_node = r->index_block;
  r->path_seg = r->index_block + l->nodes;
  double *p = r->block;
  r->inv_mass = p, p += l->nodes;
  r->mass = p, p += l->nodes;
  r->mass0 = p, p += l->nodes;
  r->inv_mass0 = p, p += l->nodes;
  r->scratch = p, p += l->nodes;
  r->x = p, p += l->nodes;
  r->v = p, p += l->nodes;
  r->a = p, p += l->nodes;
  r->xn = p, p += l->nodes;
  r->vn = p, p += l->nodes;
  r->an = p, p += l->nodes;
  r->path_mass = p, p += l->nodes;
  r->path_v = p, p += l->nodes;
  r->path_inv_mass = p, p += l->nodes;
  r->path_damping = p, p += l->nodes;
  r->path_rest = p, p += l->nodes;
  r->path_load = p, p += l->nodes;
  r->row_diag = p, p += l->nodes;
  r->row_off = p, p += l->nodes;
  r->row_pivot = p, p += l->nodes;
  r->row_rhs = p, p += l->nodes;
  r->damping0 = p, p += l->segments;
  r->damping = p, p += l->segments;
  r->spring_N = p, p += l->segments;
  r->seg_coef = p, p += l->segments;
  r->factored_coef = p, p += l->segments;
  r->row_weight = p;
  return TT_OK;
}

/* The springs' forces at positions x into acc (accelerations), with the
 * steady forces; returns the sums a step needs, and leaves each
 * segment's spring tension in spring_N (-1 where slack) for
 * tension_scan().  Broken segments have stiffness 0; the dashpots act
 * in damp(). */
typedef struct {
  double elastic_J;
  double peak_N;
  int crossing;       /* some segment's tension reaches its load */
} force_sums;

static inline double tension_of(const segment *s, double damping, const double *x,
                                const double *vh) {
  const double e = x[s->upper] - x[s->lower] - s->rest_m;
  if (!(e >= 0)) return 0.0;
  const double t = s->stiffness_Npm * e + damping * (vh[s->upper] - vh[s->lower]);
  return t > 0 ? t : 0.0;
}

static force_sums forces(const run_state *r, const double *x, double *acc) {
  const tt_lumped *l = r->l;
  force_sums f = {0.0, 0.0, 0};
  double *spring = r->spring_N;
  for (size_t i = 0; i < r->nodes; ++i) acc[i] = 0.0;
  acc[l->top] = r->force_scale * r->force_top;
  acc[l->bottom] += r->force_scale * r->force_bottom;
  const segment *seg = r->seg;
  for (size_t j = 0; j < r->segments; ++j) {
    const segment *s = &seg[j];
    const double e = x[s->upper] - x[s->lower] - s->rest_m;
    spring[j] = -1.0;
    if (e >= 0) {
      const double t = s->stiffness_Npm * e;
      spring[j] = t;
      acc[s->upper] -= t;
      acc[s->lower] += t;
      f.elastic_J += 0.5 * t * e;
      if (t > f.peak_N) f.peak_N = t;
      if (t >= s->load_N) f.crossing = 1;
    }
  }
  for (size_t i = 0; i < r->nodes; ++i) acc[i] *= r->inv_mass[i];
  return f;
}

/* The half kick and drift of a step of length h from (x, v, a) into
 * (xn, vn = the half-step velocity). */
static void drift(const run_state *r, double h) {
  const size_t nodes = r->nodes;
  const double *restrict x = r->x, *restrict v = r->v, *restrict a = r->a;
  double *restrict xn = r->xn, *restrict vn = r->vn;
  for (size_t i = 0; i < nodes; ++i) {
    const double vh = v[i] + 0.5 * h * a[i];
    vn[i] = vh;
    xn[i] = x[i] + h * vh;
  }
}

/* The tension of segment j after a drift of theta h, as drift() and
 * forces() compute it. */
static double tension_after(const run_state *r, size_t j, double h) {
  const segment *s = &r->seg[j];
  double xs[2];
  const uint32_t ends[2] = {s->upper, s->lower};
  for (int e = 0; e < 2; ++e) {
    const double vh = r->v[ends[e]] + 0.5 * h * r->a[ends[e]];
    xs[e] = r->x[ends[e]] + h * vh;
  }
  const double ext = xs[0] - xs[1] - s->rest_m;
  if (!(ext >= 0)) return 0.0;
  return s->stiffness_Npm * ext;
}

/* The earliest fraction of the step h at which a segment's tension
 * reaches its load, among those that do at its end; *which is that
 * segment.  Bisection on each (the tension is smooth in the fraction). */
static double locate_crossing(const run_state *r, double h, size_t *which) {
  double best = 1.0;
  *which = SIZE_MAX;
  const segment *seg = r->seg;
  for (size_t j = 0; j < r->segments; ++j) {
    if (!(seg[j].stiffness_Npm > 0)) continue;
    if (!(tension_after(r, j, h) >= seg[j].load_N)) continue;
    double lo = 0.0, hi = 1.0;
    if (tension_after(r, j, lo * h) >= seg[j].load_N) {
      hi = 0.0;
    } else {
      for (int it = 0; it < 60 && hi - lo > 1e-15; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (tension_after(r, j, mid * h) >= seg[j].load_N) hi = mid; else lo = mid;
      }
    }
    if (hi < best || *which == SIZE_MAX) {
      best = hi;
      *which = j;
    }
  }
  return best;
}

/* Elastic energy of an element's segments at positions x. */
static double element_energy(const segment *seg, const element *el, const double *x) {
  double w = 0.0;
  for (size_t j = el->first; j < el->first + el->count; ++j) {
    const double e = x[seg[j].upper] - x[seg[j].lower] - seg[j].rest_m;
    if (e > 0) w += 0.5 * seg[j].stiffness_Npm * e * e;
  }
  return w;
}

/* Tension through the airborne end and the station end. */
static void end_tensions(const run_state *r, const segment *seg, const double *x,
                         const double *v, double *top, double *bottom) {
  const tt_lumped *l = r->l;
  *top = *bottom = 0.0;
  for (size_t j = 0; j < r->segments; ++j) {
    if (seg[j].upper == l->top) *top += tension_of(&seg[j], r->damping[j], x, v);
    if (seg[j].lower == l->bottom) *bottom += tension_of(&seg[j], r->damping[j], x, v);
  }
}

/* The most steps one run may take: TT_LUMPED_STEPS_MAX, and
 * TT_LUMPED_UPDATES_MAX node and segment updates. */
static double step_budget(const tt_lumped *l) {
  const double budget = TT_LUMPED_UPDATES_MAX / (double)(l->nodes + l->segments);
  return budget < TT_LUMPED_STEPS_MAX ? budget : TT_LUMPED_STEPS_MAX;
}

typedef struct {
  double fraction;        /* the step as a fraction of the stability limit */
  double sample_step_s;
  tt_model_sample_fn sample;
  void *user;
  double *segment_peak_N; /* per segment, its largest tension so far (NULL: not kept) */
} run_settings;

typedef struct {
  tt_snap_summary summary;
  double residual;
  size_t steps;
  double step_s;          /* the smallest step used */
  double input_energy_J;
} run_result;

/* Starting state: just taut, or the tensioned equilibrium with its node
 * accelerations; all at rest relative to the station but the airborne
 * node (the frame moves with V0). */
static void initial_state(run_state *r, segment *seg, const tt_snap_setup *setup,
                          double centre_acceleration) {
  const tt_lumped *l = r->l;
  memcpy(r->x, l->position_m, r->nodes * sizeof *r->x);
  if (setup->start == TT_START_TENSIONED) {
    /* the path from the top: tension T_j = F1 - a_c (masses above) */
    double above = r->mass[l->top];
    double *tension = r->xn; /* scratch, one per path segment */
    for (size_t j = 0; j < l->path_segments; ++j) {
      tension[j] = setup->system.airborne_force_N - centre_acceleration * above;
      above += r->mass[seg[j].lower];
    }
    /* positions from the station up */
    r->x[l->bottom] = 0.0;
    for (size_t j = l->path_segments; j-- > 0;) {
      const double t = tension[j] > 0 ? tension[j] : 0.0;
      r->x[seg[j].upper] = r->x[seg[j].lower] + seg[j].rest_m + t / seg[j].stiffness_Npm;
    }
  }
  /* the snap: the airborne node at u0 relative to the station, the
   * tether's nodes at rest or linearly in between (by their place along
   * the just-taut tether; riding nodes too, so a secondary engages with
   * its primary's velocity) */
  const double u0 = setup->snap_velocity_mps;
  const int linear = l->options.initial_velocity == TT_LUMPED_VELOCITY_LINEAR;
  for (size_t i = 0; i < r->nodes; ++i) {
    r->v[i] = linear && l->length_m > 0 ? u0 * l->position_m[i] / l->length_m : 0.0;
  }
  r->v[l->top] = u0;
  if (isinf(setup->system.station_mass_kg)) r->v[l->bottom] = 0.0;
}

/* The stability limit of the step for the masses and springs engaged now:
 * Gershgorin, omega^2 <= 2 sum k / m at every node. */
static double stable_step(const run_state *r) {
  double *ksum = r->scratch;
  for (size_t i = 0; i < r->nodes; ++i) ksum[i] = 0.0;
  for (size_t j = 0; j < r->segments; ++j) {
    ksum[r->seg[j].upper] += r->seg[j].stiffness_Npm;
    ksum[r->seg[j].lower] += r->seg[j].stiffness_Npm;
  }
  double omega2 = 0.0;
  for (size_t i = 0; i < r->nodes; ++i) {
    const double w2 = 2.0 * ksum[i] * r->inv_mass[i];
    if (w2 > omega2) omega2 = w2;
  }
  /* the dashpots are implicit: the springs' limit holds */
  return 2.0 / sqrt(omega2);
}

/* An undamped step of h from (x, v, a): positions and the half-step
 * velocity into (xn, vn), the forces at xn into an. */
static force_sums trial_step(const run_state *r, double h) {
  drift(r, h);
  return forces(r, r->xn, r->an);
}

/* ---- implicit dashpots ------------------------------------------------------ */

/* The damped step's loops, compiled twice on x86-64 with GCC: for AVX2
 * (four doubles a vector) and the baseline, the one the processor runs
 * chosen at load time.  The results are the same bit for bit: the code
 * is ISO C (-std=c11: no contraction into fused multiply-adds) and its
 * sums keep their order.  Not under AddressSanitizer (its runtime and the
 * loader's function resolution do not mix; the CI's sanitizer build has
 * it with UBSan) nor other compilers. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
    !defined(__SANITIZE_ADDRESS__)
#define LUMPED_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define LUMPED_VECTOR_CLONES
#endif

/* The loaded path from the top node down: in every cell the element that
 * carries the load (the primary, or its secondary once it broke); its
 * segments in order and the nodes between them.  Nothing else carries a
 * dashpot: riding nodes and broken fragments are off the path. */
static void build_path(run_state *r) {
  const tt_lumped *l = r->l;
  size_t count = 0;
  r->path_node[0] = l->top;
  for (size_t i = 0; i < l->cells; ++i) {
    const element *pri = &l->elems[i];
    const element *el = r->seg[pri->first].stiffness_Npm > 0 ? pri : &l->elems[pri->partner];
    for (size_t j = el->first; j < el->first + el->count; ++j) {
      r->path_seg[count] = j;
      r->path_node[count + 1] = r->seg[j].lower;
      count += 1;
    }
  }
  r->path_count = count;
  /* the masses and dashpots change only where the path does (a break) */
  for (size_t i = 0; i <= count; ++i) {
    r->path_mass[i] = r->mass[r->path_node[i]];
    r->path_inv_mass[i] = 1.0 / r->path_mass[i];
  }
  r->path_contiguous = 1;
  for (size_t i = 0; i <= count; ++i) r->path_contiguous &= r->path_node[i] == i;
  r->path_rate_bound = 0.0;
  for (size_t p = 0; p < count; ++p) {
    const size_t j = r->path_seg[p];
    r->path_damping[p] = r->damping[j];
    r->path_rest[p] = r->seg[j].rest_m;
    r->path_load[p] = r->seg[j].load_N;
  }
  const size_t free_nodes = r->anchored ? count : count + 1;
  for (size_t i = 0; i < free_nodes; ++i) {
    const double sum = (i > 0 ? r->path_damping[i - 1] : 0.0) + (i < count ? r->path_damping[i] : 0.0);
    const double rate = sum * r->path_inv_mass[i];
    if (rate > r->path_rate_bound) r->path_rate_bound = rate;
  }
  r->factored_h = 0.0; /* the rows are the path's */
}

/* The forces' share at time t: a linear rise over rise_s, then 1. */
static double force_share(const run_state *r, double t) {
  if (!(r->rise_s > 0) || t >= r->rise_s) return 1.0;
  return t > 0 ? t / r->rise_s : 0.0;
}

/* The rows of (M + alpha C) on the path's `n` free nodes (all of them,
 * or all but a fixed station), coef[p] the dashpot between path nodes p
 * and p + 1, factored from both ends towards the middle row (a twisted
 * factorisation: the two halves' eliminations are independent, so a
 * solve runs two recurrences side by side instead of one twice as long).
 * The rows are symmetric and diagonally dominant: no pivoting.  Kept:
 * the reciprocal pivots, the eliminations' weights, and each row's
 * coupling to the row it is substituted from, over its pivot. */
static void factor_rows(run_state *r, size_t n, const double *coef, double alpha) {
  double *d = r->row_diag, *off = r->row_off, *piv = r->row_pivot, *w = r->row_weight;
  const double *m = r->path_mass;
  for (size_t i = 0; i < n; ++i) {
    const double above = i > 0 ? coef[i - 1] : 0.0;
    const double below = i < r->path_count ? coef[i] : 0.0;
    d[i] = m[i] + alpha * (above + below);
    if (i + 1 < n) off[i] = -alpha * coef[i];
  }
  const size_t mid = n / 2;
  r->row_middle = mid;
  /* the upper half, top down to the middle row's forward pivot */
  double pivot = d[0];
  for (size_t i = 1; i <= mid; ++i) {
    w[i] = off[i - 1] / pivot;
    piv[i - 1] = 1.0 / pivot;
    pivot = d[i] - w[i] * off[i - 1];
  }
  const double forward_mid = pivot;
  /* the lower half, bottom up to the middle row */
  double lower = d[n - 1], lower_mid_weight = 0.0;
  for (size_t i = n - 1; i > mid; --i) {
    const double weight = off[i - 1] / lower;
    piv[i] = 1.0 / lower;
    if (i - 1 == mid) {
      lower_mid_weight = weight;
    } else {
      w[i - 1] = weight;
    }
    lower = d[i - 1] - weight * off[i - 1];
  }
  /* the middle row: both eliminations reach it; its pivot counts its
   * own diagonal once */
  const double backward_mid = n - 1 > mid ? lower : d[mid];
  piv[mid] = 1.0 / (forward_mid + backward_mid - d[mid]);
  r->middle_weight = lower_mid_weight;
  /* the substitutions' couplings over the pivot (off keeps them) */
  for (size_t i = 0; i < mid; ++i) off[i] *= piv[i];
  for (size_t i = n - 1; i > mid; --i) off[i - 1] *= piv[i];
}

/* Solves the factored rows for rhs, in place.  Each recurrence carries
 * its last value in a register (through memory, the store's forwarding
 * would be on its critical path), and the substitutions are one
 * multiply-add deep: the elimination leaves each row over its pivot. */
static void solve_rows(const run_state *r, size_t n, double *restrict rhs) {
  const double *restrict coupling = r->row_off, *restrict piv = r->row_pivot,
               *restrict w = r->row_weight;
  const size_t mid = r->row_middle;
  const size_t up = mid, down = n - 1 - mid; /* eliminations on each side */
  const size_t longest = up > down ? up : down;
  /* both eliminations towards the middle, side by side; the lower's
   * last (into the middle row) is middle_weight's */
  double upper = rhs[0], lower = rhs[n - 1];
  if (up > 0) rhs[0] = upper * piv[0];
  if (down > 0) rhs[n - 1] = lower * piv[n - 1];
  for (size_t j = 1; j < longest + 1; ++j) {
    if (j < up) {
      upper = rhs[j] - w[j] * upper;
      rhs[j] = upper * piv[j];
    } else if (j == up) {
      rhs[j] = upper = rhs[j] - w[j] * upper; /* the middle row: not scaled yet */
    }
    if (j < down) {
      lower = rhs[n - 1 - j] - w[n - 1 - j] * lower;
      rhs[n - 1 - j] = lower * piv[n - 1 - j];
    }
  }
  double centre = rhs[mid];
  if (down > 0) centre -= r->middle_weight * lower;
  rhs[mid] = centre *= piv[mid];
  /* and the substitutions outward from it */
  upper = lower = centre;
  for (size_t j = 1; j < longest + 1; ++j) {
    if (j <= up) rhs[mid - j] = upper = rhs[mid - j] - coupling[mid - j] * upper;
    if (j <= down) rhs[mid + j] = lower = rhs[mid + j] - coupling[mid + j - 1] * lower;
  }
}

/* Alexander's two-stage SDIRK: second order and L-stable, so that a
 * dashpot whose own time scale is far below the step (a light tether)
 * damps its mode away instead of ringing. */
#define SDIRK_GAMMA 0.29289321881345248 /* 1 - 1/sqrt(2) */

/* damp() where the path's nodes are nodes 0 .. path_count in order and
 * the flow is not stiff at this step even with every path dashpot
 * acting: the explicit midpoint rule as damp() gives it, on the arrays
 * themselves, in passes the compiler can vectorise. */
LUMPED_VECTOR_CLONES
static double damp_in_order(run_state *r, double *restrict x, double *restrict v, double h) {
  const size_t segs = r->path_count;
  const size_t n = r->anchored ? segs : segs + 1; /* the free path nodes */
  const double *restrict im = r->path_inv_mass, *restrict c0 = r->path_damping;
  const double *restrict rest = r->path_rest;
  double *restrict coef = r->seg_coef, *restrict g = r->row_diag, *restrict u = r->row_rhs;
  const double half = 0.5 * h;
  if (segs == 0) return 0.0;
  /* each segment's dashpot at the middle of the step (0 while slack) and
   * its tension */
  for (size_t p = 0; p < segs; ++p) {
    const double rate = v[p] - v[p + 1];
    const double e = x[p] - x[p + 1] - rest[p] - half * rate;
    coef[p] = e >= 0 ? c0[p] : 0.0;
    g[p] = coef[p] * rate;
  }
  /* u = v - h/2 M^-1 C v */
  u[0] = v[0] - half * g[0] * im[0];
  for (size_t i = 1; i < segs; ++i) u[i] = v[i] + half * (g[i - 1] - g[i]) * im[i];
  u[segs] = r->anchored ? v[segs] : v[segs] + half * g[segs - 1] * im[segs];
  /* g = the tensions at u; v+ = v - h M^-1 C u, x with it; u then holds
   * v + v+ */
  for (size_t p = 0; p < segs; ++p) g[p] = coef[p] * (u[p] - u[p + 1]);
  for (size_t i = 0; i < n; ++i) {
    const double w = v[i] + h * ((i > 0 ? g[i - 1] : 0.0) - (i < segs ? g[i] : 0.0)) * im[i];
    x[i] += half * (w - v[i]);
    u[i] = w + v[i];
    v[i] = w;
  }
  if (r->anchored) u[segs] = 2.0 * v[segs];
  double even = 0.0, odd = 0.0;
  for (size_t p = 0; p < segs; ++p) {
    const double dw = g[p] * (u[p] - u[p + 1]);
    if (p & 1) odd += dw; else even += dw;
  }
  return 0.5 * h * (even + odd);
}

/* The dashpots' flow over h at positions x (which it does not change):
 * M v' = -C v along the path, each taut segment's dashpot C e' (MODEL.md
 * section 13: while taut the law holds as it is, a segment shortening
 * faster than it recovers pushes back).  Where the flow is not stiff at
 * this step (h times Gershgorin's bound on the rates of M^-1 C, halved,
 * at most 1: every mode's factor 1 - z + z^2/2 lies in [1/2, 1]) the
 * explicit midpoint rule, two passes down the path; otherwise the
 * L-stable SDIRK on the factored rows.  x holds the step's end
 * positions as the velocities v before the flow give them (the flow
 * acts at the middle of the step, x - h/2 v); updates v on the path and
 * x with it (x + h/2 times the change); returns the kinetic energy it
 * removed (the dashpots' work). */
static double damp(run_state *r, double *restrict x, double *restrict v, double h) {
  if (r->path_contiguous && h * r->path_rate_bound <= 1.0) return damp_in_order(r, x, v, h);
  const size_t segs = r->path_count;
  const size_t n = r->anchored ? segs : segs + 1; /* the free path nodes */
  const size_t *restrict node = r->path_node;
  const double *restrict m = r->path_mass, *restrict im = r->path_inv_mass;
  const double *restrict c0 = r->path_damping, *restrict rest = r->path_rest;
  double *restrict coef = r->seg_coef, *restrict pv = r->path_v, *restrict u = r->row_rhs;
  const double half = 0.5 * h;
  /* one pass down the path: each segment's dashpot (0 while slack), the
   * velocities in path order, the rate bound, and the midpoint's
   * velocities u = v - h/2 M^-1 C v, a node behind */
  double x_above = x[node[0]], v_above = v[node[0]], f_above = 0.0;
  double rate = 0.0, c_above = 0.0;
  pv[0] = v_above;
  for (size_t p = 0; p < segs; ++p) {
    /* segment p joins path nodes p (above) and p + 1 */
    const size_t below = node[p + 1];
    const double x_below = x[below], v_below = v[below];
    const double e = x_above - x_below - rest[p] - half * (v_above - v_below); /* at the middle */
    const double c = e >= 0 ? c0[p] : 0.0;
    coef[p] = c;
    pv[p + 1] = v_below;
    const double f = c * (v_above - v_below); /* the dashpot's tension */
    const double sum = c_above + c;
    const double node_rate = sum * im[p];
    rate = node_rate > rate ? node_rate : rate;
    u[p] = v_above + half * (f_above - f) * im[p];
    f_above = f;
    c_above = c;
    x_above = x_below;
    v_above = v_below;
  }
  if (!r->anchored) {
    rate = c_above * im[segs] > rate ? c_above * im[segs] : rate;
    u[segs] = v_above + half * f_above * im[segs];
  } else {
    u[segs] = v_above; /* a fixed station */
  }
  if (h * rate <= 1.0) {
    /* v+ = v - h M^-1 C u; the kinetic energy it removes is exactly
     * h sum g_p (mean of the segment's extension rate before and after),
     * g_p = c_p (u_p - u_p+1) (from M (v+ - v) = -h C u), summed a
     * segment behind */
    double g_above = 0.0, sum_above = 0.0, even = 0.0, odd = 0.0;
    for (size_t p = 0; p < segs; ++p) {
      const double g = coef[p] * (u[p] - u[p + 1]);
      const double w = pv[p] + h * (g_above - g) * im[p];
      v[node[p]] = w;
      x[node[p]] += half * (w - pv[p]);
      const double sum = w + pv[p];
      const double dw = g_above * (sum_above - sum);
      if (p & 1) odd += dw; else even += dw;
      g_above = g;
      sum_above = sum;
    }
    double w = pv[segs]; /* a fixed station stays */
    if (!r->anchored) {
      w += h * g_above * im[segs];
      v[node[segs]] = w;
      x[node[segs]] += half * (w - pv[segs]);
    }
    even += g_above * (sum_above - (w + pv[segs]));
    return 0.5 * h * (even + odd);
  }
  /* SDIRK: the rows change only with the step, the masses (at a break,
   * which clears factored_h) and the dashpots that act */
  const double gh = SDIRK_GAMMA * h;
  if (!(r->factored_h == h) || memcmp(coef, r->factored_coef, segs * sizeof *coef) != 0) {
    factor_rows(r, n, coef, gh);
    memcpy(r->factored_coef, coef, segs * sizeof *coef);
    r->factored_h = h;
  }
  const double fixed = pv[segs]; /* a fixed station's velocity (its row is not solved) */
  double *y = u, before = 0.0, after = 0.0;
  for (size_t i = 0; i < n; ++i) before += m[i] * pv[i] * pv[i];
  /* stage 1: (M + g h C) Y1 = M v */
  for (size_t i = 0; i < n; ++i) y[i] = m[i] * pv[i];
  if (r->anchored && segs > 0) y[n - 1] += gh * coef[segs - 1] * fixed;
  solve_rows(r, n, y);
  /* stage 2: (M + g h C) Y2 = M (v + (1 - g) h K1), K1 = (Y1 - v) / (g h) */
  for (size_t i = 0; i < n; ++i) {
    const double k1 = (y[i] - pv[i]) / gh;
    y[i] = m[i] * (pv[i] + (1.0 - SDIRK_GAMMA) * h * k1);
  }
  if (r->anchored && segs > 0) y[n - 1] += gh * coef[segs - 1] * fixed;
  solve_rows(r, n, y);
  for (size_t i = 0; i < n; ++i) {
    after += m[i] * y[i] * y[i];
    v[node[i]] = y[i];
    x[node[i]] += half * (y[i] - pv[i]);
  }
  return 0.5 * (before - after);
}

/* The largest tension, spring and dashpot, at the positions forces()
 * last saw (its spring_N) and velocities v, and whether some segment's
 * reaches its load: the path's segments, the only ones that carry load.
 * Each as tension_of() gives it. */
/* A path segment's tension from its spring's (spring_N: -1 while slack),
 * its dashpot c and its extension rate: tension_of() on forces()' sums. */
static inline double path_tension(double spring, double c, double rate) {
  const double t = spring >= 0 ? spring + c * rate : 0.0;
  return t > 0 ? t : 0.0;
}

static void tension_scan(const run_state *r, const double *restrict v, double *peak,
                         int *crossing) {
  const size_t *restrict node = r->path_node, *restrict segment_of = r->path_seg;
  const double *restrict spring = r->spring_N, *restrict c = r->path_damping,
               *restrict load = r->path_load;
  double top = 0.0;
  int any = 0;
  double above = v[node[0]];
  for (size_t p = 0; p < r->path_count; ++p) {
    const double below = v[node[p + 1]];
    const double t = path_tension(spring[segment_of[p]], c[p], above - below);
    top = t > top ? t : top;
    any |= t >= load[p];
    above = below;
  }
  *peak = top;
  *crossing = any;
}

/* A step of h from (x, v, a) with implicit dashpots, into (xn, vn, an):
 * half kick, half drift, the dashpots' flow over h, half drift, the
 * forces at the end, half kick (a symmetric composition: second order).
 * *dissipated_J receives the dashpots' work. */
LUMPED_VECTOR_CLONES
static force_sums implicit_step(run_state *r, double t, double h, double *dissipated_J,
                                double *kinetic_J) {
  const size_t nodes = r->nodes;
  const double *restrict x = r->x, *restrict v = r->v, *restrict a = r->a;
  double *restrict xn = r->xn, *restrict vn = r->vn;
  for (size_t i = 0; i < nodes; ++i) {
    vn[i] = v[i] + 0.5 * h * a[i];
    xn[i] = x[i] + h * vn[i];
  }
  *dissipated_J = damp(r, xn, vn, h);
  r->force_scale = force_share(r, t + h);
  force_sums f = forces(r, xn, r->an);
  const double *restrict mass = r->mass, *restrict an = r->an; /* written by forces() */
  double even = 0.0, odd = 0.0; /* two sums: half the chain of adds */
  size_t from = 0;
  if (r->path_contiguous) {
    /* the path's nodes first, each path segment's tension as soon as
     * both its ends have their velocity (tension_scan() in the loop) */
    const double *restrict spring = r->spring_N, *restrict c = r->path_damping,
                 *restrict load = r->path_load;
    const size_t *restrict segment_of = r->path_seg;
    double top = 0.0;
    int any = 0;
    vn[0] += 0.5 * h * an[0];
    even += mass[0] * vn[0] * vn[0];
    for (size_t i = 1; i <= r->path_count; ++i) {
      vn[i] += 0.5 * h * an[i];
      const double ke = mass[i] * vn[i] * vn[i];
      if (i & 1) odd += ke; else even += ke;
      const double tension = path_tension(spring[segment_of[i - 1]], c[i - 1], vn[i - 1] - vn[i]);
      top = tension > top ? tension : top;
      any |= tension >= load[i - 1];
    }
    f.peak_N = top;
    f.crossing = any;
    from = r->path_count + 1;
  }
  for (size_t i = from; i < nodes; ++i) {
    vn[i] += 0.5 * h * an[i];
    const double ke = mass[i] * vn[i] * vn[i];
    if (i & 1) odd += ke; else even += ke;
  }
  *kinetic_J = 0.5 * (even + odd);
  if (!r->path_contiguous) tension_scan(r, vn, &f.peak_N, &f.crossing);
  return f;
}

/* The earliest fraction of the implicit step h at which a segment's
 * tension reaches its load, among those whose tension at the step's end
 * (xn, vn) does; *which is that segment.  Each tension is modelled along
 * the step as its spring on the drift's quadratic positions plus its
 * dashpot on the relative velocity interpolated from the step's ends,
 * corrected linearly to the end's tension, and bisected. */
static double locate_crossing_implicit(const run_state *r, double h, size_t *which) {
  double best = 1.0;
  *which = SIZE_MAX;
  for (size_t j = 0; j < r->segments; ++j) {
    const segment *s = &r->seg[j];
    if (!(s->stiffness_Npm > 0)) continue;
    const double end = tension_of(s, r->damping[j], r->xn, r->vn);
    if (!(end >= s->load_N)) continue;
    const uint32_t u = s->upper, w = s->lower;
    const double c = r->damping[j];
    const double dv0 = r->v[u] - r->v[w], dv1 = r->vn[u] - r->vn[w];
    /* the model's tension at fraction th, before the correction */
    double model_end;
    {
      const double e = (r->x[u] + h * r->v[u] + 0.5 * h * h * r->a[u]) -
                       (r->x[w] + h * r->v[w] + 0.5 * h * h * r->a[w]) - s->rest_m;
      model_end = e >= 0 ? s->stiffness_Npm * e + c * dv1 : 0.0;
    }
    const double correction = end - (model_end > 0 ? model_end : 0.0);
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 60 && hi - lo > 1e-15; ++it) {
      const double th = 0.5 * (lo + hi), g = th * h;
      const double e = (r->x[u] + g * r->v[u] + 0.5 * g * g * r->a[u]) -
                       (r->x[w] + g * r->v[w] + 0.5 * g * g * r->a[w]) - s->rest_m;
      double t = e >= 0 ? s->stiffness_Npm * e + c * ((1 - th) * dv0 + th * dv1) : 0.0;
      if (t < 0) t = 0;
      t += th * correction;
      if (t >= s->load_N) hi = th; else lo = th;
    }
    if (hi < best || *which == SIZE_MAX) {
      best = hi;
      *which = j;
    }
  }
  return best;
}

/* A run's start: the secondaries take no load until their primary breaks
 * (under the tailoring condition they are slack until then); their inner
 * nodes ride with the primary's (one node, both masses) and are parked. */
static void reset_run(run_state *r, segment *seg) {
  const tt_lumped *l = r->l;
  memcpy(seg, l->segs, l->segments * sizeof *seg);
  memcpy(r->mass, r->mass0, r->nodes * sizeof *r->mass);
  memcpy(r->inv_mass, r->inv_mass0, r->nodes * sizeof *r->inv_mass);
  const size_t k = l->options.segments_per_element;
  for (size_t j = 0; j < l->segments; ++j) {
    const int inactive = l->elems[seg[j].element].role == ROLE_SECONDARY;
    if (inactive) seg[j].stiffness_Npm = 0.0;
    r->damping[j] = inactive ? 0.0 : r->damping0[j];
  }
  for (size_t e = l->cells; e < l->elements && k > 1; ++e) {
    const element *sec = &l->elems[e], *pri = &l->elems[sec->partner];
    for (size_t j = 0; j + 1 < k; ++j) {
      const size_t q = sec->inner + j, p = pri->inner + j;
      seg[sec->first + j].lower = (uint32_t)p;
      seg[sec->first + j + 1].upper = (uint32_t)p;
      r->mass[p] += r->mass[q];
      r->mass[q] = 0.0;
      r->inv_mass[q] = 0.0;
      r->inv_mass[p] = 1.0 / r->mass[p];
    }
  }
}

/* Raises every engaged segment's largest tension to its tension now
 * (the tension samples and events report: spring and dashpot). */
static void keep_peaks(const run_state *r, double *peak) {
  for (size_t j = 0; j < r->segments; ++j) {
    if (!(r->seg[j].stiffness_Npm > 0)) continue;
    const double t = tension_of(&r->seg[j], r->damping[j], r->x, r->v);
    if (t > peak[j]) peak[j] = t;
  }
}

/* What one run carries from step to step. */
typedef struct {
  const run_settings *settings;
  tt_snap_summary *summary;
  double station_velocity_mps; /* V0: the frame the nodes move in */
  double t;
  double h_full, h_min;        /* the step, and the smallest one used */
  double dissipated;
  force_sums f;
} run_loop;

/* Hands the state at `time` to the run's sample function (with `kind`,
 * -1 or an event, and at a break the breaking element's tension
 * `element_force`, NAN otherwise); returns 0 when it stopped the run. */
static int emit(const run_state *r, const run_loop *lp, int kind, double time,
                double element_force) {
  if (lp->settings->sample == NULL) return 1;
  const tt_lumped *l = r->l;
  const double V0 = lp->station_velocity_mps;
  tt_model_sample sm;
  sm.time_s = time;
  sm.airborne_position_m = r->x[l->top] + V0 * sm.time_s;
  sm.station_position_m = r->x[l->bottom] + V0 * sm.time_s;
  sm.airborne_velocity_mps = r->v[l->top] + V0;
  sm.station_velocity_mps = r->v[l->bottom] + V0;
  sm.relative_velocity_mps = r->v[l->top] - r->v[l->bottom];
  sm.elongation_m = r->x[l->top] - r->x[l->bottom] - l->length_m;
  end_tensions(r, r->seg, r->x, r->v, &sm.force_N, &sm.force_station_N);
  sm.stage = lp->summary->broken_primaries;
  sm.row = 1;
  sm.event = kind;
  sm.has_element_force = isfinite(element_force);
  sm.element_force_N = sm.has_element_force ? element_force : 0.0;
  return lp->settings->sample(lp->settings->user, &sm);
}

/* The elements whose tension reached their load at the end of the step,
 * from `event_segment` on (a cascade at the same instant): each removed,
 * a primary's secondary engaged, a secondary or connector complete
 * failure (*failed).  Returns TT_OK or TT_ERR_IO. */
static tt_status apply_breaks(run_state *r, run_loop *lp, size_t event_segment, int *broke,
                              int *failed) {
  const tt_lumped *l = r->l;
  segment *seg = r->seg;
  tt_snap_summary *s = lp->summary;
  while (event_segment != SIZE_MAX) {
    /* it broke because its tension reached its load */
    if (seg[event_segment].load_N > s->peak_force_N) s->peak_force_N = seg[event_segment].load_N;
    const element *el = &l->elems[seg[event_segment].element];
    /* the event row: the state at the instant, before the element goes
     * (the stage it ends, the force it reached) */
    if (!emit(r, lp, el->fails ? TT_EVENT_FAILURE : TT_EVENT_BREAK, lp->t,
              seg[event_segment].load_N)) {
      return TT_ERR_IO;
    }
    lp->dissipated += element_energy(seg, el, r->x);
    for (size_t j = el->first; j < el->first + el->count; ++j) {
      seg[j].stiffness_Npm = 0.0;
      seg[j].load_N = INFINITY;
      r->damping[j] = 0.0;
    }
    s->phases += 1;
    if (el->fails) {
      *failed = 1;
      return TT_OK;
    }
    /* its secondary takes over: its inner nodes leave the primary's
     * with their own mass at the shared position and velocity
     * (momentum and kinetic energy unchanged) */
    const element *partner = &l->elems[el->partner];
    for (size_t j = partner->first; j < partner->first + partner->count; ++j) {
      seg[j] = l->segs[j];
      r->damping[j] = r->damping0[j];
    }
    for (size_t j = 0; j + 1 < partner->count; ++j) {
      const size_t q = partner->inner + j, p = el->inner + j;
      r->x[q] = r->x[p];
      r->v[q] = r->v[p];
      r->mass[q] = r->mass0[q];
      r->inv_mass[q] = r->inv_mass0[q];
      r->mass[p] -= r->mass0[q];
      r->inv_mass[p] = 1.0 / r->mass[p];
    }
    /* the engaged secondary changes the stable step */
    lp->h_full = lp->settings->fraction * stable_step(r);
    if (lp->h_full < lp->h_min) lp->h_min = lp->h_full;
    s->broken_primaries += 1;
    *broke = 1;
    /* the accelerations without it, and a cascade at the same instant */
    lp->f = forces(r, r->x, r->a);
    if (r->implicit) {
      build_path(r);
      tension_scan(r, r->v, &lp->f.peak_N, &lp->f.crossing);
    }
    event_segment = SIZE_MAX;
    if (lp->f.crossing) {
      for (size_t j = 0; j < r->segments; ++j) {
        if (seg[j].stiffness_Npm > 0 &&
            tension_of(&seg[j], r->damping[j], r->x, r->v) >= seg[j].load_N) {
          event_segment = j;
          break;
        }
      }
    }
  }
  return TT_OK;
}

/* The end of a step of h: the clock, the peak, and the new state swapped
 * in; returns h. */
static double finish_step(run_state *r, run_loop *lp, double h, double kin, double *kinetic) {
  lp->t += h;
  if (lp->f.peak_N > lp->summary->peak_force_N) lp->summary->peak_force_N = lp->f.peak_N;
  double *tmp;
  tmp = r->x, r->x = r->xn, r->xn = tmp;
  tmp = r->v, r->v = r->vn, r->vn = tmp;
  tmp = r->a, r->a = r->an, r->an = tmp;
  *kinetic = kin;
  return h;
}

/* One velocity Verlet step, shortened to the instant a segment's tension
 * reaches its load (*event_segment, else SIZE_MAX), with the dashpots'
 * work; the new state swapped in.  Returns the step taken; *kinetic the
 * kinetic energy after it. */
static double verlet_step(run_state *r, run_loop *lp, size_t *event_segment,
                          double *kinetic) {
  double h = lp->h_full;
  *event_segment = SIZE_MAX;
  if (r->implicit) {
    double work, kin;
    lp->f = implicit_step(r, lp->t, h, &work, &kin);
    if (lp->f.crossing) {
      const double theta = locate_crossing_implicit(r, h, event_segment);
      h = theta * h;
      lp->f = implicit_step(r, lp->t, h, &work, &kin);
    }
    lp->dissipated += work;
    return finish_step(r, lp, h, kin, kinetic);
  }
  r->force_scale = force_share(r, lp->t + h);
  lp->f = trial_step(r, h);
  if (lp->f.crossing) {
    const double theta = locate_crossing(r, h, event_segment);
    h = theta * h;
    r->force_scale = force_share(r, lp->t + h);
    lp->f = trial_step(r, h);
  }
  /* the closing half kick, and the kinetic energy with it (a break's
   * split of riding nodes keeps it) */
  const size_t nodes = r->nodes;
  const double *restrict mass = r->mass, *restrict an = r->an;
  double *restrict vn = r->vn;
  double even = 0.0, odd = 0.0; /* two sums: half the chain of adds */
  for (size_t i = 0; i < nodes; ++i) {
    vn[i] += 0.5 * h * an[i];
    const double ke = mass[i] * vn[i] * vn[i];
    if (i & 1) odd += ke; else even += ke;
  }
  return finish_step(r, lp, h, 0.5 * (even + odd), kinetic);
}

static tt_status run_once(run_state *r, segment *seg, const tt_snap_setup *setup,
                          const run_settings *settings, run_result *res) {
  const tt_lumped *l = r->l;
  r->seg = seg;
  const tt_system *sys = &setup->system;
  const int anchored = isinf(sys->station_mass_kg);
  const double total_mass = sys->airborne_mass_kg + sys->station_mass_kg + l->tether_mass_kg;
  const double centre_acceleration =
      anchored ? 0.0 : (sys->airborne_force_N - sys->station_force_N) / total_mass;
  reset_run(r, seg);
  initial_state(r, seg, setup, centre_acceleration);
  tt_snap_summary *s = &res->summary;
  memset(s, 0, sizeof *s);
  run_loop lp;
  memset(&lp, 0, sizeof lp);
  lp.settings = settings;
  lp.summary = s;
  lp.station_velocity_mps = sys->station_velocity_mps;
  lp.h_full = settings->fraction * stable_step(r);
  lp.h_min = lp.h_full;
  r->force_scale = force_share(r, 0.0);
  if (r->implicit) build_path(r);
  lp.f = forces(r, r->x, r->a);
  if (r->implicit) tension_scan(r, r->v, &lp.f.peak_N, &lp.f.crossing);
  const double x_top0 = r->x[l->top], x_bottom0 = r->x[l->bottom];
  double x_top_before = x_top0, x_bottom_before = x_bottom0;
  double share_before = r->force_scale, ramp_work = 0.0;
  double kinetic = 0.0;
  for (size_t i = 0; i < r->nodes; ++i) kinetic += 0.5 * r->mass[i] * r->v[i] * r->v[i];
  const double input = kinetic + lp.f.elastic_J;
  double scale = input, residual = 0.0;
  s->outcome = TT_OUTCOME_ARRESTED;
  s->peak_force_N = lp.f.peak_N;
  s->max_elongation_m = r->x[l->top] - r->x[l->bottom] - l->length_m;
  s->phases = 1;
  const double watch = 2.0 * l->transit_s;
  double prev_rate = setup->snap_velocity_mps;
  int watching = !(prev_rate > 0);
  double watch_end = watching ? watch : 0.0;
  /* the step budget: at most TT_LUMPED_UPDATES_MAX segment or node
   * updates (about ten seconds) and TT_LUMPED_STEPS_MAX steps */
  const double budget = step_budget(l);
  size_t steps = 0;
  if (!emit(r, &lp, -1, 0.0, (double)NAN)) return TT_ERR_IO;
  if (settings->segment_peak_N != NULL) {
    for (size_t j = 0; j < r->segments; ++j) settings->segment_peak_N[j] = 0.0;
    keep_peaks(r, settings->segment_peak_N);
  }
  double next_sample = settings->sample_step_s;
  for (;;) {
    if ((double)steps > budget) return TT_ERR_BUDGET;
    steps += 1;
    size_t event_segment;
    double kin;
    const double h = verlet_step(r, &lp, &event_segment, &kin);
    /* before a break removes its element: it reached its load */
    if (settings->segment_peak_N != NULL) keep_peaks(r, settings->segment_peak_N);
    int broke = 0, failed = 0;
    if (apply_breaks(r, &lp, event_segment, &broke, &failed) != TT_OK) return TT_ERR_IO;
    const double t = lp.t;
    const double d = r->x[l->top] - r->x[l->bottom] - l->length_m;
    const double rate = r->v[l->top] - r->v[l->bottom];
    if (d > s->max_elongation_m) s->max_elongation_m = d;
    /* the energy balance */
    const double elastic = failed ? 0.0 : lp.f.elastic_J;
    if (kin + elastic > scale) scale = kin + elastic;
    if (!failed) {
      double work;
      if (r->rise_s > 0) {
        /* rising forces: their work by the trapezoid rule, step by step */
        const double share = force_share(r, t);
        ramp_work += 0.5 * (share_before + share) *
                     (sys->airborne_force_N * (r->x[l->top] - x_top_before) -
                      (anchored ? 0.0 : sys->station_force_N * (r->x[l->bottom] - x_bottom_before)));
        share_before = share;
        x_top_before = r->x[l->top];
        x_bottom_before = r->x[l->bottom];
        work = ramp_work;
      } else {
        work = sys->airborne_force_N * (r->x[l->top] - x_top0) -
               (anchored ? 0.0 : sys->station_force_N * (r->x[l->bottom] - x_bottom0));
      }
      const double err = fabs(kin + elastic + lp.dissipated - work - input);
      if (scale > 0 && err / scale > residual) residual = err / scale;
      if (!isfinite(err)) return TT_ERR_NONFINITE;
    }
    if (failed) {
      s->outcome = TT_OUTCOME_FAILED;
      s->release_velocity_mps = rate;
      s->end_time_s = t;
      s->max_elongation_m = d > s->max_elongation_m ? d : s->max_elongation_m;
      break;
    }
    if (broke && watching) {
      /* a break after the arrest: the response goes on */
      watching = 0;
      if (!(rate > 0)) {
        watching = 1;
        s->end_time_s = t;
        watch_end = t + watch;
      }
    }
    if (prev_rate > 0 && !(rate > 0)) {
      /* d' crosses 0: interpolate the top of d within the step */
      const double frac = prev_rate / (prev_rate - rate);
      const double top = d - rate * h * (1.0 - frac) * 0.5 + 0.0;
      s->end_time_s = t - h * (1.0 - frac);
      if (top > s->max_elongation_m) s->max_elongation_m = top;
      watching = 1;
      watch_end = s->end_time_s + watch;
      if (!emit(r, &lp, TT_EVENT_ARREST, s->end_time_s, (double)NAN)) return TT_ERR_IO;
    }
    prev_rate = rate;
    if (settings->sample && t >= next_sample) {
      if (!emit(r, &lp, -1, t, (double)NAN)) return TT_ERR_IO;
      while (next_sample <= t) next_sample += settings->sample_step_s;
    }
    if (watching && t >= watch_end) break;
  }
  s->dissipated_energy_J = lp.dissipated;
  res->residual = residual;
  res->steps = steps;
  res->step_s = lp.h_min;
  res->input_energy_J = input;
  return tt_snap_summary_check(s);
}

/* Node masses, dashpots and the stable step for `setup`'s masses. */
static void prepare_run(run_state *r, const tt_snap_setup *setup) {
  const tt_lumped *l = r->l;
  const tt_system *sys = &setup->system;
  const int anchored = isinf(sys->station_mass_kg);
  /* every node with its own mass: the smallest it has in a run, so the
   * step below is stable whichever secondaries are engaged */
  double *mass = r->mass0, *inv_mass = r->inv_mass0;
  for (size_t i = 0; i < r->nodes; ++i) mass[i] = l->node_mass_kg[i];
  mass[l->top] += sys->airborne_mass_kg;
  if (!anchored) mass[l->bottom] += sys->station_mass_kg;
  for (size_t i = 0; i < r->nodes; ++i) inv_mass[i] = 1.0 / mass[i];
  if (anchored) inv_mass[l->bottom] = 0.0;
  r->force_top = sys->airborne_force_N;
  r->force_bottom = anchored ? 0.0 : -sys->station_force_N;
  r->anchored = anchored;
  /* a tensioned start is the equilibrium of the whole forces: no rise */
  r->rise_s = setup->start == TT_START_SLACK ? sys->force_rise_time_s : 0.0;
  r->force_scale = 1.0;
  const double zeta = l->options.damping_ratio;
  r->implicit = l->material_damping || zeta > 0;
  for (size_t j = 0; j < r->segments; ++j) {
    const segment *s = &l->segs[j];
    /* c = 2 zeta sqrt(k mu) of the segment's two end masses */
    const double mu = 1.0 / (inv_mass[s->upper] + inv_mass[s->lower]);
    r->damping0[j] = s->dashpot_Nspm + 2.0 * zeta * sqrt(s->stiffness_Npm * mu);
  }
}

/* The step is refined at most this many times: each by the factor that
 * Verlet's h^2 error asks for (0.8 sqrt(tolerance / residual): below 0.8,
 * as the residual is above the tolerance), at least 1/1000. */
#define LUMPED_REFINEMENTS_MAX 16
#define LUMPED_FIRST_FRACTION 0.9
#define LUMPED_ROUNDING_RESIDUAL 1e-8

/* The event check halves the step at most this many times. */
#define LUMPED_EVENT_REFINEMENTS_MAX 4

/* Whether two runs' events agree: the same outcome and broken
 * primaries, the end times (failure or arrest) within `tolerance`
 * relative; *difference the end times' relative difference. */
static int events_agree(const run_result *a, const run_result *b, double tolerance,
                        double *difference) {
  const double ta = a->summary.end_time_s, tb = b->summary.end_time_s;
  const double scale = fmax(fabs(ta), fabs(tb));
  *difference = scale > 0 ? fabs(ta - tb) / scale : 0.0;
  return a->summary.outcome == b->summary.outcome &&
         a->summary.broken_primaries == b->summary.broken_primaries && *difference <= tolerance;
}

/* The response with the step refined until the energy balance holds
 * and, with *events (not NULL), until a run at half the step ends at the
 * same time within sqrt(tolerance) (1 % at the default 1e-4: an energy
 * error goes as the square of a trajectory's), with the same outcome and
 * broken primaries; *events then says whether it did (1), or the step
 * could not be refined that far (0), and *difference the last two end
 * times' relative difference (-1 where no halved run could be made).
 * Two runs that agree are evidence, not proof: where the outcome turns
 * on a grazing break, a pair of runs can agree by chance and a finer
 * step still answer otherwise (MODEL.md section 13).  The finer run is the one returned.
 * *fraction_io: the step as a fraction of the stability limit to start
 * from (0: LUMPED_FIRST_FRACTION), on return the one that held. */
static tt_status respond(const tt_lumped *l, const tt_snap_setup *setup, double *fraction_io,
                         double sample_step_s, tt_model_sample_fn sample, void *user,
                         double *segment_peak_N, run_result *res, size_t *runs, int *events,
                         double *difference) {
  run_state r;
  if (run_alloc(&r, l) != TT_OK) return TT_ERR_NOMEM;
  segment *seg = malloc(l->segments * sizeof *seg);
  if (seg == NULL) {
    run_free(&r);
    return TT_ERR_NOMEM;
  }
  prepare_run(&r, setup);
  double fraction = *fraction_io > 0 && *fraction_io <= LUMPED_FIRST_FRACTION
                        ? *fraction_io
                        : LUMPED_FIRST_FRACTION;
  tt_status status = TT_ERR_BUDGET;
  *runs = 0;
  run_settings plain = {fraction, 0.0, NULL, NULL, NULL};
  double previous = HUGE_VAL; /* the residual of the run before */
  for (int refinement = 0; refinement <= LUMPED_REFINEMENTS_MAX; ++refinement) {
    plain.fraction = fraction;
    *runs += 1;
    status = run_once(&r, seg, setup, &plain, res);
    if (status != TT_OK) break;
    if (res->residual <= l->options.tolerance) break;
    status = TT_ERR_BUDGET; /* the tolerance is not met within the refinements */
    double factor = 0.8 * sqrt(l->options.tolerance / res->residual);
    factor = factor < 1e-3 ? 1e-3 : factor;
    fraction *= factor;
    /* the steps go as 1 / step: a refined run that would need more than
     * the budget cannot finish, so it is not started; a residual near
     * rounding (below LUMPED_ROUNDING_RESIDUAL) that no longer falls with
     * the step is rounding's, which no step can cure */
    if ((double)res->steps / factor > step_budget(l) ||
        (!(res->residual < previous) && res->residual < LUMPED_ROUNDING_RESIDUAL)) {
      break;
    }
    previous = res->residual;
  }
  if (status == TT_OK && events != NULL) {
    /* the event times: halve the step until two runs agree */
    const double tolerance = sqrt(l->options.tolerance);
    *events = 0;
    *difference = -1.0; /* not measured: not even one halving could run */
    for (int refinement = 0; refinement < LUMPED_EVENT_REFINEMENTS_MAX; ++refinement) {
      if (2.0 * (double)res->steps > step_budget(l)) break;
      run_result finer;
      plain.fraction = 0.5 * fraction;
      *runs += 1;
      const tt_status st = run_once(&r, seg, setup, &plain, &finer);
      if (st == TT_ERR_BUDGET) break;
      if (st != TT_OK) {
        status = st;
        break;
      }
      fraction *= 0.5;
      const int agree = events_agree(res, &finer, tolerance, difference);
      *res = finer;
      if (agree) {
        *events = 1;
        break;
      }
    }
  }
  if (status == TT_OK && (sample != NULL || segment_peak_N != NULL)) {
    run_settings with = {fraction, sample_step_s, sample, user, segment_peak_N};
    status = run_once(&r, seg, setup, &with, res);
  }
  *fraction_io = fraction;
  free(seg);
  run_free(&r);
  return status;
}

tt_status tt_lumped_response(const tt_lumped *lumped, const tt_snap_setup *setup,
                             double sample_step_s, tt_model_sample_fn sample, void *user,
                             tt_snap_summary *out, tt_model_stats *stats) {
  assert(lumped != NULL && setup != NULL && out != NULL);
  run_result res;
  double fraction = 0.0;
  size_t runs = 0;
  if (sample != NULL && !(sample_step_s > 0 && isfinite(sample_step_s))) return TT_ERR_INVALID;
  int events = -1;
  double difference = 0.0;
  const tt_status status = respond(lumped, setup, &fraction, sample_step_s, sample, user, NULL,
                                   &res, &runs, &events, &difference);
  if (status != TT_OK) return status;
  *out = res.summary;
  if (stats != NULL) {
    stats->integrated = 1;
    stats->step_s = res.step_s;
    stats->steps = res.steps;
    stats->runs = runs;
    stats->energy_residual = res.residual;
    stats->input_energy_J = res.input_energy_J;
    stats->tether_mass_kg = lumped->tether_mass_kg;
    stats->segments_per_element = lumped->options.segments_per_element;
    stats->segments_converged = -1;
    stats->event_time_difference = difference;
    stats->events_converged = events;
  }
  return TT_OK;
}

size_t tt_lumped_element_count(const tt_lumped *lumped) { return lumped->elements; }

tt_status tt_lumped_envelope(const tt_lumped *lumped, const tt_snap_setup *setup,
                             double sample_step_s, tt_model_sample_fn sample, void *user,
                             tt_model_element_peak *peaks, tt_snap_summary *out) {
  assert(lumped != NULL && setup != NULL && peaks != NULL && out != NULL);
  if (sample != NULL && !(sample_step_s > 0 && isfinite(sample_step_s))) return TT_ERR_INVALID;
  double *segment_peak = malloc(lumped->segments * sizeof *segment_peak);
  if (segment_peak == NULL) return TT_ERR_NOMEM;
  run_result res;
  double fraction = 0.0, difference = 0.0;
  size_t runs = 0;
  int events = -1;
  const tt_status status = respond(lumped, setup, &fraction, sample_step_s, sample, user,
                                   segment_peak, &res, &runs, &events, &difference);
  if (status == TT_OK) {
    *out = res.summary;
    const double length = lumped->length_m;
    for (size_t e = 0; e < lumped->elements; ++e) {
      const element *el = &lumped->elems[e];
      tt_model_element_peak *p = &peaks[e];
      p->cell = e % lumped->cells;
      p->secondary = el->role == ROLE_SECONDARY;
      p->top_m = length - lumped->position_m[lumped->segs[el->first].upper];
      p->bottom_m = length - lumped->position_m[lumped->segs[el->first + el->count - 1].lower];
      p->load_N = lumped->segs[el->first].load_N;
      p->peak_N = 0.0;
      for (size_t j = el->first; j < el->first + el->count; ++j) {
        if (segment_peak[j] > p->peak_N) p->peak_N = segment_peak[j];
      }
    }
  }
  free(segment_peak);
  return status;
}

/* ---- the critical velocity: the lowest failing snap ------------------------ */

/* One snap of the search: its outcome and the step fraction that held. */
typedef struct {
  double velocity_mps;
  tt_status status;        /* TT_OK, or the response's error */
  int failed;              /* complete failure */
  int broke;               /* a primary broke, or the tether failed */
  size_t broken_primaries;
  double fraction;
} snap_outcome;

/* The outcome at velocity u, the step starting from `fraction`.  Touches
 * nothing but its own run state (respond() allocates it; the prepared
 * tether is only read), so snaps run on several threads at once. */
static void fails_at(const tt_lumped *l, const tt_snap_setup *base, double u, double fraction,
                     snap_outcome *out) {
  tt_snap_setup setup = *base;
  setup.snap_velocity_mps = u;
  setup.system.snap_velocity_mps = u;
  run_result res;
  size_t runs;
  out->velocity_mps = u;
  out->fraction = fraction;
  out->status =
      respond(l, &setup, &out->fraction, 0.0, NULL, NULL, NULL, &res, &runs, NULL, NULL);
  out->failed = out->status == TT_OK && res.summary.outcome == TT_OUTCOME_FAILED;
  out->broken_primaries = out->status == TT_OK ? res.summary.broken_primaries : 0;
  out->broke = out->failed || out->broken_primaries > 0;
}

/* The search's state: every snap starts from the smallest step fraction
 * that held before its batch, so the answer does not depend on how many
 * threads ran the batch. */
typedef struct {
  const tt_lumped *l;
  const tt_snap_setup *setup;
  tt_model_progress_fn progress;
  void *user;
  double fraction;
  double limit_mps;
  double arrested_mps;   /* the highest velocity known to arrest, for progress */
  size_t responses;
} critical_search;

static void report(critical_search *s, const char *stage) {
  if (s->progress == NULL) return;
  const tt_model_progress p = {stage, s->arrested_mps, s->limit_mps, s->responses};
  s->progress(s->user, &p);
}

/* The snaps at u[0..n) into out, in parallel where OpenMP is on. */
static void evaluate(critical_search *s, const double *u, size_t n, snap_outcome *out,
                     const char *stage) {
  const double fraction = s->fraction;
  const tt_lumped *l = s->l;
  const tt_snap_setup *setup = s->setup;
  const long count = (long)n;
#pragma omp parallel for schedule(dynamic, 1)
  for (long i = 0; i < count; ++i) fails_at(l, setup, u[i], fraction, &out[i]);
  for (size_t i = 0; i < n; ++i) {
    if (out[i].status == TT_OK && out[i].fraction < s->fraction) s->fraction = out[i].fraction;
  }
  s->responses += n;
  report(s, stage);
}

/* Bisects [*lo, *hi] (lo without, hi with the property: a break when
 * `on_break`, else failure) to TT_LUMPED_CRITICAL_TOLERANCE relative;
 * *hi_out: the outcome at the final hi. */
static tt_status bisect(critical_search *s, int on_break, double *lo, double *hi,
                        snap_outcome *hi_out) {
  const char *stage = on_break ? "first break" : "bisection";
  while (*hi - *lo > TT_LUMPED_CRITICAL_TOLERANCE * *hi) {
    const double mid = 0.5 * (*lo + *hi);
    snap_outcome o;
    evaluate(s, &mid, 1, &o, stage);
    if (o.status != TT_OK) return o.status;
    if (on_break ? o.broke : o.failed) {
      *hi = mid;
      *hi_out = o;
    } else {
      *lo = mid;
      s->arrested_mps = fmax(s->arrested_mps, mid);
    }
  }
  return TT_OK;
}

/* (a) The lumped first break: from a velocity that breaks nothing
 * (`start`, divided by 10 until it does, down to `floor`), doubled until
 * a primary breaks, then bisected.  *first: the highest velocity found
 * to break nothing (0 when even `floor` breaks one); *scan_from, *at: the
 * lowest found to break one, and its outcome. */
static tt_status find_first_break(critical_search *s, double start, double floor, double *first,
                                  double *scan_from, snap_outcome *at) {
  double lo = start;
  snap_outcome o;
  evaluate(s, &lo, 1, &o, "first break");
  if (o.status != TT_OK) return o.status;
  while (o.broke && lo > floor) {
    lo = fmax(0.1 * lo, floor);
    evaluate(s, &lo, 1, &o, "first break");
    if (o.status != TT_OK) return o.status;
  }
  if (o.broke) { /* the steady forces' step alone breaks a primary */
    *first = 0.0;
    *scan_from = lo;
    *at = o;
    return TT_OK;
  }
  s->arrested_mps = lo;
  double hi = lo;
  while (!o.broke) {
    lo = hi;
    hi = 2.0 * lo;
    if (hi > s->limit_mps) return TT_ERR_BUDGET;
    evaluate(s, &hi, 1, &o, "first break");
    if (o.status != TT_OK) return o.status;
    if (!o.broke) s->arrested_mps = hi;
  }
  *at = o;
  const tt_status status = bisect(s, 1, &lo, &hi, at);
  *first = lo;
  *scan_from = hi;
  return status;
}

/* The refinement of a batch's intervals below its lowest failing point
 * `f` (n: none) where fewer primaries break at the faster end: TT_LUMPED_SCAN_REFINE
 * sub-intervals each.  On a failing sub-point, *lo and *hi bracket the
 * lowest one and 1 is returned; 0 when none fails, or a status < 0. */
static int refine(critical_search *s, double below, size_t below_broken, const snap_outcome *b,
                  size_t f, double *lo, double *hi) {
  double u[TT_LUMPED_SCAN_BATCH * (TT_LUMPED_SCAN_REFINE - 1)];
  double lower[TT_LUMPED_SCAN_BATCH * (TT_LUMPED_SCAN_REFINE - 1)];
  snap_outcome o[TT_LUMPED_SCAN_BATCH * (TT_LUMPED_SCAN_REFINE - 1)];
  size_t n = 0;
  for (size_t j = 0; j < f; ++j) {
    const double a = j == 0 ? below : b[j - 1].velocity_mps, z = b[j].velocity_mps;
    const size_t broken_a = j == 0 ? below_broken : b[j - 1].broken_primaries;
    /* fewer primaries broken at the faster snap: the response took
     * another branch in between, where failing islands lie (on a long
     * chain the count grows at nearly every grid step: no refinement
     * there, the grid's guarantee stands) */
    if (b[j].broken_primaries >= broken_a) continue;
    for (int k = 1; k < TT_LUMPED_SCAN_REFINE; ++k) {
      lower[n] = k == 1 ? a : u[n - 1];
      u[n++] = a * pow(z / a, (double)k / TT_LUMPED_SCAN_REFINE);
    }
  }
  if (n == 0) return 0;
  evaluate(s, u, n, o, "scan");
  for (size_t i = 0; i < n; ++i) {
    if (o[i].status != TT_OK) return (int)o[i].status;
    if (o[i].failed) {
      *lo = lower[i];
      *hi = u[i];
      return 1;
    }
  }
  return 0;
}

/* (b) The scan upwards from `from` (which breaks a primary and does not
 * fail) on the grid of factor 1 + TT_LUMPED_SCAN_RESOLUTION, refined where
 * fewer primaries break at the faster end, in batches of TT_LUMPED_SCAN_BATCH, to the
 * lowest failing point: *lo (arrested) and *hi (failed) bracket it. */
static tt_status scan(critical_search *s, double from, size_t from_broken, double *lo,
                      double *hi) {
  double below = from;
  size_t below_broken = from_broken;
  for (size_t k = 1;; k += TT_LUMPED_SCAN_BATCH) {
    double u[TT_LUMPED_SCAN_BATCH];
    snap_outcome b[TT_LUMPED_SCAN_BATCH];
    size_t n = 0;
    while (n < TT_LUMPED_SCAN_BATCH) {
      const double v = from * pow(1.0 + TT_LUMPED_SCAN_RESOLUTION, (double)(k + n));
      if (v > s->limit_mps) break;
      u[n++] = v;
    }
    if (n == 0) return TT_ERR_BUDGET;
    evaluate(s, u, n, b, "scan");
    size_t f = 0;
    while (f < n && b[f].status == TT_OK && !b[f].failed) ++f;
    const int refined = refine(s, below, below_broken, b, f, lo, hi);
    if (refined < 0) return (tt_status)refined;
    if (refined) return TT_OK;
    if (f < n) {
      if (b[f].status != TT_OK) return b[f].status;
      *lo = f == 0 ? below : u[f - 1];
      *hi = u[f];
      return TT_OK;
    }
    below = u[n - 1];
    below_broken = b[n - 1].broken_primaries;
    s->arrested_mps = below;
  }
}

tt_status tt_lumped_critical_velocity(const tt_lumped *lumped, const tt_snap_setup *setup,
                                      tt_model_progress_fn progress, void *user,
                                      tt_model_critical *out) {
  assert(lumped != NULL && setup != NULL && out != NULL);
  tt_model_critical massless;
  tt_model exact;
  tt_status status = tt_model_prepare(&exact, tt_model_for_role(TT_ROLE_REFERENCE), setup->chain,
                                      setup->strengths, (double)setup->chain->cells, NULL, NULL);
  if (status == TT_OK) status = tt_model_critical_of(&exact, setup, &massless);
  tt_model_release(&exact);
  if (status != TT_OK) return status;
  out->critical_mps = 0.0;
  out->first_break_mps = 0.0;
  out->resolution = TT_LUMPED_SCAN_RESOLUTION;
  out->segments_per_element = lumped->options.segments_per_element;
  out->segments_converged = -1;
  const double reference = massless.critical_mps;
  if (!(reference > 0)) return TT_OK; /* the steady forces alone fail it */
  /* The outcome need not change once with the velocity (with damping it
   * does not): (a) the first break, where the peak tension, growing with
   * the velocity while nothing breaks, reaches a breaking load; (b) an
   * upward scan from there to the first failure; (c) its bisection.
   * Above TT_LUMPED_SCAN_LIMIT x the massless value: TT_ERR_BUDGET. */
  critical_search s = {lumped, setup, progress, user, 0.0, TT_LUMPED_SCAN_LIMIT * reference,
                       0.0, 0};
  const double floor = 1e-6 * reference;
  double start = TT_LUMPED_SCAN_START * massless.first_break_mps;
  if (!(start > floor)) start = floor;
  double first = 0.0, from = 0.0, lo = 0.0, hi = 0.0;
  snap_outcome at;
  status = find_first_break(&s, start, floor, &first, &from, &at);
  if (status != TT_OK) return status;
  out->first_break_mps = first;
  if (at.failed) { /* the first break is complete failure */
    out->critical_mps = first;
    return TT_OK;
  }
  status = scan(&s, from, at.broken_primaries, &lo, &hi);
  if (status == TT_OK) status = bisect(&s, 0, &lo, &hi, &at);
  if (status != TT_OK) return status;
  /* the highest velocity found to arrest below the lowest failing one */
  out->critical_mps = lo;
  return isfinite(lo) ? TT_OK : TT_ERR_NONFINITE;
}

/* ---- the lumped model's settings: its lumped: section ---------------------- */

static const tt_key_choice segment_names[] = {
    {"auto", TT_LUMPED_SEGMENTS_AUTO,
     "doubled from 1 (up to 8) until the outcome and the critical velocity change by less than 1 %"},
};
static const tt_key_choice velocity_starts[] = {
    {"linear", TT_LUMPED_VELOCITY_LINEAR,
     "the tether's nodes from the station's velocity to the airborne mass's, linearly along it"},
    {"rest", TT_LUMPED_VELOCITY_REST,
     "every node at rest with the station but the airborne one (the harsher start)"},
};

#define LUMPED_KEYS(X)                                                                       \
  X(LUMP_SEGMENTS, "segments_per_element", TT_KIND_INTEGER, 0, TT_LOWER_AT_LEAST, 1,         \
    TT_LUMPED_SEGMENTS_MAX, 0, TT_LUMPED_SEGMENTS_DEFAULT, "",                               \
    "k: springs per primary and per secondary of the lumped tether; auto: converged by "    \
    "construction, the k used is reported",                                                  \
    TT_STORED(TT_STORE_SIZE, tt_lumped_options, segments_per_element),                       \
    TT_CHOICES(segment_names), .phrase = "%s segment(s) per element")                        \
  X(LUMP_DAMPING, "damping_ratio", TT_KIND_NUMBER, 0, TT_LOWER_AT_LEAST, 0, 1, 0,            \
    TT_LUMPED_DAMPING_DEFAULT, "",                                                           \
    "declared numerical damping, off by default: zeta of every segment's own axial mode "   \
    "(it depends on the discretisation and the mass; the material's damping is its "        \
    "retardation_time)",                                                                     \
    TT_STORED(TT_STORE_DOUBLE, tt_lumped_options, damping_ratio),                            \
    .phrase = "numerical damping ratio %s")                                                  \
  X(LUMP_TOLERANCE, "tolerance", TT_KIND_NUMBER, 0, TT_LOWER_AT_LEAST, 1e-12, 0.1, 0,        \
    TT_LUMPED_TOLERANCE_DEFAULT, "",                                                         \
    "the largest relative energy-balance residual of the lumped model's integration",       \
    TT_STORED(TT_STORE_DOUBLE, tt_lumped_options, tolerance), .phrase = "energy tolerance %s") \
  X(LUMP_START, "initial_velocity", TT_KIND_STRING, 0, TT_LOWER_NONE, 0, 0, 0,               \
    TT_LUMPED_VELOCITY_LINEAR, "",                                                           \
    "how the tether's nodes move when a snap starts (MODEL.md section 13)",                 \
    TT_STORED(TT_STORE_CHOICE, tt_lumped_options, initial_velocity),                         \
    TT_CHOICES(velocity_starts), .phrase = "%s initial velocity")
static const tt_key_spec lumped_rows[] = {LUMPED_KEYS(TT_KEY_ROW)};

static const tt_key_table lumped_keys = {
    "lumped",
    "Optional: the settings of the lumped-mass model (`--model lumped`, `design.truth_model: "
    "lumped`; src/MODEL.md section 13).",
    lumped_rows, TT_KEY_COUNT(lumped_rows), 0};

_Static_assert(sizeof(tt_lumped_options) <= TT_MODEL_OPTIONS_SIZE,
               "the lumped settings do not fit a model's room");

/* The defaults are the rows'. */
void tt_lumped_options_default(tt_lumped_options *options) {
  tt_schema_rows_defaults(lumped_keys.rows, lumped_keys.count, options);
}

static const tt_model_options_type lumped_options_type = {
    &lumped_keys,
    "the lumped-mass model's settings",
    sizeof(tt_lumped_options),
};

/* ---- the lumped model's entry in the model table (model.h) ---------------- */

/* A prepared lumped model: its tethers at the discretisations tried,
 * k = 1, 2, 4, ... (level i has k = 2^i), built when first needed; a
 * fixed k has only its own, in level 0. */
#define LUMPED_LEVELS 4 /* k = 1 .. TT_LUMPED_AUTO_MAX */
typedef struct {
  tt_lumped_options options;
  const tt_chain *chain;
  const tt_strengths *strengths;
  tt_lumped *level[LUMPED_LEVELS];
} lumped_model;

_Static_assert((1u << (LUMPED_LEVELS - 1)) == TT_LUMPED_AUTO_MAX, "auto's levels");

static lumped_model *lumped_of(const tt_model *model) {
  lumped_model *lm;
  memcpy(&lm, model->state.bytes, sizeof lm);
  return lm;
}

static int lumped_auto(const lumped_model *lm) {
  return lm->options.segments_per_element == TT_LUMPED_SEGMENTS_AUTO;
}

/* The tether of level i (built on first use); NULL when out of memory. */
static tt_lumped *lumped_level(lumped_model *lm, int i, tt_status *status) {
  *status = TT_OK;
  if (lm->level[i] == NULL) {
    tt_lumped_options o = lm->options;
    if (lumped_auto(lm)) o.segments_per_element = (size_t)1 << i;
    *status = tt_lumped_create(lm->chain, lm->strengths, &o, &lm->level[i], NULL);
  }
  return lm->level[i];
}

static tt_status lumped_prepare(tt_model *model, tt_diag *diag) {
  lumped_model *lm = calloc(1, sizeof *lm);
  memcpy(model->state.bytes, &lm, sizeof lm);
  if (lm == NULL) return tt_diag_set(diag, TT_ERR_NOMEM, NULL, 0, 0, "out of memory");
  tt_lumped_options_default(&lm->options);
  if (model->options) memcpy(&lm->options, model->options, sizeof lm->options);
  lm->chain = model->chain;
  lm->strengths = model->strengths;
  /* the first level now: the chain's faults are reported here */
  tt_lumped_options first = lm->options;
  if (lumped_auto(lm)) first.segments_per_element = 1;
  return tt_lumped_create(lm->chain, lm->strengths, &first, &lm->level[0], diag);
}

static void lumped_release(tt_model *model) {
  lumped_model *lm = lumped_of(model);
  if (lm != NULL) {
    for (int i = 0; i < LUMPED_LEVELS; ++i) tt_lumped_destroy(lm->level[i]);
    free(lm);
  }
  lumped_model *none = NULL;
  memcpy(model->state.bytes, &none, sizeof none);
}

/* Whether two responses agree: the same outcome and broken primaries,
 * the peak force within TT_LUMPED_AUTO_AGREEMENT. */
static int responses_agree(const tt_snap_summary *a, const tt_snap_summary *b) {
  return a->outcome == b->outcome && a->broken_primaries == b->broken_primaries &&
         fabs(a->peak_force_N - b->peak_force_N) <=
             TT_LUMPED_AUTO_AGREEMENT * fmax(a->peak_force_N, b->peak_force_N);
}

/* The response at the discretisation auto chooses: level i's summary
 * and stats when level i + 1's agrees with it, or the last level that
 * finished when a finer one cannot (not converged); *level_out the
 * level.  The caller samples that level again only when it wants
 * samples. */
static tt_status auto_response(lumped_model *lm, const tt_snap_setup *setup, int *level_out,
                               int *converged, tt_snap_summary *out, tt_model_stats *stats) {
  tt_snap_summary fine;
  tt_model_stats fine_stats;
  tt_status status;
  tt_lumped *l = lumped_level(lm, 0, &status);
  if (status == TT_OK) status = tt_lumped_response(l, setup, 0.0, NULL, NULL, out, stats);
  for (int i = 0; status == TT_OK; ++i) {
    *level_out = i;
    *converged = 0;
    if (i + 1 == LUMPED_LEVELS) return TT_OK;
    l = lumped_level(lm, i + 1, &status);
    if (status == TT_OK) {
      status = tt_lumped_response(l, setup, 0.0, NULL, NULL, &fine, &fine_stats);
    }
    /* a finer one that cannot finish ends the doubling here */
    if (status == TT_ERR_BUDGET) return TT_OK;
    if (status == TT_OK && responses_agree(out, &fine)) {
      *converged = 1;
      return TT_OK;
    }
    *out = fine;
    if (stats != NULL) *stats = fine_stats;
  }
  return status;
}
/* Quasi-static loading has no inertia: the lumped chain's capacity and
 * curve are those of the massless reference model, prepared for the same
 * chain and strengths. */
static tt_status lumped_capacity(const tt_model *model, tt_model_capacity *out) {
  tt_model reference;
  tt_status status = tt_model_prepare(&reference, tt_model_for_role(TT_ROLE_REFERENCE),
                                      model->chain, model->strengths, model->cells, NULL, NULL);
  if (status == TT_OK) status = tt_model_capacity_of(&reference, out);
  tt_model_release(&reference);
  return status;
}

static int lumped_quasi_static(const tt_model *model, tt_curve_point_fn point, void *user) {
  tt_model reference;
  int ok = tt_model_prepare(&reference, tt_model_for_role(TT_ROLE_REFERENCE), model->chain,
                            model->strengths, model->cells, NULL, NULL) == TT_OK;
  ok = ok && tt_model_quasi_static(&reference, point, user);
  tt_model_release(&reference);
  return ok;
}

/* The outcome of level i at snap velocity u: 1 failed, 0 arrested, or a
 * status < 0. */
static int level_fails_at(lumped_model *lm, int i, const tt_snap_setup *base, double u) {
  tt_status status;
  tt_lumped *l = lumped_level(lm, i, &status);
  if (status != TT_OK) return (int)status;
  snap_outcome o;
  fails_at(l, base, u, 0.0, &o);
  return o.status != TT_OK ? (int)o.status : o.failed;
}

/* Whether level i's lowest failing snap lies within the window
 * [(1 - a) v, (1 + a) v] of v (a = TT_LUMPED_AUTO_AGREEMENT): it arrests
 * at the window's foot and fails at one of the scan's grid points in the
 * window (an island as narrow as the grid counts).  For v = 0: it fails
 * at a tiny snap.  1 agrees, 0 not, or a status < 0. */
static int level_agrees(lumped_model *lm, int i, const tt_snap_setup *setup, double v) {
  const double a = TT_LUMPED_AUTO_AGREEMENT;
  if (!(v > 0)) {
    const double tiny = 1e-6 * (setup->snap_velocity_mps > 0 ? setup->snap_velocity_mps : 1.0);
    return level_fails_at(lm, i, setup, tiny);
  }
  const int foot = level_fails_at(lm, i, setup, (1 - a) * v);
  if (foot != 0) return foot < 0 ? foot : 0;
  for (double u = (1 - a) * v * (1 + TT_LUMPED_SCAN_RESOLUTION); u <= (1 + a) * v;
       u *= 1 + TT_LUMPED_SCAN_RESOLUTION) {
    const int f = level_fails_at(lm, i, setup, u);
    if (f != 0) return f;
  }
  return level_fails_at(lm, i, setup, (1 + a) * v);
}

/* auto: level i's critical velocity v is kept when level i + 1's lowest
 * failing snap lies within TT_LUMPED_AUTO_AGREEMENT of it
 * (level_agrees); otherwise level i + 1's own is found and checked in
 * turn.  A level that cannot finish within its budget ends the doubling:
 * the level before it is reported, not converged. */
static tt_status auto_critical(lumped_model *lm, const tt_snap_setup *setup,
                               tt_model_progress_fn progress, void *user, tt_model_critical *out,
                               int *level_out, int *converged) {
  *converged = 0;
  for (int i = 0;; ++i) {
    tt_status status;
    tt_model_critical found;
    tt_lumped *l = lumped_level(lm, i, &status);
    if (status == TT_OK) status = tt_lumped_critical_velocity(l, setup, progress, user, &found);
    if (status == TT_ERR_BUDGET && i > 0) return TT_OK; /* *out: level i - 1's */
    if (status != TT_OK) return status;
    *out = found;
    out->segments_per_element = (size_t)1 << i;
    *level_out = i;
    if (i + 1 == LUMPED_LEVELS) return TT_OK;
    const int agrees = level_agrees(lm, i + 1, setup, found.critical_mps);
    if (agrees == (int)TT_ERR_BUDGET) return TT_OK;
    if (agrees < 0) return (tt_status)agrees;
    if (agrees) {
      *converged = 1;
      return TT_OK;
    }
  }
}

static tt_status lumped_critical(const tt_model *model, const tt_snap_setup *setup,
                                 tt_model_critical *out) {
  lumped_model *lm = lumped_of(model);
  if (!lumped_auto(lm)) {
    return tt_lumped_critical_velocity(lm->level[0], setup, model->progress,
                                       model->progress_user, out);
  }
  int level, converged;
  const tt_status status = auto_critical(lm, setup, model->progress, model->progress_user, out,
                                         &level, &converged);
  out->segments_converged = converged;
  return status;
}

static tt_status lumped_response_op(const tt_model *model, const tt_snap_setup *setup,
                                    double step_s, tt_model_sample_fn fn, void *user,
                                    tt_snap_summary *out, tt_model_stats *stats) {
  lumped_model *lm = lumped_of(model);
  if (!lumped_auto(lm)) {
    return tt_lumped_response(lm->level[0], setup, step_s, fn, user, out, stats);
  }
  int level = 0, converged = 0;
  tt_status status = auto_response(lm, setup, &level, &converged, out, stats);
  /* samples: the chosen level once more, with them */
  if (status == TT_OK && fn != NULL) {
    status = tt_lumped_response(lm->level[level], setup, step_s, fn, user, out, stats);
  }
  if (status == TT_OK && stats != NULL) stats->segments_converged = converged;
  return status;
}

/* The envelope at the discretisation auto chooses (as the response's). */
static tt_status lumped_envelope_op(const tt_model *model, const tt_snap_setup *setup,
                                    double step_s, tt_model_sample_fn fn, void *user,
                                    tt_model_element_peak *peaks, tt_snap_summary *out) {
  lumped_model *lm = lumped_of(model);
  int level = 0, converged = 0;
  tt_status status = TT_OK;
  if (lumped_auto(lm)) status = auto_response(lm, setup, &level, &converged, out, NULL);
  if (status != TT_OK) return status;
  return tt_lumped_envelope(lm->level[level], setup, step_s, fn, user, peaks, out);
}

/* How the critical velocity is found, one clause from the search's
 * constants (lumped.h); returns what snprintf does. */
static int lumped_describe_critical(char *out, size_t size) {
  return snprintf(out, size,
                  "the lowest failing snap on a %.3g %% geometric grid scanned upwards from the "
                  "first break (every failing interval at least %.3g %% wide is found; the grid "
                  "is refined %dx where fewer primaries break at the faster end), bisected to %.0e relative",
                  100 * TT_LUMPED_SCAN_RESOLUTION, 100 * TT_LUMPED_SCAN_RESOLUTION,
                  TT_LUMPED_SCAN_REFINE, TT_LUMPED_CRITICAL_TOLERANCE);
}

static int lumped_describe_budget(char *out, size_t size) {
  return snprintf(out, size,
                  "the lumped model's step budget (%.0e steps, %.0e node and segment updates) "
                  "or its energy tolerance cannot be met for this design (raise "
                  "lumped.tolerance, or lower lumped.segments_per_element where it is above 1), "
                  "or its critical-velocity scan found no failing snap below %g x the massless "
                  "critical velocity",
                  TT_LUMPED_STEPS_MAX, TT_LUMPED_UPDATES_MAX, TT_LUMPED_SCAN_LIMIT);
}

extern const tt_model_type tt_model_lumped; /* listed in model.c's table */
const tt_model_type tt_model_lumped = {
    .name = "lumped",
    .title = "lumped-mass model",
    .curve_label = "exact zig-zag",
    .roles = TT_ROLE_TRUTH,
    .real_cells = 0,
    .needs_system = 1,
    .two_end_forces = 1,
    .critical_tolerance = TT_LUMPED_CRITICAL_TOLERANCE,
    .accuracy = 0.0,
    .options = &lumped_options_type,
    .prepare = lumped_prepare,
    .release = lumped_release,
    .capacity = lumped_capacity,
    .quasi_static = lumped_quasi_static,
    .critical_velocity = lumped_critical,
    .response = lumped_response_op,
    .envelope = lumped_envelope_op,
    .sim_start = NULL,
    .sim_next = NULL,
    .domain = NULL,
    .describe_critical = lumped_describe_critical,
    .describe_budget = lumped_describe_budget,
};
