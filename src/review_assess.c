/* review_assess.c: the assessment of a design review (review_assess.h). */
#include "review_assess.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "review_cost.h"
#include "review_truth.h"
#include "review_verdict.h"
#include "strength.h"

/* ---- curves as arrays ------------------------------------------------------ */

static int trace_add(tt_review_trace *tr, double t, double d, double p) {
  if (tr->count == tr->capacity) {
    const size_t grown = tr->capacity ? 2 * tr->capacity : 256;
    double *t2 = realloc(tr->t, grown * sizeof *t2);
    if (t2 == NULL) return 0;
    tr->t = t2;
    double *d2 = realloc(tr->d, grown * sizeof *d2);
    if (d2 == NULL) return 0;
    tr->d = d2;
    double *p2 = realloc(tr->p, grown * sizeof *p2);
    if (p2 == NULL) return 0;
    tr->p = p2;
    tr->capacity = grown;
  }
  tr->t[tr->count] = t;
  tr->d[tr->count] = d;
  tr->p[tr->count] = p / 1000.0;
  tr->count += 1;
  return 1;
}

static void trace_free(tt_review_trace *tr) {
  free(tr->t);
  free(tr->d);
  free(tr->p);
  memset(tr, 0, sizeof *tr);
}

/* Samples one phase: its start when the force jumped there, `interior`
 * points inside, its end. */
static int sample_phase(tt_review_trace *tr, const tt_snap_setup *setup, const tt_phase *ph,
                        int jumped, int interior) {
  tt_snap_state st;
  if (jumped) {
    tt_phase_state(setup, ph, ph->start_s, &st);
    if (!trace_add(tr, st.time_s, st.elongation_m, st.force_N)) return 0;
  }
  for (int k = 1; k <= interior; ++k) {
    tt_phase_state(setup, ph, ph->start_s + (ph->end_s - ph->start_s) * k / (interior + 1.0), &st);
    if (!trace_add(tr, st.time_s, st.elongation_m, st.force_N)) return 0;
  }
  tt_phase_state(setup, ph, ph->end_s, &st);
  return trace_add(tr, st.time_s, st.elongation_m, st.force_N);
}

/* Samples the response of `model`: a response of at most 8 phases (the
 * approximate model's) gets 60 interior points a phase; a longer one 6 when
 * the chain has at most 149 cells (2 n + 2 <= 300 phases), none beyond,
 * where the phases themselves are dense enough. */
static int collect(const tt_model *model, const tt_snap_setup *setup, tt_review_trace *tr) {
  tt_phase ph;
  tt_model_sim sim;
  size_t phases = 0;
  tt_model_sim_start(&sim, model, setup);
  while (tt_model_sim_next(&sim, &ph)) ++phases;
  const int interior = phases <= 8 ? 60 : 2 * setup->chain->cells + 2 <= 300 ? 6 : 0;
  int jumped = 1;
  tt_model_sim_start(&sim, model, setup);
  while (tt_model_sim_next(&sim, &ph)) {
    if (!sample_phase(tr, setup, &ph, jumped, interior)) return 0;
    jumped = ph.ends_with == TT_EVENT_BREAK;
    tr->failed |= ph.ends_with == TT_EVENT_FAILURE;
  }
  /* after complete failure the tether carries nothing */
  if (tr->failed && !trace_add(tr, tr->t[tr->count - 1], tr->d[tr->count - 1], 0.0)) return 0;
  return 1;
}

static int trace_point(void *user, double elongation_m, double force_N) {
  return trace_add(user, 0, elongation_m, force_N);
}

/* ---- shared with the renderers ------------------------------------------------ */

double tt_review_relative(double a, double e) {
  if (a == e) return 0.0;
  return e != 0 ? (a - e) / fabs(e) : HUGE_VAL;
}

double tt_review_quantity_unit(const char *quantity, const char **label) {
  static const struct {
    const char *name, *label;
    double scale;
  } units[] = {
      {"mass", "mass [kg]", 1.0},
      {"length", "length [m]", 1.0},
      {"elongation_at_failure", "elongation at failure [m]", 1.0},
      {"energy_to_failure", "energy to failure [MJ]", 1e-6},
      {"critical_velocity", "critical velocity [m/s]", 1.0},
      {"energy_quantile", "lower quantile of the energy to failure [MJ]", 1e-6},
      {"critical_velocity_quantile", "lower quantile of the critical velocity [m/s]", 1.0},
      {"arrested_snap_energy", "arrested snap energy [MJ]", 1e-6},
      {"power_loss", "power loss [% of the zero-drag power]", 100.0},
      {"diameter", "diameter [mm]", 1e3},
  };
  for (size_t k = 0; k < sizeof units / sizeof *units; ++k) {
    if (strcmp(quantity, units[k].name) == 0) {
      *label = units[k].label;
      return units[k].scale;
    }
  }
  *label = quantity;
  return 1.0;
}

