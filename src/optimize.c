/* optimize.c: the optimization job's steps (method in optimize.h): the
 * start and the objective's scale, the profile (optimize_profile.c), the
 * refinement of the best counts, the exact re-check and polish, the polish
 * and re-check of a design for reliability (optimize_recheck.c), the
 * truth check (optimize_truth.c), the verdict and the diagnosis of
 * an infeasible problem.  The stage driver is optimize_job.c. */
#include "optimize.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "optimize_job.h"
#include "optimize_truth.h"
#include "optimize_profile.h"
#include "optimize_recheck.h"

/* Refines the design of profile entry e at its count (global stage, then
 * the local polish from its result and from the entry); returns the best
 * design by the exact model in *point. */
static void refine(tt_opt_job *j, const tt_profile_entry *e, size_t global_budget, size_t local_budget,
                   tt_design_point *point) {
  const tt_design_spec *spec = j->spec;
  tt_optimize_result *r = j->result;
  const int has_local = spec->local_algorithm != TT_ALGORITHM_NONE;
  const int has_global = spec->algorithm != TT_ALGORITHM_LN_COBYLA || !has_local;
  double starts[2][TT_VAR_COUNT];
  int count = 0;
  memcpy(starts[count++], e->x, sizeof starts[0]);
  if (has_global) {
    j->progress.stage = "global";
    double x[TT_VAR_COUNT];
    memcpy(x, e->x, sizeof x);
    tt_opt_choose_free(j, x, 1);
    tt_opt_stage_reset(j);
    tt_opt_run_stage(j, spec->algorithm, global_budget, x, 0.0, &r->run.stop[TT_STAGE_GLOBAL]);
    if (tt_opt_stage_best(j, x, NULL) && memcmp(x, e->x, sizeof x) != 0) memcpy(starts[count++], x, sizeof x);
  } else {
    r->run.stop[TT_STAGE_GLOBAL] = TT_STOP_NONE;
  }
  int have = 0;
  tt_design_point best;
  memset(&best, 0, sizeof best);
  for (int s = 0; s < count; ++s) {
    double x[TT_VAR_COUNT];
    memcpy(x, starts[s], sizeof x);
    if (has_local) {
      j->progress.stage = "local";
      tt_opt_choose_free(j, x, 1);
      tt_opt_stage_reset(j);
      tt_opt_polish(j, spec->local_algorithm, local_budget / (size_t)count, x,
                    &r->run.stop[TT_STAGE_LOCAL]);
      tt_opt_stage_best(j, x, NULL);
    } else {
      r->run.stop[TT_STAGE_LOCAL] = TT_STOP_NONE;
    }
    tt_design_point p;
    tt_opt_assess(j, x, &p);
    if (!have || tt_opt_exact_better(j, &p, &best)) best = p;
    have = 1;
  }
  *point = best;
}

/* The centre of the box (cells rounded), for the objective's scale. */
static void centre(const tt_opt_job *j, double *x) {
  for (size_t k = 0; k < j->spec->variable_count; ++k) {
    x[k] = 0.5 * (j->spec->variables[k].min + j->spec->variables[k].max);
    if (k == j->vars.cells_index) x[k] = floor(x[k] + 0.5);
  }
}

static tt_status run_job(const tt_problem *problem, const tt_design_spec *spec, tt_opt_goal g,
                         const tt_optimize_options *options, int diagnose,
                         tt_optimize_result *result, tt_diag *diag);

/* For every violated constraint of the reported optimum: the job without
 * it, optimizing its quantity (the limit that would make the problem
 * feasible), and the constraints active there (what it conflicts with). */
