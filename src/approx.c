/* approx.c: the three-stage work-equivalent model: its law and its snap
 * response (derivation in approx.h). */
#include "approx.h"

#include <assert.h>
#include <math.h>
#include <stdio.h>

#include "arc.h"
#include "model.h"
#include "path.h"
#include "special.h"
#include "system.h"

/* Fixes the yield line's end (d2, F2) from the equal-work condition, once
 * everything else of the law is set. */
static tt_status finish_law(tt_approx_law *law) {
  if (!law->has_yield) {
    law->yield_end_elongation_m = law->first_break_elongation_m;
    law->yield_end_force_N = law->first_break_force_N;
    law->yield_stiffness_Npm = 0.0;
  } else {
    const double w = law->energy_to_failure_J, f1 = law->first_break_force_N;
    const double d1 = law->first_break_elongation_m, c_f = law->final_compliance_mpN;
    const double o = law->final_offset_m, f3 = law->failure_force_N;
    const double y = (2.0 * w - f1 * o - f3 * f3 * c_f) / (f1 + (o - d1) / c_f);
    double d2, f2;
    if (y >= 0) {
      d2 = o + y;
      f2 = y / c_f;
    } else {
      d2 = (2.0 * w - f3 * f3 * c_f) / f1;
      f2 = 0.0;
    }
    /* Rounding only: the exact zig-zag's area lies between these bounds. */
    if (d2 < d1) d2 = d1;
    if (d2 > law->failure_elongation_m) d2 = law->failure_elongation_m;
    if (f2 > f3) f2 = f3;
    law->yield_end_elongation_m = d2;
    law->yield_end_force_N = f2;
    law->yield_stiffness_Npm = d2 > d1 ? (f2 - f1) / (d2 - d1) : 0.0;
  }
  const double check = law->energy_to_failure_J + law->yield_end_elongation_m +
                       law->yield_end_force_N + law->yield_stiffness_Npm +
                       law->failure_elongation_m;
  return isfinite(check) ? TT_OK : TT_ERR_NONFINITE;
}

tt_status tt_approx_law_from_path(const tt_chain *chain, const tt_strengths *strengths,
                                  tt_approx_law *law) {
  tt_path path;
  tt_path_segment s;
  double last_primary_break = 0.0;
  size_t primary_breaks = 0;
  tt_path_init(&path, chain, strengths);
  law->cells = (double)chain->cells;
  while (tt_path_next(&path, &s)) {
    if (s.stage.broken == 0) {
      law->first_compliance_mpN = s.stage.compliance_mpN;
      law->first_break_force_N = s.end_force_N;
      law->first_break_elongation_m = s.end_elongation_m;
    }
    if (!s.is_final) {
      primary_breaks += 1;
      last_primary_break = s.end_elongation_m;
      continue;
    }
    law->has_yield = s.stage.broken > 0;
    law->final_compliance_mpN = s.stage.compliance_mpN;
    law->final_offset_m = s.stage.slack_offset_m;
    law->failure_force_N = s.end_force_N;
    law->failure_elongation_m = s.end_elongation_m;
    law->broken_at_failure = (double)s.stage.broken;
  }
  law->energy_to_failure_J = path.work_J;
  law->break_spacing_m = primary_breaks >= 2 ? (last_primary_break - law->first_break_elongation_m) /
                                                   (double)(primary_breaks - 1)
                                             : HUGE_VAL;
  return finish_law(law);
}

/* Sum of the stage compliances c_b = c0 + b delta for b = 1..x. */
static double compliance_sum(double c0, double delta, double x) {
  return x * c0 + delta * 0.5 * x * (x + 1.0);
}

/* Work of the intermediate stages b = 1 .. x (x = n - 1 may be real), each
 * ending with a primary break at pp. */
