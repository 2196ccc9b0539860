/* review.c: the design review's renderer (contents in review.h): walks the
 * assessment (review_assess.h) into the document builder (review_doc.h)
 * and the figures (review_figures.h).  No model runs here and no file is
 * read: every number and every decision is the record's. */
#define _POSIX_C_SOURCE 200809L
#include "review.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "numfmt.h"
#include "review_doc.h"
#include "review_figures.h"
#include "review_verdict.h"
#include "versions.h"

static void compare_row(tt_doc *d, const char *label, double exact, double other, double gap) {
  char e[64], a[64], g[64];
  snprintf(e, sizeof e, "%.6g", exact);
  snprintf(a, sizeof a, "%.6g", other);
  snprintf(g, sizeof g, "%+.2e", gap);
  const char *cells[4] = {label, e, a, g};
  tt_doc_table_row(d, cells, 4);
}

/* Appends "a, b" style items to a list; keeps it whole when one does not fit. */
static void list_add(char *list, size_t size, size_t *used, const char *format, ...)
    TT_DOC_PRINTF(4, 5);
static void list_add(char *list, size_t size, size_t *used, const char *format, ...) {
  char item[512];
  va_list args;
  va_start(args, format);
  vsnprintf(item, sizeof item, format, args);
  va_end(args);
  const int w = snprintf(list + *used, size - *used, "%s%s", *used ? ", " : "", item);
  if (w > 0 && (size_t)w < size - *used) *used += (size_t)w;
}

/* ---- the verdict ------------------------------------------------------------------ */

static void verdict_snap(tt_doc *d, const tt_review *r) {
  const double uc = r->critical_exact;
  if (r->has_snap) {
    tt_doc_paragraph(
        d,
        "At its snap velocity of %.6g m/s the tether %s the %s%s (%s): %zu of %zu primaries "
        "break, the peak force is %.6g N and the elongation reaches %.6g m. The critical "
        "velocity is %.6g m/s, %.3g times the snap velocity%s.",
        r->u0, r->arrests ? "arrests" : "does NOT arrest", tt_system_airborne_name(&r->problem->system),
        r->arrests ? "" : ": it fails completely", r->reference->title,
        r->at_exact.broken_primaries, r->problem->chain.cells, r->at_exact.peak_force_N,
        r->at_exact.max_elongation_m, uc, r->critical_over_snap,
        r->arrests ? "" : ", so the design is not safe for this snap");
  } else {
    tt_doc_paragraph(d, "The file gives no snap velocity. The critical velocity is %.6g m/s: every "
                        "faster snap breaks the tether, every slower one is arrested.", uc);
  }
}

static void verdict_approx(tt_doc *d, const tt_review *r) {
  char domain[300];
  snprintf(domain, sizeof domain,
           "This tether lies outside the approximate model's validated domain (%s)",
           r->domain.why);
  char agreement[128];
  if (r->approx_same) {
    snprintf(agreement, sizeof agreement, "agrees with the exact one (both put the energy "
                                          "barrier at complete failure)");
  } else {
    snprintf(agreement, sizeof agreement, "differs from the exact one by %+.2g %%",
             100 * r->gap_critical);
  }
  const double accuracy = 100 * r->search->accuracy;
  if (r->domain_outside) {
    tt_doc_paragraph(d, "The approximate model's critical velocity %s. %s%s", agreement, domain,
                     r->approx_off
                         ? ", and here the model is off: trust the exact model, not the "
                           "approximate one."
                         : "; for this design the two models agree, but the numbers to use are "
                           "the exact model's.");
  } else if (r->approx_trusted) {
    tt_doc_paragraph(d, "The approximate model's critical velocity %s. The approximate model can "
                        "be trusted for this design's critical velocity and response (its "
                        "elongation and end time at the snap velocity within %.3g %% of the exact "
                        "ones); any other quantity beyond %.3g %% is named below.",
                     agreement, accuracy, accuracy);
  } else {
    tt_doc_paragraph(d, "The approximate model's critical velocity %s. Use the exact model's "
                        "numbers for this design.", agreement);
  }
  if (r->has_snap) {
    char gap[TT_NUMFMT_PERCENT_SIZE];
    tt_numfmt_percent(gap, r->gap_response, 2, 0);
    tt_doc_paragraph(d, "At the snap velocity the approximate model's elongation and end time "
                        "differ from the exact model's by at most %s.", gap);
  }
  /* every quantity of the comparison table beyond the model's stated accuracy */
  char list[1024] = "";
  size_t used = 0;
  for (size_t k = 0; k < r->comparison_count; ++k) {
    const tt_review_comparison *c = &r->comparison[k];
    if (!c->beyond) continue;
    if (isfinite(c->gap)) list_add(list, sizeof list, &used, "%s (%+.2g %%)", c->quantity, 100 * c->gap);
    else list_add(list, sizeof list, &used, "%s", c->quantity);
  }
  if (used > 0) {
    tt_doc_paragraph(d, "Beyond its stated accuracy of %.3g %% the approximate model differs from "
                        "the exact one in %s: take %s from the exact model.",
                     accuracy, list, strchr(list, ',') != NULL ? "these" : "it");
  }
}

static void verdict_design(tt_doc *d, const tt_review *r) {
  char violated[512] = "";
  size_t used = 0;
  for (size_t k = 0; k < r->constraint_count; ++k) {
    if (r->constraints[k].violated) {
      list_add(violated, sizeof violated, &used, "%s", tt_constraint_name(r->constraints[k].kind));
    }
  }
  char judges[160];
  snprintf(judges, sizeof judges, "the %s", r->reference->title);
  if (tt_design_steered(r->design) && r->has_lumped) {
    snprintf(judges, sizeof judges, "the %s (its velocity requirements by the %s, as the job "
             "steered)", r->reference->title, r->truth->title);
  }
  if (r->design_feasible) {
    tt_doc_paragraph(d, "The design meets every constraint of its design section by %s "
                        "(feasibility tolerance %.3g relative to each limit).",
                     judges, r->design->feasibility_tolerance);
  } else {
    tt_doc_paragraph(d, "The design is INFEASIBLE: by %s it violates %s (see Requirements). "
                        "Where it comes from an optimization, it is the least violating design "
                        "found, not a design to build; optimize.md says what would make the "
                        "problem feasible.",
                     judges, violated);
  }
}

static void verdict_cases(tt_doc *d, const tt_review *r) {
  const tt_problem *p = r->problem;
  char failing[512] = "";
  size_t used = 0;
  for (size_t k = 0; k < r->case_count; ++k) {
    if (!r->cases[k].arrested) list_add(failing, sizeof failing, &used, "%s", p->load_cases[k].name);
  }
  char damage[256] = "";
  if (r->case_damaged < r->case_count) {
    const tt_review_case *c = &r->cases[r->case_damaged];
    snprintf(damage, sizeof damage, " The worst damage a survived case leaves: %zu of %zu "
             "primaries broken (%s), peak force %.6g N.",
             c->exact.broken_primaries, p->chain.cells, p->load_cases[r->case_damaged].name,
             c->exact.peak_force_N);
  }
  char nearest[192] = "";
  if (r->case_closest < r->case_count && isfinite(r->case_closest_utilisation)) {
    snprintf(nearest, sizeof nearest, "; the closest to failure is %s, at %.3g of its critical "
             "velocity", p->load_cases[r->case_closest].name, r->case_closest_utilisation);
  }
  /* by the truth model: the cases arrested at every damping setting */
  char truth[256] = "";
  if (r->damping_count > 0) {
    size_t held = 0;
    for (size_t k = 0; k < r->case_count; ++k) {
      int all = 1;
      for (size_t s = 0; s < r->damping_count; ++s) {
        const tt_review_truth_case *t = &r->damping[s].cases[k + 1];
        all &= t->answered && t->at.outcome == TT_OUTCOME_ARRESTED &&
               tt_review_case_arrested(p->load_cases[k].snap_velocity_mps, t->critical_mps);
      }
      held += (size_t)all;
    }
    snprintf(truth, sizeof truth, " By the %s it arrests %zu of them at every damping setting "
             "checked (Requirements).", r->truth->title, held);
  }
  tt_doc_paragraph(d, "Of its %zu load cases the tether arrests %zu by the %s%s%s%s%s.%s%s",
                   r->case_count, r->cases_arrested, r->reference->title,
                   used ? " (it FAILS in " : "", failing, used ? ")" : "", nearest, damage, truth);
}

