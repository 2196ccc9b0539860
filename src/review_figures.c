/* review_figures.c: the SVG figures of a design review (review_figures.h). */
#include "review_figures.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "figure.h"
#include "numfmt.h"

/* The fragility figure's axis runs to this many times the largest snap
 * velocity of the problem and its load cases. */
#define TT_REVIEW_FRAGILITY_RANGE 3.0

/* Writes `panels` to folder/file. */
static tt_status write_svg(const char *folder, const char *file, const tt_panel *panels,
                           size_t count, tt_diag *diag) {
  char *path = tt_path_join(folder, file);
  const tt_status status = path ? tt_figure_write_svg(path, panels, count, diag) : TT_ERR_NOMEM;
  free(path);
  return status;
}

static tt_status figure_quasi_static(const tt_review *r, const char *folder, tt_diag *diag) {
  char label_exact[128], label_approx[128], label_conv[128], energy[32];
  snprintf(label_exact, sizeof label_exact, "%s, W = %s", r->reference->curve_label,
           tt_figure_energy_text(energy, sizeof energy, r->capacity.energy_to_failure_J));
  snprintf(label_approx, sizeof label_approx, "%s, W = %s", r->search->curve_label,
           tt_figure_energy_text(energy, sizeof energy, r->approx_capacity.energy_to_failure_J));
  const tt_review_trace *zig = &r->quasi_exact, *approx = &r->quasi_approx;
  const tt_review_trace *conv = &r->quasi_conventional;
  tt_series series[3] = {{zig->d, zig->p, zig->count, label_exact, TT_LINE_FIRST},
                         {approx->d, approx->p, approx->count, label_approx, TT_LINE_SECOND},
                         {NULL, NULL, 0, label_conv, TT_LINE_THIRD}};
  size_t count = 2;
  if (isfinite(r->conventional)) {
    snprintf(label_conv, sizeof label_conv, "conventional, same mass, W = %s",
             tt_figure_energy_text(energy, sizeof energy, r->conventional));
    series[2].x = conv->d;
    series[2].y = conv->p;
    series[2].count = conv->count;
    count = 3;
  }
  tt_panel panel = {"Quasi-static force against elongation", "elongation [m]", "force [kN]",
                    series, count};
  return write_svg(folder, "quasi-static.svg", &panel, 1, diag);
}

/* Force and elongation against time at the given velocities, both models. */
static tt_status figure_snap(const char *folder, const char *file, const char *title,
                             const tt_review_snap *snaps, size_t count, tt_diag *diag) {
  char labels[4][96];
  tt_series force[4], elongation[4];
  size_t n = 0;
  for (size_t v = 0; v < count; ++v) {
    for (int model = 0; model < 2; ++model) {
      const tt_review_trace *tr = model ? &snaps[v].approx : &snaps[v].exact;
      snprintf(labels[n], sizeof labels[n], "%s, %.4g m/s%s", model ? "approximate" : "exact",
               snaps[v].velocity_mps, tr->failed ? " (fails)" : " (arrested)");
      const tt_line_style style = (tt_line_style)(v == 0 ? (model ? 1 : 0) : (model ? 3 : 2));
      force[n] = (tt_series){tr->t, tr->p, tr->count, labels[n], style};
      elongation[n] = (tt_series){tr->t, tr->d, tr->count, labels[n], style};
      ++n;
    }
  }
  char top[160];
  snprintf(top, sizeof top, "%s: tether force", title);
  tt_panel panels[2] = {{top, "time [s]", "force [kN]", force, n},
                        {"elongation", "time [s]", "elongation [m]", elongation, n}};
  return write_svg(folder, file, panels, 2, diag);
}

/* The front by both models with its points marked, the problem file's
 * own limit on the swept quantity and the reviewed design, and what the
 * sweep established below its lightest point: no feasible design at or
 * below its highest infeasible limit there, else that it was not swept
 * (or nothing was established) below it. */
