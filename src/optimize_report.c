/* optimize_report.c: optimum.yaml, optimize.yaml, history.csv,
 * profile.csv and optimize.md of an optimization job; and the readers of
 * optimize.yaml and profile.csv for a review, beside their writers. */
#include "optimize_report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "csv.h"
#include "key_rows.h"
#include "numfmt.h"
#include "optimize_truth.h"
#include "problem_write.h"
#include "provenance.h"
#include "schema.h"
#include "versions.h"
#include "yaml_out.h"

typedef tt_status (*writer_fn)(FILE *stream, const tt_problem *p, const tt_optimize_result *r);

typedef struct {
  writer_fn writer;
  const tt_problem *problem;
  const tt_optimize_result *result;
} one_file;

static tt_status fill(FILE *f, const void *context) {
  const one_file *c = context;
  return c->writer(f, c->problem, c->result);
}

static tt_status write_one(const char *folder, const char *file, writer_fn writer,
                           const tt_problem *problem, const tt_optimize_result *result,
                           tt_diag *diag) {
  const one_file context = {writer, problem, result};
  return tt_atomic_write(folder, file, fill, &context, diag);
}


static double conventional_energy(const tt_problem *p, double mass) {
  const tt_material *m = tt_problem_element_material(p, &p->primary_spec);
  return m != NULL ? tt_conventional_energy(m->modulus_Pa, m->strength_Pa, m->density_kgpm3, mass)
                   : (double)NAN;
}

/* ---- optimum.yaml --------------------------------------------------------- */

static tt_status write_optimum(FILE *f, const tt_problem *p, const tt_optimize_result *r,
                               const tt_reliability_spec *reliability) {
  tt_tether_values values;
  values.chain = r->optimum.chain;
  tt_design_areas(p, r->spec, r->optimum.x, values.area_m2);
  char line1[256], line2[160];
  snprintf(line1, sizeof line1, "optimum of %s by tether %s (status %s, seed %llu)", p->path,
           TT_VERSION, tt_run_status_name(r->run.status), (unsigned long long)r->spec->seed);
  snprintf(line2, sizeof line2, "input sha256 %s", p->sha256);
  const char *header[] = {line1, line2};
  return tt_problem_write(f, p, r->spec, reliability, &values, header, 2);
}

typedef struct {
  const tt_problem *problem;
  const tt_optimize_result *result;
  const tt_reliability_spec *reliability;
} optimum_file;

static tt_status fill_optimum(FILE *f, const void *context) {
  const optimum_file *c = context;
  return write_optimum(f, c->problem, c->result, c->reliability);
}

/* ---- optimize.yaml -------------------------------------------------------- */

static void write_point_variables(tt_yaml_out *y, const tt_design_spec *spec,
                                  const tt_design_point *point) {
  tt_yaml_out_begin_map(y, "variables");
  for (size_t k = 0; k < spec->variable_count; ++k) {
    tt_yaml_out_double(y, tt_var_name(spec->variables[k].kind), point->x[k]);
  }
  tt_yaml_out_end_map(y);
}

/* The objective of a point by both views; `judged` 1 for the optimum of
 * a steered job, whose exact view holds the truth model's velocities.
 * A steered velocity objective says what its exact value is
 * (exact_value_by: the truth model's name, or "inertia rule"). */
static void write_point_objective(tt_yaml_out *y, const tt_design_spec *spec,
                                  const tt_design_point *point, int judged) {
  tt_yaml_out_begin_map(y, "objective");
  tt_yaml_out_string(y, "name", tt_objective_name(spec->objective));
  tt_yaml_out_string(y, "sense", tt_objective_minimised(spec->objective) ? "minimize" : "maximize");
  tt_yaml_out_double(y, "approx", tt_design_objective_value(spec, &point->approx));
  tt_yaml_out_double(y, "exact", tt_design_objective_value(spec, &point->exact));
  tt_yaml_out_double(y, "gap", point->gap);
  if (tt_design_steered(spec) && (spec->objective == TT_OBJECTIVE_CRITICAL_VELOCITY ||
                                  spec->objective == TT_OBJECTIVE_ARRESTED_SNAP_ENERGY)) {
    tt_yaml_out_string(y, "exact_value_by",
                       judged ? tt_design_model(spec, TT_ROLE_TRUTH)->name : "inertia rule");
  }
  tt_yaml_out_end_map(y);
}

/* "mass_max 45 kg" */
static void limit_text(char *out, size_t size, const tt_design_spec *spec, tt_constraint_kind c) {
  if (c == TT_CON_LOAD_CASES) {
    snprintf(out, size, "arrest_all_load_cases (every load case arrested)");
    return;
  }
  const char *unit = tt_constraint_unit(c);
  snprintf(out, size, "%s%s %.6g%s%s", tt_constraint_name(c),
           c == TT_CON_WORKING_LOAD ? " x safety_factor" : "", tt_design_constraint_limit(spec, c),
           unit[0] ? " " : "", unit);
}

/* x to 6 significant digits, rounded away from the infeasible side: up for
 * an upper limit (a mass that is enough), down for a lower one. */
static double round_safe(double x, int up) {
  if (!(x != 0) || !isfinite(x)) return x;
  const double scale = pow(10.0, floor(log10(fabs(x))) - 5.0);
  return (up ? ceil(x / scale) : floor(x / scale)) * scale;
}

/* The sentence that says why no design is feasible and what would make
 * one, for relaxation x. */
void tt_optimize_relaxation_text(char *out, size_t size, const tt_design_spec *spec,
                                 const tt_relaxation *x) {
  char limit[96], others[512] = "";
  limit_text(limit, sizeof limit, spec, x->constraint);
  size_t used = 0;
  int any = 0;
  for (int k = 0; k < TT_CON_COUNT; ++k) {
    if (!x->conflicts[k] || k == TT_CON_TAILORING) continue;
    char text[96];
    limit_text(text, sizeof text, spec, (tt_constraint_kind)k);
    const int w = snprintf(others + used, sizeof others - used, "%s%s", any ? ", " : "", text);
    if (w > 0 && (size_t)w < sizeof others - used) used += (size_t)w;
    any = 1;
  }
  const char *quantity = tt_constraint_quantity(x->constraint);
  const char *unit = tt_constraint_unit(x->constraint);
  const int upper = tt_constraint_upper(x->constraint);
  if (!x->feasible) {
    snprintf(out, size, "no design meets the other constraints even without %s", limit);
  } else if (x->constraint == TT_CON_MASS_MAX) {
    snprintf(out, size, "no design meets %s within %s; the lightest feasible tether weighs %.6g kg",
             any ? others : "the other constraints", limit, round_safe(x->best_value, 1));
  } else {
    snprintf(out, size, "no design meets %s together with %s; under the other constraints the %s "
             "%s is %.6g%s%s",
             limit, any ? others : "the other constraints", upper ? "least" : "largest", quantity,
             round_safe(x->best_value, upper), unit[0] ? " " : "", unit);
  }
}