static void verdict_reliability(tt_doc *d, const tt_review *r) {
  const tt_reliability_result *m = &r->mc;
  char arrest[160] = "", first[160] = "";
  if (m->has_arrest) {
    snprintf(arrest, sizeof arrest, " the snap at %.6g m/s is arrested with probability %.4g "
             "(95 %%: %.4g to %.4g);", r->u0, m->arrest.value, m->arrest.low, m->arrest.high);
  }
  if (m->has_first_break) {
    snprintf(first, sizeof first, " the weakest primary breaks below %.6g N with probability "
             "%.3g.", m->first_break_load_N, m->first_break_probability);
  }
  tt_doc_paragraph(d, "Under strength scatter (Weibull modulus %.3g, %zu realisations) the median "
                      "tether absorbs %.3g %% of the nominal energy to failure and the %.3g "
                      "quantile %.3g %%;%s%s",
                   r->reliability->modulus[0], m->samples, r->median_energy_percent,
                   m->quantile, r->quantile_energy_percent, arrest,
                   first[0] ? first : "");
}

/* The models and settings the verdict covers, in words. */
static void verdict_scope(const tt_review *r, char *out, size_t size) {
  size_t used = 0;
  out[0] = '\0';
  list_add(out, size, &used, "the %s", r->reference->title);
  if (r->damping_count > 0) {
    char settings[256] = "";
    size_t u = 0;
    for (size_t k = 0; k < r->damping_count; ++k) {
      list_add(settings, sizeof settings, &u, "%s", r->damping[k].label);
    }
    list_add(out, size, &used, "the %s at %s", r->truth->title, settings);
  }
  if (r->has_design) list_add(out, size, &used, "the design section's constraints");
  if (r->has_reliability) list_add(out, size, &used, "the Monte Carlo under strength scatter");
}

/* The checks of one status, each with what would make it pass. */
static void verdict_list(tt_doc *d, const tt_review *r, tt_check_status status) {
  for (size_t k = 0; k < r->verdict.count; ++k) {
    const tt_review_check *c = &r->verdict.checks[k];
    if (c->status != status) continue;
    tt_doc_paragraph(d, "%s: %s by the %s: %s.%s%s%s", tt_check_status_str(status), c->requirement,
                     c->model, c->finding, c->fix[0] ? " To pass: " : "", c->fix,
                     c->fix[0] ? "." : "");
  }
}

static void verdict_headline(tt_doc *d, const tt_review *r) {
  const tt_review_verdict *v = &r->verdict;
  char scope[512];
  verdict_scope(r, scope, sizeof scope);
  char counts[160];
  snprintf(counts, sizeof counts, "%zu of %zu checks fail, %zu not established, %zu warning%s",
           v->counts[TT_CHECK_FAIL], v->count, v->counts[TT_CHECK_NOT_ESTABLISHED],
           v->counts[TT_CHECK_WARNING], v->counts[TT_CHECK_WARNING] == 1 ? "" : "s");
  const char *meaning = v->overall == TT_CHECK_FAIL ? "The design does not meet its requirements"
                        : v->overall == TT_CHECK_NOT_ESTABLISHED
                            ? "No check fails, but not every one could be decided"
                            : "Every check passes";
  tt_doc_paragraph(d, "Verdict: %s. %s (%s). It covers %s; every check and the model that "
                      "judged it is in Requirements.",
                   tt_verdict_str(v->overall), meaning, counts, scope);
  verdict_list(d, r, TT_CHECK_FAIL);
  verdict_list(d, r, TT_CHECK_NOT_ESTABLISHED);
  verdict_list(d, r, TT_CHECK_WARNING);
}

static void section_verdict(tt_doc *d, const tt_review *r) {
  tt_doc_heading(d, 2, "verdict", "Verdict");
  tt_doc_block_start(d, "verdict");
  verdict_headline(d, r);
  tt_doc_block_end(d);
  verdict_snap(d, r);
  verdict_approx(d, r);
  if (r->has_design) verdict_design(d, r);
  if (r->case_count > 0) verdict_cases(d, r);
  if (r->has_reliability) verdict_reliability(d, r);
}

/* ---- requirements ------------------------------------------------------------------- */

/* One table of every check of the verdict: the job, the design's
 * constraints, every case by every model, the probabilities. */
static void section_requirements(tt_doc *d, const tt_review *r) {
  tt_doc_heading(d, 2, "requirements", "Requirements");
  tt_doc_paragraph(d, "Every check of the verdict, each with the model that judged it.  Margin is "
                      "how far inside its limit the value lies (positive passes).  A case (the "
                      "system's snap, each load case) passes a model when its critical velocity "
                      "by that model exceeds its snap velocity by more than the model's own "
                      "resolution and the snap is arrested; beside it the damage the snap leaves "
                      "(primaries broken) and its peak force.  \"no equilibrium\": the steady "
                      "forces alone break a tensioned tether.");
  const char *h[9] = {"requirement", "model", "quantity", "value", "limit", "margin", "result",
                      "primaries broken", "peak force [N]"};
  tt_doc_table_start(d, "requirements-table", h, 9);
  for (size_t k = 0; k < r->verdict.count; ++k) {
    const tt_review_check *c = &r->verdict.checks[k];
    const char *cells[9] = {c->requirement, c->model, c->quantity, c->value, c->limit, c->margin,
                            tt_check_status_str(c->status), c->broken, c->peak};
    tt_doc_table_row(d, cells, 9);
  }
  tt_doc_table_end(d);
  for (size_t k = 0; k < r->damping_count; ++k) {
    tt_doc_paragraph(d, "The %s at %s: %s.", r->truth->title, r->damping[k].label,
                     r->damping[k].taus);
  }
  for (size_t k = 0; r->job != NULL && k < r->job->message_count; ++k) {
    tt_doc_paragraph(d, "What would make it feasible: %s.", r->job->messages[k]);
  }
}

/* ---- the start, the design, the system ---------------------------------------------- */

/* Against the starting design of the job behind it. */
static void section_start(tt_doc *d, const tt_review *r) {
  tt_doc_heading(d, 2, "start", "Against the starting design");
  tt_doc_paragraph(d, "The optimization job's starting tether (optimize.yaml: start) and the "
                      "reviewed design, by the exact model.");
  const char *hs[3] = {"quantity", "start", "reviewed design"};
  tt_doc_table_start(d, "start-table", hs, 3);
  const tt_design_metrics *a = &r->start.exact;
  const tt_capacity *c = &r->capacity;
  const struct {
    const char *label;
    double start, reviewed;
  } rows[] = {
      {"cells", (double)r->start.chain.cells, (double)r->problem->chain.cells},
      {"energy to failure [J]", a->energy_to_failure_J, c->energy_to_failure_J},
      {"critical velocity [m/s]", a->critical_velocity_mps, r->critical_exact},
      {"mass [kg]", a->mass_kg, c->mass_kg},
      {"length [m]", a->length_m, c->length_m},
      {"elongation at failure [m]", a->elongation_at_failure_m, c->elongation_at_failure_m},
      {"first break force [N]", a->first_break_force_N, c->first_break_force_N},
      {"ultimate force [N]", a->ultimate_force_N, c->ultimate_force_N},
  };
  for (size_t k = 0; k < sizeof rows / sizeof *rows; ++k) {
    char st[64], rv[64];
    snprintf(st, sizeof st, "%.6g", rows[k].start);
    snprintf(rv, sizeof rv, "%.6g", rows[k].reviewed);
    const char *cells[3] = {rows[k].label, st, rv};
    tt_doc_table_row(d, cells, 3);
  }
  const char *cells[3] = {"meets the design section", r->start_feasible ? "yes" : "no",
                          "see Requirements"};
  tt_doc_table_row(d, cells, 3);
  tt_doc_table_end(d);
}