/* ---- the design by both models -------------------------------------------------- */

static tt_status summary_at(const tt_review *r, double u, const tt_model *model,
                            tt_snap_summary *out) {
  tt_snap_setup setup;
  tt_status s = tt_snap_setup_init(&setup, &r->problem->chain, r->strengths, &r->problem->system,
                                   u, NULL);
  if (s != TT_OK) return s;
  return tt_model_summary(model, &setup, out);
}

/* Capacity, critical velocities, the conventional tether, the responses
 * at the snap velocity and near the critical one. */
static tt_status assess_models(tt_review *r) {
  const tt_problem *problem = r->problem;
  const tt_chain *chain = &problem->chain;
  tt_status s;
  if ((s = tt_chain_capacity(chain, r->strengths, &r->capacity)) != TT_OK) return s;
  r->mu = tt_system_reduced_mass(&problem->system);
  r->feff = tt_system_effective_force(&problem->system);
  r->models_prepared = 1;
  if ((s = tt_model_prepare(&r->exact_model, r->reference, chain, r->strengths,
                            (double)chain->cells, &problem->models, NULL)) != TT_OK ||
      (s = tt_model_prepare(&r->approx_model, r->search, chain, r->strengths,
                            (double)chain->cells, &problem->models, NULL)) != TT_OK ||
      (s = tt_model_critical_velocity(&r->exact_model, r->mu, r->feff, &r->critical_exact)) != TT_OK ||
      (s = tt_model_critical_velocity(&r->approx_model, r->mu, r->feff, &r->critical_approx)) != TT_OK ||
      (s = tt_model_capacity_of(&r->approx_model, &r->approx_capacity)) != TT_OK) {
    return s;
  }
  const tt_material *m = tt_problem_element_material(problem, &problem->primary_spec);
  r->conventional = NAN;
  if (m != NULL) {
    r->conventional = tt_conventional_energy(m->modulus_Pa, m->strength_Pa, m->density_kgpm3,
                                             r->capacity.mass_kg);
    r->conventional_stretch_m = m->strength_Pa / m->modulus_Pa * r->capacity.length_m;
  }
  const double uc = r->critical_exact > 0 ? r->critical_exact : 1.0;
  r->u_below = TT_REVIEW_NEAR_BELOW * uc;
  r->u_above = TT_REVIEW_NEAR_ABOVE * uc;
  if ((s = summary_at(r, r->u_below, &r->exact_model, &r->below_exact)) != TT_OK ||
      (s = summary_at(r, r->u_below, &r->approx_model, &r->below_approx)) != TT_OK ||
      (s = summary_at(r, r->u_above, &r->exact_model, &r->above_exact)) != TT_OK ||
      (s = summary_at(r, r->u_above, &r->approx_model, &r->above_approx)) != TT_OK) {
    return s;
  }
  r->has_snap = problem->system.has_snap_velocity;
  if (r->has_snap) {
    r->u0 = problem->system.snap_velocity_mps;
    if ((s = summary_at(r, r->u0, &r->exact_model, &r->at_exact)) != TT_OK ||
        (s = summary_at(r, r->u0, &r->approx_model, &r->at_approx)) != TT_OK) {
      return s;
    }
    r->arrests = r->at_exact.outcome == TT_OUTCOME_ARRESTED;
    r->critical_over_snap = r->critical_exact / r->u0;
  }
  const tt_chain *c = chain;
  r->slack_ratio = tt_chain_slack(c) / c->primary.length_m;
  r->tailoring_margin_m = tt_chain_tailoring_margin(
      c, r->strengths ? r->strengths->primary_N[c->cells - 1] : c->primary.breaking_load_N);
  r->tether_mass_ratio = r->capacity.mass_kg / problem->system.airborne_mass_kg;
  r->heavy_tether = r->tether_mass_ratio > TT_REVIEW_HEAVY_TETHER;
  return TT_OK;
}

/* Adds a row to the comparison of the two models. */
static void compare(tt_review *r, const char *label, const char *quantity, double exact,
                    double approx) {
  tt_review_comparison *c = &r->comparison[r->comparison_count++];
  *c = (tt_review_comparison){label, quantity, exact, approx, tt_review_relative(approx, exact), 0};
  c->beyond = quantity != NULL && fabs(c->gap) > r->search->accuracy;
  r->beyond_count += (size_t)c->beyond;
}