static void diagnose_infeasible(tt_opt_job *j) {
  tt_optimize_result *r = j->result;
  const tt_design_spec *spec = j->spec;
  for (int c = 0; c < TT_CON_COUNT && !j->stopped; ++c) {
    if (!r->violated[c] || c == TT_CON_TAILORING) continue;
    const tt_constraint_kind kind = (tt_constraint_kind)c;
    tt_design_spec relaxed = *spec;
    relaxed.enabled[c] = 0;
    const tt_opt_goal sub = {kind, tt_constraint_upper(kind)};
    tt_optimize_options quiet = {j->options != NULL ? j->options->stop : NULL, NULL, NULL, 1.0,
                                 tt_opt_threads(j), 1, NULL};
    tt_optimize_result s;
    j->progress.stage = "diagnosis";
    const tt_status status = run_job(j->problem, &relaxed, sub, &quiet, 0, &s, NULL);
    if (status == TT_ERR_NOMEM) j->out_of_memory = j->stopped = 1;
    r->run.evaluations += s.run.evaluations;
    r->diagnosis_evaluations += s.run.evaluations;
    r->run.approx_evaluations += s.run.approx_evaluations;
    r->run.exact_evaluations += s.run.exact_evaluations;
    r->run.failed_evaluations += s.run.failed_evaluations;
    r->approx_time_s += s.approx_time_s;
    r->exact_time_s += s.exact_time_s;
    if (status == TT_OK && s.run.status != TT_RUN_INTERRUPTED && s.optimum.exact_ok) {
      tt_relaxation *x = &r->relaxations[r->relaxation_count++];
      memset(x, 0, sizeof *x);
      x->constraint = kind;
      x->feasible = tt_design_point_feasible(&s.optimum);
      x->best_value = tt_design_constraint_value(kind, &s.optimum.exact);
      memcpy(x->x, s.optimum.x, sizeof x->x);
      x->cells = s.optimum.chain.cells;
      for (int k = 0; k < TT_CON_COUNT; ++k) {
        if (!relaxed.enabled[k]) continue;
        const double margin = -tt_design_constraint(&relaxed, (tt_constraint_kind)k,
                                                    &s.optimum.exact);
        x->conflicts[k] = margin <= TT_ACTIVE_MARGIN;
      }
    } else if (s.run.status == TT_RUN_INTERRUPTED) {
      j->stopped = 1;
    }
    tt_optimize_result_release(&s);
  }
}

/* The job's state before its first evaluation, and the result's. */
static void job_init(tt_opt_job *j, const tt_problem *problem, const tt_design_spec *spec,
                     tt_opt_goal g, const tt_optimize_options *options,
                     tt_optimize_result *result) {
  memset(result, 0, sizeof *result);
  tt_run_summary_init(&result->run);
  result->spec = spec;
  memset(j, 0, sizeof *j);
  j->problem = problem;
  j->spec = spec;
  j->options = options;
  j->result = result;
  j->goal = g;
  j->model = tt_design_model(j->spec, TT_ROLE_SEARCH);
  j->recording = 1;
  j->progress.started_s = tt_opt_now_s();
  j->progress.last_s = j->progress.started_s;
  j->best.least_violation = HUGE_VAL;
  j->vars.cells_index = spec->variable_count;
  for (size_t k = 0; k < spec->variable_count; ++k) {
    if (spec->variables[k].kind == TT_VAR_CELLS) j->vars.cells_index = k;
  }
  tt_opt_reset_bounds(j);
  for (int c = 0; c < TT_CON_COUNT; ++c) {
    if (!spec->enabled[c]) continue;
    j->constraints[j->constraint_count++] = (tt_constraint_kind)c;
  }
  j->sampling = tt_design_needs_sampling(spec) ||
                (g.quantity < TT_CON_COUNT && tt_constraint_sampled(g.quantity));
  if (j->sampling) {
    j->samples.seed = tt_sample_search_seed(&spec->reliability);
    result->sampling.run = 1;
    result->sampling.search_seed = j->samples.seed;
  }
}

/* The start, evaluated for the report (never used by the search), and the
 * objective's scale, from the centre of the box. */
static void assess_start(tt_opt_job *j) {
  double x[TT_VAR_COUNT] = {0};
  tt_design_start(j->problem, j->spec, x);
  j->progress.stage = "start";
  tt_opt_assess(j, x, &j->result->start);
  j->objective_scale = 1.0;
  double xc[TT_VAR_COUNT] = {0}, gc[TT_CON_COUNT];
  tt_design_metrics m;
  centre(j, xc);
  if (tt_opt_evaluate(j, tt_design_model(j->spec, TT_ROLE_SEARCH), xc, &m, gc)) {
    const double v = fabs(tt_opt_goal_value(j, &m));
    if (v > 0 && isfinite(v)) j->objective_scale = v;
  }
  memcpy(j->vars.base_x, xc, sizeof xc);
}