static void write_infeasibility(tt_yaml_out *y, const tt_optimize_result *r) {
  const tt_design_spec *spec = r->spec;
  int any = 0;
  for (int c = 0; c < TT_CON_COUNT; ++c) any |= r->violated[c];
  if (!any) return;
  tt_yaml_out_begin_map(y, "infeasibility");
  tt_yaml_out_uint(y, "diagnosis_evaluations", r->diagnosis_evaluations);
  tt_yaml_out_begin_map(y, "violated");
  for (int c = 0; c < TT_CON_COUNT; ++c) {
    if (!r->violated[c]) continue;
    const tt_constraint_kind kind = (tt_constraint_kind)c;
    tt_yaml_out_double(y, tt_constraint_name(kind), tt_design_constraint_value(kind, &r->optimum.exact));
  }
  tt_yaml_out_end_map(y);
  for (size_t i = 0; i < r->relaxation_count; ++i) {
    const tt_relaxation *x = &r->relaxations[i];
    char key[64], text[1024];
    snprintf(key, sizeof key, "without_%s", tt_constraint_name(x->constraint));
    tt_yaml_out_begin_map(y, key);
    tt_yaml_out_bool(y, "feasible", x->feasible);
    tt_yaml_out_string(y, "quantity", tt_constraint_quantity(x->constraint));
    tt_yaml_out_double(y, "best_value", x->best_value);
    tt_yaml_out_double(y, "limit", tt_design_constraint_limit(spec, x->constraint));
    tt_yaml_out_begin_map(y, "conflicts_with");
    for (int k = 0; k < TT_CON_COUNT; ++k) {
      if (x->conflicts[k]) tt_yaml_out_double(y, tt_constraint_name((tt_constraint_kind)k),
                                              tt_design_constraint_limit(spec, (tt_constraint_kind)k));
    }
    tt_yaml_out_end_map(y);
    tt_yaml_out_uint(y, "cells", x->cells);
    tt_yaml_out_begin_map(y, "variables");
    for (size_t k = 0; k < spec->variable_count; ++k) {
      tt_yaml_out_double(y, tt_var_name(spec->variables[k].kind), x->x[k]);
    }
    tt_yaml_out_end_map(y);
    tt_optimize_relaxation_text(text, sizeof text, spec, x);
    tt_yaml_out_string(y, "message", text);
    tt_yaml_out_end_map(y);
  }
  tt_yaml_out_end_map(y);
}

/* The quantity of sampled constraint or objective `kind` in the re-check's
 * distribution: the interval of a quantile, or of a probability. */
static void recheck_interval(const tt_sampling_check *c, const char *quantity, double *low,
                             double *high) {
  const tt_reliability_result *m = &c->recheck;
  if (strcmp(quantity, "energy_quantile") == 0) {
    *low = m->energy_to_failure.quantile_low;
    *high = m->energy_to_failure.quantile_high;
  } else if (strcmp(quantity, "critical_velocity_quantile") == 0) {
    *low = m->critical_velocity.quantile_low;
    *high = m->critical_velocity.quantile_high;
  } else {
    *low = m->arrest.low;
    *high = m->arrest.high;
  }
}

/* reliability_recheck: the search's estimate against the full Monte Carlo
 * (designs for reliability only). */
static void write_sampling(tt_yaml_out *y, const tt_optimize_result *r) {
  const tt_sampling_check *c = &r->sampling;
  if (!c->run) return;
  const tt_design_spec *spec = r->spec;
  tt_yaml_out_begin_map(y, "reliability_recheck");
  tt_yaml_out_uint(y, "search_samples", c->search_samples);
  tt_yaml_out_uint(y, "polish_samples", c->polish_samples);
  tt_yaml_out_uint(y, "search_seed", c->search_seed);
  tt_yaml_out_uint(y, "samples", c->recheck.samples);
  tt_yaml_out_uint(y, "seed", spec->reliability.seed);
  tt_yaml_out_double(y, "quantile", spec->reliability.quantile);
  tt_yaml_out_bool(y, "completed", c->recheck_ok);
  if (c->recheck_ok) {
    const char *objective = tt_objective_name(spec->objective);
    if (tt_objective_sampled(spec->objective)) {
      double low, high;
      recheck_interval(c, objective, &low, &high);
      tt_yaml_out_begin_map(y, "objective");
      tt_yaml_out_string(y, "name", objective);
      tt_yaml_out_double(y, "search", tt_design_objective_value(spec, &c->search));
      tt_yaml_out_double(y, "search_low", c->search_low);
      tt_yaml_out_double(y, "search_high", c->search_high);
      tt_yaml_out_double(y, "recheck", tt_design_objective_value(spec, &r->optimum.exact));
      tt_yaml_out_double(y, "recheck_low", low);
      tt_yaml_out_double(y, "recheck_high", high);
      tt_yaml_out_bool(y, "agree", c->objective_agrees);
      tt_yaml_out_end_map(y);
    }
    tt_yaml_out_begin_map(y, "constraints");
    for (int k = 0; k < TT_CON_COUNT; ++k) {
      if (!spec->enabled[k] || !tt_constraint_sampled((tt_constraint_kind)k)) continue;
      const tt_constraint_kind kind = (tt_constraint_kind)k;
      double low, high;
      recheck_interval(c, tt_constraint_quantity(kind), &low, &high);
      tt_yaml_out_begin_map(y, tt_constraint_name(kind));
      tt_yaml_out_double(y, "search", tt_design_constraint_value(kind, &c->search));
      tt_yaml_out_double(y, "recheck", tt_design_constraint_value(kind, &r->optimum.exact));
      tt_yaml_out_double(y, "recheck_low", low);
      tt_yaml_out_double(y, "recheck_high", high);
      tt_yaml_out_double(y, "limit", spec->limit[k]);
      tt_yaml_out_bool(y, "met", tt_design_excess(spec, kind, tt_design_constraint(
                                                               spec, kind, &r->optimum.exact)) <= 0);
      tt_yaml_out_double(y, "backoff", c->backoff[k]);
      tt_yaml_out_end_map(y);
    }
    tt_yaml_out_end_map(y);
    tt_yaml_out_uint(y, "polish_rounds", c->polish_rounds);
    tt_yaml_out_bool(y, "passed", c->passed);
    /* realisations whose strongest primary stretches past the slack: the
     * model's tailoring condition fails there */
    tt_yaml_out_double(y, "untailored_probability", c->recheck.untailored.value);
  }
  tt_yaml_out_end_map(y);
}