/* The comparison table, in its order; the quantities the verdict names
 * when beyond the approximate model's stated accuracy. */
static void assess_comparison(tt_review *r) {
  const tt_capacity *ec = &r->capacity;
  const tt_model_capacity *ac = &r->approx_capacity;
  compare(r, "critical velocity [m/s]", "the critical velocity", r->critical_exact, r->critical_approx);
  compare(r, "energy to failure [J]", "the energy to failure", ec->energy_to_failure_J,
          ac->energy_to_failure_J);
  if (isfinite(r->conventional)) {
    compare(r, "energy gain", NULL, ec->energy_to_failure_J / r->conventional,
            ac->energy_to_failure_J / r->conventional);
  }
  compare(r, "elongation at failure [m]", "the elongation at failure", ec->elongation_at_failure_m,
          ac->elongation_at_failure_m);
  compare(r, "first break force [N]", "the first break force", ec->first_break_force_N,
          ac->first_break_force_N);
  compare(r, "ultimate force [N]", "the ultimate force", ec->ultimate_force_N, ac->ultimate_force_N);
  if (!r->has_snap) return;
  const tt_snap_summary *e = &r->at_exact, *a = &r->at_approx;
  compare(r, "peak force at the snap velocity [N]", "the peak force at the snap velocity",
          e->peak_force_N, a->peak_force_N);
  compare(r, "max elongation at the snap velocity [m]", "the elongation at the snap velocity",
          e->max_elongation_m, a->max_elongation_m);
  compare(r, "end time at the snap velocity [s]", "the end time at the snap velocity",
          e->end_time_s, a->end_time_s);
  compare(r, "dissipated energy at the snap velocity [J]",
          "the dissipated energy at the snap velocity", e->dissipated_energy_J,
          a->dissipated_energy_J);
}

/* The approximate model against the exact one: the domain, the verdict,
 * the comparison. */
static void assess_approx(tt_review *r) {
  const double uc = r->critical_exact;
  r->gap_critical = tt_review_relative(r->critical_approx, uc);
  r->gap_response = 0;
  if (r->has_snap) {
    r->gap_response =
        fmax(fabs(tt_review_relative(r->at_approx.max_elongation_m, r->at_exact.max_elongation_m)),
             fabs(tt_review_relative(r->at_approx.end_time_s, r->at_exact.end_time_s)));
  }
  tt_model_domain_of(r->search, &r->problem->chain, &r->problem->system, &r->domain);
  r->domain_outside = r->domain.outside;
  r->approx_off = !(fabs(r->gap_critical) <= TT_DOMAIN_WARNING_GAP);
  r->approx_same = fabs(r->gap_critical) < TT_REVIEW_SAME;
  r->approx_trusted = fabs(r->gap_critical) <= TT_REVIEW_CRITICAL_CLOSE &&
                      r->gap_response <= r->search->accuracy;
  assess_comparison(r);
}

/* ---- the lumped-mass truth check ------------------------------------------------ */

int tt_review_case_arrested(double snap_mps, double critical_mps) {
  return snap_mps > 0 ? snap_mps <= critical_mps : critical_mps > 0;
}

/* Every load case's critical velocity by the prepared truth model, and
 * how many it arrests (a case without equilibrium: 0, failed). */
static tt_status assess_lumped_cases(tt_review *r, const tt_model *truth) {
  const tt_problem *problem = r->problem;
  r->lumped_cases_arrested = 0;
  for (size_t k = 0; k < problem->load_case_count; ++k) {
    const tt_load_case *c = &problem->load_cases[k];
    tt_system system;
    tt_load_case_system(problem, c, &system);
    tt_snap_setup setup;
    double critical = 0.0;
    if (tt_snap_setup_init_state(&setup, &problem->chain, r->strengths, &system, 1.0,
                                 c->tensioned ? TT_START_TENSIONED : TT_START_SLACK,
                                 NULL) == TT_OK) {
      /* a case the truth model cannot answer is NaN (FAILS), the others
       * stand */
      const tt_status s = tt_model_critical_velocity_for(truth, &setup, &critical);
      if (s == TT_ERR_NOMEM) return s;
      if (s != TT_OK) critical = NAN;
    }
    r->lumped_case_critical[k] = critical;
    if (tt_review_case_arrested(c->snap_velocity_mps, critical)) r->lumped_cases_arrested++;
  }
  return TT_OK;
}

