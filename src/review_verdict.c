/* review_verdict.c: the review's one verdict (contract in
 * review_verdict.h). */
#include "review_verdict.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "design.h"

const char *tt_check_status_str(tt_check_status status) {
  switch (status) {
    case TT_CHECK_FAIL: return "FAIL";
    case TT_CHECK_NOT_ESTABLISHED: return "NOT ESTABLISHED";
    case TT_CHECK_WARNING: return "warning";
    case TT_CHECK_PASS: return "pass";
  }
  return "?";
}

const char *tt_verdict_str(tt_check_status overall) {
  return overall == TT_CHECK_FAIL ? "FAIL"
         : overall == TT_CHECK_NOT_ESTABLISHED ? "NOT ESTABLISHED"
                                               : "PASS";
}

/* A new check at the end of the list (its storage reserved by
 * tt_review_judge); every text empty. */
static tt_review_check *add(tt_review_verdict *v, const char *requirement, const char *model,
                            const char *quantity) {
  tt_review_check *c = &v->checks[v->count++];
  memset(c, 0, sizeof *c);
  snprintf(c->requirement, sizeof c->requirement, "%s", requirement);
  snprintf(c->model, sizeof c->model, "%s", model);
  snprintf(c->quantity, sizeof c->quantity, "%s", quantity);
  snprintf(c->margin, sizeof c->margin, "-");
  c->status = TT_CHECK_PASS;
  return c;
}

static void text(char *out, size_t size, const char *format, ...) __attribute__((format(printf, 3, 4)));
static void text(char *out, size_t size, const char *format, ...) {
  va_list args;
  va_start(args, format);
  vsnprintf(out, size, format, args);
  va_end(args);
}

/* The margin of value against a lower or upper limit, in percent ("-"
 * where it has no meaning). */
static void margin_text(char *out, size_t size, double value, double limit, int upper) {
  if (!(limit != 0) || !isfinite(value) || !isfinite(limit)) {
    snprintf(out, size, "-");
    return;
  }
  const double m = upper ? 1.0 - value / limit : value / limit - 1.0;
  if (fabs(m) < TT_VERDICT_AT_LIMIT) snprintf(out, size, "0 %% (at the limit)");
  else if (fabs(m) >= 1) snprintf(out, size, "%+.0f %%", 100 * m);
  else snprintf(out, size, "%+.3g %%", 100 * m);
}

/* ---- the job and the design section ----------------------------------------------- */

static void judge_job(const tt_review *r, tt_review_verdict *v) {
  if (!r->has_job) return;
  tt_review_check *c = add(v, "the optimization job", "optimizer's own checks", "status");
  snprintf(c->value, sizeof c->value, "%s", r->job->status);
  snprintf(c->limit, sizeof c->limit, "optimized");
  if (r->job_optimized) return;
  c->status = TT_CHECK_FAIL;
  text(c->finding, sizeof c->finding, "the job ended %s: the design is the least violating it "
       "found, not a design to build", r->job->status);
  if (r->job->message_count > 0) text(c->fix, sizeof c->fix, "%s", r->job->messages[0]);
  else text(c->fix, sizeof c->fix, "see optimize.md: what would make the problem feasible");
}

static void judge_constraints(const tt_review *r, tt_review_verdict *v) {
  for (size_t k = 0; k < r->constraint_count; ++k) {
    const tt_review_constraint *rc = &r->constraints[k];
    const char *unit = tt_constraint_unit(rc->kind);
    char quantity[80];
    snprintf(quantity, sizeof quantity, "%s%s%s%s", tt_constraint_quantity(rc->kind),
             unit[0] ? " [" : "", unit, unit[0] ? "]" : "");
    tt_review_check *c = add(v, tt_constraint_name(rc->kind),
                             tt_design_constraint_judge(r->design, rc->kind, r->has_lumped),
                             quantity);
    snprintf(c->value, sizeof c->value, "%.6g", rc->value);
    snprintf(c->limit, sizeof c->limit, "%.6g", rc->limit);
    if (rc->kind != TT_CON_TAILORING) {
      margin_text(c->margin, sizeof c->margin, rc->value, rc->limit, tt_constraint_upper(rc->kind));
    }
    if (rc->pass) continue;
    c->status = TT_CHECK_FAIL;
    text(c->finding, sizeof c->finding, "%s is %.6g%s%s against %s %.6g", tt_constraint_quantity(rc->kind),
         rc->value, unit[0] ? " " : "", unit, tt_constraint_upper(rc->kind) ? "at most" : "at least",
         rc->limit);
    text(c->fix, sizeof c->fix, "a design that meets %s (optimize with it), or a limit the "
         "system can accept", tt_constraint_name(rc->kind));
  }
}