/* Step 1: the profile over the whole cell counts (one count when cells is
 * not free), handed to the result.  Returns 0 when memory ran out. */
static int profile_step(tt_opt_job *j, tt_opt_profile *p) {
  const tt_design_spec *spec = j->spec;
  tt_optimize_result *result = j->result;
  size_t nmin, nmax;
  if (j->vars.cells_index < spec->variable_count) {
    nmin = (size_t)ceil(spec->variables[j->vars.cells_index].min);
    nmax = (size_t)floor(spec->variables[j->vars.cells_index].max);
  } else {
    nmin = nmax = j->problem->chain.cells;
  }
  if (nmin < 1) nmin = 1;
  if (nmax < nmin) nmax = nmin;
  j->recording = 0;
  const double profile_started = tt_opt_now_s();
  const int built = tt_opt_profile_build(j, nmin, nmax, p);
  result->profile_time_s = tt_opt_now_s() - profile_started;
  j->recording = 1;
  j->progress.counts_total = 0;
  if (!built) {
    free(p->entries);
    p->entries = NULL;
    return 0;
  }
  result->profile = p->entries;
  result->profile_count = p->count;
  result->run.stop[TT_STAGE_INTEGER] =
      j->stopped ? TT_STOP_INTERRUPTED
                 : result->profile_bracketed ? TT_STOP_BRACKETED : TT_STOP_PROFILED;
  return 1;
}

/* Step 2: the refinement of the best counts; the best design by the exact
 * model becomes the approximate optimum and, for now, the optimum. */
static void refine_step(tt_opt_job *j, const tt_opt_profile *p) {
  tt_optimize_result *result = j->result;
  size_t picks[TT_CANDIDATES];
  const size_t picked = tt_opt_pick_candidates(j, p, picks);
  tt_design_point best;
  memset(&best, 0, sizeof best);
  int have_best = 0;
  const size_t total = (size_t)j->spec->max_evaluations;
  for (size_t k = 0; k < picked && !j->stopped; ++k) {
    tt_design_point point;
    refine(j, &p->entries[picks[k]], tt_opt_share(total, 0.5) / picked,
           tt_opt_share(total, 0.2) / picked, &point);
    if (!have_best || tt_opt_exact_better(j, &point, &best)) {
      best = point;
      have_best = 1;
    }
  }
  if (!have_best) {
    /* nothing was refined (interrupted early): the best profile point, or the start */
    if (picked > 0) tt_opt_assess(j, p->entries[picks[0]].x, &best);
    else best = result->start;
  }
  for (int stage = TT_STAGE_GLOBAL; stage <= TT_STAGE_LOCAL; ++stage) {
    if (result->run.stop[stage] == TT_STOP_NOT_RUN) {
      result->run.stop[stage] = j->stopped ? TT_STOP_SKIPPED : TT_STOP_NONE;
    }
  }
  result->approx_optimum = best;
  result->optimum = best;
}

/* Step 3: the exact re-check of the approximate optimum, and an exact
 * polish when it fails. */
static void exact_recheck_step(tt_opt_job *j) {
  const tt_design_spec *spec = j->spec;
  tt_optimize_result *result = j->result;
  tt_design_point best = result->approx_optimum;
  const int recheck_failed = !tt_design_point_feasible(&best) ||
                             !(fabs(best.gap) <= spec->recheck_tolerance);
  if (!recheck_failed || j->stopped) {
    result->run.stop[TT_STAGE_EXACT_POLISH] = j->stopped ? TT_STOP_SKIPPED : TT_STOP_NOT_NEEDED;
    return;
  }
  j->model = tt_design_model(j->spec, TT_ROLE_REFERENCE);
  j->progress.stage = "exact polish";
  tt_opt_choose_free(j, best.x, 1);
  tt_opt_stage_reset(j);
  size_t budget = tt_opt_share((size_t)spec->max_evaluations, 0.1);
  if (budget < 200) budget = 200;
  tt_opt_polish(j, tt_opt_polish_algorithm(spec), budget, best.x,
                &result->run.stop[TT_STAGE_EXACT_POLISH]);
  double xe[TT_VAR_COUNT];
  const int have = tt_opt_stage_best(j, xe, NULL);
  j->model = tt_design_model(j->spec, TT_ROLE_SEARCH);
  if (have) {
    tt_design_point polished;
    tt_opt_assess(j, xe, &polished);
    if (tt_opt_exact_better(j, &polished, &best)) result->optimum = polished;
  }
  result->run.exact_polished = 1;
}