static void element_rows(tt_doc *d, const tt_review *r, const char *name,
                         const tt_element_spec *spec, const tt_element *e) {
  const tt_material *m = tt_problem_element_material(r->problem, spec);
  char value[256];
  if (m != NULL) {
    snprintf(value, sizeof value, "%s, area %.6g m², length %.6g m", m->name, spec->area_m2, e->length_m);
  } else {
    snprintf(value, sizeof value, "given directly, length %.6g m", e->length_m);
  }
  /* the material damping and dynamic rigidity the lumped model takes, when given */
  char damping[128] = "";
  int used = 0;
  if (e->retardation_time_s > 0) {
    used = snprintf(damping, sizeof damping, ", retardation time %.3g s", e->retardation_time_s);
  }
  if (e->dynamic_axial_rigidity_N > 0 && used >= 0 && (size_t)used < sizeof damping) {
    snprintf(damping + used, sizeof damping - (size_t)used, ", dynamic EA %.6g N",
             e->dynamic_axial_rigidity_N);
  }
  tt_doc_row2(d, name, "%s; EA %.6g N, breaking load %.6g N, %.6g kg/m%s", value,
              e->axial_rigidity_N, e->breaking_load_N, e->linear_density_kgpm, damping);
}

static const char *const item_value[2] = {"item", "value"};

static void section_design(tt_doc *d, const tt_review *r) {
  const tt_problem *p = r->problem;
  const tt_chain *c = &p->chain;
  tt_doc_heading(d, 2, "design", "Design");
  tt_doc_table_start(d, "design-table", item_value, 2);
  tt_doc_row2(d, "cells", "%zu", c->cells);
  element_rows(d, r, "primary", &p->primary_spec, &c->primary);
  element_rows(d, r, "secondary", &p->secondary_spec, &c->secondary);
  if (c->has_connector) element_rows(d, r, "connector", &p->connector_spec, &c->connector);
  else tt_doc_row2(d, "connector", "rigid, unbreakable, massless, zero length");
  tt_doc_row2(d, "mass [kg]", "%.6g", r->capacity.mass_kg);
  tt_doc_row2(d, "length [m]", "%.6g", r->capacity.length_m);
  tt_doc_row2(d, "slack D [m]", "%.6g (%.3g %% of the primary's length)", tt_chain_slack(c),
              100 * r->slack_ratio);
  tt_doc_row2(d, "tailoring margin [m]", "%.6g", r->tailoring_margin_m);
  if (p->scatter.enabled) {
    tt_doc_row2(d, "strength scatter", "Weibull modulus %.6g, seed %llu", p->scatter.weibull_modulus,
                (unsigned long long)p->scatter.seed);
  }
  tt_doc_table_end(d);
}

static void section_system(tt_doc *d, const tt_review *r) {
  const tt_system *s = &r->problem->system;
  tt_doc_heading(d, 2, "system", "System");
  tt_doc_table_start(d, "system-table", item_value, 2);
  tt_doc_row2(d, "airborne body", "%s", tt_system_airborne_name(s));
  tt_doc_row2(d, "airborne mass [kg]", "%.6g", s->airborne_mass_kg);
  tt_doc_row2(d, "station mass [kg]", isinf(s->station_mass_kg) ? "fixed anchor" : "%.6g",
              s->station_mass_kg);
  tt_doc_row2(d, "airborne force [N]", "%.6g", s->airborne_force_N);
  tt_doc_row2(d, "station force [N]", "%.6g", s->station_force_N);
  if (r->has_snap) tt_doc_row2(d, "snap velocity [m/s]", "%.6g", s->snap_velocity_mps);
  tt_doc_row2(d, "station velocity [m/s]", "%.6g", s->station_velocity_mps);
  tt_doc_table_end(d);
}

/* ---- the models compared ------------------------------------------------------------ */

static void section_comparison(tt_doc *d, const tt_review *r) {
  tt_doc_heading(d, 2, "comparison", "Exact and approximate models");
  const char *h4[4] = {"quantity", "exact", "approximate", "difference"};
  tt_doc_table_start(d, "comparison-table", h4, 4);
  for (size_t k = 0; k < r->comparison_count; ++k) {
    const tt_review_comparison *c = &r->comparison[k];
    compare_row(d, c->label, c->exact, c->other, c->gap);
  }
  tt_doc_table_end(d);
  if (isfinite(r->conventional)) {
    tt_doc_paragraph(d, "The conventional tether is one uniform rod of the primary's material with "
                        "the same mass and length: it absorbs %.6g J before it breaks.",
                     r->conventional);
  }
}

/* ---- tether inertia ----------------------------------------------------------------- */

static void inertia_table(tt_doc *d, const tt_review *r) {
  const char *h3[4] = {"quantity", "massless (exact)", r->truth->name, "difference"};
  tt_doc_table_start(d, "inertia-table", h3, 4);
  compare_row(d, "critical velocity [m/s]", r->critical_exact, r->critical_lumped,
              r->lumped_gap_critical);
  const tt_snap_summary *e = r->has_snap ? &r->at_exact : &r->below_exact;
  const tt_snap_summary *l = &r->at_lumped;
  char ev[64], lv[64], at[64];
  snprintf(ev, sizeof ev, "%s", tt_outcome_str(e->outcome));
  snprintf(lv, sizeof lv, "%s", tt_outcome_str(l->outcome));
  if (r->has_snap) snprintf(at, sizeof at, "outcome at the snap velocity");
  else snprintf(at, sizeof at, "outcome at %.3g x the critical velocity", TT_REVIEW_NEAR_BELOW);
  const char *out_cells[4] = {at, ev, lv, r->lumped_same_outcome ? "same" : "DIFFERS"};
  tt_doc_table_row(d, out_cells, 4);
  snprintf(ev, sizeof ev, "%zu", e->broken_primaries);
  snprintf(lv, sizeof lv, "%zu", l->broken_primaries);
  const char *b_cells[4] = {"broken primaries", ev, lv, ""};
  tt_doc_table_row(d, b_cells, 4);
  compare_row(d, "peak force [N]", e->peak_force_N, l->peak_force_N, r->lumped_gap_peak);
  compare_row(d, "max elongation [m]", e->max_elongation_m, l->max_elongation_m,
              r->lumped_gap_elongation);
  tt_doc_table_end(d);
}

static void inertia_verdict(tt_doc *d, const tt_review *r) {
  const double dv = r->lumped_gap_critical, dp = r->lumped_gap_peak;
  char worst[TT_NUMFMT_PERCENT_SIZE], velocity[TT_NUMFMT_PERCENT_SIZE], peak[TT_NUMFMT_PERCENT_SIZE];
  tt_numfmt_percent(peak, dp, 3, 1);
  if (r->lumped_holds) {
    tt_doc_paragraph(d, "Verdict: the massless answer holds within %s (critical velocity "
                        "%s, peak force %s).",
                     tt_numfmt_percent(worst, r->lumped_worst, 2, 0),
                     tt_numfmt_percent(velocity, dv, 2, 1), tt_numfmt_percent(peak, dp, 2, 1));
    return;
  }
  const char *changed = r->lumped_same_outcome ? ""
                        : r->at_lumped.outcome == TT_OUTCOME_FAILED
                            ? "; the snap the massless model arrests fails"
                            : "; the snap the massless model fails is arrested";
  tt_doc_paragraph(d, "Verdict: the massless answer does NOT hold: with its inertia the tether's "
                      "critical velocity is %.4g m/s, %s against the massless %.4g m/s%s, "
                      "and the peak force %s.",
                   r->critical_lumped, tt_numfmt_percent(velocity, dv, 3, 1), r->critical_exact,
                   changed, peak);
}

/* Every load case by the truth model: its critical velocity against the
 * snap velocity. */
static void inertia_cases(tt_doc *d, const tt_review *r) {
  const tt_problem *p = r->problem;
  if (p->load_case_count == 0) return;
  const char *h[5] = {"load case", "start", "snap velocity [m/s]", "critical velocity [m/s]",
                      "verdict"};
  tt_doc_table_start(d, "inertia-cases", h, 5);
  for (size_t k = 0; k < p->load_case_count; ++k) {
    const tt_load_case *c = &p->load_cases[k];
    char snap[32], critical[32];
    snprintf(snap, sizeof snap, "%.4g", c->snap_velocity_mps);
    snprintf(critical, sizeof critical, "%.4g", r->lumped_case_critical[k]);
    const char *cells[5] = {c->name, c->tensioned ? "tensioned" : "slack", snap, critical,
                            tt_review_case_arrested(c->snap_velocity_mps,
                                                    r->lumped_case_critical[k])
                                ? "arrested"
                                : "FAILS"};
    tt_doc_table_row(d, cells, 5);
  }
  tt_doc_table_end(d);
  tt_doc_paragraph(d, "By the %s the tether arrests %zu of its %zu load cases%s.", r->truth->title,
                   r->lumped_cases_arrested, p->load_case_count,
                   r->lumped_cases_arrested == p->load_case_count
                       ? ""
                       : ": the review cannot rest on the massless figures for the others");
}