/* ---- the cases --------------------------------------------------------------------- */

/* One case judged by one model: its critical velocity against its snap
 * velocity, within the model's resolution `resolution`, and its damage
 * at the snap against the case's max_broken_primaries (NULL: none). */
typedef struct {
  const char *requirement, *model;
  double snap_mps, critical_mps;
  int no_equilibrium, answered;
  const tt_snap_summary *at;     /* NULL: no response run (the critical velocity says it fails) */
  const tt_load_case *load_case; /* NULL: the system's snap */
  double resolution;
  const char *reason;            /* why it was not answered */
  const char *fix_fail;
} case_judgement;

static void judge_case(const tt_review *r, tt_review_verdict *v, const case_judgement *j) {
  tt_review_check *c = add(v, j->requirement, j->model, "critical velocity [m/s]");
  const size_t cells = r->problem->chain.cells;
  snprintf(c->limit, sizeof c->limit, j->snap_mps > 0 ? "%.6g" : "> 0 (at rest)", j->snap_mps);
  if (j->no_equilibrium) {
    snprintf(c->value, sizeof c->value, "no equilibrium");
    c->status = TT_CHECK_FAIL;
    text(c->finding, sizeof c->finding, "the steady forces alone break the tether");
    text(c->fix, sizeof c->fix, "a first stage (primary, connector) stronger than the case's "
         "steady forces");
    return;
  }
  if (!j->answered) {
    snprintf(c->value, sizeof c->value, "no answer");
    c->status = TT_CHECK_NOT_ESTABLISHED;
    text(c->finding, sizeof c->finding, "the model could not answer: %s", j->reason);
    text(c->fix, sizeof c->fix, "see the model's settings (the lumped: section) and src/MODEL.md");
    return;
  }
  snprintf(c->value, sizeof c->value, "%.6g", j->critical_mps);
  if (j->snap_mps > 0) margin_text(c->margin, sizeof c->margin, j->critical_mps, j->snap_mps, 0);
  const double u = j->snap_mps, uc = j->critical_mps;
  const int fails = j->at == NULL || (u > 0 ? uc < u * (1 - j->resolution) : !(uc > 0));
  if (j->at != NULL) {
    snprintf(c->broken, sizeof c->broken, "%zu of %zu", j->at->broken_primaries, cells);
    snprintf(c->peak, sizeof c->peak, "%.6g", j->at->peak_force_N);
  }
  if (fails || j->at->outcome == TT_OUTCOME_FAILED) {
    c->status = TT_CHECK_FAIL;
    if (u > 0) {
      text(c->finding, sizeof c->finding, "the snap at %.6g m/s breaks the tether: its critical "
           "velocity is %.6g m/s", u, uc);
    } else {
      text(c->finding, sizeof c->finding, "the tether does not hold the case's steady forces");
    }
    text(c->fix, sizeof c->fix, "%s", j->fix_fail);
    return;
  }
  if (u > 0 && uc < u * (1 + j->resolution)) {
    c->status = TT_CHECK_NOT_ESTABLISHED;
    text(c->finding, sizeof c->finding, "its critical velocity %.6g m/s lies within the model's "
         "resolution (%.2g %%) of the %.6g m/s snap", uc, 100 * j->resolution, u);
    text(c->fix, sizeof c->fix, "a margin above the model's resolution: %s", j->fix_fail);
    return;
  }
  const tt_load_case *lc = j->load_case;
  if (lc != NULL && lc->has_max_broken_primaries) {
    if (j->at->broken_primaries > lc->max_broken_primaries) {
      c->status = TT_CHECK_FAIL;
      text(c->finding, sizeof c->finding, "a survived snap breaks %zu primaries, more than its "
           "max_broken_primaries %zu", j->at->broken_primaries, lc->max_broken_primaries);
      text(c->fix, sizeof c->fix, "stronger primaries (a higher first-break force than the "
           "case's peak force) or a larger max_broken_primaries");
    }
    return;
  }
  if (j->at->broken_primaries > 0) {
    c->status = TT_CHECK_WARNING;
    text(c->finding, sizeof c->finding, "a survived snap breaks %zu of %zu primaries (the case "
         "sets no max_broken_primaries)", j->at->broken_primaries, cells);
  }
}

/* The names of case j (0: the system's snap). */
static void case_name(const tt_review *r, size_t j, char *out, size_t size) {
  if (j == 0) {
    snprintf(out, size, "system snap (slack)");
    return;
  }
  const tt_load_case *lc = &r->problem->load_cases[j - 1];
  snprintf(out, size, "load case %s (%s)", lc->name, lc->tensioned ? "tensioned" : "slack");
}