/* lumped_recheck: the truth check with the tether's inertia (src/MODEL.md
 * section 13): the truth model's settings (settings:, as critical and
 * simulate print them: the discretisation asked for and the starting
 * state), its critical and first-break velocity of the system's case with
 * the discretisation it used, the least over the load cases, and the
 * verdict when it judges critical_velocity_min. */
static void write_truth_check(tt_yaml_out *y, const tt_problem *p, const tt_optimize_result *r) {
  const tt_design_spec *spec = r->spec;
  const tt_truth_check *t = &r->lumped;
  const tt_model_type *truth = t->model;
  tt_yaml_out_begin_map(y, "lumped_recheck");
  if (truth->options != NULL) {
    tt_yaml_out_begin_map(y, "settings");
    tt_model_options_write(y, truth, tt_model_settings_of(&p->models, truth));
    tt_yaml_out_end_map(y);
  }
  if (t->status == TT_OK) {
    tt_yaml_out_double(y, "critical_velocity", t->critical_velocity_mps);
    tt_yaml_out_double(y, "first_break_velocity", t->first_break_velocity_mps);
    tt_model_discretisation_write(y, t->segments_per_element, t->segments_converged);
    if (p->load_case_count > 0) {
      tt_yaml_out_double(y, "critical_velocity_all_cases", t->critical_velocity_min_mps);
    }
    tt_yaml_out_double(y, "critical_velocity_relative_tolerance", truth->critical_tolerance);
    tt_yaml_out_double(y, "exact_critical_velocity", t->exact_critical_velocity_mps);
    tt_yaml_out_double(y, "difference",
                       t->exact_critical_velocity_mps > 0
                           ? t->critical_velocity_mps / t->exact_critical_velocity_mps - 1.0
                           : 0.0);
  } else {
    tt_yaml_out_string(y, "error", tt_status_str(t->status));
    if (t->status == TT_ERR_BUDGET && truth->describe_budget != NULL) {
      char budget[320];
      truth->describe_budget(budget, sizeof budget);
      tt_yaml_out_string(y, "budget", budget);
    }
  }
  tt_yaml_out_string(y, "truth_model", spec->truth_model != NULL
                                           ? spec->truth_model->name
                                           : tt_model_for_role(TT_ROLE_REFERENCE)->name);
  if (t->judges) {
    tt_yaml_out_double(y, "critical_velocity_min", spec->limit[TT_CON_CRITICAL_VELOCITY_MIN]);
    tt_yaml_out_bool(y, "critical_velocity_min_met", t->met);
  }
  tt_yaml_out_end_map(y);
}

/* The name of case `index` of a truth round: "system" for the system's
 * own (index 0), else the load case's. */
static const char *round_case_name(const tt_problem *p, size_t index) {
  return index == 0 ? "system" : p->load_cases[index - 1].name;
}

static const char *round_kind_name(tt_truth_round_kind kind) {
  switch (kind) {
    case TT_TRUTH_SEARCH: return "search";
    case TT_TRUTH_BACKOFF: return "back-off";
    case TT_TRUTH_BISECTION: return "bisection";
  }
  return "";
}

/* truth_recheck: the rounds of the truth-steered search (optimize.h, step
 * 3c): per round its corrections, and per case what the constraints ask,
 * the inertia rule's estimate by the reference model (uncorrected and
 * corrected) and the truth model's critical velocity. */
static void write_steering(tt_yaml_out *y, const tt_problem *p, const tt_optimize_result *r) {
  const tt_truth_steering *st = &r->steering;
  const tt_design_spec *spec = r->spec;
  double required[1 + TT_LOAD_CASES_MAX];
  tt_truth_requirements(p, spec, required);
  tt_yaml_out_begin_map(y, "truth_recheck");
  tt_yaml_out_string(y, "model", tt_design_model(spec, TT_ROLE_TRUTH)->name);
  tt_yaml_out_string(y, "method",
                     "the search on the massless models with the inertia rule (src/MODEL.md "
                     "section 14), its optimum checked by the truth model in every case; "
                     "back-off of the failing cases' corrections, then bisection between the "
                     "last failing and the first passing corrections");
  tt_yaml_out_uint(y, "rounds_run", st->round_count);
  tt_yaml_out_uint(y, "truth_evaluations", st->truth_evaluations);
  tt_yaml_out_uint(y, "evaluations_all_rounds", st->evaluations_all_rounds);
  tt_yaml_out_bool(y, "passed", st->adopted >= 0);
  if (st->adopted >= 0) tt_yaml_out_uint(y, "adopted_round", (uint64_t)st->adopted + 1);
  else tt_yaml_out_string(y, "adopted_round", "none");
  tt_yaml_out_begin_block_list(y, "rounds");
  for (size_t k = 0; k < st->round_count; ++k) {
    const tt_truth_round *round = &st->rounds[k];
    tt_yaml_out_begin_item(y);
    tt_yaml_out_uint(y, "round", k + 1);
    tt_yaml_out_string(y, "kind", round_kind_name(round->kind));
    tt_yaml_out_string(y, "search_status", tt_run_status_name(round->status));
    tt_yaml_out_uint(y, "cells", round->cells);
    tt_yaml_out_begin_map(y, "variables");
    for (size_t v = 0; v < spec->variable_count; ++v) {
      tt_yaml_out_double(y, tt_var_name(spec->variables[v].kind), round->x[v]);
    }
    tt_yaml_out_end_map(y);
    tt_yaml_out_double(y, "objective", round->objective);
    tt_yaml_out_bool(y, "truth_answered", round->truth_ok);
    tt_yaml_out_bool(y, "passed", round->passed);
    tt_yaml_out_begin_block_list(y, "cases");
    for (size_t c = 0; c < 1 + p->load_case_count; ++c) {
      tt_yaml_out_begin_item(y);
      tt_yaml_out_string(y, "name", round_case_name(p, c));
      tt_yaml_out_double(y, "required", required[c] <= TT_TRUTH_AT_REST ? 0.0 : required[c]);
      tt_yaml_out_double(y, "correction", round->correction[c]);
      tt_yaml_out_double(y, "overshoot", round->overshoot[c]);
      tt_yaml_out_double(y, "fast", round->fast_mps[c]);
      tt_yaml_out_double(y, "fast_corrected", round->fast_mps[c] / round->correction[c]);
      if (round->truth_ok) {
        tt_yaml_out_double(y, "truth", round->truth_mps[c]);
        tt_yaml_out_bool(y, "met", tt_truth_case_met(spec, required[c], round->truth_mps[c]));
      }
      tt_yaml_out_end_map(y);
    }
    tt_yaml_out_end_list(y);
    tt_yaml_out_end_map(y);
  }
  tt_yaml_out_end_list(y);
  tt_yaml_out_end_map(y);
}