static tt_status figure_pareto(const tt_review *r, const char *folder, tt_diag *diag) {
  const tt_pareto_table *t = r->pareto;
  const size_t n = t->row_count;
  const char *xl, *yl;
  const double sx = tt_review_quantity_unit(t->minimized, &xl);
  const double sy = tt_review_quantity_unit(t->maximized, &yl);
  double *x = malloc(n * sizeof *x), *ye = malloc(n * sizeof *ye), *ya = malloc(n * sizeof *ya);
  tt_status status = TT_OK;
  if (x == NULL || ye == NULL || ya == NULL) {
    status = tt_diag_set(diag, TT_ERR_NOMEM, folder, 0, 0, "out of memory");
  } else {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (size_t i = 0; i < n; ++i) {
      x[i] = sx * t->rows[i].minimized;
      ye[i] = sy * t->rows[i].maximized;
      ya[i] = sy * t->rows[i].maximized_approx;
      lo = fmin(lo, fmin(ye[i], ya[i]));
      hi = fmax(hi, fmax(ye[i], ya[i]));
    }
    tt_series series[6];
    size_t count = 0;
    /* a truth-steered sweep's velocities are the truth model's, its
     * approximate ones the search's inertia rule (pareto.md) */
    const int truth = r->inputs->design != NULL && tt_design_steered(r->inputs->design) &&
                      (strcmp(t->maximized, "critical_velocity") == 0 ||
                       strcmp(t->maximized, "arrested_snap_energy") == 0);
    char front[96];
    snprintf(front, sizeof front, "front, %s", truth ? r->truth->title : r->reference->title);
    series[count++] = (tt_series){x, ye, n, front, TT_LINE_FIRST};
    series[count++] = (tt_series){x, ya, n, "front, approximate model", TT_LINE_SECOND};
    series[count++] = (tt_series){x, ye, n, "optimized points", TT_MARKER_DOT};
    /* below the lightest point: what the sweep established there */
    const double infeasible = sx * t->infeasible_limit, lowest = sx * t->lowest_rejected_limit;
    double wall_x[2] = {x[0], x[0]}, wall_y[2] = {lo, hi};
    char wall[96];
    if (isfinite(infeasible)) {
      wall_x[0] = wall_x[1] = infeasible;
      snprintf(wall, sizeof wall, "at or below %.4g: no feasible design", infeasible);
    } else if (isfinite(lowest) && lowest < x[0]) {
      snprintf(wall, sizeof wall, "below %.4g: not established", x[0]);
    } else {
      snprintf(wall, sizeof wall, "not swept below %.4g", x[0]);
    }
    series[count++] = (tt_series){wall_x, wall_y, 2, wall, TT_LINE_FOURTH};
    const double limit = sx * r->pareto_limit;
    double limit_x[2] = {limit, limit}, limit_y[2] = {lo, hi};
    char limit_label[96];
    if (isfinite(limit)) {
      char stated[TT_NUMFMT_SIZE];
      snprintf(limit_label, sizeof limit_label, "the problem file's limit, %s",
               tt_numfmt_double(stated, limit));
      series[count++] = (tt_series){limit_x, limit_y, 2, limit_label, TT_LINE_THIRD};
    }
    double mark_x = sx * r->pareto_reviewed_x, mark_y = sy * r->pareto_reviewed_y;
    if (isfinite(mark_x) && isfinite(mark_y)) {
      series[count++] = (tt_series){&mark_x, &mark_y, 1, "the reviewed design", TT_MARKER_CIRCLE};
    }
    tt_panel panel = {"Pareto front", xl, yl, series, count};
    status = write_svg(folder, "pareto-front.svg", &panel, 1, diag);
  }
  free(x);
  free(ye);
  free(ya);
  return status;
}

