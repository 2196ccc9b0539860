/* optimize_recheck.c: the polish and the re-check of a design for
 * reliability (optimize_recheck.h; the method in optimize.h). */
#include "optimize_recheck.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "reliability.h"
#include "study.h"

/* The Monte Carlo of the section's samples on point p (what `tether
 * reliability` gives for it); its quantities replace the exact view's
 * sampled ones.  Returns 0 when it did not run to the end. */
static int recheck_point(tt_opt_job *j, tt_design_point *p, tt_reliability_result *out) {
  memset(out, 0, sizeof *out);
  if (!p->exact_ok) return 0;
  tt_problem copy = *j->problem;
  copy.chain = p->chain;
  tt_study study;
  tt_study_init(&study);
  study.design = *j->spec;
  study.reliability = j->spec->reliability;
  /* the re-check of the search's sampled quantities: the exact walk the
   * search's sample takes, whatever reliability.model says */
  study.reliability.model = NULL;
  /* after a stop request the re-check still runs when it is short (at
   * most TT_RECHECK_AFTER_STOP cell-walks), so that even an interrupted
   * job reports its design by the re-check, never by the search's sample */
  const double work = (double)j->spec->reliability.samples * (double)p->chain.cells;
  if (j->stopped && work > TT_RECHECK_AFTER_STOP) return 0;
  const tt_reliability_options o = {j->stopped || j->options == NULL ? NULL : j->options->stop,
                                    tt_opt_threads(j), 0,
                                    j->options != NULL ? j->options->runner : NULL,
                                    NULL, 0, NULL, NULL};
  tt_diag diag;
  tt_diag_init(&diag);
  tt_status status = tt_reliability_run(&copy, &study, &o, out, &diag);
  if (status != TT_OK && o.runner != NULL) {
    /* the ranks could not (a file they cannot read, memory): the
     * re-check runs here alone, and the caller hears why */
    tt_sampling_check *c = &j->result->sampling;
    if (c->ranks_failed.code == TT_OK) c->ranks_failed = diag;
    tt_reliability_result_release(out);
    tt_reliability_options alone = o;
    alone.runner = NULL;
    tt_diag_init(&diag);
    status = tt_reliability_run(&copy, &study, &alone, out, &diag);
  }
  free(out->realisations);
  out->realisations = NULL;
  if (status != TT_OK || out->interrupted) {
    if (out->interrupted) j->stopped = 1;
    if (status == TT_ERR_NOMEM) j->out_of_memory = j->stopped = 1;
    return 0;
  }
  p->exact.energy_quantile_J = out->energy_to_failure.quantile;
  p->exact.critical_velocity_quantile_mps = out->critical_velocity.quantile;
  p->exact.arrest_probability = out->arrest.value;
  p->exact_violation = tt_design_violation(j->spec, &p->exact);
  p->gap = tt_design_point_gap(j->spec, p);
  return 1;
}

/* How far a sampled constraint's search value must move for its re-check
 * value to meet the limit: the ratio of the two (at least 1 + the
 * re-check's relative shortfall, at most 2 per round). */
static double backoff_factor(const tt_opt_job *j, tt_constraint_kind kind, const tt_design_metrics *search,
                             const tt_design_metrics *full) {
  const double s = tt_design_constraint_value(kind, search);
  const double f = tt_design_constraint_value(kind, full);
  const double shortfall = tt_design_constraint(j->spec, kind, full);
  double factor = f > 0 && s > 0 ? s / f : 2.0;
  if (factor < 1.0 + shortfall) factor = 1.0 + shortfall;
  if (!(factor <= 2.0)) factor = 2.0;
  return factor;
}

/* Step 3a (see optimize.h): the local polish of the optimum at its count on
 * the larger polish sample, whose estimate the re-check then tests. */
void tt_opt_sampled_polish(tt_opt_job *j) {
  tt_optimize_result *r = j->result;
  tt_sampling_check *c = &r->sampling;
  const size_t cells = r->optimum.chain.cells;
  c->search_samples = tt_sample_search_size(&j->spec->reliability, cells);
  c->polish_samples = tt_sample_polish_size(&j->spec->reliability, cells);
  j->samples.polishing = 1;
  tt_design_point start;
  tt_opt_assess(j, r->optimum.x, &start);
  r->optimum = start;
  if (c->polish_samples == c->search_samples || j->stopped) return;
  j->model = tt_design_model(j->spec, TT_ROLE_SEARCH);
  j->progress.stage = "sample polish";
  tt_opt_choose_free(j, start.x, 1);
  tt_opt_stage_reset(j);
  tt_stop stop;
  tt_opt_polish(j, tt_opt_polish_algorithm(j->spec), 60 * (j->vars.free_count + 2), start.x,
                &stop);
  double x[TT_VAR_COUNT];
  if (!tt_opt_stage_best(j, x, NULL)) return;
  tt_design_point polished;
  tt_opt_assess(j, x, &polished);
  if (tt_opt_exact_better(j, &polished, &r->optimum)) r->optimum = polished;
}

