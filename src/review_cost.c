/* review_cost.c: the review's system cost (contract in review_cost.h). */
#include "review_cost.h"

#include <math.h>
#include <string.h>

#include "design.h"

/* The design's critical velocity and arrested snap energy by `type`: the
 * truth model's velocity from the truth check (unanswered there:
 * unanswered here, with TT_ERR_INVALID), every other model's run as
 * `tether capacity` runs it (a real-cell model on identical cells). */
static tt_status design_critical(tt_review *r, const tt_model_type *type, tt_cost_critical *out) {
  const tt_problem *p = r->problem;
  const tt_strengths *strengths = type->real_cells ? NULL : r->strengths;
  if (type != r->truth || strengths != r->strengths) {
    tt_cost_critical_of(type, &p->chain, strengths, &p->system, &p->models, out);
    return out->status == TT_ERR_NOMEM ? TT_ERR_NOMEM : TT_OK;
  }
  memset(out, 0, sizeof *out);
  out->critical.critical_mps = out->critical.first_break_mps = NAN;
  out->arrested_snap_energy_J = NAN;
  out->status = TT_ERR_INVALID;
  if (!r->has_lumped) return TT_OK;
  r->cost.truth_reused = 1;
  out->critical.critical_mps = r->critical_lumped;
  tt_model model;
  tt_status s = tt_model_prepare(&model, type, &p->chain, strengths, (double)p->chain.cells,
                                 &p->models, NULL);
  if (s == TT_OK) {
    s = tt_cost_arrested_snap_energy(&model, &p->chain, strengths, &p->system, r->critical_lumped,
                                     &out->arrested_snap_energy_J);
  }
  tt_model_release(&model);
  out->status = s;
  return s == TT_ERR_NOMEM ? s : TT_OK;
}

/* The ratios and differences of what tailoring buys and costs. */
static void derive(tt_review *r) {
  tt_review_cost *c = &r->cost;
  const tt_cost_comparison *k = &c->comparison;
  const tt_conventional *v = &k->conventional;
  c->energy_ratio = c->mass_ratio = c->diameter_ratio = c->power_loss_added = NAN;
  for (size_t m = 0; m < TT_COST_MODELS_MAX; ++m) c->critical_added[m] = c->arrested_added[m] = NAN;
  c->quoted = k->model_count;
  if (!v->present) return;
  c->energy_ratio = r->capacity.energy_to_failure_J / v->energy_to_failure_J;
  c->mass_ratio = k->design.mass_kg / v->cost.mass_kg;
  if (k->design.has_diameter) c->diameter_ratio = k->design.diameter_m / v->cost.diameter_m;
  c->has_power = isfinite(k->design.power_loss) && isfinite(v->cost.power_loss);
  if (c->has_power) c->power_loss_added = k->design.power_loss - v->cost.power_loss;
  for (size_t m = 0; m < k->model_count; ++m) {
    const tt_cost_critical *a = &k->design_critical[m], *b = &k->conventional_critical[m];
    if (a->status != TT_OK || b->status != TT_OK) continue;
    c->critical_added[m] = a->critical.critical_mps - b->critical.critical_mps;
    c->arrested_added[m] = a->arrested_snap_energy_J - b->arrested_snap_energy_J;
    if (k->model[m] == r->reference && c->quoted == k->model_count) c->quoted = m;
  }
  /* the truth model's figures where it answered for both */
  if (c->truth < k->model_count && isfinite(c->critical_added[c->truth])) c->quoted = c->truth;
}

size_t tt_review_cost_velocity_model(const tt_review *r) {
  const tt_review_cost *c = &r->cost;
  const tt_cost_comparison *k = &c->comparison;
  /* a truth-steered sweep's velocities are the truth model's, any other's
   * the reference model's (pareto.md) */
  const int steered = r->inputs->design != NULL && tt_design_steered(r->inputs->design);
  for (size_t m = 0; m < k->model_count; ++m) {
    if (k->model[m] == (steered ? r->truth : r->reference) &&
        k->design_critical[m].status == TT_OK) {
      return m;
    }
  }
  return c->quoted;
}

/* The largest power loss the system-cost figure shows: the design's, the
 * conventional tether's and a power-loss sweep's points. */
static double figure_power_loss_max(const tt_review *r) {
  const tt_cost_comparison *k = &r->cost.comparison;
  double top = fmax(k->design.power_loss, k->conventional.cost.power_loss);
  const tt_pareto_table *t = r->inputs->pareto; /* (r->pareto is set after the cost) */
  if (t != NULL && strcmp(t->minimized, "power_loss") == 0) {
    for (size_t i = 0; i < t->row_count; ++i) top = fmax(top, t->rows[i].minimized);
  }
  return top;
}