static tt_status write_summary(FILE *f, const tt_problem *p, const tt_optimize_result *r) {
  const tt_design_spec *spec = r->spec;
  const tt_design_point *o = &r->optimum;
  tt_yaml_out y;
  tt_yaml_out_start(&y, f);
  tt_yaml_out_string(&y, "name", p->name);
  tt_yaml_out_string(&y, "status", tt_run_status_name(r->run.status));
  tt_yaml_out_bool(&y, "feasible", tt_design_point_feasible(o));
  /* the truth model's value where it answered (and, for the arrested
   * snap energy, could run its response) */
  const tt_truth_check *t = &r->lumped;
  const int judged = r->steering.run && t->run && t->status == TT_OK && !t->interrupted &&
                     (spec->objective != TT_OBJECTIVE_ARRESTED_SNAP_ENERGY ||
                      isfinite(t->arrested_snap_energy_J));
  write_point_objective(&y, spec, o, judged);
  tt_yaml_out_double(&y, "recheck_tolerance", spec->recheck_tolerance);
  /* the exact model's re-check of the approximate optimum; for a design
   * for reliability also the re-check on the reliability section's samples
   * (reliability_recheck: passed and agree) */
  const tt_sampling_check *sc = &r->sampling;
  tt_yaml_out_bool(&y, "recheck_passed",
                   tt_design_point_feasible(&r->approx_optimum) &&
                       fabs(r->approx_optimum.gap) <= spec->recheck_tolerance &&
                       (!sc->run || (sc->recheck_ok && sc->passed && sc->objective_agrees)));
  write_point_variables(&y, spec, o);
  tt_yaml_out_uint(&y, "cells", o->chain.cells);
  tt_yaml_out_begin_map(&y, "constraints");
  for (int c = 0; c < TT_CON_COUNT; ++c) {
    if (!spec->enabled[c]) continue;
    const tt_constraint_kind kind = (tt_constraint_kind)c;
    double margin;
    const char *state = tt_design_constraint_state(spec, kind, &o->exact, &margin);
    tt_yaml_out_begin_map(&y, tt_constraint_name(kind));
    tt_yaml_out_string(&y, "quantity", tt_constraint_quantity(kind));
    tt_yaml_out_double(&y, "value", tt_design_constraint_value(kind, &o->exact));
    tt_yaml_out_double(&y, "approx_value", tt_design_constraint_value(kind, &o->approx));
    tt_yaml_out_double(&y, "limit", tt_design_constraint_limit(spec, kind));
    tt_yaml_out_double(&y, "margin", margin);
    tt_yaml_out_bool(&y, "active", margin >= -tt_design_allowance(spec, kind) &&
                                       margin <= TT_ACTIVE_MARGIN);
    tt_yaml_out_string(&y, "state", state);
    tt_yaml_out_end_map(&y);
  }
  tt_yaml_out_end_map(&y);
  tt_yaml_out_begin_map(&y, "design");
  tt_yaml_out_double(&y, "energy_to_failure", o->exact.energy_to_failure_J);
  tt_yaml_out_double(&y, "critical_velocity", o->exact.critical_velocity_mps);
  tt_yaml_out_double(&y, "mass", o->exact.mass_kg);
  tt_yaml_out_double(&y, "length", o->exact.length_m);
  tt_yaml_out_double(&y, "elongation_at_failure", o->exact.elongation_at_failure_m);
  tt_yaml_out_double(&y, "first_break_force", o->exact.first_break_force_N);
  tt_yaml_out_double(&y, "ultimate_force", o->exact.ultimate_force_N);
  const double conventional = conventional_energy(p, o->exact.mass_kg);
  if (isfinite(conventional)) {
    tt_yaml_out_double(&y, "conventional_energy", conventional);
    tt_yaml_out_double(&y, "energy_gain", o->exact.energy_to_failure_J / conventional);
  }
  /* what it costs the system (system_cost.h), where it is known */
  if (isfinite(o->exact.diameter_m)) tt_yaml_out_double(&y, "diameter", o->exact.diameter_m);
  if (isfinite(o->exact.power_loss)) tt_yaml_out_double(&y, "power_loss", o->exact.power_loss);
  /* under strength scatter, where the file has a reliability section */
  if (isfinite(o->exact.first_break_probability)) {
    tt_yaml_out_double(&y, "first_break_probability", o->exact.first_break_probability);
  }
  if (isfinite(o->exact.energy_quantile_J)) {
    tt_yaml_out_double(&y, "energy_quantile", o->exact.energy_quantile_J);
    tt_yaml_out_double(&y, "critical_velocity_quantile", o->exact.critical_velocity_quantile_mps);
    tt_yaml_out_double(&y, "arrest_probability", o->exact.arrest_probability);
  }
  tt_yaml_out_end_map(&y);
  if (r->lumped.run) write_truth_check(&y, p, r);
  if (r->steering.run) write_steering(&y, p, r);
  tt_yaml_out_begin_map(&y, "start");
  write_point_variables(&y, spec, &r->start);
  write_point_objective(&y, spec, &r->start, 0);
  tt_yaml_out_bool(&y, "feasible", tt_design_point_feasible(&r->start));
  tt_yaml_out_end_map(&y);
  tt_yaml_out_bool(&y, "exact_polished", r->run.exact_polished);
  if (r->run.exact_polished) {
    tt_yaml_out_begin_map(&y, "approx_optimum");
    write_point_variables(&y, spec, &r->approx_optimum);
    write_point_objective(&y, spec, &r->approx_optimum, 0);
    tt_yaml_out_bool(&y, "feasible", tt_design_point_feasible(&r->approx_optimum));
    tt_yaml_out_end_map(&y);
  }
  tt_provenance_write_run(&y, &r->run);
  tt_yaml_out_begin_map(&y, "profile");
  tt_yaml_out_uint(&y, "counts", r->profile_count);
  tt_yaml_out_uint(&y, "counts_in_bounds", r->profile_total);
  tt_yaml_out_string(&y, "method", r->profile_sampled && r->profile_count < r->profile_total
                                       ? "grid and bisection"
                                   : r->profile_bracketed ? "grid and bracket"
                                                          : "every count");
  tt_yaml_out_uint(&y, "sweeps", r->profile_sweeps);
  tt_yaml_out_uint(&y, "evaluations", r->profile_evaluations);
  tt_yaml_out_end_map(&y);
  write_sampling(&y, r);
  write_infeasibility(&y, r);
  tt_provenance_write(&y, spec, p);
  return tt_yaml_out_finish(&y);
}

/* ---- history.csv ------------------------------------------------------------ */

/* Whether constraint c is the first enabled one of its quantity (length_min
 * and length_max share one column). */