/* The verdict on the optimum: its status and the constraints it violates
 * by the exact model (and the lumped truth check when that judges).
 * Returns 1 when it is feasible. */
static int verdict(tt_opt_job *j) {
  const tt_design_spec *spec = j->spec;
  tt_optimize_result *result = j->result;
  const int feasible = tt_design_point_feasible(&result->optimum) &&
                       !(result->lumped.judges && !result->lumped.met);
  result->run.status = j->stopped ? TT_RUN_INTERRUPTED : feasible ? TT_RUN_OPTIMIZED : TT_RUN_INFEASIBLE;
  if (result->optimum.exact_ok) {
    for (size_t c = 0; c < j->constraint_count; ++c) {
      const tt_constraint_kind kind = j->constraints[c];
      result->violated[kind] =
          tt_design_excess(spec, kind, tt_design_constraint(spec, kind, &result->optimum.exact)) > 0;
    }
    if (result->lumped.judges && !result->lumped.met) {
      result->violated[TT_CON_CRITICAL_VELOCITY_MIN] = 1;
    }
  }
  return feasible;
}

/* The job (the steps of optimize.h); diagnose: the top-level job, which
 * runs the lumped truth check (unless skipped) and the diagnosis of an
 * infeasible problem. */
static tt_status run_job(const tt_problem *problem, const tt_design_spec *spec, tt_opt_goal g,
                         const tt_optimize_options *options, int diagnose,
                         tt_optimize_result *result, tt_diag *diag) {
  tt_opt_job j;
  job_init(&j, problem, spec, g, options, result);
  assess_start(&j);

  /* 1: the profile; 2: refinement of the best counts */
  tt_opt_profile p = {NULL, 0, 0};
  if (!profile_step(&j, &p)) {
    tt_opt_samples_release(&j);
    return tt_diag_set(diag, TT_ERR_NOMEM, problem->path, 0, 0, "out of memory for the profile");
  }
  refine_step(&j, &p);

  /* 3: the exact re-check, and an exact polish when it fails */
  exact_recheck_step(&j);

  /* 3a, 3b: the polish of a design for reliability on a larger sample,
   * and its re-check on the section's own */
  if (j.sampling && !j.stopped) tt_opt_sampled_polish(&j);
  if (j.sampling) tt_opt_sampled_recheck(&j);

  /* 3c: the truth check with the tether's inertia */
  /* (steered, tt_optimize_run's rounds run it) */
  if (!tt_design_steered(spec) &&
      ((diagnose && !(options != NULL && options->skip_lumped_recheck)) || spec->truth_model != NULL) &&
      result->optimum.exact_ok && !j.stopped) {
    tt_optimize_truth_check(problem, spec, &result->optimum, options != NULL ? options->stop : NULL,
                            &result->lumped);
    /* a truth check that could not run for want of memory is no verdict
     * on the design: the job fails rather than report it */
    if (result->lumped.status == TT_ERR_NOMEM) j.out_of_memory = 1;
  }
  const int feasible = verdict(&j);
  /* 4: what would make an infeasible problem feasible (not when the truth
   * model could not judge the optimum: that is no constraint to relax) */
  const int judged = !(result->lumped.judges && result->lumped.status != TT_OK);
  if (!feasible && !j.stopped && diagnose && judged) {
    diagnose_infeasible(&j);
    if (j.stopped) result->run.status = TT_RUN_INTERRUPTED;
  }
  result->run_time_s = tt_opt_now_s() - j.progress.started_s;
  tt_opt_samples_release(&j);
  if (j.out_of_memory) {
    return tt_diag_set(diag, TT_ERR_NOMEM, problem->path, 0, 0, "out of memory optimizing");
  }
  return TT_OK;
}

/* ---- the truth-steered search (step 3c when steered) ------------------------ */

/* The inertia rule's cases at point p by the reference model with the
 * round's overshoot factors; 0 when it cannot say (velocities NaN). */