static tt_status assess_lumped(tt_review *r) {
  const tt_problem *problem = r->problem;
  const tt_chain *chain = &problem->chain;
  r->transit_s = tt_chain_transit_time(chain);
  r->response_s = r->has_snap ? r->at_exact.end_time_s : r->below_exact.end_time_s;
  r->crossings = r->transit_s > 0 ? r->response_s / r->transit_s : 0.0;
  const tt_model_type *truth = r->truth;
  if (truth->options != NULL) {
    tt_model_options_describe(r->truth_settings, sizeof r->truth_settings, truth,
                              tt_model_settings_of(&problem->models, truth));
  }
  if (truth->describe_critical != NULL) {
    truth->describe_critical(r->truth_method, sizeof r->truth_method);
  }
  tt_model lumped;
  tt_diag local;
  tt_diag_init(&local);
  tt_status s = tt_model_prepare(&lumped, truth, chain, r->strengths, (double)chain->cells,
                                 &problem->models, &local);
  if (s == TT_OK) {
    tt_snap_setup setup;
    const double u = r->has_snap ? r->u0 : r->u_below;
    s = tt_snap_setup_init(&setup, chain, r->strengths, &problem->system, u, NULL);
    if (s == TT_OK) s = tt_model_critical_velocity_for(&lumped, &setup, &r->critical_lumped);
    if (s == TT_OK) {
      s = tt_model_response(&lumped, &setup, 0.0, NULL, NULL, &r->at_lumped, &r->lumped_stats);
    }
    if (s == TT_OK) s = assess_lumped_cases(r, &lumped);
    if (s == TT_OK) {
      r->has_lumped = 1;
    } else if (s == TT_ERR_BUDGET && truth->describe_budget != NULL) {
      char budget[320];
      truth->describe_budget(budget, sizeof budget);
      snprintf(r->lumped_reason, sizeof r->lumped_reason, "it did not complete: %s", budget);
    } else {
      snprintf(r->lumped_reason, sizeof r->lumped_reason,
               "the lumped model did not complete (%s)", tt_status_str(s));
    }
  } else {
    snprintf(r->lumped_reason, sizeof r->lumped_reason, "%s", local.message);
  }
  tt_model_release(&lumped);
  if (s == TT_ERR_NOMEM) return s;
  if (r->has_lumped) {
    const tt_snap_summary *e = r->has_snap ? &r->at_exact : &r->below_exact;
    r->lumped_gap_critical = tt_review_relative(r->critical_lumped, r->critical_exact);
    r->lumped_gap_peak = tt_review_relative(r->at_lumped.peak_force_N, e->peak_force_N);
    r->lumped_gap_elongation = tt_review_relative(r->at_lumped.max_elongation_m, e->max_elongation_m);
    r->lumped_worst = fmax(fabs(r->lumped_gap_critical), fabs(r->lumped_gap_peak));
    r->lumped_same_outcome = e->outcome == r->at_lumped.outcome;
    r->lumped_holds = r->lumped_same_outcome && r->lumped_worst <= TT_REVIEW_LUMPED_HOLDS;
  }
  return TT_OK;
}

/* ---- the load cases --------------------------------------------------------------- */

/* Every load case by both models. */
static tt_status assess_cases(tt_review *r) {
  const tt_problem *problem = r->problem;
  r->case_count = problem->load_case_count;
  for (size_t k = 0; k < r->case_count; ++k) {
    const tt_load_case *lc = &problem->load_cases[k];
    tt_review_case *rc = &r->cases[k];
    tt_system system;
    tt_load_case_system(problem, lc, &system);
    const tt_start_state start = lc->tensioned ? TT_START_TENSIONED : TT_START_SLACK;
    tt_snap_setup setup;
    if (tt_snap_setup_init_state(&setup, &problem->chain, r->strengths, &system,
                                 lc->snap_velocity_mps, start, NULL) != TT_OK) {
      rc->no_equilibrium = 1;
      rc->utilisation = INFINITY;
      continue;
    }
    const double mu = tt_system_reduced_mass(&system), feff = tt_system_effective_force(&system);
    tt_status s;
    if ((s = tt_model_summary(&r->exact_model, &setup, &rc->exact)) != TT_OK ||
        (s = tt_model_summary(&r->approx_model, &setup, &rc->approx)) != TT_OK ||
        (s = tt_model_critical_velocity_from(&r->exact_model, mu, feff, setup.initial_elongation_m, &rc->critical_exact)) != TT_OK ||
        (s = tt_model_critical_velocity_from(&r->approx_model, mu, feff, setup.initial_elongation_m, &rc->critical_approx)) != TT_OK) {
      return s;
    }
    rc->utilisation = rc->critical_exact > 0 ? lc->snap_velocity_mps / rc->critical_exact
                                             : (double)INFINITY;
    rc->arrested = rc->exact.outcome == TT_OUTCOME_ARRESTED;
  }
  return TT_OK;
}