/* Step 3b (see optimize.h): the optimum re-checked on the full sample and,
 * while that violates a sampled constraint, polished on the common sample
 * with that constraint's limit backed off. */
void tt_opt_sampled_recheck(tt_opt_job *j) {
  tt_optimize_result *r = j->result;
  tt_sampling_check *c = &r->sampling;
  const tt_design_spec *spec = j->spec;
  for (int k = 0; k < TT_CON_COUNT; ++k) c->backoff[k] = 1.0;
  tt_design_point best = r->optimum;
  tt_reliability_result full;
  c->search = best.exact;
  if (c->search_samples == 0) {
    c->search_samples = tt_sample_search_size(&spec->reliability, best.chain.cells);
  }
  if (!recheck_point(j, &best, &full)) {
    /* no re-check: the sampled quantities are unknown, the design not
     * shown feasible */
    r->optimum.exact.energy_quantile_J = NAN;
    r->optimum.exact.critical_velocity_quantile_mps = NAN;
    r->optimum.exact.arrest_probability = NAN;
    if (r->optimum.exact_ok) r->optimum.exact_violation = fmax(r->optimum.exact_violation, 1.0);
    return;
  }
  r->optimum = best;
  c->recheck = full;
  c->recheck_ok = 1;
  tt_design_spec backed = *spec;
  for (size_t round = 0; round < TT_BACKOFF_ROUNDS && !j->stopped; ++round) {
    int violated = 0;
    for (int k = 0; k < TT_CON_COUNT; ++k) {
      const tt_constraint_kind kind = (tt_constraint_kind)k;
      if (!spec->enabled[k] || !tt_constraint_sampled(kind)) continue;
      if (tt_design_excess(spec, kind, tt_design_constraint(spec, kind, &r->optimum.exact)) <= 0) {
        continue;
      }
      violated = 1;
      c->backoff[k] *= backoff_factor(j, kind, &c->search, &r->optimum.exact);
      backed.limit[k] = spec->limit[k] * c->backoff[k];
      if (kind == TT_CON_ARREST_PROBABILITY_MIN && backed.limit[k] > 1.0) backed.limit[k] = 1.0;
    }
    if (!violated) break;
    j->spec = &backed;
    j->model = tt_design_model(j->spec, TT_ROLE_SEARCH);
    j->progress.stage = "reliability polish";
    tt_opt_choose_free(j, r->optimum.x, 1);
    tt_opt_stage_reset(j);
    size_t budget = tt_opt_share((size_t)spec->max_evaluations, 0.1);
    if (budget < 200) budget = 200;
    tt_stop stop;
    tt_opt_polish(j, tt_opt_polish_algorithm(spec), budget, r->optimum.x, &stop);
    double x[TT_VAR_COUNT];
    const int have = tt_opt_stage_best(j, x, NULL);
    j->spec = spec;
    c->polish_rounds += 1;
    if (!have) break;
    tt_design_point polished;
    tt_opt_assess(j, x, &polished);
    const tt_design_metrics search = polished.exact;
    if (!recheck_point(j, &polished, &full)) break;
    if (tt_opt_exact_better(j, &polished, &r->optimum)) {
      r->optimum = polished;
      c->search = search;
      c->recheck = full;
    }
  }
  c->passed = 1;
  for (int k = 0; k < TT_CON_COUNT; ++k) {
    const tt_constraint_kind kind = (tt_constraint_kind)k;
    if (spec->enabled[k] && tt_constraint_sampled(kind) &&
        tt_design_excess(spec, kind, tt_design_constraint(spec, kind, &r->optimum.exact)) > 0) {
      c->passed = 0;
    }
  }
  const tt_distribution *d = spec->objective == TT_OBJECTIVE_ENERGY_QUANTILE ? &c->recheck.energy_to_failure
                             : spec->objective == TT_OBJECTIVE_CRITICAL_VELOCITY_QUANTILE
                                 ? &c->recheck.critical_velocity
                                 : NULL;
  c->objective_agrees = 1;
  if (d != NULL) {
    /* the search's own interval, from the polish sample at the optimum */
    tt_design_metrics m;
    if (!tt_opt_sample_design(j, &r->optimum.chain, &m)) return;
    const double *sorted = spec->objective == TT_OBJECTIVE_ENERGY_QUANTILE ? j->samples.energies
                                                                           : j->samples.velocities;
    tt_quantile_interval(sorted, tt_opt_sample_size(j, r->optimum.chain.cells),
                         spec->reliability.quantile, &c->search_low, &c->search_high);
    const double v = tt_design_objective_value(spec, &c->search);
    const double hs = 0.5 * (c->search_high - c->search_low);
    const double hr = 0.5 * (d->quantile_high - d->quantile_low);
    c->objective_agrees = fabs(v - d->quantile) <= sqrt(hs * hs + hr * hr);
  }
}