static int first_of_quantity(const tt_design_spec *spec, int c) {
  for (int k = 0; k < c; ++k) {
    if (spec->enabled[k] && strcmp(tt_constraint_quantity((tt_constraint_kind)k),
                                   tt_constraint_quantity((tt_constraint_kind)c)) == 0) {
      return 0;
    }
  }
  return 1;
}

static tt_status write_history(FILE *f, const tt_problem *p, const tt_optimize_result *r) {
  (void)p;
  const tt_design_spec *spec = r->spec;
  char text[TT_NUMFMT_SIZE];
  fprintf(f, "evaluation,model");
  for (size_t k = 0; k < spec->variable_count; ++k) fprintf(f, ",%s", tt_var_name(spec->variables[k].kind));
  fprintf(f, ",%s", tt_objective_name(spec->objective));
  for (int c = 0; c < TT_CON_COUNT; ++c) {
    if (spec->enabled[c] && first_of_quantity(spec, c)) {
      fprintf(f, ",%s", tt_constraint_quantity((tt_constraint_kind)c));
    }
  }
  fprintf(f, ",feasible\n");
  for (size_t i = 0; i < r->history_count; ++i) {
    const tt_evaluation_record *h = &r->history[i];
    fprintf(f, "%zu,%s", h->evaluation, h->model->name);
    for (size_t k = 0; k < spec->variable_count; ++k) fprintf(f, ",%s", tt_numfmt_double(text, h->x[k]));
    fprintf(f, ",%s", tt_numfmt_double(text, h->objective));
    for (int c = 0; c < TT_CON_COUNT; ++c) {
      if (spec->enabled[c] && first_of_quantity(spec, c)) {
        fprintf(f, ",%s", tt_numfmt_double(text, h->quantity[c]));
      }
    }
    fprintf(f, ",%s\n", h->feasible ? "true" : "false");
  }
  return TT_OK;
}

/* ---- profile.csv ------------------------------------------------------------ */

/* A count's feasible_approx and feasible_exact columns (-1: the exact
 * model did not evaluate it, the column is empty); the profile table of a
 * review reads the same. */
static int feasible_approx(const tt_profile_entry *e) {
  return e->approx_ok && e->approx_violation <= 0;
}

static int feasible_exact(const tt_profile_entry *e) {
  if (!e->exact_evaluated) return -1;
  return e->exact_ok && e->exact_violation <= 0;
}

static tt_status write_profile(FILE *f, const tt_problem *p, const tt_optimize_result *r) {
  (void)p;
  const tt_design_spec *spec = r->spec;
  char text[TT_NUMFMT_SIZE];
  const char *objective = tt_objective_name(spec->objective);
  fprintf(f, "cells,%s_approx,%s_exact", objective, objective);
  for (int c = 0; c < TT_CON_COUNT; ++c) {
    if (spec->enabled[c] && first_of_quantity(spec, c)) {
      fprintf(f, ",%s", tt_constraint_quantity((tt_constraint_kind)c));
    }
  }
  for (size_t k = 0; k < spec->variable_count; ++k) {
    if (spec->variables[k].kind != TT_VAR_CELLS) fprintf(f, ",%s", tt_var_name(spec->variables[k].kind));
  }
  fprintf(f, ",feasible_approx,feasible_exact\n");
  for (size_t i = 0; i < r->profile_count; ++i) {
    const tt_profile_entry *e = &r->profile[i];
    const int exact = e->exact_evaluated && e->exact_ok;
    fprintf(f, "%zu,%s", e->cells,
            e->approx_ok ? tt_numfmt_double(text, tt_design_objective_value(spec, &e->approx)) : "");
    fprintf(f, ",%s", exact ? tt_numfmt_double(text, tt_design_objective_value(spec, &e->exact)) : "");
    /* constraint values: the exact model's where it was evaluated */
    const tt_design_metrics *m = exact ? &e->exact : &e->approx;
    for (int c = 0; c < TT_CON_COUNT; ++c) {
      if (spec->enabled[c] && first_of_quantity(spec, c)) {
        fprintf(f, ",%s", e->approx_ok ? tt_numfmt_double(text, tt_design_constraint_value(
                                                                   (tt_constraint_kind)c, m))
                                       : "");
      }
    }
    for (size_t k = 0; k < spec->variable_count; ++k) {
      if (spec->variables[k].kind != TT_VAR_CELLS) fprintf(f, ",%s", tt_numfmt_double(text, e->x[k]));
    }
    const int by_exact = feasible_exact(e);
    fprintf(f, ",%s,%s\n", feasible_approx(e) ? "true" : "false",
            by_exact < 0 ? "" : by_exact ? "true" : "false");
  }
  return TT_OK;
}

/* ---- optimize.md -------------------------------------------------------------- */

/* What the profile scan covered, for prose: "every one of the 381 whole
 * cell counts from 20 to 400", or "23 of the 381 whole cell counts from
 * 20 to 400 (a grid, then ...)"; without a profile, "the file's cell
 * count". */
static void profile_coverage(char *out, size_t size, const tt_optimize_result *r) {
  if (r->profile_count == 0) {
    snprintf(out, size, "the file's cell count");
    return;
  }
  const size_t low = r->profile[0].cells, high = r->profile[r->profile_count - 1].cells;
  const int partial = r->profile_bracketed || r->profile_count < r->profile_total;
  if (r->profile_count == 1) {
    snprintf(out, size, "its one cell count (%zu)", low);
  } else if (!partial) {
    snprintf(out, size, "every one of the %zu whole cell counts from %zu to %zu",
             r->profile_count, low, high);
  } else {
    snprintf(out, size, "%zu of the %zu whole cell counts from %zu to %zu%s", r->profile_count,
             r->profile_total, low, high,
             r->profile_sampled
                 ? " (a grid, then the gaps beside the best count halved down to the next counts)"
                 : " (a grid and the intervals that could hold a better count)");
  }
}

/* The optimum against the starting design and the conventional tether of
 * the same mass, with what each costs the system where it is known. */