/* The rods of the figure's line (review_assess.h): from the conventional
 * tether's area to the one whose power loss is 5 % above the figure's
 * largest (MODEL.md section 15: C_D,t = C_D,k (1 / sqrt(1 - loss) - 1),
 * d = 4 S C_D,t / (Cd_cyl L), A = pi d^2 phi / 4), on a geometric grid; their
 * critical velocities by the truth model (else the quoted one) only with a
 * sweep of the critical velocity against the power loss. */
static tt_status rod_line(tt_review *r) {
  const tt_problem *p = r->problem;
  tt_review_cost *c = &r->cost;
  const tt_cost_comparison *k = &c->comparison;
  const tt_conventional *v = &k->conventional;
  if (!c->has_power) return TT_OK;
  const double top = fmin(0.99, 1.05 * figure_power_loss_max(r));
  const double cdt = p->kite.drag_coefficient * (1.0 / sqrt(1.0 - top) - 1.0);
  const double d = 4.0 * p->kite.area_m2 * cdt / (p->kite.tether_drag_coefficient * v->cost.length_m);
  const double area = 0.25 * 3.14159265358979323846 * d * d * p->packing_factor;
  /* no stronger than the design's peak-force limit: a rod arrests a snap
   * only up to its breaking load */
  const double span = fmin(area / v->area_m2, k->equal_diameter_cap_N / v->breaking_load_N);
  if (!(span > 1.0)) return TT_OK;
  const tt_pareto_table *t = r->inputs->pareto; /* (r->pareto is set after the cost) */
  c->rod_velocities = t != NULL && t->row_count > 0 && strcmp(t->minimized, "power_loss") == 0 &&
                      strcmp(t->maximized, "critical_velocity") == 0;
  c->rod_model = tt_review_cost_velocity_model(r);
  if (c->rod_model >= k->model_count) c->rod_velocities = 0;
  for (size_t i = 0; i < TT_REVIEW_COST_RODS; ++i) {
    tt_conventional rod;
    tt_conventional_scaled(p, v, pow(span, (double)i / (TT_REVIEW_COST_RODS - 1)), &rod);
    c->rod_power_loss[i] = rod.cost.power_loss;
    c->rod_energy_J[i] = rod.energy_to_failure_J;
    c->rod_critical_mps[i] = NAN;
    if (c->rod_velocities) {
      tt_cost_critical critical;
      tt_cost_critical_of(k->model[c->rod_model], &rod.chain, NULL, &p->system, &p->models,
                          &critical);
      if (critical.status == TT_ERR_NOMEM) return TT_ERR_NOMEM;
      if (critical.status == TT_OK) c->rod_critical_mps[i] = critical.critical.critical_mps;
    }
  }
  c->rod_count = TT_REVIEW_COST_RODS;
  return TT_OK;
}

tt_status tt_review_assess_cost(tt_review *r) {
  const tt_problem *p = r->problem;
  tt_review_cost *c = &r->cost;
  tt_cost_comparison *k = &c->comparison;
  memset(c, 0, sizeof *c);
  tt_design_working_load(r->inputs->design, p, &c->working_load_N, &c->safety_factor,
                         &c->working_load_from);
  const double cells = (double)p->chain.cells;
  tt_cost_of_chain(p, &p->chain, cells, &k->design);
  const double margin = tt_design_conventional_margin(r->inputs->design, p, &p->chain, cells);
  tt_conventional_sized(p, &p->chain, cells, c->working_load_N, c->safety_factor, margin,
                        &k->conventional);
  k->equal_diameter_cap_N = tt_design_rod_cap(r->inputs->design);
  if (k->conventional.present && k->design.has_diameter) {
    const double factor =
        tt_cost_equal_diameter_factor(&k->conventional, k->design.fibre_area_m2,
                                      k->equal_diameter_cap_N, &k->equal_diameter_capped);
    tt_conventional_scaled(p, &k->conventional, factor, &k->equal_diameter);
  }
  c->truth = TT_COST_MODELS_MAX;
  for (size_t i = 0; tt_model_types[i] != NULL && k->model_count < TT_COST_MODELS_MAX; ++i) {
    const tt_model_type *type = tt_model_types[i];
    const size_t m = k->model_count++;
    k->model[m] = type;
    if (type == r->truth) c->truth = m;
    if (design_critical(r, type, &k->design_critical[m]) == TT_ERR_NOMEM) return TT_ERR_NOMEM;
    if (k->conventional.present &&
        tt_cost_critical_of(type, &k->conventional.chain, NULL, &p->system, &p->models,
                            &k->conventional_critical[m]) == TT_ERR_NOMEM) {
      return TT_ERR_NOMEM;
    }
    if (k->equal_diameter.present &&
        tt_cost_critical_of(type, &k->equal_diameter.chain, NULL, &p->system, &p->models,
                            &k->equal_diameter_critical[m]) == TT_ERR_NOMEM) {
      return TT_ERR_NOMEM;
    }
  }
  if (c->truth == TT_COST_MODELS_MAX) c->truth = k->model_count;
  derive(r);
  return rod_line(r);
}