/* The damping band: every case's critical velocity by the truth model at
 * each damping setting the verdict checks. */
static void damping_table(tt_doc *d, const tt_review *r) {
  if (r->damping_count < 2) return;
  const tt_problem *p = r->problem;
  tt_doc_paragraph(d, "Across the damping band (MODEL.md section 13: the literature's band of "
                      "each material's retardation time): every case's critical velocity [m/s] "
                      "by the %s at each setting the verdict checks.", r->truth->title);
  enum { COLUMNS_MAX = 1 + TT_REVIEW_DAMPING_MAX };
  const char *h[COLUMNS_MAX] = {"case"};
  char heads[TT_REVIEW_DAMPING_MAX][sizeof r->damping[0].label + sizeof r->damping[0].taus + 8];
  for (size_t k = 0; k < r->damping_count; ++k) {
    snprintf(heads[k], sizeof heads[k], "%s (%s)", r->damping[k].label, r->damping[k].taus);
    h[1 + k] = heads[k];
  }
  tt_doc_table_start(d, "damping-table", h, 1 + r->damping_count);
  for (size_t j = 0; j <= p->load_case_count; ++j) {
    if (!r->damping[0].cases[j].present) continue;
    char name[112], values[TT_REVIEW_DAMPING_MAX][32];
    if (j == 0) snprintf(name, sizeof name, "system snap");
    else snprintf(name, sizeof name, "%s", p->load_cases[j - 1].name);
    const char *cells[COLUMNS_MAX] = {name};
    for (size_t k = 0; k < r->damping_count; ++k) {
      const tt_review_truth_case *t = &r->damping[k].cases[j];
      if (t->no_equilibrium) snprintf(values[k], sizeof values[k], "no equilibrium");
      else if (!t->answered) snprintf(values[k], sizeof values[k], "no answer");
      else snprintf(values[k], sizeof values[k], "%.4g", t->critical_mps);
      cells[1 + k] = values[k];
    }
    tt_doc_table_row(d, cells, 1 + r->damping_count);
  }
  tt_doc_table_end(d);
}

static void section_inertia(tt_doc *d, const tt_review *r) {
  tt_doc_heading(d, 2, "inertia", "Tether inertia");
  if (!r->truth->needs_system) {
    /* a truth model without the tether's inertia (design.truth_model) */
    tt_doc_paragraph(d, "The truth model of this study is the %s (design.truth_model): its "
                        "numbers against the massless exact model's.", r->truth->title);
  } else {
    tt_doc_paragraph(d, "The two models above treat the tether as massless. The lumped-mass model "
                      "(src/MODEL.md section 13) gives every element its mass, so that a snap "
                      "travels along the tether as a stress wave and the energy released at a "
                      "break stays in the chain as waves and vibration. The tether weighs %.4g "
                      "kg, %.3g x the airborne mass; a tension wave needs L/c = %.4g s to cross "
                      "it, against a response time of %.4g s (%.3g crossings).",
                   r->capacity.mass_kg, r->tether_mass_ratio, r->transit_s, r->response_s,
                   r->crossings);
  }
  if (!r->has_lumped) {
    tt_doc_paragraph(d, "The %s could not run for this design: %s.", r->truth->title,
                     r->lumped_reason);
    return;
  }
  inertia_table(d, r);
  inertia_verdict(d, r);
  inertia_cases(d, r);
  damping_table(d, r);
  if (!r->lumped_stats.integrated) return;
  const tt_chain *c = &r->problem->chain;
  char damping[160];
  if (c->primary.retardation_time_s > 0 || c->secondary.retardation_time_s > 0) {
    snprintf(damping, sizeof damping,
             "the materials' Kelvin-Voigt damping, retardation time %.3g s (primary) and %.3g s "
             "(secondary)",
             c->primary.retardation_time_s, c->secondary.retardation_time_s);
  } else {
    snprintf(damping, sizeof damping, "no material damping (undamped: the harshest case)");
  }
  const tt_model_stats *st = &r->lumped_stats;
  const char *discretisation =
      st->segments_converged == 0 ? ", NOT converged in the discretisation (auto's finest, and "
                                    "half as many segments disagreed by more than 1 %)"
                                  : "";
  char events[240];
  if (st->event_time_difference < 0) {
    snprintf(events, sizeof events, "; the step could not be halved within the budget to check the "
                                    "event times: they are NOT known to be converged");
  } else {
    snprintf(events, sizeof events, "; the end time moved by %.2g (relative) when the step was "
                                    "halved%s",
             st->event_time_difference,
             st->events_converged == 0 ? ": more than the event tolerance, the event times are "
                                         "NOT converged in the step"
                                       : "");
  }
  tt_doc_paragraph(d, "Lumped model settings: %s, %zu segment(s) per element used%s (step %.4g s, "
                      "largest energy-balance residual %.2g%s), with %s; the critical velocity is "
                      "%s (the lumped outcome need not change only once with the velocity). "
                      "The massless model dissipates the energy released at a break; in the "
                      "lumped chain it stays, damped only by the material, and its impact on "
                      "the engaging secondary can break it: the material's damping and the "
                      "starting state decide how much of the massless answer survives "
                      "(src/MODEL.md section 13).",
                   r->truth_settings, st->segments_per_element, discretisation, st->step_s,
                   st->energy_residual, events, damping,
                   r->truth_method);
  if (r->lumped_response.present && r->snap_count > 0) {
    tt_doc_figure(d, "figure-lumped-response", "lumped-response.svg",
                  "The lumped-mass model at the snap velocity: the tension at the airborne end "
                  "and at the station end against time, beside the massless exact model's one "
                  "force; below, every element's largest tension over that response along the "
                  "tether, with the elements' breaking loads.");
  }
}

/* ---- the system cost ------------------------------------------------------------------ */

/* A number of the system-cost tables ("-": unknown). */
static const char *cost_number(char *out, size_t size, double value, double scale) {
  if (isfinite(value)) snprintf(out, size, "%.6g", scale * value);
  else snprintf(out, size, "-");
  return out;
}

/* A row of the design, the conventional tether at equal working load and
 * (columns 4) the one of the design's diameter. */
static void cost_row(tt_doc *d, size_t columns, const char *label, double design,
                     double conventional, double equal_diameter, double scale) {
  char a[64], b[64], e[64];
  const char *cells[4] = {label, cost_number(a, sizeof a, design, scale),
                          cost_number(b, sizeof b, conventional, scale),
                          cost_number(e, sizeof e, equal_diameter, scale)};
  tt_doc_table_row(d, cells, columns);
}

/* A model's critical velocity or arrested snap energy (NaN: no answer). */
static double cost_critical(const tt_cost_critical *c, int energy) {
  if (c->status != TT_OK) return NAN;
  return energy ? c->arrested_snap_energy_J : c->critical.critical_mps;
}

/* The design beside the conventional tether, quantity by quantity (and
 * beside the rod of its own diameter, where it has one). */