/* 1 when a load case is the system's own snap (slack, the system's
 * forces and snap velocity): the system's row would repeat it. */
static int system_snap_is_a_load_case(const tt_review *r) {
  const tt_problem *p = r->problem;
  for (size_t k = 0; k < p->load_case_count; ++k) {
    const tt_load_case *lc = &p->load_cases[k];
    tt_system system;
    tt_load_case_system(p, lc, &system);
    if (!lc->tensioned && lc->snap_velocity_mps == r->u0 &&
        system.airborne_force_N == p->system.airborne_force_N &&
        system.station_force_N == p->system.station_force_N) {
      return 1;
    }
  }
  return 0;
}

static void judge_cases(const tt_review *r, tt_review_verdict *v) {
  static const char *const more_energy =
      "a tether that absorbs more energy before it fails (more mass, a larger slack)";
  static const char *const truth_fix =
      "steer the optimization by the truth model (design.truth_model: lumped, with "
      "arrest_all_load_cases or critical_velocity_min), more mass, or stronger secondaries";
  const size_t cases = 1 + r->problem->load_case_count;
  for (size_t j = 0; j < cases; ++j) {
    if (j == 0 && (!r->has_snap || system_snap_is_a_load_case(r))) continue;
    char name[112];
    case_name(r, j, name, sizeof name);
    const tt_load_case *lc = j > 0 ? &r->problem->load_cases[j - 1] : NULL;
    case_judgement e = {name, r->reference->title, 0, 0, 0, 1, NULL, lc, TT_REVIEW_SAME, "", more_energy};
    if (j == 0) {
      e.snap_mps = r->u0;
      e.critical_mps = r->critical_exact;
      e.at = &r->at_exact;
    } else {
      const tt_review_case *rc = &r->cases[j - 1];
      e.snap_mps = lc->snap_velocity_mps;
      e.critical_mps = rc->critical_exact;
      e.no_equilibrium = rc->no_equilibrium;
      e.at = &rc->exact;
    }
    judge_case(r, v, &e);
    for (size_t k = 0; k < r->damping_count; ++k) {
      const tt_review_damping *d = &r->damping[k];
      const tt_review_truth_case *t = &d->cases[j];
      char model[112];
      snprintf(model, sizeof model, "%s, %s", r->truth->title, d->label);
      case_judgement l = {name, model, e.snap_mps, t->critical_mps, t->no_equilibrium,
                          t->answered, t->responded ? &t->at : NULL, lc,
                          r->truth->critical_tolerance, d->reason,
                          truth_fix};
      judge_case(r, v, &l);
    }
  }
}

/* ---- the scatter ------------------------------------------------------------------- */

/* A sampled probability against a lower limit (0: none, a warning below
 * TT_VERDICT_ARREST_WARN): met when its whole interval is above it. */
static void judge_probability(const tt_review *r, tt_review_verdict *v, const char *requirement,
                              const tt_probability *p) {
  const int limited = r->has_design && r->design->enabled[TT_CON_ARREST_PROBABILITY_MIN];
  const double limit = limited ? r->design->limit[TT_CON_ARREST_PROBABILITY_MIN] : 0.0;
  char model[112];
  snprintf(model, sizeof model, "Monte Carlo, %zu realisations, %s", r->mc.samples,
           r->mc.model != NULL ? r->mc.model->title : r->reference->title);
  tt_review_check *c = add(v, requirement, model, "arrest probability [95 % interval]");
  snprintf(c->value, sizeof c->value, "%.4g [%.4g, %.4g]", p->value, p->low, p->high);
  if (!limited) {
    snprintf(c->limit, sizeof c->limit, "none set");
    if (p->value < TT_VERDICT_ARREST_WARN) {
      c->status = TT_CHECK_WARNING;
      text(c->finding, sizeof c->finding, "the snap is arrested with probability %.4g only "
           "(below %.3g, and the design section sets no arrest_probability_min)", p->value,
           TT_VERDICT_ARREST_WARN);
    }
    return;
  }
  snprintf(c->limit, sizeof c->limit, "%.6g", limit);
  margin_text(c->margin, sizeof c->margin, p->low, limit, 0);
  if (p->high < limit) {
    c->status = TT_CHECK_FAIL;
    text(c->finding, sizeof c->finding, "arrested with probability %.4g (95 %%: %.4g to %.4g), "
         "below arrest_probability_min %.6g", p->value, p->low, p->high, limit);
    text(c->fix, sizeof c->fix, "stronger elements or less scatter (a higher Weibull modulus "
         "from better quality control)");
  } else if (p->low < limit) {
    c->status = TT_CHECK_NOT_ESTABLISHED;
    text(c->finding, sizeof c->finding, "the 95 %% interval %.4g to %.4g straddles "
         "arrest_probability_min %.6g", p->low, p->high, limit);
    text(c->fix, sizeof c->fix, "more realisations (reliability.samples) to narrow the interval");
  }
}