static tt_status figure_profile(const tt_review *r, const char *folder, tt_diag *diag) {
  const tt_profile_table *t = r->profile;
  const size_t n = t->row_count;
  double *x = malloc(n * sizeof *x), *ya = malloc(n * sizeof *ya);
  double *xe = malloc(n * sizeof *xe), *ye = malloc(n * sizeof *ye);
  tt_status status = TT_OK;
  if (x == NULL || ya == NULL || xe == NULL || ye == NULL) {
    status = tt_diag_set(diag, TT_ERR_NOMEM, folder, 0, 0, "out of memory");
  } else {
    const char *label;
    const double scale = tt_review_quantity_unit(t->objective, &label);
    size_t ne = 0;
    for (size_t i = 0; i < n; ++i) {
      x[i] = t->rows[i].cells;
      ya[i] = scale * t->rows[i].approx;
      if (isfinite(t->rows[i].exact)) {
        xe[ne] = x[i];
        ye[ne++] = scale * t->rows[i].exact;
      }
    }
    double cx = (double)r->problem->chain.cells, cy = scale * r->profile_reviewed;
    double lo = cy, hi = cy;
    for (size_t i = 0; i < n; ++i) {
      lo = fmin(lo, ya[i]);
      hi = fmax(hi, ya[i]);
    }
    double vx[2] = {cx, cx}, vy[2] = {lo, hi};
    char marked[96];
    snprintf(marked, sizeof marked, "the reviewed design (%zu cells)", r->problem->chain.cells);
    tt_series series[4] = {{x, ya, n, "best design at each count, approximate", TT_LINE_SECOND},
                           {xe, ye, ne, "the same designs, exact", TT_LINE_FIRST},
                           {&cx, &cy, 1, marked, TT_MARKER_CIRCLE},
                           {vx, vy, 2, "", TT_LINE_THIRD}};
    tt_panel panel = {"Best objective against the number of cells", "cells", label, series, 4};
    status = write_svg(folder, "profile.svg", &panel, 1, diag);
  }
  free(x);
  free(ya);
  free(xe);
  free(ye);
  return status;
}

/* The largest snap velocity the review asks about: the problem's and
 * every load case's (0: none). */
static double largest_snap(const tt_review *r) {
  double largest = r->has_snap ? r->u0 : 0.0;
  for (size_t i = 0; i < r->problem->load_case_count; ++i) {
    largest = fmax(largest, r->problem->load_cases[i].snap_velocity_mps);
  }
  return largest;
}

/* The fragility curve, the probability that a snap at v fails
 * (P(critical velocity < v)), over the velocities that matter: up to
 * TT_REVIEW_FRAGILITY_RANGE x the largest snap velocity (clipped to the
 * data, the curve ended there at its interpolated value), not to the
 * largest critical velocity of any realisation. */
static tt_status figure_fragility(const tt_review *r, const char *curve_label, const char *folder,
                                  tt_diag *diag) {
  enum { N = TT_REVIEW_CURVE_POINTS };
  const double *v = r->critical_curve, *p = r->curve_probability;
  const double largest = largest_snap(r);
  const double reach = largest > 0 ? TT_REVIEW_FRAGILITY_RANGE * largest : HUGE_VAL;
  double fx[N + 1], fy[N + 1];
  size_t n = 0;
  while (n < N && v[n] <= reach) {
    fx[n] = v[n];
    fy[n] = p[n];
    ++n;
  }
  if (n < N && n > 0 && v[n] > v[n - 1]) {
    fx[n] = reach;
    fy[n] = p[n - 1] + (p[n] - p[n - 1]) * (reach - v[n - 1]) / (v[n] - v[n - 1]);
    ++n;
  }
  if (n < 2) {
    /* every realisation survives beyond the range: the probability is 0 over it */
    fx[0] = 0.0;
    fx[1] = reach;
    fy[0] = fy[1] = 0.0;
    n = 2;
  }
  tt_series fragility[2] = {{fx, fy, n, curve_label, TT_LINE_FIRST},
                            {NULL, NULL, 0, "", TT_LINE_SECOND}};
  double sx[2], sy[2] = {0, 1};
  char snap_label[96];
  size_t count = 1;
  if (r->has_snap) {
    sx[0] = sx[1] = r->u0;
    snprintf(snap_label, sizeof snap_label, "snap velocity %.4g m/s", r->u0);
    fragility[1] = (tt_series){sx, sy, 2, snap_label, TT_LINE_SECOND};
    count = 2;
  }
  char title[160];
  if (isfinite(reach)) {
    snprintf(title, sizeof title, "Fragility: probability of failure up to %.3g x the largest snap velocity",
             TT_REVIEW_FRAGILITY_RANGE);
  } else {
    snprintf(title, sizeof title, "Fragility: probability that the tether fails against the snap velocity");
  }
  tt_panel fpanel = {title, "snap velocity [m/s]", "probability of failure", fragility, count};
  return write_svg(folder, "fragility.svg", &fpanel, 1, diag);
}