static int rule_cases(const tt_problem *problem, const tt_design_spec *spec, const tt_design_point *p,
                      tt_inertia_case *cases) {
  const size_t n = 1 + problem->load_case_count;
  if (tt_design_inertia_cases(problem, spec, tt_model_for_role(TT_ROLE_REFERENCE), &p->chain,
                              (double)p->chain.cells, cases) == TT_OK) {
    return 1;
  }
  memset(cases, 0, n * sizeof *cases);
  for (size_t k = 0; k < n; ++k) cases[k].velocity_mps = NAN;
  return 0;
}

/* The corrections after failing round r, aimed past each failing case's
 * limit by twice the truth model's own resolution (so that the next truth
 * value meets it by more than its noise): a just-taut case with a steady
 * force takes the overshoot factor with which the rule gives the truth
 * value at r's optimum (F1/Feff where the truth model fails it at any
 * velocity), extrapolated by half its step, never less than before; any
 * other case's velocity factor grows by the ratio of its corrected
 * estimate to the truth value, at
 * least by its shortfall, at most 2 x per round (the first order of space
 * mapping, as the reliability re-check's back-off). */
static void back_off(const tt_design_spec *spec, const tt_truth_round *r,
                     const tt_inertia_case *cases, const double *required, size_t n,
                     double *beta, double *overshoot) {
  const double margin = 2.0 * tt_design_model(spec, TT_ROLE_TRUTH)->critical_tolerance;
  for (size_t k = 0; k < n; ++k) {
    beta[k] = r->correction[k];
    overshoot[k] = r->overshoot[k];
    if (tt_truth_case_met(spec, required[k], r->truth_mps[k])) continue;
    /* the margin on the velocity the next round is aimed at */
    const double from_truth =
        isfinite(r->fast_mps[k]) ? tt_inertia_overshoot_for(&cases[k], r->truth_mps[k] / (1.0 + margin))
                                 : (double)NAN;
    if (isfinite(from_truth)) {
      /* D grows with the design the rounds move to (a stronger primary,
       * a higher overshoot), so the plain update closes the gap only by
       * a factor of about 4 a round: it is extrapolated by half its step,
       * and the bisection rounds take back what that overdoes */
      if (from_truth > overshoot[k]) overshoot[k] = from_truth + 0.5 * (from_truth - overshoot[k]);
      continue;
    }
    const double estimate = r->fast_mps[k] / r->correction[k];
    const double shortfall = required[k] > TT_TRUTH_AT_REST ? 1.0 - r->truth_mps[k] / required[k] : 1.0;
    double factor = r->truth_mps[k] > 0 ? estimate / r->truth_mps[k] : 2.0;
    if (!(factor >= 1.0 + shortfall)) factor = 1.0 + shortfall;
    factor *= 1.0 + margin;
    if (!(factor <= 2.0)) factor = 2.0;
    beta[k] = r->correction[k] * factor;
  }
}

/* The corrections of a bisection round between the last failing and the
 * best passing ones (each with its round's truth values), in beta and
 * over: a just-taut case whose truth values bracket its requirement
 * takes the overshoot factor interpolated to its target (regula falsi,
 * kept within the inner 80 % of the bracket), every other factor the
 * geometric mean.  Returns 0 when no factor is 1 % apart. */
static int bracket_step(const tt_design_spec *spec, const double *required, size_t n,
                        const double *pass_beta, const double *fail_beta, const double *pass_over,
                        const double *fail_over, const double *pass_truth,
                        const double *fail_truth, double *beta, double *over) {
  const double margin = 2.0 * tt_design_model(spec, TT_ROLE_TRUTH)->critical_tolerance;
  int apart = 0;
  for (size_t k = 0; k < n; ++k) {
    beta[k] = sqrt(pass_beta[k] * fail_beta[k]);
    over[k] = sqrt(pass_over[k] * fail_over[k]);
    const double target = required[k] * (1.0 + margin);
    if (required[k] > TT_TRUTH_AT_REST && pass_over[k] > fail_over[k] &&
        fail_truth[k] < target && pass_truth[k] > target) {
      double t = (target - fail_truth[k]) / (pass_truth[k] - fail_truth[k]);
      t = fmin(0.9, fmax(0.1, t));
      over[k] = fail_over[k] + t * (pass_over[k] - fail_over[k]);
    }
    if (pass_beta[k] > fail_beta[k] * (1.0 + 1e-2) || pass_over[k] > fail_over[k] * (1.0 + 1e-2)) {
      apart = 1;
    }
  }
  return apart;
}