static void cost_table(tt_doc *d, const tt_review *r) {
  const tt_cost_comparison *k = &r->cost.comparison;
  const tt_conventional *v = &k->conventional, *e = &k->equal_diameter;
  const double no = NAN;
  const size_t n = e->present ? 4 : 3;
  const char *h[4] = {"quantity", "tailored design", "conventional, equal working load",
                      k->equal_diameter_capped ? "conventional, at the peak-force limit"
                                               : "conventional, equal diameter"};
  tt_doc_table_start(d, "cost-table", h, n);
#define COST_ROW(label, design, of, scale)                                                     \
  cost_row(d, n, label, design, v->present ? v->of : no, e->present ? e->of : no, scale)
  COST_ROW("diameter [mm]", k->design.diameter_m, cost.diameter_m, 1e3);
  COST_ROW("breaking load [N] (design: first break)", r->capacity.first_break_force_N,
           breaking_load_N, 1.0);
  COST_ROW("mass [kg]", k->design.mass_kg, cost.mass_kg, 1.0);
  COST_ROW("mass per length [kg/m]", k->design.mass_per_length_kgpm, cost.mass_per_length_kgpm,
           1.0);
  COST_ROW("energy to failure [J]", r->capacity.energy_to_failure_J, energy_to_failure_J, 1.0);
  for (int energy = 0; energy <= 1; ++energy) {
    for (size_t m = 0; m < k->model_count; ++m) {
      char label[160];
      snprintf(label, sizeof label, "%s, %s", energy ? "arrested snap energy [J]"
                                                     : "critical velocity [m/s]", k->model[m]->title);
      cost_row(d, n, label, cost_critical(&k->design_critical[m], energy),
               v->present ? cost_critical(&k->conventional_critical[m], energy) : no,
               e->present ? cost_critical(&k->equal_diameter_critical[m], energy) : no, 1.0);
    }
  }
  if (isfinite(k->design.power_loss)) {
    COST_ROW("tether drag coefficient C_D,t", k->design.drag_coefficient_tether,
             cost.drag_coefficient_tether, 1.0);
    COST_ROW("power loss [% of the zero-drag power]", k->design.power_loss, cost.power_loss,
             100.0);
  }
#undef COST_ROW
  tt_doc_table_end(d);
}

/* A row "label | 19.7647 x" (unit NULL: a ratio) or "label | 27.7558 m/s"
 * (a difference, its magnitude: a "buys: ..." label whose difference is
 * negative reads "costs: ..."). */
static void tailoring_row(tt_doc *d, const char *label, double value, double scale,
                          const char *unit) {
  if (!isfinite(value)) return;
  char text[96], named[200];
  if (unit == NULL) snprintf(text, sizeof text, "%.6g x", scale * value);
  else snprintf(text, sizeof text, "%.6g %s", scale * fabs(value), unit);
  snprintf(named, sizeof named, "%s", label);
  if (unit != NULL && value < 0 && strncmp(label, "buys: ", 6) == 0) {
    snprintf(named, sizeof named, "costs: %s", label + 6);
  }
  const char *cells[2] = {named, text};
  tt_doc_table_row(d, cells, 2);
}

/* What tailoring buys (energy, critical velocity, arrested snap energy)
 * and costs (mass, diameter, power), as `tether capacity`'s tailoring:. */
static void tailoring_table(tt_doc *d, const tt_review *r) {
  const tt_review_cost *c = &r->cost;
  const tt_cost_comparison *k = &c->comparison;
  const char *h[2] = {"tailoring", "against the conventional tether"};
  tt_doc_table_start(d, "tailoring-table", h, 2);
  tailoring_row(d, "buys: energy to failure", c->energy_ratio, 1.0, NULL);
  for (int energy = 0; energy <= 1; ++energy) {
    for (size_t m = 0; m < k->model_count; ++m) {
      char label[160];
      snprintf(label, sizeof label, "buys: %s, %s", energy ? "arrested snap energy" : "critical velocity",
               k->model[m]->title);
      tailoring_row(d, label, energy ? c->arrested_added[m] : c->critical_added[m], 1.0,
                    energy ? "J" : "m/s");
    }
  }
  tailoring_row(d, "costs: mass", c->mass_ratio, 1.0, NULL);
  tailoring_row(d, "costs: diameter", c->diameter_ratio, 1.0, NULL);
  tailoring_row(d, "costs: power", c->power_loss_added, 100.0, "points of the zero-drag power");
  tt_doc_table_end(d);
}

/* Joins `n` items as "a, b and c" into out. */
static void join_and(char *out, size_t size, char items[][160], size_t n) {
  size_t used = 0;
  out[0] = '\0';
  for (size_t i = 0; i < n && used < size; ++i) {
    const char *sep = i == 0 ? "" : i + 1 == n ? " and " : ", ";
    const int w = snprintf(out + used, size - used, "%s%s", sep, items[i]);
    if (w < 0 || (size_t)w >= size - used) break;
    used += (size_t)w;
  }
}

/* The verdict sentence: what tailoring buys for what it costs, in words
 * the numbers choose. */
static void cost_verdict(tt_doc *d, const tt_review *r) {
  const tt_review_cost *c = &r->cost;
  const tt_cost_comparison *k = &c->comparison;
  const tt_conventional *v = &k->conventional;
  char buys[4][160], costs[4][160];
  size_t nb = 0, nc = 0;
  snprintf(c->energy_ratio >= 1 ? buys[nb++] : costs[nc++], 160,
           "%.3gx the energy to failure (quasi-static)", c->energy_ratio);
  char failing[256] = "";
  size_t clause = 0;
  if (c->quoted < k->model_count) {
    const size_t m = c->quoted;
    const double vd = k->design_critical[m].critical.critical_mps;
    const double vc = k->conventional_critical[m].critical.critical_mps;
    const char *title = k->model[m]->title;
    if (!(vc > 0) && vd > 0) {
      snprintf(buys[nb++], 160, "a critical velocity of %.3g m/s (%s) where the conventional "
               "tether fails the snap at any velocity", vd, title);
      clause = nb; /* a clause of its own: a comma before what follows */
      if (2.0 * r->feff >= v->breaking_load_N) {
        snprintf(failing, sizeof failing, ". The conventional tether cannot take even the step "
                 "of the steady force: on a massless rod a step of %.0f N doubles to %.0f N, at "
                 "or above its breaking load of %.0f N (safety factor %.3g%s)",
                 r->feff, 2.0 * r->feff, v->breaking_load_N, v->safety_factor,
                 v->safety_factor < 2 ? ", below 2" : "");
      }
    } else if (!(vc > 0) && !(vd > 0)) {
      snprintf(failing, sizeof failing, "; by the %s neither tether survives the snap at any "
               "velocity", title);
    } else if (c->critical_added[m] >= 0) {
      snprintf(buys[nb++], 160, "%.3g m/s more critical velocity (%s)", c->critical_added[m],
               title);
    } else {
      snprintf(costs[nc++], 160, "%.3g m/s of critical velocity (%s)", -c->critical_added[m],
               title);
    }
  }
  snprintf(c->mass_ratio > 1 ? costs[nc++] : buys[nb++], 160, "%.3gx the mass", c->mass_ratio);
  if (isfinite(c->diameter_ratio)) {
    snprintf(c->diameter_ratio > 1 ? costs[nc++] : buys[nb++], 160, "%.3gx the diameter",
             c->diameter_ratio);
  }
  if (c->has_power) {
    snprintf(c->power_loss_added > 0 ? costs[nc++] : buys[nb++], 160,
             "%.3g points %sof the zero-drag power (%.1f %% against %.1f %%)",
             100 * fabs(c->power_loss_added), c->power_loss_added > 0 ? "" : "less ",
             100 * k->design.power_loss, 100 * v->cost.power_loss);
  }
  char bought[700], paid[700];
  join_and(bought, sizeof bought, buys, nb);
  join_and(paid, sizeof paid, costs, nc);
  tt_doc_paragraph(d, "Against the conventional tether at equal working load, tailoring %s%s%s%s%s.",
                   nb ? "buys " : "buys nothing", bought,
                   nc ? (nb ? (clause == nb ? ", for " : " for ") : " and costs ") : "",
                   nc ? paid : " at no cost", failing);
}

/* The sentence on the rod of the design's own diameter: whether the same
 * cross-section flown as one rod arrests faster snaps (by the model the
 * verdict sentence quotes). */