static tt_status figure_reliability(const tt_review *r, const char *folder, tt_diag *diag) {
  enum { N = TT_REVIEW_CURVE_POINTS };
  double x[N];
  for (size_t j = 0; j < N; ++j) x[j] = 1e-6 * r->energy_curve[j];
  const double *y = r->curve_probability;
  /* the nominal energy and the quantile as vertical lines */
  const double nominal = 1e-6 * r->capacity.energy_to_failure_J;
  const double quantile = 1e-6 * r->mc.energy_to_failure.quantile;
  double nx[2] = {nominal, nominal}, qx[2] = {quantile, quantile}, vy[2] = {0, 1};
  char nominal_label[96], quantile_label[96], curve_label[96];
  snprintf(curve_label, sizeof curve_label, "%zu realisations, Weibull modulus %.3g",
           r->mc.samples, r->reliability->modulus[0]);
  snprintf(nominal_label, sizeof nominal_label, "nominal (no scatter), %.4g MJ", nominal);
  snprintf(quantile_label, sizeof quantile_label, "%.3g quantile, %.4g MJ", r->mc.quantile, quantile);
  /* a marker on the nominal line, so that it stands clear of the frame */
  double mx = nominal, my = 0.9;
  tt_series energy[4] = {{x, y, N, curve_label, TT_LINE_FIRST},
                         {nx, vy, 2, nominal_label, TT_LINE_SECOND},
                         {qx, vy, 2, quantile_label, TT_LINE_THIRD},
                         {&mx, &my, 1, "", TT_MARKER_CIRCLE}};
  tt_panel panel = {"Energy to failure under strength scatter (empirical distribution)",
                    "energy to failure [MJ]", "probability of less", energy, 4};
  tt_status status = write_svg(folder, "reliability.svg", &panel, 1, diag);
  if (status != TT_OK) return status;
  return figure_fragility(r, curve_label, folder, diag);
}

/* One kind of element's values along the tether as steps: (top, v),
 * (bottom, v) per element of that kind; returns the points written. */
static size_t envelope_steps(const tt_review_lumped_response *l, int secondary, const double *value,
                             double *x, double *y) {
  size_t n = 0;
  for (size_t e = 0; e < l->elements; ++e) {
    if (l->secondary[e] != secondary) continue;
    x[n] = l->top_m[e];
    y[n++] = value[e];
    x[n] = l->bottom_m[e];
    y[n++] = value[e];
  }
  return n;
}

/* The lumped response at the snap velocity: the tension at both ends
 * against time beside the massless exact model's one force, and the
 * tension envelope along the tether with the breaking loads. */