static double intermediate_work(double c0, double delta, double g, double pp, double x) {
  if (!(x > 0)) return 0.0;
  const double h = g / pp;  /* a stage is taut when c_b > h */
  const double slack_factor = 0.5 * pp * pp, taut_constant = g * pp, taut_factor = 0.5 * g * g;
  if (delta == 0.0) {
    return x * (c0 > h ? taut_constant - taut_factor / c0 : slack_factor * c0);
  }
  const double b_star = (h - c0) / delta;  /* c_b = h there */
  if (delta > 0) {
    /* slack for b <= b_star, taut above */
    if (b_star >= x) return slack_factor * compliance_sum(c0, delta, x);
    const double k = b_star > 0 ? floor(b_star) : 0.0;
    const double slack = slack_factor * compliance_sum(c0, delta, k);
    const double base = c0 / delta;
    const double inverse_sum = tt_digamma_difference(base + k + 1.0, x - k) / delta;
    return slack + (x - k) * taut_constant - taut_factor * inverse_sum;
  }
  /* delta < 0: taut for b < b_star, slack from there on */
  double m = b_star > 1 ? ceil(b_star) - 1.0 : 0.0;
  if (m > x) m = x;
  const double a = c0 / -delta;  /* c_b = |delta| (a - b) */
  const double inverse_sum = tt_digamma_difference(a - m, m) / -delta;
  const double taut = m * taut_constant - taut_factor * inverse_sum;
  const double slack = slack_factor * (compliance_sum(c0, delta, x) - compliance_sum(c0, delta, m));
  return taut + slack;
}

tt_status tt_approx_law_uniform(const tt_chain *chain, double cells, tt_approx_law *law) {
  assert(chain != NULL && law != NULL && cells >= 1);
  if (!(isfinite(cells) && cells >= 1.0)) return TT_ERR_RANGE;
  const double n = cells;
  const double cp = chain->primary.length_m / chain->primary.axial_rigidity_N;
  const double cs = chain->secondary.length_m / chain->secondary.axial_rigidity_N;
  const double cc = chain->has_connector
                        ? (n + 1.0) * chain->connector.length_m / chain->connector.axial_rigidity_N
                        : 0.0;
  const double pp = chain->primary.breaking_load_N, ps = chain->secondary.breaking_load_N;
  const double pc = chain->has_connector ? chain->connector.breaking_load_N : HUGE_VAL;
  const double slack = chain->secondary.length_m - chain->primary.length_m;
  const double delta = cs - cp;
  const double c0 = n * cp + cc;
  law->cells = n;
  law->first_compliance_mpN = c0;
  if (pc <= pp) {
    /* a connector breaks before any primary: stage I only */
    law->has_yield = 0;
    law->first_break_force_N = pc;
    law->first_break_elongation_m = pc * c0;
    law->final_compliance_mpN = c0;
    law->final_offset_m = 0.0;
    law->failure_force_N = pc;
    law->failure_elongation_m = pc * c0;
    law->energy_to_failure_J = 0.5 * pc * pc * c0;
    law->broken_at_failure = 0.0;
    law->break_spacing_m = INFINITY;
    return finish_law(law);
  }
  law->has_yield = 1;
  law->first_break_force_N = pp;
  law->first_break_elongation_m = pp * c0;
  const double cap = fmin(ps, pc);
  const double first_work = 0.5 * pp * pp * c0;
  if (cap <= pp) {
    /* the first loaded secondary (or a connector) fails in stage 1 */
    const double c1 = c0 + delta;
    const double f1 = fmax(0.0, (pp * c0 - slack) / c1);
    law->final_compliance_mpN = c1;
    law->final_offset_m = slack;
    law->broken_at_failure = 1.0;
    law->break_spacing_m = INFINITY;
    if (f1 >= cap) {
      law->failure_force_N = f1;
      law->failure_elongation_m = pp * c0;
      law->energy_to_failure_J = first_work;
    } else {
      law->failure_force_N = cap;
      law->failure_elongation_m = slack + cap * c1;
      law->energy_to_failure_J = first_work + 0.5 * (cap - f1) * (cap + f1) * c1;
    }
    return finish_law(law);
  }
  /* every primary breaks, then a secondary or a connector at `cap` */
  const double g = slack + pp * delta;
  const double cn = c0 + n * delta;
  const double fn = fmax(0.0, pp - g / cn);
  law->final_compliance_mpN = cn;
  law->final_offset_m = n * slack;
  law->failure_force_N = cap;
  law->failure_elongation_m = n * slack + cap * cn;
  law->broken_at_failure = n;
  law->break_spacing_m = g;
  law->energy_to_failure_J = first_work + intermediate_work(c0, delta, g, pp, n - 1.0) +
                             0.5 * (cap - fn) * (cap + fn) * cn;
  return finish_law(law);
}