/* The verdict over the load cases: how many are arrested, the closest to
 * failure, the worst damage a survived one leaves. */
static void assess_case_verdict(tt_review *r) {
  r->case_closest = r->case_damaged = r->case_count;
  double worst = -1;
  for (size_t k = 0; k < r->case_count; ++k) {
    const tt_review_case *rc = &r->cases[k];
    if (!rc->no_equilibrium && rc->arrested) {
      r->cases_arrested += 1;
      if (r->case_damaged == r->case_count ||
          rc->exact.broken_primaries > r->cases[r->case_damaged].exact.broken_primaries) {
        r->case_damaged = k;
      }
    }
    if (rc->utilisation > worst) {
      worst = rc->utilisation;
      r->case_closest = k;
    }
  }
  r->case_closest_utilisation = worst;
}

/* ---- the design section and the job behind it ------------------------------------ */

/* Both models' view of the design, as the optimizer reports it (with a
 * reliability section: the closed-form first-break probability, and for
 * a design for reliability the sampled quantities on the polish and the
 * re-check samples), and its constraints by the exact model. */
static tt_status assess_design(tt_review *r, tt_diag *diag) {
  const tt_problem *problem = r->problem;
  const tt_design_spec *spec = r->design;
  double x[TT_VAR_COUNT] = {0};
  tt_design_values(problem, spec, x);
  tt_design_point point;
  tt_status s = tt_design_point_assess(problem, spec, x, &point);
  if (s != TT_OK) return tt_diag_set(diag, s, problem->path, 0, 0, "out of memory assessing the design");
  r->design_approx = point.approx;
  r->design_exact = point.exact;
  if (tt_design_steered(spec) && r->has_lumped) {
    /* a job steered by the truth model is judged by it, as the job did
     * (optimize.c): its velocities in place of the inertia rule's */
    double critical[1 + TT_LOAD_CASES_MAX];
    critical[0] = r->critical_lumped;
    memcpy(critical + 1, r->lumped_case_critical, problem->load_case_count * sizeof *critical);
    tt_design_set_case_velocities(problem, critical, &r->design_exact);
  }
  r->design_feasible = 1;
  for (int k = 0; k < TT_CON_COUNT; ++k) {
    if (!spec->enabled[k]) continue;
    const tt_constraint_kind kind = (tt_constraint_kind)k;
    tt_review_constraint *c = &r->constraints[r->constraint_count++];
    c->kind = kind;
    c->value = tt_design_constraint_value(kind, &r->design_exact);
    c->limit = tt_design_constraint_limit(spec, kind);
    c->pass = tt_design_excess(spec, kind, tt_design_constraint(spec, kind, &r->design_exact)) <= 0;
    if (kind == TT_CON_TAILORING || c->limit == 0 || c->value == 0) {
      c->utilisation = NAN;
    } else {
      c->utilisation = tt_constraint_upper(kind) ? c->value / c->limit : c->limit / c->value;
    }
    /* the verdict's list (a NaN excess fails the table, not the verdict) */
    c->violated = tt_design_excess(spec, kind, tt_design_constraint(spec, kind, &r->design_exact)) > 0;
    if (c->violated) r->design_feasible = 0;
  }
  return TT_OK;
}

/* The job's status and its starting design by both models (all of the
 * design's variables given, or no start). */
static tt_status assess_job(tt_review *r, tt_diag *diag) {
  const tt_optimize_summary *job = r->job;
  r->has_job = job->has_status;
  r->job_optimized = r->has_job && strcmp(job->status, "optimized") == 0;
  if (!r->has_design) return TT_OK;
  const tt_design_spec *spec = r->design;
  double x[TT_VAR_COUNT] = {0};
  size_t found = 0;
  for (size_t k = 0; k < spec->variable_count; ++k) {
    const tt_var_kind kind = spec->variables[k].kind;
    if (!job->start_known[kind]) continue;
    x[k] = job->start[kind];
    ++found;
  }
  if (found != spec->variable_count) return TT_OK;
  const tt_status s = tt_design_point_assess(r->problem, spec, x, &r->start);
  r->has_start = s == TT_OK && r->start.exact_ok;
  if (s != TT_OK) {
    return tt_diag_set(diag, s, r->inputs->job_name != NULL ? r->inputs->job_name : r->problem->path,
                       0, 0, "out of memory assessing its start");
  }
  r->start_feasible = tt_design_point_feasible(&r->start);
  return TT_OK;
}

