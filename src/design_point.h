/* design_point.h: the assessment of one design point: both models' view
 * of a design at its whole cell count, and how far the approximate
 * model's objective is from the exact one's (MODEL.md section 6).
 *
 * The optimization job assesses its start, its candidates and its optimum
 * this way, counting the evaluations as its own
 * (tt_design_point_assess_with); the Pareto sweep and the review assess a
 * design given by a file (tt_design_point_assess).  The sampled quantities
 * of a design for reliability come from the search model on the polish
 * sample and from the re-check model on the section's samples, as the
 * optimization job reports its optimum.  Pure functions of plain data. */
#ifndef TT_DESIGN_POINT_H
#define TT_DESIGN_POINT_H

#include "chain.h"
#include "design.h"
#include "model.h"
#include "problem.h"
#include "status.h"

/* A design point with both models' view of it. */
typedef struct {
  double x[TT_VAR_COUNT];
  tt_chain chain;              /* cells = the whole number evaluated exactly */
  tt_design_metrics approx;
  tt_design_metrics exact;
  int approx_ok, exact_ok;     /* the model could evaluate it */
  double approx_violation, exact_violation; /* worst scaled g */
  double gap;                  /* (approx - exact) / |exact| of the objective */
} tt_design_point;

/* Evaluates design x by `model`: returns 1 with its metrics and its worst
 * scaled constraint value, 0 when the model failed on it. */
typedef int (*tt_point_evaluator)(void *user, const tt_model_type *model, const double *x,
                                  tt_design_metrics *m, double *violation);

/* Both models' view of design x of `problem`'s design section at its whole
 * cell count (the point's violations by tt_design_violation).  Pure.
 * Returns TT_OK, or TT_ERR_NOMEM when an evaluation ran out of memory:
 * the point then says nothing about the design (a model that fails on the
 * design is TT_OK with approx_ok or exact_ok 0). */
tt_status tt_design_point_assess(const tt_problem *problem, const tt_design_spec *spec,
                                 const double *x, tt_design_point *point);

/* The same assessment through `eval` (called once per model, the
 * approximate one first), for a caller that counts its evaluations. */
void tt_design_point_assess_with(const tt_problem *problem, const tt_design_spec *spec,
                                 const double *x, tt_point_evaluator eval, void *user,
                                 tt_design_point *point);

/* Whether the point is feasible by the exact model (within the
 * feasibility tolerance its violation was computed with). */
int tt_design_point_feasible(const tt_design_point *point);

/* (approx - exact) / |exact| of the spec's objective at the point; HUGE_VAL
 * when a model failed or the exact value is 0 and the approximate one not. */
double tt_design_point_gap(const tt_design_spec *spec, const tt_design_point *point);

#endif