double tt_approx_force(const tt_approx_law *law, double d) {
  const double d1 = law->first_break_elongation_m, d2 = law->yield_end_elongation_m;
  if (d <= d1 || !law->has_yield) return d / law->first_compliance_mpN;
  if (d <= d2) return law->first_break_force_N + law->yield_stiffness_Npm * (d - d1);
  const double stretch = d - law->final_offset_m;
  return stretch > 0 ? stretch / law->final_compliance_mpN : 0.0;
}

double tt_approx_work(const tt_approx_law *law, double d) {
  const double d1 = law->first_break_elongation_m, d2 = law->yield_end_elongation_m;
  if (d <= d1 || !law->has_yield) return 0.5 * d * d / law->first_compliance_mpN;
  const double f1 = law->first_break_force_N;
  const double first = 0.5 * f1 * d1;
  if (d <= d2) return first + 0.5 * (f1 + tt_approx_force(law, d)) * (d - d1);
  const double yield = 0.5 * (f1 + law->yield_end_force_N) * (d2 - d1);
  const double c_f = law->final_compliance_mpN, f2 = law->yield_end_force_N;
  const double f = tt_approx_force(law, d);
  return first + yield + 0.5 * (f - f2) * (f + f2) * c_f;
}

/* Elastic energy the tether holds at a point of the law (see approx.h). */
static double stored_energy(const tt_approx_law *law, double d, double force) {
  const double d1 = law->first_break_elongation_m, d2 = law->yield_end_elongation_m;
  double c = law->first_compliance_mpN;
  if (law->has_yield && d > d1) {
    const double fraction = d2 > d1 ? fmin(1.0, (d - d1) / (d2 - d1)) : 1.0;
    c += (law->final_compliance_mpN - law->first_compliance_mpN) * fraction;
  }
  return 0.5 * force * force * c;
}

void tt_approx_start(tt_approx_sim *sim, const tt_snap_setup *setup, const tt_approx_law *law) {
  assert(sim != NULL && setup != NULL && law != NULL);
  sim->setup = setup;
  sim->law = law;
  sim->next = 0;
  tt_motion_start(&sim->motion, setup);
}

static int follow(tt_approx_sim *sim, tt_phase *p, tt_phase_kind kind, size_t stage,
                  double force0, double stiffness, double distance) {
  return tt_phase_follow(sim->setup, &sim->motion, p, kind, stage, force0, stiffness, distance);
}

/* Ends the response with an arrest at the current point.  Stages I and III
 * are elastic and release nothing; on the yield line the energy released
 * so far is the work done less what the unloading line would give back. */
static void arrest(tt_approx_sim *sim, tt_phase *p) {
  double released = 0.0;
  if (p->kind == TT_PHASE_YIELD) {
    const double d = sim->motion.elongation_m;
    released = tt_approx_work(sim->law, d) - stored_energy(sim->law, d, p->end_force_N) -
               sim->motion.dissipated_J;
  }
  p->ends_with = TT_EVENT_ARREST;
  p->dissipated_at_end_J = released > 0 ? released : 0.0;
  sim->motion.dissipated_J += p->dissipated_at_end_J;
  sim->next = 3;
}

/* Ends the phase on a known point of the law (the follower stopped at the
 * arc's end; the law's own numbers are exact there). */
static void land(tt_approx_sim *sim, tt_phase *p, double elongation, double force,
                 tt_event_kind event) {
  p->end_elongation_m = elongation;
  p->end_force_N = force;
  p->ends_with = event;
  sim->motion.elongation_m = elongation;
}

