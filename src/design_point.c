/* design_point.c: the assessment of one design point (design_point.h). */
#include "design_point.h"

#include <math.h>
#include <string.h>

#include "sampling.h"

double tt_design_point_gap(const tt_design_spec *spec, const tt_design_point *p) {
  if (!p->approx_ok || !p->exact_ok) return HUGE_VAL;
  const double a = tt_design_objective_value(spec, &p->approx);
  const double e = tt_design_objective_value(spec, &p->exact);
  return e != 0 ? (a - e) / fabs(e) : (a == 0 ? 0 : HUGE_VAL);
}

/* x with cells at the whole count the models see. */
static void whole_cells(const tt_problem *problem, const tt_design_spec *spec, const double *x,
                        double *xi, tt_chain *chain) {
  double cells;
  tt_design_apply(problem, spec, x, chain, &cells);
  memcpy(xi, x, TT_VAR_COUNT * sizeof *xi);
  for (size_t k = 0; k < spec->variable_count; ++k) {
    if (spec->variables[k].kind == TT_VAR_CELLS) xi[k] = (double)chain->cells;
  }
}

void tt_design_point_assess_with(const tt_problem *problem, const tt_design_spec *spec,
                                 const double *x, tt_point_evaluator eval, void *user,
                                 tt_design_point *p) {
  memset(p, 0, sizeof *p);
  whole_cells(problem, spec, x, p->x, &p->chain);
  p->approx_ok = eval(user, tt_design_model(spec, TT_ROLE_SEARCH), p->x, &p->approx,
                      &p->approx_violation);
  if (!p->approx_ok) p->approx_violation = 1.0;
  p->exact_ok = eval(user, tt_design_model(spec, TT_ROLE_REFERENCE), p->x, &p->exact,
                     &p->exact_violation);
  if (!p->exact_ok) p->exact_violation = 1.0;
  p->gap = tt_design_point_gap(spec, p);
}

typedef struct {
  const tt_problem *problem;
  const tt_design_spec *spec;
  int out_of_memory;
} plain_evaluation;

static int evaluate_plain(void *user, const tt_model_type *model, const double *x,
                          tt_design_metrics *m, double *violation) {
  plain_evaluation *e = user;
  tt_chain chain;
  double cells;
  tt_design_apply(e->problem, e->spec, x, &chain, &cells);
  const tt_status evaluated = tt_design_evaluate_for(e->problem, e->spec, model, &chain, cells, m);
  if (evaluated == TT_ERR_NOMEM) e->out_of_memory = 1;
  if (evaluated != TT_OK) return 0;
  if (tt_design_needs_sampling(e->spec)) {
    /* the search model on the polish sample, the re-check model on the
     * section's samples: what the optimization job reports for its optimum
     * (the polish sample's realisations drawn one by one: the same
     * numbers as its common sample, without keeping it) */
    const tt_reliability_spec *r = &e->spec->reliability;
    tt_sample_summary summary;
    tt_status status;
    if (model->real_cells) {
      status = tt_sample_stream_evaluate(&chain, &e->problem->system, r, tt_sample_search_seed(r),
                                         tt_sample_polish_size(r, chain.cells), 1, &summary);
    } else {
      status = tt_sample_stream_evaluate(&chain, &e->problem->system, r, r->seed,
                                         (size_t)r->samples, 1, &summary);
    }
    if (status == TT_ERR_NOMEM) e->out_of_memory = 1;
    if (status != TT_OK) return 0;
    m->energy_quantile_J = summary.energy_quantile_J;
    m->critical_velocity_quantile_mps = summary.critical_velocity_quantile_mps;
    m->arrest_probability = summary.arrest_probability;
  }
  *violation = tt_design_violation(e->spec, m);
  return 1;
}

tt_status tt_design_point_assess(const tt_problem *problem, const tt_design_spec *spec,
                                 const double *x, tt_design_point *p) {
  plain_evaluation e = {problem, spec, 0};
  tt_design_point_assess_with(problem, spec, x, evaluate_plain, &e, p);
  return e.out_of_memory ? TT_ERR_NOMEM : TT_OK;
}

int tt_design_point_feasible(const tt_design_point *point) {
  return point->exact_ok && point->exact_violation <= 0;
}