/* ---- the reliability section ------------------------------------------------------- */

/* The empirical distribution of one quantity of the Monte Carlo at
 * TT_REVIEW_CURVE_POINTS evenly spaced probabilities. */
static int empirical(tt_review *r, int which, double *x) {
  const size_t n = r->mc.samples;
  double *v = malloc(n * sizeof *v);
  if (v == NULL) return 0;
  for (size_t k = 0; k < n; ++k) {
    const tt_realisation *z = &r->mc.realisations[k];
    v[k] = which == 0 ? z->energy_to_failure_J : z->critical_velocity_mps;
  }
  tt_values_sort(v, n);
  const int last = TT_REVIEW_CURVE_POINTS - 1;
  for (int j = 0; j <= last; ++j) {
    r->curve_probability[j] = j / (double)last;
    x[j] = tt_empirical_quantile(v, n, r->curve_probability[j]);
  }
  free(v);
  return 1;
}

static tt_status assess_reliability(tt_review *r, tt_diag *diag) {
  tt_study study;
  tt_study_init(&study);
  study.reliability = *r->reliability;
  /* the review's Monte Carlo is the exact walk's (a truth model's takes
   * minutes: `tether reliability --model lumped`) */
  study.reliability.model = NULL;
  if (r->has_design) study.design = *r->design;
  tt_reliability_options mc = {.threads = 1};
  tt_status s = tt_reliability_run(r->problem, &study, &mc, &r->mc, diag);
  if (s != TT_OK) return s;
  r->has_reliability = 1;
  const double w = r->capacity.energy_to_failure_J;
  r->median_energy_percent = 100 * r->mc.energy_to_failure.median / w;
  r->quantile_energy_percent = 100 * r->mc.energy_to_failure.quantile / w;
  if (!empirical(r, 0, r->energy_curve) || !empirical(r, 1, r->critical_curve)) {
    return tt_diag_set(diag, TT_ERR_NOMEM, r->problem->path, 0, 0, "out of memory");
  }
  return TT_OK;
}

/* ---- the tables beside it ---------------------------------------------------------- */

/* The reviewed design's value of a Pareto or profile quantity (NaN when
 * unknown; a quantile: the reliability section's Monte Carlo); with
 * `sweep` the critical velocity of a truth-steered design is the truth
 * model's, as its sweep's points are. */
static double reviewed_value(const tt_review *r, const char *quantity, int sweep) {
  if (strcmp(quantity, "mass") == 0) return r->capacity.mass_kg;
  if (strcmp(quantity, "length") == 0) return r->capacity.length_m;
  if (strcmp(quantity, "elongation_at_failure") == 0) return r->capacity.elongation_at_failure_m;
  if (strcmp(quantity, "energy_to_failure") == 0) return r->capacity.energy_to_failure_J;
  if (strcmp(quantity, "critical_velocity") == 0) {
    /* a truth-steered sweep's velocities are the truth model's */
    const int steered = sweep && r->inputs->design != NULL && tt_design_steered(r->inputs->design);
    return steered && r->has_lumped ? r->critical_lumped : r->critical_exact;
  }
  if (strcmp(quantity, "power_loss") == 0) return r->cost.comparison.design.power_loss;
  if (strcmp(quantity, "diameter") == 0) return r->cost.comparison.design.diameter_m;
  if (r->mc.samples > 0 && strcmp(quantity, "energy_quantile") == 0) {
    return r->mc.energy_to_failure.quantile;
  }
  if (r->mc.samples > 0 && strcmp(quantity, "critical_velocity_quantile") == 0) {
    return r->mc.critical_velocity.quantile;
  }
  return NAN;
}

/* The limit the file's own design section sets on the swept quantity, or
 * NaN. */
static double own_limit(const tt_review *r, const char *quantity) {
  if (!r->has_design) return NAN;
  const tt_design_spec *spec = r->design;
  for (int k = 0; k < TT_CON_KEYED; ++k) {
    if (spec->enabled[k] && tt_constraint_upper((tt_constraint_kind)k) &&
        strcmp(tt_constraint_quantity((tt_constraint_kind)k), quantity) == 0) {
      return spec->limit[k];
    }
  }
  return NAN;
}

/* The rows of the profile table: the bounds, the reviewed count and the
 * round counts (1, 2, 5 x 10^k) between them, at most
 * TT_REVIEW_PROFILE_ROWS, by ascending cells. */