static void write_against_start(FILE *f, const tt_problem *p, const tt_design_point *s,
                                const tt_design_point *o) {
  const double conv_start = conventional_energy(p, s->exact.mass_kg);
  const double conv_opt = conventional_energy(p, o->exact.mass_kg);
  fprintf(f, "\n## Against the starting design and the conventional tether (exact model)\n\n"
             "| quantity | start | optimum |\n|---|---:|---:|\n");
  fprintf(f, "| energy to failure [J] | %.6g | %.6g |\n", s->exact.energy_to_failure_J,
          o->exact.energy_to_failure_J);
  fprintf(f, "| critical velocity [m/s] | %.6g | %.6g |\n", s->exact.critical_velocity_mps,
          o->exact.critical_velocity_mps);
  fprintf(f, "| mass [kg] | %.6g | %.6g |\n", s->exact.mass_kg, o->exact.mass_kg);
  fprintf(f, "| length [m] | %.6g | %.6g |\n", s->exact.length_m, o->exact.length_m);
  fprintf(f, "| elongation at failure [m] | %.6g | %.6g |\n", s->exact.elongation_at_failure_m,
          o->exact.elongation_at_failure_m);
  fprintf(f, "| first break force [N] | %.6g | %.6g |\n", s->exact.first_break_force_N,
          o->exact.first_break_force_N);
  if (isfinite(conv_opt)) {
    fprintf(f, "| conventional equal-mass tether energy [J] | %.6g | %.6g |\n", conv_start, conv_opt);
    fprintf(f, "| energy gain of tailoring | %.4g | %.4g |\n",
            s->exact.energy_to_failure_J / conv_start, o->exact.energy_to_failure_J / conv_opt);
  }
  if (isfinite(o->exact.diameter_m)) {
    fprintf(f, "| diameter [mm] (packing factor %.3g) | %.4g | %.4g |\n", p->packing_factor,
            1e3 * s->exact.diameter_m, 1e3 * o->exact.diameter_m);
  }
  if (isfinite(o->exact.power_loss)) {
    fprintf(f, "| power loss to the tether's drag [%%] | %.4g | %.4g |\n",
            100 * s->exact.power_loss, 100 * o->exact.power_loss);
  }
  fprintf(f, "| feasible | %s | %s |\n", tt_design_point_feasible(s) ? "yes" : "no",
          tt_design_point_feasible(o) ? "yes" : "no");
}

static tt_status write_markdown(FILE *f, const tt_problem *p, const tt_optimize_result *r) {
  const tt_design_spec *spec = r->spec;
  const tt_design_point *o = &r->optimum, *s = &r->start;
  fprintf(f, "# Optimization of %s\n\n", p->name);
  if (p->description != NULL) fprintf(f, "%s\n\n", p->description);
  fprintf(f, "Status: **%s**; objective: %s %s.  ", tt_run_status_name(r->run.status),
          tt_objective_minimised(spec->objective) ? "minimize" : "maximize",
          tt_objective_name(spec->objective));
  char coverage[256];
  profile_coverage(coverage, sizeof coverage, r);
  fprintf(f,
          "Profiled over %s with the approximate model (%s refinement, %s "
          "polish at the best counts), then re-checked with the exact model%s.\n\n",
          coverage, tt_algorithm_name(spec->algorithm), tt_algorithm_name(spec->local_algorithm),
          r->run.exact_polished ? "; the re-check failed, so the design was polished with the exact "
                              "model as objective"
                            : "");
  fprintf(f, "| | approximate | exact | gap |\n|---|---:|---:|---:|\n");
  fprintf(f, "| %s at the optimum | %.6g | %.6g | %+.2e |\n\n", tt_objective_name(spec->objective),
          tt_design_objective_value(spec, &o->approx), tt_design_objective_value(spec, &o->exact),
          o->gap);
  fprintf(f, "## Design\n\n| variable | start | optimum | bounds | at a bound |\n|---|---:|---:|---|---|\n");
  for (size_t k = 0; k < spec->variable_count; ++k) {
    const tt_variable *v = &spec->variables[k];
    const char *unit = tt_var_unit(v->kind);
    const double span = v->max - v->min;
    const char *bound = span > 0 && o->x[k] <= v->min + 1e-6 * span   ? "min"
                        : span > 0 && o->x[k] >= v->max - 1e-6 * span ? "max"
                                                                      : "";
    fprintf(f, "| %s%s%s%s | %.6g | %.6g | [%.6g, %.6g] | %s |\n", tt_var_name(v->kind),
            unit[0] ? " [" : "", unit, unit[0] ? "]" : "", s->x[k], o->x[k], v->min, v->max, bound);
  }
  fprintf(f, "\n## Constraints\n\nEach constraint at the optimum with the model that judged it "
             "(the review's Requirements say the same).\n\n"
             "| constraint | judged by | quantity | value | limit | margin | state |\n"
             "|---|---|---|---:|---:|---:|---|\n");
  const tt_truth_check *t = &r->lumped;
  const int truth_judged = r->steering.run && t->run && t->status == TT_OK && !t->interrupted;
  for (int c = 0; c < TT_CON_COUNT; ++c) {
    if (!spec->enabled[c]) continue;
    const tt_constraint_kind kind = (tt_constraint_kind)c;
    double margin;
    const char *state = tt_design_constraint_state(spec, kind, &o->exact, &margin);
    const char *unit = tt_constraint_unit(kind);
    fprintf(f, "| %s | %s | %s%s%s%s | %.6g | %.6g | %+.3e | %s |\n", tt_constraint_name(kind),
            tt_design_constraint_judge(spec, kind, truth_judged), tt_constraint_quantity(kind),
            unit[0] ? " [" : "", unit, unit[0] ? "]" : "",
            tt_design_constraint_value(kind, &o->exact), tt_design_constraint_limit(spec, kind), margin,
            state);
  }
  int any_violated = 0;
  for (int c = 0; c < TT_CON_COUNT; ++c) any_violated |= r->violated[c];
  if (any_violated) {
    fprintf(f, "\n## Why no design is feasible\n\n");
    for (size_t i = 0; i < r->relaxation_count; ++i) {
      char text[1024];
      tt_optimize_relaxation_text(text, sizeof text, spec, &r->relaxations[i]);
      fprintf(f, "* %s.\n", text);
    }
    if (r->relaxation_count == 0) {
      fprintf(f, "* the tailoring condition cannot be met within the bounds.\n");
    }
  }
  const tt_sampling_check *c = &r->sampling;
  if (c->run && c->recheck_ok) {
    fprintf(f, "\n## Reliability re-check\n\n"
               "The search saw %zu common realisations of the Weibull strengths at every design "
               "(seed %llu), the polish at the best count %zu; the optimum was then re-checked on "
               "%zu independent realisations (seed %llu, what `tether reliability` draws), "
               "%zu back-off polish%s.\n\n"
               "| quantity | search | re-check | 95 %% interval | limit | met |\n"
               "|---|---:|---:|---|---:|---|\n",
            c->search_samples, (unsigned long long)c->search_seed, c->polish_samples,
            c->recheck.samples, (unsigned long long)spec->reliability.seed, c->polish_rounds,
            c->polish_rounds == 1 ? "" : "es");
    if (tt_objective_sampled(spec->objective)) {
      double low, high;
      recheck_interval(c, tt_objective_name(spec->objective), &low, &high);
      fprintf(f, "| %s (objective) | %.6g | %.6g | [%.6g, %.6g] | | %s |\n",
              tt_objective_name(spec->objective), tt_design_objective_value(spec, &c->search),
              tt_design_objective_value(spec, &o->exact), low, high,
              c->objective_agrees ? "the two agree within their intervals"
                                  : "the two differ beyond their intervals");
    }
    for (int k = 0; k < TT_CON_COUNT; ++k) {
      if (!spec->enabled[k] || !tt_constraint_sampled((tt_constraint_kind)k)) continue;
      const tt_constraint_kind kind = (tt_constraint_kind)k;
      double low, high;
      recheck_interval(c, tt_constraint_quantity(kind), &low, &high);
      fprintf(f, "| %s | %.6g | %.6g | [%.6g, %.6g] | %.6g | %s |\n", tt_constraint_quantity(kind),
              tt_design_constraint_value(kind, &c->search), tt_design_constraint_value(kind, &o->exact),
              low, high, spec->limit[k],
              tt_design_excess(spec, kind, tt_design_constraint(spec, kind, &o->exact)) <= 0 ? "yes"
                                                                                             : "no");
    }
    if (isfinite(o->exact.first_break_probability)) {
      fprintf(f, "| first_break_probability (closed form) | %.6g | %.6g | exact | %s | %s |\n",
              o->exact.first_break_probability, o->exact.first_break_probability,
              spec->enabled[TT_CON_FIRST_BREAK_PROBABILITY_MAX] ? "" : "-",
              spec->enabled[TT_CON_FIRST_BREAK_PROBABILITY_MAX]
                  ? (o->exact.first_break_probability <=
                             spec->limit[TT_CON_FIRST_BREAK_PROBABILITY_MAX] *
                                 (1 + spec->feasibility_tolerance)
                         ? "yes"
                         : "no")
                  : "-");
    }
  }
  if (c->run && c->recheck_ok && c->recheck.untailored.value > 0) {
    fprintf(f, "\nIn %.3g %% of the re-check's realisations (95 %%: %.3g to %.3g %%) the "
               "strongest drawn primary stretches past the slack before it breaks: the "
               "tailoring condition fails there and the model's numbers for them are not a "
               "tailored tether's; lengthen the secondaries or raise the slack ratio's lower "
               "bound.\n",
            100 * c->recheck.untailored.value, 100 * c->recheck.untailored.low,
            100 * c->recheck.untailored.high);
  }
  fprintf(f, "\n## Profile over the cell count\n\n");
  fprintf(f, "The continuous variables were optimized at %s (%zu sweeps, "
             "%zu evaluations; `profile.csv` lists them); the best counts were refined.\n",
          coverage, r->profile_sweeps, r->profile_evaluations);
  write_against_start(f, p, s, o);
  fprintf(f,
          "\nEvaluations: %zu (approximate %zu, exact %zu, failed %zu; %zu of them in the profile "
          "scan); feasibility tolerance %.3g; seed %llu; tether %s; input SHA-256 `%s`.\n",
          r->run.evaluations, r->run.approx_evaluations, r->run.exact_evaluations, r->run.failed_evaluations,
          r->profile_evaluations, spec->feasibility_tolerance, (unsigned long long)spec->seed,
          TT_VERSION, p->sha256);
  return TT_OK;
}