static void judge_reliability(const tt_review *r, tt_review_verdict *v) {
  if (!r->has_reliability) return;
  const tt_reliability_result *m = &r->mc;
  if (m->has_first_break &&
      !(r->has_design && r->design->enabled[TT_CON_FIRST_BREAK_PROBABILITY_MAX])) {
    tt_review_check *c = add(v, "first break at the working load", "closed form (Weibull)",
                             "first_break_probability");
    snprintf(c->value, sizeof c->value, "%.4g", m->first_break_probability);
    snprintf(c->limit, sizeof c->limit, "none set");
    if (m->first_break_probability > TT_VERDICT_FIRST_BREAK_WARN) {
      c->status = TT_CHECK_WARNING;
      text(c->finding, sizeof c->finding, "the weakest primary breaks below %.6g N with "
           "probability %.3g (above %.3g, and the design section sets no "
           "first_break_probability_max)", m->first_break_load_N, m->first_break_probability,
           TT_VERDICT_FIRST_BREAK_WARN);
    }
  }
  if (m->has_arrest) judge_probability(r, v, "system snap (slack), under scatter", &m->arrest);
  for (size_t k = 0; k < m->case_count; ++k) {
    char name[112];
    case_name(r, k + 1, name, sizeof name);
    strncat(name, ", under scatter", sizeof name - strlen(name) - 1);
    judge_probability(r, v, name, &m->case_arrest[k]);
  }
  if (r->damping_count > 0 && m->model != r->truth) {
    /* the arrests under scatter judged by a massless model while the
     * truth model disagrees with it: say so, with how to run it */
    tt_review_check *c = add(v, "arrests under scatter", r->truth->title,
                             "arrest probability");
    snprintf(c->value, sizeof c->value, "not run");
    snprintf(c->limit, sizeof c->limit, "-");
    c->status = TT_CHECK_WARNING;
    text(c->finding, sizeof c->finding, "not run: the Monte Carlo judged each realisation's "
         "arrests by the %s; under strength scatter the %s can arrest far fewer (a "
         "realisation's weakest cell breaks first and the chain may unzip)",
         m->model != NULL ? m->model->title : r->reference->title, r->truth->title);
    text(c->fix, sizeof c->fix, "reliability.model: lumped, or tether reliability FILE --model "
         "lumped (slow: a critical-velocity search per realisation and case)");
  }
  if (m->untailored.value > 0) {
    tt_review_check *c = add(v, "the model holds under scatter", "Monte Carlo",
                             "untailored fraction");
    snprintf(c->value, sizeof c->value, "%.4g", m->untailored.value);
    snprintf(c->limit, sizeof c->limit, "0");
    c->status = TT_CHECK_WARNING;
    text(c->finding, sizeof c->finding, "a fraction %.4g of the realisations are not tailored "
         "(a primary too strong for its slack): the models do not hold for them",
         m->untailored.value);
  }
}

/* ---- the verdict ------------------------------------------------------------------- */

tt_status tt_review_judge(tt_review *r) {
  tt_review_verdict *v = &r->verdict;
  memset(v, 0, sizeof *v);
  const size_t cases = 1 + r->problem->load_case_count;
  /* the job, the constraints, every case by every model, the scatter's rows */
  const size_t reserve = 1 + TT_CON_COUNT + cases * (1 + TT_REVIEW_DAMPING_MAX) + 4 + cases;
  v->checks = calloc(reserve, sizeof *v->checks);
  if (v->checks == NULL) return TT_ERR_NOMEM;
  judge_job(r, v);
  if (r->has_design) judge_constraints(r, v);
  judge_cases(r, v);
  judge_reliability(r, v);
  for (size_t k = 0; k < v->count; ++k) v->counts[v->checks[k].status]++;
  v->overall = v->counts[TT_CHECK_FAIL] > 0               ? TT_CHECK_FAIL
               : v->counts[TT_CHECK_NOT_ESTABLISHED] > 0 ? TT_CHECK_NOT_ESTABLISHED
                                                          : TT_CHECK_PASS;
  return TT_OK;
}

void tt_review_verdict_release(tt_review_verdict *verdict) {
  free(verdict->checks);
  verdict->checks = NULL;
  verdict->count = 0;
}