int tt_approx_next(tt_approx_sim *sim, tt_phase *p) {
  const tt_approx_law *law = sim->law;
  const double d1 = law->first_break_elongation_m, d2 = law->yield_end_elongation_m;
  switch (sim->next) {
    case 0: /* stage I */
      /* from d = 0, or from inside stage I (a tensioned start) */
      if (follow(sim, p, TT_PHASE_TAUT, 0, sim->setup->initial_force_N,
                 1.0 / law->first_compliance_mpN, d1 - sim->motion.elongation_m)) {
        arrest(sim, p);
        return 1;
      }
      land(sim, p, d1, law->first_break_force_N,
           law->has_yield ? TT_EVENT_YIELD : TT_EVENT_FAILURE);
      if (!law->has_yield) {
        p->dissipated_at_end_J = law->energy_to_failure_J;
        sim->motion.dissipated_J += p->dissipated_at_end_J;
        sim->next = 3;
      } else {
        sim->next = 1;
      }
      return 1;
    case 1: /* stage II: the yield line (zero length for a vertical drop) */
      if (follow(sim, p, TT_PHASE_YIELD, 1, law->first_break_force_N, law->yield_stiffness_Npm,
                 d2 - d1)) {
        arrest(sim, p);
        return 1;
      }
      land(sim, p, d2, law->yield_end_force_N, TT_EVENT_YIELD);
      /* what the yield line released: work along it less the change in
       * stored energy from (d1, F1) to (d2, F2) */
      p->dissipated_at_end_J = tt_approx_work(law, d2) - stored_energy(law, d2, law->yield_end_force_N) -
                               sim->motion.dissipated_J;
      sim->motion.dissipated_J += p->dissipated_at_end_J;
      sim->next = 2;
      return 1;
    case 2: { /* stage III, with its slack part first when F2 = 0 */
      const double offset = law->final_offset_m;
      if (sim->motion.elongation_m < offset) {
        follow(sim, p, TT_PHASE_SLACK, 2, 0.0, 0.0, offset - sim->motion.elongation_m);
        land(sim, p, offset, 0.0, TT_EVENT_TAUT);
        return 1;
      }
      const double d3 = law->failure_elongation_m;
      const double force0 = (sim->motion.elongation_m - offset) / law->final_compliance_mpN;
      if (follow(sim, p, TT_PHASE_TAUT, 2, force0, 1.0 / law->final_compliance_mpN,
                 d3 > sim->motion.elongation_m ? d3 - sim->motion.elongation_m : 0.0)) {
        arrest(sim, p);
        return 1;
      }
      land(sim, p, d3, law->failure_force_N, TT_EVENT_FAILURE);
      p->dissipated_at_end_J = law->energy_to_failure_J - sim->motion.dissipated_J;
      sim->motion.dissipated_J = law->energy_to_failure_J;
      sim->next = 3;
      return 1;
    }
    default:
      return 0;
  }
}

tt_status tt_approx_summary(const tt_snap_setup *setup, const tt_approx_law *law,
                            tt_snap_summary *out) {
  assert(setup != NULL && law != NULL && out != NULL);
  tt_approx_sim sim;
  tt_phase p;
  tt_approx_start(&sim, setup, law);
  out->peak_force_N = 0.0;
  out->phases = 0;
  out->release_velocity_mps = 0.0;
  out->outcome = TT_OUTCOME_ARRESTED;
  out->broken_primaries = 0;
  size_t last_stage = 0;
  while (tt_approx_next(&sim, &p)) {
    out->phases += 1;
    out->peak_force_N = fmax(out->peak_force_N, fmax(p.start_force_N, p.end_force_N));
    if (p.ends_with == TT_EVENT_FAILURE) {
      out->outcome = TT_OUTCOME_FAILED;
      out->release_velocity_mps = p.end_velocity_mps;
    }
    last_stage = p.stage;
  }
  const double d = sim.motion.elongation_m, d1 = law->first_break_elongation_m;
  if (out->outcome == TT_OUTCOME_FAILED || last_stage == 2) {
    out->broken_primaries = (size_t)llround(law->broken_at_failure);
  } else if (last_stage == 1) {
    /* arrested on the yield line: breaks so far at the mean spacing */
    const double estimate = floor((d - d1) / law->break_spacing_m) + 1.0;
    out->broken_primaries = (size_t)fmin(estimate, floor(law->broken_at_failure));
  }
  out->max_elongation_m = d;
  out->end_time_s = sim.motion.time_s;
  out->dissipated_energy_J = sim.motion.dissipated_J;
  return tt_snap_summary_check(out);
}