/* One progress line for a round's step (shown whatever the interval). */
static void round_progress(const tt_optimize_options *options, size_t round, const char *what,
                           size_t evaluations, double started_s) {
  if (options == NULL || options->progress == NULL) return;
  char stage[64];
  snprintf(stage, sizeof stage, "truth round %zu: %s", round + 1, what);
  tt_optimize_progress p;
  memset(&p, 0, sizeof p);
  p.evaluations = evaluations;
  p.best_objective = NAN;
  p.elapsed_s = tt_opt_now_s() - started_s;
  p.stage = stage;
  options->progress(&p, options->progress_user);
}

/* The evaluation counts of round result s added to the totals t. */
static void add_counts(tt_optimize_result *t, const tt_optimize_result *s) {
  t->run.evaluations += s->run.evaluations;
  t->run.approx_evaluations += s->run.approx_evaluations;
  t->run.exact_evaluations += s->run.exact_evaluations;
  t->run.failed_evaluations += s->run.failed_evaluations;
  t->approx_time_s += s->approx_time_s;
  t->exact_time_s += s->exact_time_s;
}

/* Point o's velocity quantities replaced by truth check t's, so that
 * every constraint, the objective and the report read them. */
static void apply_truth(const tt_problem *problem, const tt_design_spec *spec,
                        const tt_truth_check *t, tt_design_point *o) {
  tt_design_set_case_velocities(problem, t->case_critical_mps, &o->exact);
  if (isfinite(t->arrested_snap_energy_J)) o->exact.arrested_snap_energy_J = t->arrested_snap_energy_J;
  o->exact_violation = tt_design_violation(spec, &o->exact);
  o->gap = tt_design_point_gap(spec, o);
}

/* Whether point p meets every constraint once truth check t (which
 * answered) has replaced its velocity quantities, and its objective
 * then. */
static int truth_feasible(const tt_problem *problem, const tt_design_spec *spec,
                          const tt_design_point *p, const tt_truth_check *t, double *objective) {
  tt_design_point judged = *p;
  apply_truth(problem, spec, t, &judged);
  *objective = tt_design_objective_value(spec, &judged.exact);
  return tt_design_point_feasible(&judged);
}

/* The optimum of record judged by the truth check (apply_truth), then
 * the verdict. */
static void judge_by_truth(const tt_problem *problem, const tt_design_spec *spec, int stopped,
                           tt_optimize_result *r) {
  tt_design_point *o = &r->optimum;
  const tt_truth_check *t = &r->lumped;
  const int answered = t->run && t->status == TT_OK && !t->interrupted;
  if (answered && o->exact_ok) apply_truth(problem, spec, t, o);
  /* no verdict is no pass: a caller that reads feasibility alone (a
   * Pareto point) must not take this design */
  if (!answered) o->exact_violation = fmax(o->exact_violation, 1.0);
  const int feasible = answered && t->met && tt_design_point_feasible(o);
  r->run.status = stopped ? TT_RUN_INTERRUPTED : feasible ? TT_RUN_OPTIMIZED : TT_RUN_INFEASIBLE;
  memset(r->violated, 0, sizeof r->violated);
  if (o->exact_ok) {
    for (int c = 0; c < TT_CON_COUNT; ++c) {
      if (!spec->enabled[c]) continue;
      const tt_constraint_kind kind = (tt_constraint_kind)c;
      r->violated[c] = tt_design_excess(spec, kind, tt_design_constraint(spec, kind, &o->exact)) > 0;
    }
  }
}

/* Round r's record of its search's result s (searched with round_spec)
 * and the truth check of its optimum, also of a least violating one (the
 * rule can be off either way: the truth model may pass it); the rule's
 * cases at the optimum in `cases`.  Returns the truth check's status. */
