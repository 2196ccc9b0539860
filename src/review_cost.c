/* review_cost.c: the review's system cost (contract in review_cost.h). */
#include "review_cost.h"

#include <math.h>
#include <string.h>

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

tt_status tt_review_assess_cost(tt_review *r) {
  const tt_problem *p = r->problem;
  tt_review_cost *c = &r->cost;
  tt_cost_comparison *k = &c->comparison;
  memset(c, 0, sizeof *c);
  tt_design_working_load(r->inputs->design, p, &c->working_load_N, &c->safety_factor,
                         &c->working_load_from);
  const double cells = (double)p->chain.cells;
  tt_cost_of_chain(p, &p->chain, cells, &k->design);
  tt_conventional_equal_load(p, &p->chain, cells, c->working_load_N, c->safety_factor,
                             &k->conventional);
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
  }
  if (c->truth == TT_COST_MODELS_MAX) c->truth = k->model_count;
  derive(r);
  return TT_OK;
}