static void choose_profile_rows(tt_review *r) {
  const tt_profile_table *t = r->profile;
  const size_t n = t->row_count;
  size_t *rows = r->profile_rows;
  size_t count = 0;
  const double lo = t->rows[0].cells, hi = t->rows[n - 1].cells;
  double targets[16];
  size_t nt = 0;
  targets[nt++] = lo;
  for (double decade = 1; decade <= hi && nt < 12; decade *= 10) {
    const double steps[3] = {1, 2, 5};
    for (int k = 0; k < 3 && nt < 12; ++k) {
      const double v = steps[k] * decade;
      if (v > lo && v < hi) targets[nt++] = v;
    }
  }
  targets[nt++] = hi;
  targets[nt++] = (double)r->problem->chain.cells;
  for (size_t j = 0; j < nt && count < TT_REVIEW_PROFILE_ROWS; ++j) {
    size_t best = 0;
    for (size_t i = 1; i < n; ++i) {
      if (fabs(t->rows[i].cells - targets[j]) < fabs(t->rows[best].cells - targets[j])) best = i;
    }
    int dup = 0;
    for (size_t k = 0; k < count; ++k) dup |= rows[k] == best;
    if (!dup) rows[count++] = best;
  }
  for (size_t a = 1; a < count; ++a) { /* ascending cells */
    const size_t key = rows[a];
    size_t b = a;
    while (b > 0 && rows[b - 1] > key) {
      rows[b] = rows[b - 1];
      --b;
    }
    rows[b] = key;
  }
  r->profile_row_count = count;
  /* each row's exact objective against the reviewed design's, in the table's units */
  const char *label;
  const double scale = tt_review_quantity_unit(t->objective, &label);
  const double own = scale * r->profile_reviewed;
  for (size_t k = 0; k < count; ++k) {
    const double exact = t->rows[rows[k]].exact;
    r->profile_percent_shown[k] = isfinite(exact) && own != 0;
    r->profile_percent[k] = 100 * (scale * exact - own) / fabs(own);
  }
}

/* A profile of other cell counts than the design's is an error, found
 * before any model runs. */
static tt_status check_profile(const tt_review *r, tt_diag *diag) {
  const tt_review_inputs *in = r->inputs;
  if (in->profile == NULL) return TT_OK;
  const tt_profile_table *t = in->profile;
  const double cells = (double)r->problem->chain.cells;
  if (t->counts == 0 || cells < t->min_cells || cells > t->max_cells) {
    return tt_diag_set(diag, TT_ERR_INVALID, in->profile_name != NULL ? in->profile_name : "", 0, 0,
                       "this profile spans %.0f to %.0f cells, not the reviewed design's %zu: "
                       "give the profile.csv of the job whose optimum this is",
                       t->min_cells, t->max_cells, r->problem->chain.cells);
  }
  return TT_OK;
}

/* The Pareto front's marks and the profile's rows. */
static tt_status assess_tables(tt_review *r) {
  const tt_review_inputs *in = r->inputs;
  if (in->pareto != NULL) {
    r->pareto = in->pareto;
    /* the problem file's, as it states it (a sweep's point file states
     * its own sweep limit instead) */
    r->pareto_limit = isfinite(r->pareto->file_limit) ? r->pareto->file_limit
                                                      : own_limit(r, r->pareto->minimized);
    r->pareto_reviewed_x = reviewed_value(r, r->pareto->minimized, 1);
    r->pareto_reviewed_y = reviewed_value(r, r->pareto->maximized, 1);
  }
  if (in->profile == NULL) return TT_OK;
  const tt_profile_table *t = in->profile;
  r->profile = t;
  r->profile_reviewed = reviewed_value(r, t->objective, 0);
  r->profile_quantile = strstr(t->objective, "quantile") != NULL;
  if (t->row_count > 0) choose_profile_rows(r);
  return TT_OK;
}

/* ---- the figures' curves ------------------------------------------------------------ */

/* The quasi-static curves of both models and of the conventional tether
 * (a straight line to its breaking point, W = F e / 2). */
static int sample_quasi_static(tt_review *r) {
  if (!tt_model_quasi_static(&r->exact_model, trace_point, &r->quasi_exact) ||
      !tt_model_quasi_static(&r->approx_model, trace_point, &r->quasi_approx)) {
    return 0;
  }
  if (!isfinite(r->conventional)) return 1;
  const double e = r->conventional_stretch_m, f = 2.0 * r->conventional / e;
  tt_review_trace *conv = &r->quasi_conventional;
  return trace_add(conv, 0, 0, 0) && trace_add(conv, 0, e, f) && trace_add(conv, 0, e, 0);
}