static tt_status check_round(const tt_problem *problem, const tt_design_spec *spec,
                             const tt_design_spec *round_spec, const tt_optimize_result *s,
                             const volatile sig_atomic_t *stop, tt_truth_round *r,
                             tt_inertia_case *cases, tt_truth_check *check,
                             tt_truth_steering *st) {
  const size_t n = 1 + problem->load_case_count;
  r->status = s->run.status;
  r->cells = s->optimum.chain.cells;
  memcpy(r->x, s->optimum.x, sizeof r->x);
  r->objective = tt_design_objective_value(spec, &s->optimum.exact);
  rule_cases(problem, round_spec, &s->optimum, cases);
  for (size_t k = 0; k < n; ++k) {
    r->fast_mps[k] = cases[k].velocity_mps;
    r->truth_mps[k] = NAN;
  }
  memset(check, 0, sizeof *check);
  if (s->run.status == TT_RUN_INTERRUPTED || !s->optimum.exact_ok) return TT_OK;
  const double started = tt_opt_now_s();
  tt_optimize_truth_check(problem, round_spec, &s->optimum, stop, check);
  st->truth_time_s += tt_opt_now_s() - started;
  st->truth_evaluations += check->searches;
  r->truth_ok = check->status == TT_OK && !check->interrupted;
  memcpy(r->truth_mps, check->case_critical_mps, n * sizeof *r->truth_mps);
  if (r->truth_ok) {
    const int feasible = truth_feasible(problem, spec, &s->optimum, check, &r->objective);
    r->passed = check->met && feasible;
  }
  return check->status;
}

/* Step 3c steered (optimize.h): rounds of the whole search with the
 * inertia rule's corrections, each optimum checked by the truth model,
 * back-off while it fails, bisection between the last failing and the
 * first passing corrections; the best passing optimum is the optimum of
 * record (else the last round's, infeasible). */