static tt_status figure_lumped(const tt_review *r, const char *folder, tt_diag *diag) {
  const tt_review_lumped_response *l = &r->lumped_response;
  const tt_review_trace *exact = &r->snap[0].exact;
  char top[200], exact_label[96];
  snprintf(top, sizeof top, "Snap at %.4g m/s by the %s: tension at both ends (%s, %zu primaries broken)",
           l->velocity_mps, r->truth->title,
           l->summary.outcome == TT_OUTCOME_FAILED ? "fails" : "arrested",
           l->summary.broken_primaries);
  snprintf(exact_label, sizeof exact_label, "%s (massless), one force along the tether",
           r->reference->title);
  tt_series ends[3] = {
      {exact->t, exact->p, exact->count, exact_label, TT_LINE_FIRST},
      {l->time_s, l->airborne_kN, l->count, "lumped-mass, airborne end", TT_LINE_SECOND},
      {l->time_s, l->station_kN, l->count, "lumped-mass, station end", TT_LINE_THIRD}};
  const size_t n = 2 * l->elements;
  double *x = malloc(4 * n * sizeof *x), *y = malloc(4 * n * sizeof *y);
  tt_status status = TT_OK;
  if (x == NULL || y == NULL) {
    status = tt_diag_set(diag, TT_ERR_NOMEM, folder, 0, 0, "out of memory");
  } else {
    size_t counts[4];
    counts[0] = envelope_steps(l, 0, l->peak_kN, x, y);
    counts[1] = envelope_steps(l, 1, l->peak_kN, x + n, y + n);
    counts[2] = envelope_steps(l, 0, l->load_kN, x + 2 * n, y + 2 * n);
    counts[3] = envelope_steps(l, 1, l->load_kN, x + 3 * n, y + 3 * n);
    tt_series envelope[4] = {
        {x + 2 * n, y + 2 * n, counts[2], "primaries' breaking loads", TT_LINE_BAND},
        {x + 3 * n, y + 3 * n, counts[3], "secondaries' breaking loads", TT_LINE_FOURTH},
        {x, y, counts[0], "primaries' largest tension", TT_LINE_FIRST},
        {x + n, y + n, counts[1], "secondaries' largest tension", TT_LINE_SECOND}};
    tt_panel panels[2] = {
        {top, "time [s]", "force [kN]", ends, 3},
        {"Tension envelope: each element's largest tension over the response",
         "distance from the airborne end [m]", "tension [kN]", envelope, 4}};
    status = write_svg(folder, "lumped-response.svg", panels, 2, diag);
  }
  free(x);
  free(y);
  return status;
}

/* The system cost: what the tether absorbs (its energy to failure, or
 * with a Pareto sweep of critical velocity against power loss its
 * critical velocity by the truth model) against the power loss, for the
 * design, the conventional tether at equal working load and the sweep's
 * points. */