tt_status tt_optimize_write(const tt_problem *problem, const tt_optimize_result *result,
                            const tt_reliability_spec *reliability, const char *folder,
                            tt_diag *diag) {
  tt_status status = tt_make_directories(folder, diag);
  if (status != TT_OK) return status;
  const optimum_file optimum = {problem, result, reliability};
  if ((status = tt_atomic_write(folder, "optimum.yaml", fill_optimum, &optimum, diag)) != TT_OK ||
      (status = write_one(folder, "optimize.yaml", write_summary, problem, result, diag)) != TT_OK ||
      (status = write_one(folder, "history.csv", write_history, problem, result, diag)) != TT_OK ||
      (status = write_one(folder, "profile.csv", write_profile, problem, result, diag)) != TT_OK ||
      (status = write_one(folder, "optimize.md", write_markdown, problem, result, diag)) != TT_OK) {
    return status;
  }
  return TT_OK;
}

/* ---- what a review reads of a job: optimize.yaml and profile.csv ------------- */

void tt_optimize_summary_of(const tt_optimize_result *result, tt_optimize_summary *out) {
  memset(out, 0, sizeof *out);
  out->has_status = 1;
  snprintf(out->status, sizeof out->status, "%s", tt_run_status_name(result->run.status));
  /* the messages of optimize.yaml's infeasibility: section (write_infeasibility) */
  int any = 0;
  for (int c = 0; c < TT_CON_COUNT; ++c) any |= result->violated[c];
  for (size_t i = 0; any && i < result->relaxation_count && i < TT_OPTIMIZE_MESSAGES_MAX; ++i) {
    /* cut where a line of the file read back would be */
    tt_optimize_relaxation_text(out->messages[out->message_count++], sizeof out->messages[0],
                                result->spec, &result->relaxations[i]);
  }
  const tt_design_spec *spec = result->spec;
  for (size_t k = 0; k < spec->variable_count; ++k) {
    const tt_var_kind kind = spec->variables[k].kind;
    out->start[kind] = result->start.x[k];
    out->start_known[kind] = isfinite(result->start.x[k]);
  }
}

/* A value of mapping `map` by key, or NULL. */
static yaml_node_t *yaml_value(yaml_document_t *doc, yaml_node_t *map, const char *key) {
  if (map == NULL || map->type != YAML_MAPPING_NODE) return NULL;
  for (yaml_node_pair_t *pair = map->data.mapping.pairs.start; pair < map->data.mapping.pairs.top;
       ++pair) {
    yaml_node_t *k = yaml_document_get_node(doc, pair->key);
    if (k != NULL && k->type == YAML_SCALAR_NODE && strcmp((const char *)k->data.scalar.value, key) == 0) {
      return yaml_document_get_node(doc, pair->value);
    }
  }
  return NULL;
}

static const char *yaml_text(const yaml_node_t *node) {
  return node != NULL && node->type == YAML_SCALAR_NODE ? tt_schema_text(node) : NULL;
}