/* Both models' responses at one velocity. */
static int sample_snap(tt_review *r, double velocity, tt_review_snap *out) {
  out->velocity_mps = velocity;
  tt_snap_setup setup;
  tt_snap_setup_init(&setup, &r->problem->chain, r->strengths, &r->problem->system, velocity, NULL);
  return collect(&r->exact_model, &setup, &out->exact) &&
         collect(&r->approx_model, &setup, &out->approx);
}

static tt_status sample_curves(tt_review *r, tt_diag *diag) {
  int ok = sample_quasi_static(r);
  if (ok && r->has_snap) {
    r->snap_count = 1;
    ok = sample_snap(r, r->u0, &r->snap[0]);
  }
  ok = ok && sample_snap(r, r->u_below, &r->near[0]) && sample_snap(r, r->u_above, &r->near[1]);
  return ok ? TT_OK : tt_diag_set(diag, TT_ERR_NOMEM, r->problem->path, 0, 0, "out of memory");
}

/* The truth model's response at the snap velocity, its ends and its
 * envelope (review_lumped.h), where its check completed. */
static tt_status sample_lumped_response(tt_review *r, tt_diag *diag) {
  if (!r->has_lumped || !r->has_snap) return TT_OK;
  const tt_status s = tt_review_lumped_sample(r->problem, r->strengths, r->truth, r->u0,
                                              r->at_lumped.end_time_s, &r->lumped_response);
  return s == TT_OK ? TT_OK : tt_diag_set(diag, s, r->problem->path, 0, 0, "out of memory");
}

/* ---- the assessment ---------------------------------------------------------------- */

tt_status tt_review_assess(const tt_problem *problem, const tt_review_inputs *inputs,
                           tt_review *out, tt_diag *diag) {
  tt_review *r = out;
  memset(r, 0, sizeof *r);
  r->problem = problem;
  r->inputs = inputs;
  /* the models by role: the study's truth model (design.truth_model) or
   * the table's */
  r->reference = tt_design_model(inputs->design, TT_ROLE_REFERENCE);
  r->search = tt_design_model(inputs->design, TT_ROLE_SEARCH);
  r->truth = tt_design_model(inputs->design, TT_ROLE_TRUTH);
  tt_status s = check_profile(r, diag);
  if (s != TT_OK) return s;
  if ((s = tt_problem_strengths(problem, &r->strengths, diag)) != TT_OK) return s;
  if ((s = assess_models(r)) != TT_OK) return s;
  assess_approx(r);
  if ((s = assess_lumped(r)) != TT_OK) return s;
  if ((s = tt_review_assess_truth(r)) != TT_OK) return s;
  if ((s = tt_review_assess_cost(r)) != TT_OK) {
    return tt_diag_set(diag, s, problem->path, 0, 0, "out of memory assessing the system cost");
  }
  if ((s = assess_cases(r)) != TT_OK) return s;
  assess_case_verdict(r);
  if (inputs->design != NULL && inputs->design->present) {
    r->has_design = 1;
    r->design = inputs->design;
    if ((s = assess_design(r, diag)) != TT_OK) return s;
  }
  if (inputs->job != NULL) {
    r->job = inputs->job;
    if ((s = assess_job(r, diag)) != TT_OK) return s;
  }
  if (inputs->reliability != NULL && inputs->reliability->present) {
    r->reliability = inputs->reliability;
    if ((s = assess_reliability(r, diag)) != TT_OK) return s;
  }
  if ((s = assess_tables(r)) != TT_OK) return s;
  if ((s = tt_review_judge(r)) != TT_OK) {
    return tt_diag_set(diag, s, problem->path, 0, 0, "out of memory judging the review");
  }
  if ((s = sample_curves(r, diag)) != TT_OK) return s;
  return sample_lumped_response(r, diag);
}

void tt_review_release(tt_review *r) {
  if (r->models_prepared) {
    tt_model_release(&r->exact_model);
    tt_model_release(&r->approx_model);
  }
  tt_strengths_destroy(r->strengths);
  tt_reliability_result_release(&r->mc);
  tt_review_verdict_release(&r->verdict);
  tt_review_lumped_release(&r->lumped_response);
  trace_free(&r->quasi_exact);
  trace_free(&r->quasi_approx);
  trace_free(&r->quasi_conventional);
  trace_free(&r->snap[0].exact);
  trace_free(&r->snap[0].approx);
  for (size_t k = 0; k < 2; ++k) {
    trace_free(&r->near[k].exact);
    trace_free(&r->near[k].approx);
  }
}