static void equal_diameter_verdict(tt_doc *d, const tt_review *r) {
  const tt_review_cost *c = &r->cost;
  const tt_cost_comparison *k = &c->comparison;
  const tt_conventional *e = &k->equal_diameter;
  if (!e->present || c->quoted >= k->model_count) return;
  const size_t m = c->quoted;
  if (k->equal_diameter_critical[m].status != TT_OK || k->design_critical[m].status != TT_OK) {
    return;
  }
  const double vd = k->design_critical[m].critical.critical_mps;
  const double ve = k->equal_diameter_critical[m].critical.critical_mps;
  const char *title = k->model[m]->title;
  char against[200], which[400];
  snprintf(against, sizeof against, "arrests snaps up to %.4g m/s by the %s, against the "
           "design's %.4g m/s", ve, title, vd);
  if (k->equal_diameter_capped) {
    snprintf(which, sizeof which, "The strongest conventional rod the design's own limits "
             "allow (its diameter, and its peak_force_max of %.6g N: a rod arrests a snap only "
             "up to its breaking load), %.4g mm and %.4g kg against %.4g mm and %.4g kg, "
             "%.3g %% power loss against %.3g %%,",
             k->equal_diameter_cap_N, 1e3 * e->cost.diameter_m, e->cost.mass_kg,
             1e3 * k->design.diameter_m, k->design.mass_kg, 100 * e->cost.power_loss,
             100 * k->design.power_loss);
  } else {
    snprintf(which, sizeof which, "At the design's own diameter (the same drag and power loss), "
             "one conventional rod breaking at %.4g N (%.4g kg against %.4g kg)",
             e->breaking_load_N, e->cost.mass_kg, k->design.mass_kg);
  }
  if (ve > vd) {
    tt_doc_paragraph(d, "%s %s: by the %s the tailoring does not pay for itself in the snap "
                        "here, one rod within the same limits arrests faster snaps; what it buys "
                        "is the energy to failure (%.4g MJ against %.4g MJ, quasi-static).",
                     which, against, title, 1e-6 * r->capacity.energy_to_failure_J,
                     1e-6 * e->energy_to_failure_J);
  } else {
    tt_doc_paragraph(d, "%s %s: by the %s the tailoring pays for its cross-section in the snap "
                        "too.", which, against, title);
  }
}

static void section_cost(tt_doc *d, const tt_review *r) {
  const tt_problem *p = r->problem;
  const tt_review_cost *c = &r->cost;
  const tt_cost_comparison *k = &c->comparison;
  const tt_conventional *v = &k->conventional;
  tt_doc_heading(d, 2, "cost", "System cost");
  const int from_design = strcmp(c->working_load_from, "system.airborne_force") != 0;
  if (v->present) {
    char margin[240] = "";
    if (v->margin > 1) {
      snprintf(margin, sizeof margin, ", times %.4g so that its %zu pieces meet the design's "
               "first-break probability as the primaries must", v->margin, v->chain.cells);
    }
    tt_doc_paragraph(d, "The tailored design beside the conventional tether at equal working load "
                        "(src/MODEL.md section 15): a uniform rod of the primary's material and the "
                        "design's length %.6g m, of area %.6g m² so that it breaks at %.6g N, the "
                        "working load of %.6g N times the safety factor %.6g (%s%s)%s; and beside "
                        "the rod of the design's own diameter, which flies at the same drag and "
                        "power loss. Critical "
                        "velocities and arrested snap energies are the system's snap, just taut, "
                        "by every model%s.",
                     v->cost.length_m, v->area_m2, v->breaking_load_N, c->working_load_N,
                     c->safety_factor, c->working_load_from,
                     from_design ? ", as the design section sets them"
                                 : ": the system's steady traction, the file's design section "
                                   "setting no working_load",
                     margin,
                     c->truth_reused ? "; the design's by the truth model is the truth check's "
                                       "(Tether inertia)" : "");
  } else {
    tt_doc_paragraph(d, "There is no conventional tether at equal working load to compare: it "
                        "needs a primary given by a material and a working load above 0 "
                        "(design.constraints.working_load or system.airborne_force; here %.6g N "
                        "from %s). The design's own cost:", c->working_load_N,
                     c->working_load_from);
  }
  const tt_cost_critical *truth = c->truth < k->model_count ? &k->design_critical[c->truth] : NULL;
  if (truth != NULL && truth->status != TT_OK) {
    tt_doc_paragraph(d, "The design's critical velocity or arrested snap energy by the %s is not "
                        "known: %s.", r->truth->title,
                     r->has_lumped ? tt_status_str(truth->status) : r->lumped_reason);
  }
  if (k->design.has_diameter) {
    tt_doc_paragraph(d, "Diameters from the fibre area at a packing factor of %.6g "
                        "(tether.packing_factor; the default %.2g is a braided UHMWPE rope's), "
                        "connectors not counted.", p->packing_factor, TT_PACKING_FACTOR_DEFAULT);
  } else {
    tt_doc_paragraph(d, "The design's elements are given directly, not by a material and an "
                     "area: its fibre area, diameter, drag and power loss are not known.");
  }
  if (p->kite.present) {
    tt_doc_paragraph(d, "Drag and power (system.kite, the Loyd crosswind model): kite area %.6g "
                        "m², lift coefficient %.6g, drag coefficient %.6g, tether drag coefficient "
                        "Cd_cyl %.6g; the power loss is the fraction of the power with a tether "
                        "of zero drag.", p->kite.area_m2, p->kite.lift_coefficient,
                     p->kite.drag_coefficient, p->kite.tether_drag_coefficient);
  }
  cost_table(d, r);
  if (v->present) {
    tailoring_table(d, r);
    cost_verdict(d, r);
    equal_diameter_verdict(d, r);
  }
  if (c->has_power) {
    tt_doc_figure(d, "figure-system-cost", "system-cost.svg",
                  r->pareto != NULL && strcmp(r->pareto->minimized, "power_loss") == 0
                      ? "What the tether absorbs against the power its drag takes: the tailored "
                        "design, the conventional tether at equal working load, conventional "
                        "tethers of larger area, and the Pareto points of the sweep against the "
                        "power loss."
                      : "What the tether absorbs against the power its drag takes: the tailored "
                        "design, the conventional tether at equal working load and conventional "
                        "tethers of larger area.");
  } else {
    tt_doc_paragraph(d, "The power cost needs a system.kite section (area, lift_coefficient, "
                        "drag_coefficient%s), so there is no figure of energy against power "
                        "loss.", k->design.has_diameter ? "" : ", and elements given by "
                        "material and area");
  }
}

static void section_figures(tt_doc *d, const tt_review *r) {
  tt_doc_heading(d, 2, "figures", "Figures");
  tt_doc_figure(d, "figure-quasi-static", "quasi-static.svg",
                "Quasi-static force against elongation: the exact zig-zag, the approximate "
                "three-stage line and the conventional equal-mass tether, with their energies to "
                "failure.");
  if (r->has_snap) {
    tt_doc_figure(d, "figure-snap-velocity", "snap-velocity.svg",
                  "Snap response at the snap velocity: tether force and elongation against time, "
                  "exact and approximate.");
  }
  char caption[256];
  snprintf(caption, sizeof caption,
           "Snap response just below (%.3g) and just above (%.3g) the critical velocity, exact "
           "and approximate.", TT_REVIEW_NEAR_BELOW, TT_REVIEW_NEAR_ABOVE);
  tt_doc_figure(d, "figure-snap-critical", "snap-critical.svg", caption);
}

/* ---- the tables beside it ------------------------------------------------------------ */

static void section_pareto(tt_doc *d, const tt_review *r) {
  const tt_pareto_table *t = r->pareto;
  tt_doc_heading(d, 2, "pareto", "Pareto front");
  /* a truth-steered sweep's velocities are the truth model's */
  const int truth = r->inputs->design != NULL && tt_design_steered(r->inputs->design) &&
                    (strcmp(t->maximized, "critical_velocity") == 0 ||
                     strcmp(t->maximized, "arrested_snap_energy") == 0);
  char caption[400];
  snprintf(caption, sizeof caption,
           "The Pareto front: each point optimized at its limit, by the %s and the "
           "approximate model%s, with the file's own limit and the reviewed design marked; "
           "left of the lightest point no design meets the other constraints.",
           truth ? r->truth->title : "exact model",
           truth ? " (the search's inertia rule, section 14 of src/MODEL.md)" : "");
  tt_doc_figure(d, "figure-pareto", "pareto-front.svg", caption);
  const char *xl, *yl;
  const double sx = tt_review_quantity_unit(t->minimized, &xl);
  const double sy = tt_review_quantity_unit(t->maximized, &yl);
  char approx_label[96], marginal_label[128];
  snprintf(approx_label, sizeof approx_label, "%s, approximate", yl);
  /* the units inside the labels' brackets: "marginal [MJ per kg]" */
  const char *ux = strchr(xl, '['), *uy = strchr(yl, '[');
  if (ux != NULL && uy != NULL) {
    snprintf(marginal_label, sizeof marginal_label, "marginal [%.*s per %.*s]",
             (int)strcspn(uy + 1, "]"), uy + 1, (int)strcspn(ux + 1, "]"), ux + 1);
  } else {
    snprintf(marginal_label, sizeof marginal_label, "marginal");
  }
  const char *hp[5] = {"point", xl, yl, approx_label, marginal_label};
  tt_doc_table_start(d, "pareto-table", hp, 5);
  for (size_t i = 0; i < t->row_count; ++i) {
    const tt_pareto_row *row = &t->rows[i];
    char a[32], b[64], e[64], f[64], g[64];
    snprintf(a, sizeof a, "%.0f", row->point);
    snprintf(b, sizeof b, "%.6g", sx * row->minimized);
    snprintf(e, sizeof e, "%.6g", sy * row->maximized);
    snprintf(f, sizeof f, "%.6g", sy * row->maximized_approx);
    if (isfinite(row->marginal)) snprintf(g, sizeof g, "%.6g", sy / sx * row->marginal);
    else snprintf(g, sizeof g, "%s", "-");
    const char *cells[5] = {a, b, e, f, g};
    tt_doc_table_row(d, cells, 5);
  }
  tt_doc_table_end(d);
}