/* The parts of a parsed optimize.yaml the summary holds. */
static void summary_from(yaml_document_t *doc, tt_optimize_summary *out) {
  yaml_node_t *root = yaml_document_get_root_node(doc);
  const char *status = yaml_text(yaml_value(doc, root, "status"));
  if (status != NULL) {
    out->has_status = 1;
    snprintf(out->status, sizeof out->status, "%s", status);
  }
  yaml_node_t *infeasibility = yaml_value(doc, root, "infeasibility");
  if (infeasibility != NULL && infeasibility->type == YAML_MAPPING_NODE) {
    for (yaml_node_pair_t *pair = infeasibility->data.mapping.pairs.start;
         pair < infeasibility->data.mapping.pairs.top &&
         out->message_count < TT_OPTIMIZE_MESSAGES_MAX;
         ++pair) {
      const char *message =
          yaml_text(yaml_value(doc, yaml_document_get_node(doc, pair->value), "message"));
      if (message != NULL) {
        snprintf(out->messages[out->message_count++], sizeof out->messages[0], "%s", message);
      }
    }
  }
  yaml_node_t *vars = yaml_value(doc, yaml_value(doc, root, "start"), "variables");
  for (int kind = 0; vars != NULL && kind < TT_VAR_COUNT; ++kind) {
    const char *text = yaml_text(yaml_value(doc, vars, tt_var_name((tt_var_kind)kind)));
    char *end = NULL;
    if (text == NULL) continue;
    out->start[kind] = strtod(text, &end);
    out->start_known[kind] = end != text && *end == '\0' && isfinite(out->start[kind]);
  }
}

tt_status tt_optimize_summary_read(const char *path, tt_optimize_summary *out, tt_diag *diag) {
  memset(out, 0, sizeof *out);
  unsigned char *data = NULL;
  size_t length = 0;
  tt_status status = tt_schema_read_file(path, &data, &length, diag);
  if (status != TT_OK) return status;
  yaml_parser_t parser;
  yaml_document_t doc;
  if (!yaml_parser_initialize(&parser)) {
    free(data);
    return tt_diag_set(diag, TT_ERR_NOMEM, path, 0, 0, "out of memory");
  }
  yaml_parser_set_input_string(&parser, data, length);
  if (!yaml_parser_load(&parser, &doc)) {
    const int out_of_memory = tt_schema_parser_out_of_memory(&parser);
    yaml_parser_delete(&parser);
    free(data);
    if (out_of_memory) return tt_diag_set(diag, TT_ERR_NOMEM, path, 0, 0, "out of memory reading the YAML");
    return tt_diag_set(diag, TT_ERR_INVALID, path, 0, 0, "not an optimize.yaml: it does not parse");
  }
  summary_from(&doc, out);
  yaml_document_delete(&doc);
  yaml_parser_delete(&parser);
  free(data);
  return TT_OK;
}

/* Appends a row; 0 when memory runs out (the table is left as it was). */
static int profile_append(tt_profile_table *t, size_t *capacity, const tt_profile_row *row) {
  if (t->row_count == *capacity) {
    const size_t grown = *capacity ? 2 * *capacity : 64;
    tt_profile_row *bigger = realloc(t->rows, grown * sizeof *bigger);
    if (bigger == NULL) return 0;
    t->rows = bigger;
    *capacity = grown;
  }
  t->rows[t->row_count++] = *row;
  return 1;
}

/* Counts one profiled count of `cells`. */
static void profile_count(tt_profile_table *t, double cells) {
  if (t->counts == 0 || cells < t->min_cells) t->min_cells = cells;
  if (t->counts == 0 || cells > t->max_cells) t->max_cells = cells;
  t->counts += 1;
}

tt_status tt_profile_table_of(const tt_optimize_result *result, tt_profile_table *out) {
  memset(out, 0, sizeof *out);
  const tt_design_spec *spec = result->spec;
  snprintf(out->objective, sizeof out->objective, "%s", tt_objective_name(spec->objective));
  size_t capacity = 0;
  for (size_t i = 0; i < result->profile_count; ++i) {
    const tt_profile_entry *e = &result->profile[i];
    profile_count(out, (double)e->cells);
    /* profile.csv's feasible_exact where it was evaluated, else feasible_approx */
    const int exact = e->exact_evaluated && e->exact_ok;
    const int by_exact = feasible_exact(e);
    const int feasible = by_exact >= 0 ? by_exact : feasible_approx(e);
    if (!feasible || !e->approx_ok) continue;
    const tt_profile_row row = {(double)e->cells, tt_design_objective_value(spec, &e->approx),
                                exact ? tt_design_objective_value(spec, &e->exact) : (double)NAN};
    if (!profile_append(out, &capacity, &row)) return TT_ERR_NOMEM;
  }
  return TT_OK;
}

/* One data row of profile.csv (`n` fields, its header's width). */
static tt_status profile_read_row(tt_profile_table *out, size_t *capacity, char **fields,
                                  size_t n) {
  const double row_cells = strtod(fields[0], NULL);
  profile_count(out, row_cells);
  const int exact_known = fields[n - 1][0] != '\0';
  const int feasible = exact_known ? strcmp(fields[n - 1], "true") == 0
                                   : strcmp(fields[n - 2], "true") == 0;
  if (!feasible || fields[1][0] == '\0') return TT_OK;
  const tt_profile_row row = {row_cells, strtod(fields[1], NULL),
                              fields[2][0] != '\0' ? strtod(fields[2], NULL) : (double)NAN};
  if (!profile_append(out, capacity, &row)) return TT_ERR_NOMEM;
  return TT_OK;
}

tt_status tt_profile_table_read(const char *path, tt_profile_table *out, tt_diag *diag) {
  memset(out, 0, sizeof *out);
  FILE *f = fopen(path, "r");
  if (f == NULL) return tt_diag_set(diag, TT_ERR_IO, path, 0, 0, "cannot read this profile table");
  char line[16384];
  char *fields[64];
  size_t capacity = 0, columns = 0, row = 0;
  tt_status status = TT_OK;
  while (status == TT_OK && fgets(line, sizeof line, f) != NULL) {
    ++row;
    const size_t n = tt_csv_fields(line, fields, 64);
    if (row == 1) {
      const size_t len = n >= 2 ? strlen(fields[1]) : 0;
      if (n < 5 || strcmp(fields[0], "cells") != 0 || len < 8 ||
          strcmp(fields[1] + len - 7, "_approx") != 0 ||
          strcmp(fields[n - 1], "feasible_exact") != 0) {
        status = tt_diag_set(diag, TT_ERR_INVALID, path, 1, 1, "not a profile.csv header");
        break;
      }
      snprintf(out->objective, sizeof out->objective, "%.*s", (int)(len - 7), fields[1]);
      columns = n;
      continue;
    }
    if (n != columns) {
      status = tt_diag_set(diag, TT_ERR_INVALID, path, row, 1, "%zu fields where the header has %zu",
                           n, columns);
      break;
    }
    if (profile_read_row(out, &capacity, fields, n) != TT_OK) {
      status = tt_diag_set(diag, TT_ERR_NOMEM, path, 0, 0, "out of memory");
    }
  }
  fclose(f);
  return status;
}

void tt_profile_table_release(tt_profile_table *table) {
  free(table->rows);
  memset(table, 0, sizeof *table);
}
