/* chain.c: the stage law of a chain, its validation and the conventional
 * tether. */
#include "chain.h"

#include <assert.h>
#include <math.h>
#include <stdio.h>


double tt_element_compliance(const tt_element *e) {
  return e->length_m / e->axial_rigidity_N;
}

double tt_chain_connectors_compliance(const tt_chain *chain) {
  if (!chain->has_connector) return 0.0;
  return ((double)chain->cells + 1.0) * tt_element_compliance(&chain->connector);
}


double tt_chain_compliance(const tt_chain *chain, size_t b) {
  return tt_stage_compliance((double)chain->cells, (double)b, tt_element_compliance(&chain->primary),
                          tt_element_compliance(&chain->secondary), tt_chain_connectors_compliance(chain));
}

double tt_chain_slack(const tt_chain *chain) {
  return chain->secondary.length_m - chain->primary.length_m;
}

double tt_chain_length(const tt_chain *chain) {
  const double n = (double)chain->cells;
  double length = n * chain->primary.length_m;
  if (chain->has_connector) length += (n + 1.0) * chain->connector.length_m;
  return length;
}

double tt_chain_mass(const tt_chain *chain) {
  const double n = (double)chain->cells;
  double mass = n * (chain->primary.linear_density_kgpm * chain->primary.length_m +
                     chain->secondary.linear_density_kgpm *
                         chain->secondary.length_m);
  if (chain->has_connector) {
    mass += (n + 1.0) * chain->connector.linear_density_kgpm *
            chain->connector.length_m;
  }
  return mass;
}

double tt_chain_tailoring_margin(const tt_chain *chain, double primary_load_N) {
  return tt_chain_slack(chain) -
         primary_load_N * tt_element_compliance(&chain->primary);
}

/* Fills everything of stage b but its stiffness and compliance. */
void tt_chain_stage_threshold(const tt_chain *chain, const tt_strengths *strengths, size_t b,
                              double slack_m, tt_stage *stage) {
  assert(chain != NULL && stage != NULL && b <= chain->cells);
  const size_t n = chain->cells;
  stage->broken = b;
  stage->slack_offset_m = (double)b * slack_m;

  /* The weakest element already carrying load, other than the primaries. */
  double cap = INFINITY;
  tt_break_kind cap_kind = TT_BREAK_CONNECTOR;
  if (chain->has_connector) cap = chain->connector.breaking_load_N;
  if (b >= 1) {
    const double secondary = strengths != NULL ? strengths->secondary_min_N[b - 1]
                                               : chain->secondary.breaking_load_N;
    if (secondary <= cap) {
      cap = secondary;
      cap_kind = TT_BREAK_SECONDARY;
    }
  }
  if (b < n) {
    const double primary = strengths != NULL ? strengths->primary_N[b]
                                             : chain->primary.breaking_load_N;
    if (primary < cap) { /* a tie is complete failure: strict < */
      stage->threshold_N = primary;
      stage->ends_with = TT_BREAK_PRIMARY;
      return;
    }
  }
  stage->threshold_N = cap;
  stage->ends_with = cap_kind;
}

void tt_chain_stage(const tt_chain *chain, const tt_strengths *strengths, size_t b,
                    tt_stage *stage) {
  assert(chain != NULL && stage != NULL && b <= chain->cells);
  stage->compliance_mpN = tt_chain_compliance(chain, b);
  stage->stiffness_Npm = 1.0 / stage->compliance_mpN;
  tt_chain_stage_threshold(chain, strengths, b, tt_chain_slack(chain), stage);
}

static int range_error(tt_diag *diag, const char *what, double value,
                       const char *allowed) {
  tt_diag_set(diag, TT_ERR_RANGE, NULL, 0, 0, "%s = %.17g: must be %s", what,
              value, allowed);
  return 1;
}

static int check_element(const tt_element *e, const char *name, int may_be_zero,
                         tt_diag *diag) {
  char what[64];
  snprintf(what, sizeof what, "%s axial_rigidity", name);
  if (!(isfinite(e->axial_rigidity_N) && e->axial_rigidity_N > 0))
    return range_error(diag, what, e->axial_rigidity_N, "finite and > 0 N");
  snprintf(what, sizeof what, "%s breaking_load", name);
  if (!(isfinite(e->breaking_load_N) && e->breaking_load_N > 0))
    return range_error(diag, what, e->breaking_load_N, "finite and > 0 N");
  snprintf(what, sizeof what, "%s linear_density", name);
  if (!(isfinite(e->linear_density_kgpm) && e->linear_density_kgpm >= 0))
    return range_error(diag, what, e->linear_density_kgpm, "finite and >= 0 kg/m");
  snprintf(what, sizeof what, "%s length", name);
  if (!(isfinite(e->length_m) && (may_be_zero ? e->length_m >= 0 : e->length_m > 0)))
    return range_error(diag, what, e->length_m,
                       may_be_zero ? "finite and >= 0 m" : "finite and > 0 m");
  return 0;
}

tt_status tt_chain_validate(const tt_chain *chain, tt_diag *diag) {
  assert(chain != NULL);
  if (chain->cells < 1) {
    return tt_diag_set(diag, TT_ERR_RANGE, NULL, 0, 0,
                       "cells = %zu: must be an integer >= 1", chain->cells);
  }
  if (check_element(&chain->primary, "primary", 0, diag) ||
      check_element(&chain->secondary, "secondary", 0, diag) ||
      (chain->has_connector &&
       check_element(&chain->connector, "connector", 1, diag))) {
    return TT_ERR_RANGE;
  }
  const double margin =
      tt_chain_tailoring_margin(chain, chain->primary.breaking_load_N);
  if (!(margin > 0)) {
    return tt_diag_set(
        diag, TT_ERR_TAILORING, NULL, 0, 0,
        "tailoring condition violated: the secondary's slack D = %.6g m must "
        "exceed the primary's elongation at break Pp/kp = %.6g m (short by "
        "%.6g m)",
        tt_chain_slack(chain),
        chain->primary.breaking_load_N * tt_element_compliance(&chain->primary),
        -margin);
  }
  return TT_OK;
}

double tt_conventional_energy(double modulus_Pa, double strength_Pa,
                              double density_kgpm3, double mass_kg) {
  /* the strength divided before it is squared: no overflow of strength^2 */
  return 0.5 * mass_kg * (strength_Pa / modulus_Pa) * (strength_Pa / density_kgpm3);
}

double tt_chain_transit_time(const tt_chain *chain) {
  const tt_element *p = &chain->primary, *c = &chain->connector;
  double t = (double)chain->cells * p->length_m * sqrt(p->linear_density_kgpm / p->axial_rigidity_N);
  if (chain->has_connector) {
    t += (double)(chain->cells + 1) * c->length_m *
         sqrt(c->linear_density_kgpm / c->axial_rigidity_N);
  }
  return t;
}