tt_status tt_approx_critical_velocity(const tt_approx_law *law, double reduced_mass_kg,
                                      double effective_force_N, double *critical_mps) {
  return tt_approx_critical_velocity_from(law, reduced_mass_kg, effective_force_N, 0.0,
                                          critical_mps);
}

tt_status tt_approx_critical_velocity_from(const tt_approx_law *law, double reduced_mass_kg,
                                           double effective_force_N, double initial_elongation_m,
                                           double *critical_mps) {
  const double d1 = law->first_break_elongation_m, d2 = law->yield_end_elongation_m;
  const double d3 = law->failure_elongation_m, feff = effective_force_N;
  double barrier = tt_approx_work(law, d1) - feff * d1;
  if (law->has_yield) {
    const double f1 = law->first_break_force_N, f2 = law->yield_end_force_N;
    if (f1 > feff && f2 < feff && d2 > d1) {
      /* a falling yield line crosses Feff: the barrier's top lies inside */
      const double dc = d1 + (feff - f1) / law->yield_stiffness_Npm;
      barrier = fmax(barrier, tt_approx_work(law, dc) - feff * dc);
    }
    barrier = fmax(barrier, tt_approx_work(law, d2) - feff * d2);
    barrier = fmax(barrier, law->energy_to_failure_J - feff * d3);
  }
  /* W - Feff d at the start: 0 for a just-taut tether */
  const double d0 = initial_elongation_m;
  const double start = d0 > 0 ? tt_approx_work(law, d0) - feff * d0 : 0.0;
  if (barrier < start) barrier = start;
  *critical_mps = sqrt(2.0 * (barrier - start) / reduced_mass_kg);
  return isfinite(*critical_mps) ? TT_OK : TT_ERR_NONFINITE;
}

/* ---- the approximate model's entry in the model table (model.h) ----------- */

typedef struct {
  tt_approx_law law;
} approx_state;

typedef struct {
  tt_approx_sim sim;
} approx_sim_state;

_Static_assert(sizeof(approx_state) <= TT_MODEL_STATE_SIZE, "the law fits a tt_model");
_Static_assert(sizeof(approx_sim_state) <= TT_MODEL_SIM_SIZE, "tt_approx_sim fits a tt_model_sim");

static const tt_approx_law *law_of(const tt_model *model) {
  return &((const approx_state *)(const void *)model->state.bytes)->law;
}

/* The law: in closed form for identical cells at the model's (real) cell
 * count, as the optimizer uses it; from the exact path with scatter. */
static tt_status approx_prepare(tt_model *model, tt_diag *diag) {
  (void)diag;
  tt_approx_law *law = &((approx_state *)(void *)model->state.bytes)->law;
  return model->strengths != NULL ? tt_approx_law_from_path(model->chain, model->strengths, law)
                                  : tt_approx_law_uniform(model->chain, model->cells, law);
}

static tt_status approx_capacity(const tt_model *model, tt_model_capacity *out) {
  const tt_approx_law *law = law_of(model);
  out->energy_to_failure_J = law->energy_to_failure_J;
  out->elongation_at_failure_m = law->failure_elongation_m;
  out->first_break_force_N = law->first_break_force_N;
  out->ultimate_force_N = fmax(law->first_break_force_N, law->failure_force_N);
  return TT_OK;
}

static int approx_quasi_static(const tt_model *model, tt_curve_point_fn point, void *user) {
  const tt_approx_law *l = law_of(model);
  int ok = point(user, 0, 0) && point(user, l->first_break_elongation_m, l->first_break_force_N) &&
           point(user, l->yield_end_elongation_m, l->yield_end_force_N);
  if (ok && l->yield_end_force_N == 0 && l->final_offset_m > l->yield_end_elongation_m) {
    ok = point(user, l->final_offset_m, 0.0);
  }
  return ok && point(user, l->failure_elongation_m, l->failure_force_N) &&
         point(user, l->failure_elongation_m, 0.0);
}

/* The lowest snap that ends the law's first stage, sqrt(2 (U(d1) -
 * U(d0)) / mu) with U = W - Feff d (0 when the steady forces alone reach
 * d1); the critical velocity when that stage ends in complete failure. */