static void profile_table(tt_doc *d, const tt_review *r, const char *label, double scale) {
  const tt_profile_table *t = r->profile;
  const double cells = (double)r->problem->chain.cells;
  char approx_head[96], exact_head[96];
  snprintf(approx_head, sizeof approx_head, "%s, approximate model", label);
  snprintf(exact_head, sizeof exact_head, "%s, exact model", label);
  const char *hq[4] = {"cells", approx_head, exact_head, "exact, against the reviewed design"};
  tt_doc_table_start(d, "profile-table", hq, 4);
  for (size_t k = 0; k < r->profile_row_count; ++k) {
    const tt_profile_row *v = &t->rows[r->profile_rows[k]];
    char a[32], b[64], e[64], f[64];
    snprintf(a, sizeof a, v->cells == cells ? "%.0f (reviewed)" : "%.0f", v->cells);
    snprintf(b, sizeof b, "%.6g", scale * v->approx);
    snprintf(e, sizeof e, isfinite(v->exact) ? "%.6g" : "not evaluated", scale * v->exact);
    if (!r->profile_percent_shown[k]) {
      f[0] = '\0';
    } else if (fabs(r->profile_percent[k]) < 0.005) {
      /* "+0.00 %" would hide the difference: its relative size */
      tt_numfmt_percent(f, r->profile_percent[k] / 100, 2, 1);
    } else {
      snprintf(f, sizeof f, "%+.2f %%", r->profile_percent[k]);
    }
    const char *row[4] = {a, b, e, f};
    tt_doc_table_row(d, row, 4);
  }
  tt_doc_table_end(d);
}

static void section_profile(tt_doc *d, const tt_review *r) {
  const tt_profile_table *t = r->profile;
  tt_doc_heading(d, 2, "profile", "Profile over the number of cells");
  if (t->row_count == 0) {
    tt_doc_paragraph(d, "The optimizer profiled %zu cell counts (%.0f to %.0f) and found no "
                        "feasible design at any of them, so there is no profile to draw.",
                     t->counts, t->min_cells, t->max_cells);
    return;
  }
  char caption[512];
  snprintf(caption, sizeof caption,
           "The best objective the optimizer found at each of the %zu cell counts it profiled, "
           "from %.0f to %.0f (feasible counts only), by the approximate model and by the exact "
           "model, with the reviewed design marked: how flat or sharp the optimum is.",
           t->counts, t->min_cells, t->max_cells);
  tt_doc_figure(d, "figure-profile", "profile.svg", caption);
  const char *label;
  const double scale = tt_review_quantity_unit(t->objective, &label);
  if (r->profile_quantile) {
    tt_doc_paragraph(d, "The objective is a quantile under strength scatter: the profile's values "
                        "are the search's estimates on its common sample of realisations, and lie "
                        "above the truth where the search picked a design for its luck on that "
                        "sample; the reviewed design's value is the re-check's on the reliability "
                        "section's %zu realisations (optimize.yaml: reliability_recheck).",
                     r->mc.samples);
  }
  profile_table(d, r, label, scale);
  if (t->counts > t->row_count) {
    tt_doc_paragraph(d, "%zu of the %zu counts profiled (%.0f to %.0f) have no feasible design and "
                        "are left out.",
                     t->counts - t->row_count, t->counts, t->min_cells, t->max_cells);
  }
}

/* ---- reliability ---------------------------------------------------------------------- */

static void reliability_quantities(tt_doc *d, const tt_review *r) {
  const tt_reliability_result *m = &r->mc;
  char qhead[64];
  snprintf(qhead, sizeof qhead, "%.3g quantile [95 %%]", m->quantile);
  const char *hr[5] = {"quantity", "nominal", "mean", "median", qhead};
  tt_doc_table_start(d, "reliability-table", hr, 5);
  const struct {
    const char *name;
    double nominal;
    const tt_distribution *dist;
  } rows[4] = {{"energy to failure [J]", r->capacity.energy_to_failure_J, &m->energy_to_failure},
               {"elongation at failure [m]", r->capacity.elongation_at_failure_m,
                &m->elongation_at_failure},
               {"first break force [N]", r->capacity.first_break_force_N, &m->first_break_force},
               {"critical velocity [m/s]", r->critical_exact, &m->critical_velocity}};
  for (int k = 0; k < 4; ++k) {
    char a[64], b[64], c2[64], e[128];
    snprintf(a, sizeof a, "%.6g", rows[k].nominal);
    snprintf(b, sizeof b, "%.6g", rows[k].dist->mean);
    snprintf(c2, sizeof c2, "%.6g", rows[k].dist->median);
    snprintf(e, sizeof e, "%.6g [%.6g, %.6g]", rows[k].dist->quantile, rows[k].dist->quantile_low,
             rows[k].dist->quantile_high);
    const char *cells[5] = {rows[k].name, a, b, c2, e};
    tt_doc_table_row(d, cells, 5);
  }
  tt_doc_table_end(d);
}

static void reliability_probabilities(tt_doc *d, const tt_review *r) {
  const tt_reliability_result *m = &r->mc;
  const char *hp[4] = {"probability", "value", "95 % low", "95 % high"};
  tt_doc_table_start(d, "reliability-probabilities", hp, 4);
  const struct {
    const char *name;
    const tt_probability *p;
    int show;
  } probs[3] = {{"every primary breaks before complete failure", &m->full_progression, 1},
                {"the snap at the snap velocity is arrested", &m->arrest, m->has_arrest},
                {"a realisation is not tailored (model does not hold)", &m->untailored, 1}};
  for (int k = 0; k < 3; ++k) {
    if (!probs[k].show) continue;
    char a[32], b[32], c2[32];
    snprintf(a, sizeof a, "%.4g", probs[k].p->value);
    snprintf(b, sizeof b, "%.4g", probs[k].p->low);
    snprintf(c2, sizeof c2, "%.4g", probs[k].p->high);
    const char *cells[4] = {probs[k].name, a, b, c2};
    tt_doc_table_row(d, cells, 4);
  }
  if (m->has_first_break) {
    char name[128], a[32];
    snprintf(name, sizeof name, "the weakest primary breaks below %.6g N (closed form)",
             m->first_break_load_N);
    snprintf(a, sizeof a, "%.4g", m->first_break_probability);
    const char *cells[4] = {name, a, "", ""};
    tt_doc_table_row(d, cells, 4);
  }
  tt_doc_table_end(d);
}

static void section_reliability(tt_doc *d, const tt_review *r) {
  const tt_reliability_result *m = &r->mc;
  const tt_reliability_spec *rs = r->reliability;
  tt_doc_heading(d, 2, "reliability", "Reliability under strength scatter");
  tt_doc_paragraph(d, "%zu realisations (seed %llu): every primary, secondary and connector drawn "
                      "from its Weibull law (moduli %.3g, %.3g, %.3g; mean = the nominal load%s), "
                      "each walked by the exact model.",
                   m->samples, (unsigned long long)m->seed, rs->modulus[0], rs->modulus[1],
                   rs->modulus[2], rs->reference_length_m > 0 ? ", at the reference length" : "");
  reliability_quantities(d, r);
  reliability_probabilities(d, r);
  tt_doc_figure(d, "figure-reliability", "reliability.svg",
                "The energy to failure under strength scatter: the empirical distribution of the "
                "realisations, with the nominal value and the quantile marked.");
  tt_doc_figure(d, "figure-fragility", "fragility.svg",
                "Fragility curve: the fraction of realisations whose critical velocity is below a "
                "snap velocity, the probability that a snap at that velocity breaks the tether.");
}