static tt_status steer(const tt_problem *problem, const tt_design_spec *spec,
                       const tt_optimize_options *options, tt_optimize_result *result,
                       tt_diag *diag) {
  const tt_opt_goal g = {TT_CON_COUNT, tt_objective_minimised(spec->objective)};
  const volatile sig_atomic_t *stop = options != NULL ? options->stop : NULL;
  const double started = tt_opt_now_s();
  const size_t n = 1 + problem->load_case_count;
  tt_truth_steering st;
  memset(&st, 0, sizeof st);
  st.run = 1;
  st.adopted = -1;
  double required[1 + TT_LOAD_CASES_MAX], beta[1 + TT_LOAD_CASES_MAX];
  double pass_beta[1 + TT_LOAD_CASES_MAX], fail_beta[1 + TT_LOAD_CASES_MAX];
  double over[1 + TT_LOAD_CASES_MAX], pass_over[1 + TT_LOAD_CASES_MAX];
  double fail_over[1 + TT_LOAD_CASES_MAX], pass_truth[1 + TT_LOAD_CASES_MAX];
  double fail_truth[1 + TT_LOAD_CASES_MAX];
  tt_inertia_case cases[1 + TT_LOAD_CASES_MAX];
  tt_truth_requirements(problem, spec, required);
  for (size_t k = 0; k < n; ++k) {
    beta[k] = tt_design_truth_correction(spec, k);
    over[k] = tt_design_truth_overshoot(spec, k);
  }
  int have_pass = 0, have_fail = 0, have_best = 0, have_last = 0, stopped = 0;
  size_t backoffs = 0, bisections = 0;
  tt_optimize_result best, last, totals;
  tt_truth_check best_check, last_check;
  memset(&totals, 0, sizeof totals);
  memset(&last_check, 0, sizeof last_check);
  tt_status status = TT_OK;
  tt_design_spec *round_spec = malloc(sizeof *round_spec);
  if (round_spec == NULL) {
    memset(result, 0, sizeof *result);
    return tt_diag_set(diag, TT_ERR_NOMEM, problem->path, 0, 0, "out of memory optimizing");
  }
  while (st.round_count < TT_TRUTH_ROUNDS_MAX) {
    const size_t index = st.round_count;
    tt_truth_round *r = &st.rounds[index];
    memset(r, 0, sizeof *r);
    r->kind = index == 0 ? TT_TRUTH_SEARCH : bisections > 0 ? TT_TRUTH_BISECTION : TT_TRUTH_BACKOFF;
    memcpy(r->correction, beta, n * sizeof *beta);
    memcpy(r->overshoot, over, n * sizeof *over);
    *round_spec = *spec;
    memcpy(round_spec->truth_correction, beta, n * sizeof *beta);
    memcpy(round_spec->truth_overshoot, over, n * sizeof *over);
    const double t0 = tt_opt_now_s();
    round_progress(options, index, "search", totals.run.evaluations, started);
    tt_optimize_result s;
    status = run_job(problem, round_spec, g, options, 0, &s, diag);
    add_counts(&totals, &s);
    if (status != TT_OK) {
      tt_optimize_result_release(&s);
      break;
    }
    st.round_count++;
    round_progress(options, index, "truth check", totals.run.evaluations, started);
    tt_truth_check check;
    if (check_round(problem, spec, round_spec, &s, stop, r, cases, &check, &st) == TT_ERR_NOMEM) {
      status = TT_ERR_NOMEM;
    }
    r->time_s = tt_opt_now_s() - t0;
    stopped = s.run.status == TT_RUN_INTERRUPTED || check.interrupted || (stop != NULL && *stop);
    if (r->passed) {
      memcpy(pass_beta, beta, n * sizeof *beta);
      memcpy(pass_over, over, n * sizeof *over);
      memcpy(pass_truth, r->truth_mps, n * sizeof *pass_truth);
      have_pass = 1;
      if (!have_best || tt_design_better(spec, r->objective, st.rounds[st.adopted].objective)) {
        if (have_best) tt_optimize_result_release(&best);
        best = s;
        best_check = check;
        st.adopted = (int)index;
        have_best = 1;
      } else {
        tt_optimize_result_release(&s);
      }
    } else {
      if (r->truth_ok) {
        memcpy(fail_beta, beta, n * sizeof *beta);
        memcpy(fail_over, over, n * sizeof *over);
        memcpy(fail_truth, r->truth_mps, n * sizeof *fail_truth);
        have_fail = 1;
      }
      if (have_last) tt_optimize_result_release(&last);
      last = s;
      last_check = check;
      have_last = 1;
    }
    /* the next round, if any: none after a stop, a search the corrections
     * left without a feasible design, a truth model that could not answer,
     * or a first round that passed */
    if (stopped || status != TT_OK || s.run.status != TT_RUN_OPTIMIZED) break;
    if (!r->passed && !r->truth_ok) break;
    if (have_pass && !have_fail) break;
    if (have_pass) {
      if (bisections == TT_TRUTH_BISECTIONS) break;
      if (!bracket_step(spec, required, n, pass_beta, fail_beta, pass_over, fail_over, pass_truth,
                        fail_truth, beta, over)) {
        break;
      }
      ++bisections;
    } else {
      if (backoffs == TT_TRUTH_BACKOFFS) break;
      back_off(spec, r, cases, required, n, beta, over);
      ++backoffs;
    }
  }
  free(round_spec);
  if (have_best) {
    if (have_last) tt_optimize_result_release(&last);
    *result = best;
    result->lumped = best_check;
  } else if (have_last) {
    *result = last;
    result->lumped = last_check;
  } else {
    memset(result, 0, sizeof *result);
    tt_run_summary_init(&result->run);
    result->run.status = TT_RUN_NOT_RUN;
  }
  result->spec = spec;
  /* the counts of the adopted round stay the result's (its history and
   * profile); those of every round are the steering's */
  st.evaluations_all_rounds = totals.run.evaluations;
  result->approx_time_s = totals.approx_time_s;
  result->exact_time_s = totals.exact_time_s;
  result->steering = st;
  judge_by_truth(problem, spec, stopped, result);
  result->run_time_s = tt_opt_now_s() - started;
  return status;
}

tt_status tt_optimize_run(const tt_problem *problem, const tt_design_spec *spec,
                          const tt_optimize_options *options, tt_optimize_result *result,
                          tt_diag *diag) {
  if (!spec->present || spec->variable_count == 0) {
    memset(result, 0, sizeof *result);
    return tt_diag_set(diag, TT_ERR_INVALID, problem->path, 0, 0,
                       "the problem has no design: section to optimize");
  }
  if (tt_design_steered(spec)) return steer(problem, spec, options, result, diag);
  const tt_opt_goal g = {TT_CON_COUNT, tt_objective_minimised(spec->objective)};
  return run_job(problem, spec, g, options, 1, result, diag);
}

void tt_optimize_result_release(tt_optimize_result *result) {
  free(result->history);
  free(result->profile);
  result->history = NULL;
  result->history_count = 0;
  result->profile = NULL;
  result->profile_count = 0;
}
