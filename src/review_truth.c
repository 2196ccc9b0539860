/* review_truth.c: every case by the truth model at every damping setting
 * (contract in review_truth.h). */
#include "review_truth.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "snap.h"

/* The retardation times of the chain's three elements: the file's, or an
 * end of each material's band (an element without a material or a band
 * keeps its own). */
static void damping_taus(const tt_problem *p, int end, double *tau) {
  const tt_element_spec *specs[3] = {&p->primary_spec, &p->secondary_spec, &p->connector_spec};
  const tt_element *elements[3] = {&p->chain.primary, &p->chain.secondary, &p->chain.connector};
  for (int k = 0; k < 3; ++k) {
    tau[k] = elements[k]->retardation_time_s;
    const tt_material *m = tt_problem_element_material(p, specs[k]);
    if (end >= 0 && m != NULL && m->has_retardation_time_band) tau[k] = m->retardation_time_band_s[end];
  }
}

static int same_taus(const double *a, const double *b) {
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

/* The settings: the file's, then the band's low and high ends where they
 * differ from every setting before them. */
static void choose_settings(tt_review *r) {
  static const char *const labels[3] = {"the file's damping", "band low end", "band high end"};
  const tt_problem *p = r->problem;
  r->damping_count = 0;
  /* without a band anywhere, the file's damping is the only setting */
  int banded = 0;
  for (size_t k = 0; k < p->material_count; ++k) banded |= p->materials[k].has_retardation_time_band;
  for (int end = -1; end <= (banded ? 1 : -1); ++end) {
    double tau[3];
    damping_taus(p, end, tau);
    int seen = 0;
    for (size_t k = 0; k < r->damping_count && !seen; ++k) {
      tt_review_damping *d = &r->damping[k];
      if (!same_taus(d->tau_s, tau)) continue;
      seen = 1; /* one setting, both names: "the file's damping (band low end)" */
      const size_t used = strlen(d->label);
      snprintf(d->label + used, sizeof d->label - used, " (%s)", labels[end + 1]);
    }
    if (seen) continue;
    tt_review_damping *d = &r->damping[r->damping_count++];
    memset(d, 0, sizeof *d);
    snprintf(d->label, sizeof d->label, "%s", labels[end + 1]);
    memcpy(d->tau_s, tau, sizeof tau);
    d->is_file = end == -1;
    if (p->chain.has_connector) {
      snprintf(d->taus, sizeof d->taus, "tau %.3g s (primary), %.3g s (secondary), %.3g s (connector)",
               tau[0], tau[1], tau[2]);
    } else {
      snprintf(d->taus, sizeof d->taus, "tau %.3g s (primary), %.3g s (secondary)", tau[0], tau[1]);
    }
  }
}

/* Case j's system, start and snap velocity; 0 when it has none (no snap
 * velocity for the system's case). */
static int case_setup(const tt_review *r, size_t j, tt_system *system, tt_start_state *start,
                      double *snap_mps) {
  const tt_problem *p = r->problem;
  if (j == 0) {
    if (!r->has_snap) return 0;
    *system = p->system;
    *start = TT_START_SLACK;
    *snap_mps = r->u0;
    return 1;
  }
  const tt_load_case *c = &p->load_cases[j - 1];
  tt_load_case_system(p, c, system);
  *start = c->tensioned ? TT_START_TENSIONED : TT_START_SLACK;
  *snap_mps = c->snap_velocity_mps;
  return 1;
}

/* Case j by `truth` (prepared for the setting's chain); the file's
 * setting takes its critical velocities from the assessment before. */
static tt_status truth_case(const tt_review *r, const tt_model *truth, const tt_chain *chain,
                            int is_file, size_t j, tt_review_truth_case *out, tt_status *why) {
  tt_system system;
  tt_start_state start;
  double snap;
  memset(out, 0, sizeof *out);
  out->critical_mps = NAN;
  if (!case_setup(r, j, &system, &start, &snap)) return TT_OK;
  out->present = 1;
  tt_snap_setup setup;
  if (tt_snap_setup_init_state(&setup, chain, r->strengths, &system, snap, start, NULL) != TT_OK) {
    out->no_equilibrium = 1;
    out->answered = 1;
    out->critical_mps = 0.0;
    out->at.outcome = TT_OUTCOME_FAILED;
    return TT_OK;
  }
  tt_status s = TT_OK;
  if (is_file) {
    out->critical_mps = j == 0 ? r->critical_lumped : r->lumped_case_critical[j - 1];
  } else {
    s = tt_model_critical_velocity_for(truth, &setup, &out->critical_mps);
  }
  const int fails = s == TT_OK && snap > 0 &&
                    out->critical_mps < snap * (1.0 - r->truth->critical_tolerance);
  if (s == TT_OK && is_file && j == 0) {
    out->at = r->at_lumped;
    out->responded = 1;
  } else if (s == TT_OK && fails) {
    out->at.outcome = TT_OUTCOME_FAILED; /* no response: its critical velocity says it */
  } else if (s == TT_OK) {
    s = tt_model_response(truth, &setup, 0.0, NULL, NULL, &out->at, NULL);
    out->responded = s == TT_OK;
  }
  if (s == TT_ERR_NOMEM) return s;
  out->answered = s == TT_OK && isfinite(out->critical_mps);
  if (!out->answered) {
    out->critical_mps = NAN;
    if (*why == TT_OK) *why = s != TT_OK ? s : TT_ERR_NONFINITE;
  }
  return TT_OK;
}

/* Every case at setting d. */
static tt_status assess_setting(tt_review *r, tt_review_damping *d) {
  const tt_problem *p = r->problem;
  const size_t cases = 1 + p->load_case_count;
  if (d->is_file && !r->has_lumped) {
    snprintf(d->reason, sizeof d->reason, "%s", r->lumped_reason);
    for (size_t j = 0; j < cases; ++j) {
      tt_system system;
      tt_start_state start;
      double snap;
      d->cases[j].present = case_setup(r, j, &system, &start, &snap);
      d->cases[j].critical_mps = NAN;
    }
    return TT_OK;
  }
  tt_chain chain = p->chain;
  chain.primary.retardation_time_s = d->tau_s[0];
  chain.secondary.retardation_time_s = d->tau_s[1];
  chain.connector.retardation_time_s = d->tau_s[2];
  tt_model truth;
  tt_diag diag;
  tt_diag_init(&diag);
  tt_status s = tt_model_prepare(&truth, r->truth, &chain, r->strengths, (double)chain.cells,
                                 &p->models, &diag);
  tt_status why = TT_OK;
  if (s == TT_OK) {
    for (size_t j = 0; j < cases && s == TT_OK; ++j) {
      s = truth_case(r, &truth, &chain, d->is_file, j, &d->cases[j], &why);
    }
  } else {
    snprintf(d->reason, sizeof d->reason, "%s", diag.message);
  }
  tt_model_release(&truth);
  if (s == TT_ERR_NOMEM) return s;
  if (s == TT_OK && why != TT_OK) {
    if (why == TT_ERR_BUDGET && r->truth->describe_budget != NULL) {
      char budget[320];
      r->truth->describe_budget(budget, sizeof budget);
      snprintf(d->reason, sizeof d->reason, "it did not complete: %s", budget);
    } else {
      snprintf(d->reason, sizeof d->reason, "the %s did not complete (%s)", r->truth->title,
               tt_status_str(why));
    }
  }
  return TT_OK;
}

tt_status tt_review_assess_truth(tt_review *r) {
  r->damping_count = 0;
  if (!(tt_chain_mass(&r->problem->chain) > 0)) return TT_OK;
  choose_settings(r);
  for (size_t k = 0; k < r->damping_count; ++k) {
    const tt_status s = assess_setting(r, &r->damping[k]);
    if (s != TT_OK) return s;
  }
  return TT_OK;
}