static tt_status figure_cost(const tt_review *r, const char *folder, tt_diag *diag) {
  const tt_review_cost *c = &r->cost;
  const tt_cost_comparison *k = &c->comparison;
  const tt_pareto_table *t = r->pareto;
  int sweep = t != NULL && t->row_count > 0 && strcmp(t->minimized, "power_loss") == 0;
  int by_velocity = sweep && strcmp(t->maximized, "critical_velocity") == 0;
  /* the truth model's velocities, or the reference's where it did not
   * answer (neither: the energies, without the sweep's velocities) */
  size_t m = tt_review_cost_velocity_model(r);
  if (by_velocity && m >= k->model_count) sweep = by_velocity = 0;
  double design_x = 100 * k->design.power_loss, conventional_x = 100 * k->conventional.cost.power_loss;
  double design_y = 1e-6 * r->capacity.energy_to_failure_J;
  double conventional_y = 1e-6 * k->conventional.energy_to_failure_J;
  char title[200];
  snprintf(title, sizeof title, "Energy absorbed against the power the tether's drag takes");
  if (by_velocity) {
    design_y = k->design_critical[m].critical.critical_mps;
    conventional_y = k->conventional_critical[m].critical.critical_mps;
    snprintf(title, sizeof title, "Critical velocity (%s) against the power the tether's drag takes",
             k->model[m]->title);
  }
  const size_t n = sweep ? t->row_count : 0;
  double *x = malloc((n + 1) * sizeof *x), *y = malloc((n + 1) * sizeof *y);
  if (x == NULL || y == NULL) {
    free(x);
    free(y);
    return tt_diag_set(diag, TT_ERR_NOMEM, folder, 0, 0, "out of memory");
  }
  const char *unused;
  const double sy = sweep ? tt_review_quantity_unit(t->maximized, &unused) : 1.0;
  for (size_t i = 0; i < n; ++i) {
    x[i] = 100 * t->rows[i].minimized;
    y[i] = sy * t->rows[i].maximized;
  }
  double join_x[2] = {conventional_x, design_x}, join_y[2] = {conventional_y, design_y};
  /* the line of conventional tethers of other areas (review_assess.h) */
  double rod_x[TT_REVIEW_COST_RODS], rod_y[TT_REVIEW_COST_RODS];
  size_t rods = 0;
  for (size_t i = 0; i < c->rod_count && (!by_velocity || c->rod_velocities); ++i) {
    const double ry = by_velocity ? c->rod_critical_mps[i] : 1e-6 * c->rod_energy_J[i];
    if (!isfinite(ry) || !isfinite(c->rod_power_loss[i])) continue;
    rod_x[rods] = 100 * c->rod_power_loss[i];
    rod_y[rods++] = ry;
  }
  tt_series series[5];
  size_t count = 0;
  if (n > 0) series[count++] = (tt_series){x, y, n, "Pareto front (pareto.csv)", TT_LINE_SECOND};
  if (rods >= 2) {
    series[count++] = (tt_series){rod_x, rod_y, rods,
                                  isfinite(k->equal_diameter_cap_N)
                                      ? "conventional tethers of larger area, up to the "
                                        "peak-force limit (uniform rods)"
                                      : "conventional tethers of larger area (uniform rods)",
                                  TT_LINE_FOURTH};
  }
  if (isfinite(conventional_x) && isfinite(conventional_y)) {
    series[count++] = (tt_series){join_x, join_y, 2, "from the conventional tether to the design",
                                  TT_LINE_THIRD};
    series[count++] = (tt_series){join_x, join_y, 1, "conventional tether, equal working load",
                                  TT_MARKER_DOT};
  }
  series[count++] = (tt_series){join_x + 1, join_y + 1, 1, "the reviewed design", TT_MARKER_CIRCLE};
  tt_panel panel = {title, "power loss [% of the zero-drag power]",
                    by_velocity ? "critical velocity [m/s]" : "energy to failure [MJ]", series, count};
  const tt_status status = write_svg(folder, "system-cost.svg", &panel, 1, diag);
  free(x);
  free(y);
  return status;
}

tt_status tt_review_figures_write(const tt_review *r, const char *folder, tt_diag *diag) {
  tt_status status = figure_quasi_static(r, folder, diag);
  if (status == TT_OK && r->snap_count > 0) {
    status = figure_snap(folder, "snap-velocity.svg", "At the snap velocity", r->snap, 1, diag);
  }
  if (status == TT_OK) {
    status = figure_snap(folder, "snap-critical.svg", "Near the critical velocity", r->near, 2, diag);
  }
  if (status == TT_OK && r->pareto != NULL && r->pareto->row_count > 0) {
    status = figure_pareto(r, folder, diag);
  }
  if (status == TT_OK && r->profile != NULL && r->profile->row_count > 0) {
    status = figure_profile(r, folder, diag);
  }
  if (status == TT_OK && r->has_reliability) status = figure_reliability(r, folder, diag);
  if (status == TT_OK && r->lumped_response.present && r->snap_count > 0) {
    status = figure_lumped(r, folder, diag);
  }
  if (status == TT_OK && r->cost.has_power) status = figure_cost(r, folder, diag);
  return status;
}