/* ---- what the numbers rest on, and where they come from ------------------------------ */

static void section_assumptions(tt_doc *d, const tt_review *r) {
  const tt_problem *p = r->problem;
  tt_doc_heading(d, 2, "assumptions", "Assumptions and limits");
  char mass_note[320];
  snprintf(mass_note, sizeof mass_note, "here it weighs %.4g kg, %.3g x the airborne mass%s",
           r->capacity.mass_kg, r->tether_mass_ratio,
           r->heavy_tether ? ": enough for the tether's own inertia and its stress waves to "
                             "matter (see Tether inertia for the lumped-mass model's check)"
                           : "");
  tt_doc_paragraph(d, "Massless tether: the exact and approximate models carry one force along the "
                      "whole chain at every instant, with no stress waves and no inertia of the "
                      "tether itself (%s).",
                   mass_note);
  tt_doc_paragraph(d, "Constant forces: the traction and the brake stay at their values during the "
                      "snap (no aerodynamic damping or control response); a tensioned load case "
                      "starts in the static equilibrium of those forces.");
  tt_doc_paragraph(d, "No damping, creep or splice efficiency: every element is linear elastic up "
                      "to its breaking load as given (terminations and splices at full strength), "
                      "and energy leaves the chain only at breaks.");
  if (r->has_reliability) {
    tt_doc_paragraph(d, "Strength: the numbers above are for nominal breaking loads; the "
                        "reliability section gives the distribution under Weibull scatter "
                        "(modulus %.3g for the primaries, %zu realisations, seed %llu).",
                     r->reliability->modulus[0], r->mc.samples,
                     (unsigned long long)r->reliability->seed);
  } else if (p->scatter.enabled) {
    tt_doc_paragraph(d, "Strength: one realisation of Weibull scatter (modulus %.3g, seed %llu), "
                        "not a distribution; add a reliability: section for quantiles and "
                        "probabilities.",
                     p->scatter.weibull_modulus, (unsigned long long)p->scatter.seed);
  } else {
    tt_doc_paragraph(d, "Strength: deterministic, every primary breaking at exactly its nominal "
                        "load; real sub-ropes scatter (a reliability: section says by how much "
                        "that costs).");
  }
  tt_doc_paragraph(d, "The approximate model is the seed's three stages of equal work, validated "
                      "against the exact model for %s (beyond, it has been measured 45 %% off on "
                      "the critical velocity at 20 %% and 0.6 P_p): this design lies %s that "
                      "domain (%s).",
                   r->domain.limits, r->domain_outside ? "OUTSIDE" : "inside", r->domain.measured);
}

static void section_provenance(tt_doc *d, const tt_review *r) {
  const tt_problem *p = r->problem;
  tt_doc_heading(d, 2, "provenance", "Provenance");
  int major, minor, bugfix;
  tt_version_nlopt(&major, &minor, &bugfix);
  tt_doc_table_start(d, "provenance-table", item_value, 2);
  tt_doc_row2(d, "input", "%s", p->path);
  tt_doc_row2(d, "input SHA-256", "%s", p->sha256);
  tt_doc_row2(d, "tool", "tether %s", TT_VERSION);
  tt_doc_row2(d, "libraries", "NLopt %d.%d.%d, libyaml %s", major, minor, bugfix, tt_version_yaml());
  if (r->has_design) tt_doc_row2(d, "optimizer seed", "%llu", (unsigned long long)r->design->seed);
  if (p->scatter.enabled) tt_doc_row2(d, "scatter seed", "%llu", (unsigned long long)p->scatter.seed);
  tt_doc_table_end(d);
}

/* ---- the two documents ---------------------------------------------------------------- */

static void write_documents(tt_doc *d, const tt_review *r, const char *date) {
  const tt_problem *p = r->problem;
  char title[256];
  snprintf(title, sizeof title, "Design review: %s: %s", p->name,
           tt_verdict_str(r->verdict.overall));
  tt_doc_start(d, title);
  if (p->description != NULL) tt_doc_text(d, p->description); /* whole, however long */
  /* the revision line: what exactly is reviewed, by what */
  tt_doc_paragraph(d, "Revision: %s, SHA-256 %.16s, reviewed with tether %s%s%s.", p->path,
                   p->sha256, TT_VERSION, date != NULL ? " on " : "", date != NULL ? date : "");
  section_verdict(d, r); /* first: what the board reads */
  section_requirements(d, r);
  if (r->has_start) section_start(d, r);
  section_design(d, r);
  section_system(d, r);
  section_comparison(d, r);
  section_inertia(d, r);
  section_cost(d, r);
  section_figures(d, r);
  if (r->pareto != NULL && r->pareto->row_count > 0) section_pareto(d, r);
  if (r->profile != NULL && r->profile->counts > 0) section_profile(d, r);
  if (r->has_reliability) section_reliability(d, r);
  section_assumptions(d, r);
  section_provenance(d, r);
  tt_doc_end(d);
}

/* Writes review.md and review.html, both or neither. */
static tt_status write_files(const tt_review *r, const tt_review_options *options, tt_diag *diag) {
  char *md_path = tt_path_join(options->folder, "review.md");
  char *html_path = tt_path_join(options->folder, "review.html");
  tt_status status = TT_OK;
  if (md_path == NULL || html_path == NULL) {
    status = tt_diag_set(diag, TT_ERR_NOMEM, options->folder, 0, 0, "out of memory");
  }
  tt_atomic_file md, html;
  if (status == TT_OK && (status = tt_atomic_file_open(&md, md_path, diag)) == TT_OK) {
    if ((status = tt_atomic_file_open(&html, html_path, diag)) == TT_OK) {
      tt_doc d = {md.stream, html.stream, options->folder, TT_OK, diag};
      write_documents(&d, r, options->date);
      status = tt_atomic_file_finish(&md, d.status, diag);
      if (status == TT_OK) status = tt_atomic_file_commit(&html, diag);
      else tt_atomic_file_abort(&html);
    } else {
      tt_atomic_file_abort(&md);
    }
  }
  free(md_path);
  free(html_path);
  return status;
}

/* The verdict in brief (review.h). */
static void summarise(const tt_review *r, tt_review_summary *out) {
  const tt_review_verdict *v = &r->verdict;
  memset(out, 0, sizeof *out);
  out->verdict = tt_verdict_str(v->overall);
  out->checks = v->count;
  out->failed = v->counts[TT_CHECK_FAIL];
  out->not_established = v->counts[TT_CHECK_NOT_ESTABLISHED];
  out->warnings = v->counts[TT_CHECK_WARNING];
  for (size_t k = 0; k < v->count && out->first[0] == '\0'; ++k) {
    const tt_review_check *c = &v->checks[k];
    if (c->status != v->overall || v->overall == TT_CHECK_PASS) continue;
    snprintf(out->first, sizeof out->first, "%s by the %s: %s", c->requirement, c->model,
             c->finding);
  }
}

tt_status tt_review_write(const tt_problem *problem, const tt_review_options *options,
                          tt_diag *diag) {
  tt_review r;
  /* every number first (the tables beside it included), then the folder */
  tt_status status = tt_review_assess(problem, &options->inputs, &r, diag);
  if (status == TT_OK) status = tt_make_directories(options->folder, diag);
  if (status == TT_OK) status = tt_review_figures_write(&r, options->folder, diag);
  if (status == TT_OK) status = write_files(&r, options, diag);
  if (status == TT_OK && options->summary != NULL) summarise(&r, options->summary);
  tt_review_release(&r);
  if (status != TT_OK && diag != NULL && diag->code == TT_OK) {
    tt_diag_set(diag, status, problem->path, 0, 0, "the review could not be computed (%s)",
                tt_status_str(status));
  }
  return status;
}