static double approx_first_break(const tt_approx_law *law, const tt_snap_setup *setup,
                                 double critical_mps) {
  if (!law->has_yield) return critical_mps;
  const double d0 = setup->initial_elongation_m, d1 = law->first_break_elongation_m;
  const double feff = setup->effective_force_N;
  const double start = d0 > 0 ? tt_approx_work(law, d0) - feff * d0 : 0.0;
  const double u = sqrt(2.0 * (tt_approx_work(law, d1) - feff * d1 - start) /
                        setup->reduced_mass_kg);
  return u > 0 ? fmin(u, critical_mps) : 0.0;
}

static tt_status approx_critical(const tt_model *model, const tt_snap_setup *setup,
                                 tt_model_critical *out) {
  const tt_status status = tt_approx_critical_velocity_from(
      law_of(model), setup->reduced_mass_kg, setup->effective_force_N,
      setup->initial_elongation_m, &out->critical_mps);
  out->first_break_mps = approx_first_break(law_of(model), setup, out->critical_mps);
  out->resolution = 0.0;
  out->segments_per_element = 0;
  out->segments_converged = -1;
  return status;
}

static tt_status approx_response(const tt_model *model, const tt_snap_setup *setup,
                                 double step_s, tt_model_sample_fn fn, void *user,
                                 tt_snap_summary *out, tt_model_stats *stats) {
  (void)stats;
  if (fn != NULL) {
    const tt_status status = tt_model_phase_samples(model, setup, step_s, fn, user);
    if (status != TT_OK) return status;
  }
  return tt_approx_summary(setup, law_of(model), out);
}

/* The validated domain (src/MODEL.md section 5; tests/test_approx.c):
 * outside it the model has been measured far off (45 % on the critical
 * velocity at D / l_p = 20 % and 0.6 P_p, results/compare/large-slack.md,
 * and more beyond). */
static void approx_domain(const tt_chain *chain, const tt_system *system, tt_model_domain *out) {
  const double slack_ratio = tt_chain_slack(chain) / chain->primary.length_m;
  const double traction_ratio =
      fmax(0.0, tt_system_effective_force(system)) / chain->primary.breaking_load_N;
  out->outside = slack_ratio > TT_APPROX_SLACK_RATIO_MAX || traction_ratio > TT_APPROX_TRACTION_MAX;
  snprintf(out->why, sizeof out->why,
           "slack ratio %.3g %% against at most %.3g %%, steady traction %.3g x P_p against at "
           "most %.3g",
           100 * slack_ratio, 100 * TT_APPROX_SLACK_RATIO_MAX, traction_ratio,
           TT_APPROX_TRACTION_MAX);
  snprintf(out->measured, sizeof out->measured, "slack ratio %.3g %%, steady traction %.3g x P_p",
           100 * slack_ratio, traction_ratio);
  snprintf(out->limits, sizeof out->limits,
           "slack ratios up to %.3g %% under a steady traction up to %.3g x P_p",
           100 * TT_APPROX_SLACK_RATIO_MAX, TT_APPROX_TRACTION_MAX);
}

static void approx_sim_start(tt_model_sim *sim, const tt_model *model, const tt_snap_setup *setup) {
  tt_approx_start(&((approx_sim_state *)(void *)sim->state.bytes)->sim, setup, law_of(model));
}

static int approx_sim_next(tt_model_sim *sim, tt_phase *phase) {
  return tt_approx_next(&((approx_sim_state *)(void *)sim->state.bytes)->sim, phase);
}

extern const tt_model_type tt_model_approx; /* listed in model.c's table */
const tt_model_type tt_model_approx = {
    .name = "approx",
    .title = "approximate model",
    .curve_label = "approximate, 3 stages",
    .roles = TT_ROLE_SEARCH,
    .real_cells = 1,
    .needs_system = 0,
    .two_end_forces = 0,
    .critical_tolerance = 0.0,
    .accuracy = TT_APPROX_ACCURACY,
    .options = NULL,
    .prepare = approx_prepare,
    .release = NULL,
    .capacity = approx_capacity,
    .quasi_static = approx_quasi_static,
    .critical_velocity = approx_critical,
    .response = approx_response,
    .sim_start = approx_sim_start,
    .sim_next = approx_sim_next,
    .domain = approx_domain,
    .describe_critical = NULL,
};
