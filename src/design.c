/* design.c: design variables, constraints and the evaluation of a design
 * point by either model. */
#include "design.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model.h"
#include "problem.h"
#include "strength.h"
#include "system_cost.h"

static const char *const objective_names[] = {
#define NAME(id, key, minimised) [id] = key,
    TT_OBJECTIVE_TABLE(NAME)
#undef NAME
};

static const int objective_minimised[] = {
#define SENSE(id, key, minimised) [id] = minimised,
    TT_OBJECTIVE_TABLE(SENSE)
#undef SENSE
};

const char *tt_objective_name(tt_objective objective) {
  return objective_names[objective];
}

static const struct {
  const char *name;
  const char *unit;
} variable_table[TT_VAR_COUNT] = {
#define ROW(id, key, unit) [id] = {key, unit},
    TT_VARIABLE_TABLE(ROW)
#undef ROW
};

const char *tt_var_name(tt_var_kind kind) { return variable_table[kind].name; }
const char *tt_var_unit(tt_var_kind kind) { return variable_table[kind].unit; }

tt_var_kind tt_var_from_name(const char *name) {
  for (int k = 0; k < TT_VAR_COUNT; ++k) {
    if (strcmp(variable_table[k].name, name) == 0) return (tt_var_kind)k;
  }
  return TT_VAR_COUNT;
}

static const struct {
  const char *name, *quantity, *unit;
  int upper;
  double default_limit;
} constraint_table[TT_CON_COUNT] = {
#define ROW(id, key, quantity, unit, sense, lowest, inclusive, highest, default_limit) \
  [id] = {key, quantity, unit, sense == TT_UPPER, default_limit},
    TT_CONSTRAINT_TABLE(ROW)
#undef ROW
    [TT_CON_LOAD_CASES] = {"arrest_all_load_cases", "load_case_margin", "", 0, 1.0},
    [TT_CON_TAILORING] = {"tailoring", "tailoring_margin", "m", 0, 0.0},
};

int tt_constraint_upper(tt_constraint_kind kind) { return constraint_table[kind].upper; }

const char *tt_constraint_name(tt_constraint_kind kind) { return constraint_table[kind].name; }
const char *tt_constraint_quantity(tt_constraint_kind kind) { return constraint_table[kind].quantity; }
const char *tt_constraint_unit(tt_constraint_kind kind) { return constraint_table[kind].unit; }

const char *tt_sweep_name(tt_sweep_quantity quantity) {
  switch (quantity) {
    case TT_SWEEP_MASS: return "mass";
    case TT_SWEEP_LENGTH: return "length";
    case TT_SWEEP_ELONGATION: return "elongation_at_failure";
    case TT_SWEEP_POWER_LOSS: return "power_loss";
  }
  return "";
}

tt_constraint_kind tt_sweep_constraint(tt_sweep_quantity quantity) {
  switch (quantity) {
    case TT_SWEEP_MASS: return TT_CON_MASS_MAX;
    case TT_SWEEP_LENGTH: return TT_CON_LENGTH_MAX;
    case TT_SWEEP_ELONGATION: return TT_CON_ELONGATION_MAX;
    case TT_SWEEP_POWER_LOSS: return TT_CON_POWER_LOSS_MAX;
  }
  return TT_CON_MASS_MAX;
}

void tt_design_spec_defaults(tt_design_spec *spec) {
  memset(spec, 0, sizeof *spec);
  spec->objective = TT_OBJECTIVE_ENERGY;
  for (int c = 0; c < TT_CON_KEYED; ++c) {
    if (isnan(constraint_table[c].default_limit)) continue;
    spec->enabled[c] = 1;
    spec->limit[c] = constraint_table[c].default_limit;
  }
  spec->enabled[TT_CON_TAILORING] = 1;
  spec->limit[TT_CON_TAILORING] = 0.0;
  spec->safety_factor = TT_DEFAULT_SAFETY_FACTOR;
  spec->algorithm = TT_DEFAULT_ALGORITHM;
  spec->local_algorithm = TT_DEFAULT_LOCAL_ALGORITHM;
  spec->max_evaluations = TT_DEFAULT_MAX_EVALUATIONS;
  spec->relative_tolerance = TT_DEFAULT_RELATIVE_TOLERANCE;
  spec->seed = TT_DEFAULT_SEED;
  spec->recheck_tolerance = TT_DEFAULT_RECHECK_TOLERANCE;
  spec->feasibility_tolerance = TT_DEFAULT_FEASIBILITY_TOLERANCE;
}

double tt_design_constraint_value(tt_constraint_kind kind, const tt_design_metrics *m) {
  switch (kind) {
    case TT_CON_MASS_MAX: return m->mass_kg;
    case TT_CON_LENGTH_MIN:
    case TT_CON_LENGTH_MAX: return m->length_m;
    case TT_CON_ELONGATION_MAX: return m->elongation_at_failure_m;
    case TT_CON_ELONGATION_RATIO_MAX: return m->elongation_at_failure_m / m->length_m;
    case TT_CON_WORKING_LOAD: return m->first_break_force_N;
    case TT_CON_STRENGTH_RATIO_MIN: return m->strength_ratio;
    case TT_CON_PEAK_FORCE_MAX: return m->ultimate_force_N;
    case TT_CON_ENERGY_MIN: return m->energy_to_failure_J;
    case TT_CON_CRITICAL_VELOCITY_MIN:
      /* a response limit: it holds for the system's case and every load
       * case (steered: by the inertia rule or the truth model) */
      return fmin(isnan(m->inertia_critical_mps) ? m->critical_velocity_mps
                                                 : m->inertia_critical_mps,
                  m->load_case_critical_min);
    case TT_CON_FIRST_BREAK_PROBABILITY_MAX: return m->first_break_probability;
    case TT_CON_ARREST_PROBABILITY_MIN: return m->arrest_probability;
    case TT_CON_ENERGY_QUANTILE_MIN: return m->energy_quantile_J;
    case TT_CON_CRITICAL_VELOCITY_QUANTILE_MIN: return m->critical_velocity_quantile_mps;
    case TT_CON_POWER_LOSS_MAX: return m->power_loss;
    case TT_CON_DIAMETER_MAX: return m->diameter_m;
    case TT_CON_LOAD_CASES: return m->load_case_margin;
    case TT_CON_TAILORING: return m->tailoring_margin_m;
    case TT_CON_COUNT: break;
  }
  return NAN;
}

double tt_design_constraint(const tt_design_spec *spec, tt_constraint_kind kind,
                            const tt_design_metrics *m) {
  if (kind == TT_CON_TAILORING) {
    /* margin relative to the slack, with a hair of room: D > Pp / kp */
    return 1e-9 - m->tailoring_margin_m / m->slack_m;
  }
  const double value = tt_design_constraint_value(kind, m);
  const double limit = spec->limit[kind];
  if (kind == TT_CON_LOAD_CASES && isinf(value) && value > 0) {
    return -1.0; /* no case can fail: met */
  }
  if (kind == TT_CON_FIRST_BREAK_PROBABILITY_MAX) {
    /* a probability that spans decades: its logarithm, which near the limit
     * is the relative excess like every other g (a probability below 1e-300
     * counts as 1e-300, so that g stays finite) */
    return isnan(value) ? (double)NAN : log(fmax(value, 1e-300) / limit);
  }
  return constraint_table[kind].upper ? value / limit - 1.0 : 1.0 - value / limit;
}

const char *tt_design_constraint_state(const tt_design_spec *spec, tt_constraint_kind kind,
                                       const tt_design_metrics *m, double *margin) {
  *margin = -tt_design_constraint(spec, kind, m);
  if (*margin < -tt_design_allowance(spec, kind)) return "violated";
  return *margin <= TT_ACTIVE_MARGIN ? "active" : "inactive";
}

double tt_design_allowance(const tt_design_spec *spec, tt_constraint_kind kind) {
  return kind == TT_CON_TAILORING ? 0.0 : spec->feasibility_tolerance;
}

double tt_design_excess(const tt_design_spec *spec, tt_constraint_kind kind, double g) {
  double v = isfinite(g) ? g - tt_design_allowance(spec, kind) : 1.0;
  /* an untailored chain is no valid tether: worse than any tailored one */
  if (kind == TT_CON_TAILORING && v > 0) v += 1.0;
  return v;
}

double tt_design_violation(const tt_design_spec *spec, const tt_design_metrics *m) {
  double worst = -HUGE_VAL;
  for (int c = 0; c < TT_CON_COUNT; ++c) {
    if (!spec->enabled[c]) continue;
    const tt_constraint_kind kind = (tt_constraint_kind)c;
    worst = fmax(worst, tt_design_excess(spec, kind, tt_design_constraint(spec, kind, m)));
  }
  return worst;
}

double tt_design_objective_value(const tt_design_spec *spec, const tt_design_metrics *m) {
  switch (spec->objective) {
    case TT_OBJECTIVE_ENERGY: return m->energy_to_failure_J;
    case TT_OBJECTIVE_CRITICAL_VELOCITY:
      return isnan(m->inertia_critical_mps) ? m->critical_velocity_mps : m->inertia_critical_mps;
    case TT_OBJECTIVE_ARRESTED_SNAP_ENERGY: return m->arrested_snap_energy_J;
    case TT_OBJECTIVE_MASS: return m->mass_kg;
    case TT_OBJECTIVE_POWER_LOSS: return m->power_loss;
    case TT_OBJECTIVE_ENERGY_QUANTILE: return m->energy_quantile_J;
    case TT_OBJECTIVE_CRITICAL_VELOCITY_QUANTILE: return m->critical_velocity_quantile_mps;
    case TT_OBJECTIVE_COUNT: break;
  }
  return NAN;
}

int tt_objective_minimised(tt_objective objective) { return objective_minimised[objective]; }

int tt_design_better(const tt_design_spec *spec, double a, double b) {
  return tt_objective_minimised(spec->objective) ? a < b : a > b;
}

/* The element's values of a new area of its material (its length kept). */
static void set_area(const tt_material *material, double area, tt_element *e) {
  tt_material_element(material, area, e);
}

/* A new axial rigidity of an element given directly: a dynamic axial
 * rigidity given with it keeps its ratio to the static one (the same
 * material, more or less of it). */
static void set_rigidity(const tt_element *given, double rigidity, tt_element *e) {
  e->axial_rigidity_N = rigidity;
  if (given->dynamic_axial_rigidity_N > 0) {
    e->dynamic_axial_rigidity_N =
        given->dynamic_axial_rigidity_N * (rigidity / given->axial_rigidity_N);
  }
}

void tt_design_apply(const tt_problem *problem, const tt_design_spec *spec, const double *x,
                     tt_chain *chain, double *cells_out) {
  *chain = problem->chain;
  double cells = (double)problem->chain.cells;
  double slack_ratio = -1.0;
  for (size_t k = 0; k < spec->variable_count; ++k) {
    const double v = x[k];
    switch (spec->variables[k].kind) {
      case TT_VAR_CELLS: cells = v; break;
      case TT_VAR_PRIMARY_AREA:
        set_area(tt_problem_element_material(problem, &problem->primary_spec), v, &chain->primary);
        break;
      case TT_VAR_SECONDARY_AREA:
        set_area(tt_problem_element_material(problem, &problem->secondary_spec), v,
                 &chain->secondary);
        break;
      case TT_VAR_CONNECTOR_AREA:
        set_area(tt_problem_element_material(problem, &problem->connector_spec), v,
                 &chain->connector);
        break;
      case TT_VAR_PRIMARY_LENGTH: chain->primary.length_m = v; break;
      case TT_VAR_SECONDARY_LENGTH: chain->secondary.length_m = v; break;
      case TT_VAR_CONNECTOR_LENGTH: chain->connector.length_m = v; break;
      case TT_VAR_SLACK_RATIO: slack_ratio = v; break;
      case TT_VAR_PRIMARY_LOAD: chain->primary.breaking_load_N = v; break;
      case TT_VAR_PRIMARY_RIGIDITY: set_rigidity(&problem->chain.primary, v, &chain->primary); break;
      case TT_VAR_SECONDARY_LOAD: chain->secondary.breaking_load_N = v; break;
      case TT_VAR_SECONDARY_RIGIDITY:
        set_rigidity(&problem->chain.secondary, v, &chain->secondary);
        break;
      case TT_VAR_CONNECTOR_LOAD: chain->connector.breaking_load_N = v; break;
      case TT_VAR_CONNECTOR_RIGIDITY:
        set_rigidity(&problem->chain.connector, v, &chain->connector);
        break;
      case TT_VAR_COUNT: break;
    }
  }
  /* the slack ratio acts after the primary's length is known */
  if (slack_ratio >= 0) chain->secondary.length_m = chain->primary.length_m * (1.0 + slack_ratio);
  const double rounded = floor(cells + 0.5);
  chain->cells = rounded < 1 ? 1 : (size_t)rounded;
  *cells_out = cells;
}

void tt_design_areas(const tt_problem *problem, const tt_design_spec *spec, const double *x,
                     double areas[3]) {
  areas[0] = problem->primary_spec.area_m2;
  areas[1] = problem->secondary_spec.area_m2;
  areas[2] = problem->connector_spec.area_m2;
  for (size_t k = 0; k < spec->variable_count; ++k) {
    switch (spec->variables[k].kind) {
      case TT_VAR_PRIMARY_AREA: areas[0] = x[k]; break;
      case TT_VAR_SECONDARY_AREA: areas[1] = x[k]; break;
      case TT_VAR_CONNECTOR_AREA: areas[2] = x[k]; break;
      default: break;
    }
  }
}

static double variable_value(const tt_problem *problem, tt_var_kind kind) {
  const tt_chain *c = &problem->chain;
  switch (kind) {
    case TT_VAR_CELLS: return (double)c->cells;
    case TT_VAR_PRIMARY_AREA: return problem->primary_spec.area_m2;
    case TT_VAR_SECONDARY_AREA: return problem->secondary_spec.area_m2;
    case TT_VAR_CONNECTOR_AREA: return problem->connector_spec.area_m2;
    case TT_VAR_PRIMARY_LENGTH: return c->primary.length_m;
    case TT_VAR_SECONDARY_LENGTH: return c->secondary.length_m;
    case TT_VAR_CONNECTOR_LENGTH: return c->connector.length_m;
    case TT_VAR_SLACK_RATIO: return c->secondary.length_m / c->primary.length_m - 1.0;
    case TT_VAR_PRIMARY_LOAD: return c->primary.breaking_load_N;
    case TT_VAR_PRIMARY_RIGIDITY: return c->primary.axial_rigidity_N;
    case TT_VAR_SECONDARY_LOAD: return c->secondary.breaking_load_N;
    case TT_VAR_SECONDARY_RIGIDITY: return c->secondary.axial_rigidity_N;
    case TT_VAR_CONNECTOR_LOAD: return c->connector.breaking_load_N;
    case TT_VAR_CONNECTOR_RIGIDITY: return c->connector.axial_rigidity_N;
    case TT_VAR_COUNT: break;
  }
  return NAN;
}

int tt_design_objective_bounded(const tt_design_spec *spec) {
  const int *on = spec->enabled;
  if (spec->objective == TT_OBJECTIVE_MASS || spec->objective == TT_OBJECTIVE_POWER_LOSS) {
    return on[TT_CON_ENERGY_MIN] || on[TT_CON_CRITICAL_VELOCITY_MIN] || on[TT_CON_WORKING_LOAD] ||
           on[TT_CON_LENGTH_MIN] || on[TT_CON_FIRST_BREAK_PROBABILITY_MAX] ||
           on[TT_CON_ARREST_PROBABILITY_MIN] || on[TT_CON_ENERGY_QUANTILE_MIN] ||
           on[TT_CON_CRITICAL_VELOCITY_QUANTILE_MIN];
  }
  /* power_loss_max bounds the diameter times the length (MODEL.md
   * section 15), so every quantity a maximised objective grows with */
  return on[TT_CON_MASS_MAX] || on[TT_CON_ELONGATION_MAX] || on[TT_CON_ELONGATION_RATIO_MAX] ||
         on[TT_CON_LENGTH_MAX] || on[TT_CON_PEAK_FORCE_MAX] || on[TT_CON_POWER_LOSS_MAX];
}

void tt_design_values(const tt_problem *problem, const tt_design_spec *spec, double *x) {
  for (size_t k = 0; k < spec->variable_count; ++k) {
    x[k] = variable_value(problem, spec->variables[k].kind);
  }
}

void tt_design_start(const tt_problem *problem, const tt_design_spec *spec, double *x) {
  for (size_t k = 0; k < spec->variable_count; ++k) {
    const tt_variable *v = &spec->variables[k];
    double value = v->has_start ? v->start : variable_value(problem, v->kind);
    if (!(value >= v->min)) value = v->min;
    if (value > v->max) value = v->max;
    x[k] = value;
  }
}

static void common_metrics(const tt_problem *problem, const tt_chain *chain, double cells,
                           tt_design_metrics *m) {
  const double n = cells;
  tt_tether_cost cost;
  tt_cost_of_chain(problem, chain, cells, &cost);
  m->diameter_m = cost.diameter_m;
  m->power_loss = cost.power_loss;
  m->cells = n;
  m->mass_kg = cost.mass_kg;   /* n l_p + (n + 1) l_c and the elements' masses at n */
  m->length_m = cost.length_m;
  m->strength_ratio = chain->secondary.breaking_load_N / chain->primary.breaking_load_N;
  m->slack_m = tt_chain_slack(chain);
  m->tailoring_margin_m = tt_chain_tailoring_margin(chain, chain->primary.breaking_load_N);
  m->first_break_probability = NAN;
  m->energy_quantile_J = NAN;
  m->critical_velocity_quantile_mps = NAN;
  m->arrest_probability = NAN;
  m->load_case_margin = INFINITY;
  m->load_case_critical_min = INFINITY;
  m->inertia_critical_mps = NAN;
  m->arrested_snap_energy_J = NAN;
}

void tt_reliability_means(const tt_chain *chain, const tt_reliability_spec *spec,
                          double means[3]) {
  const tt_element *elements[3] = {&chain->primary, &chain->secondary, &chain->connector};
  for (int k = 0; k < 3; ++k) {
    double mean = elements[k]->breaking_load_N;
    const double length = elements[k]->length_m;
    if (spec->reference_length_m > 0 && length > 0) {
      mean *= pow(spec->reference_length_m / length, 1.0 / spec->modulus[k]);
    }
    means[k] = mean;
  }
}

void tt_design_reliability_closed_form(const tt_design_spec *spec, const tt_chain *chain,
                                       double cells, tt_design_metrics *m) {
  m->first_break_probability = NAN;
  m->energy_quantile_J = NAN;
  m->critical_velocity_quantile_mps = NAN;
  m->arrest_probability = NAN;
  if (!spec->reliability.present || !spec->enabled[TT_CON_WORKING_LOAD]) return;
  double means[3];
  tt_reliability_means(chain, &spec->reliability, means);
  m->first_break_probability = tt_weakest_below(spec->limit[TT_CON_WORKING_LOAD], means[0],
                                                spec->reliability.modulus[0], cells);
}

int tt_constraint_sampled(tt_constraint_kind kind) {
  return kind == TT_CON_ARREST_PROBABILITY_MIN || kind == TT_CON_ENERGY_QUANTILE_MIN ||
         kind == TT_CON_CRITICAL_VELOCITY_QUANTILE_MIN;
}

int tt_objective_sampled(tt_objective objective) {
  return objective == TT_OBJECTIVE_ENERGY_QUANTILE ||
         objective == TT_OBJECTIVE_CRITICAL_VELOCITY_QUANTILE;
}

double tt_design_constraint_limit(const tt_design_spec *spec, tt_constraint_kind kind) {
  return kind == TT_CON_TAILORING ? 0.0 : spec->limit[kind];
}

int tt_design_needs_sampling(const tt_design_spec *spec) {
  if (tt_objective_sampled(spec->objective)) return 1;
  for (int k = 0; k < TT_CON_COUNT; ++k) {
    if (spec->enabled[k] && tt_constraint_sampled((tt_constraint_kind)k)) return 1;
  }
  return 0;
}

int tt_design_needs_reliability(const tt_design_spec *spec) {
  return tt_design_needs_sampling(spec) || spec->enabled[TT_CON_FIRST_BREAK_PROBABILITY_MAX];
}

static tt_status check_metrics(const tt_design_metrics *m) {
  const double sum = m->energy_to_failure_J + m->critical_velocity_mps + m->mass_kg + m->length_m +
                     m->elongation_at_failure_m + m->first_break_force_N + m->ultimate_force_N +
                     m->strength_ratio + m->tailoring_margin_m;
  return isfinite(sum) ? TT_OK : TT_ERR_NONFINITE;
}

/* What model `type` sees of `chain` (model.h): a search model identical
 * cells at the real count *cells, a re-check model whole cells and the
 * problem's strength realisation (*strengths, NULL without scatter; the
 * caller destroys it). */
static tt_status model_view(const tt_problem *problem, const tt_model_type *type,
                            const tt_chain *chain, double *cells, tt_strengths **strengths) {
  *strengths = NULL;
  if (type->real_cells) return TT_OK;
  *cells = (double)chain->cells;
  if (!problem->scatter.enabled) return TT_OK;
  return tt_strengths_draw(chain, &problem->scatter, strengths, NULL);
}

/* The compliance c_0 of the chain's first stage at `cells` cells. */
static double first_stage_compliance(const tt_chain *chain, double cells) {
  return tt_stage_compliance(cells, 0, tt_element_compliance(&chain->primary),
                             tt_element_compliance(&chain->secondary),
                             chain->has_connector
                                 ? (cells + 1.0) * tt_element_compliance(&chain->connector)
                                 : 0.0);
}

/* The least critical velocity / snap velocity over the problem's load
 * cases, by the prepared model (MODEL.md section 12): a tensioned case
 * starts at d0 = Feff c_0 on the first stage (c_0 at the model's cell
 * count), and has no equilibrium, margin 0, when Feff reaches the first
 * stage's threshold. */
static tt_status load_case_margin(const tt_problem *problem, const tt_model *model,
                                  const tt_chain *chain, const tt_strengths *strengths,
                                  double cells, tt_design_metrics *m) {
  m->load_case_margin = INFINITY;
  m->load_case_critical_min = INFINITY;
  tt_stage first;
  tt_chain_stage(chain, strengths, 0, &first);
  const double c0 = first_stage_compliance(chain, cells);
  for (size_t k = 0; k < problem->load_case_count; ++k) {
    const tt_load_case *c = &problem->load_cases[k];
    tt_system system;
    tt_load_case_system(problem, c, &system);
    const double force = tt_system_effective_force(&system);
    double d0 = 0.0;
    if (c->tensioned) {
      if (!(force < first.threshold_N)) {
        m->load_case_margin = 0.0;
        m->load_case_critical_min = 0.0;
        continue;
      }
      d0 = force * c0;
    }
    double critical;
    const tt_status status = tt_model_critical_velocity_from(
        model, tt_system_reduced_mass(&system), force, d0, &critical);
    if (status != TT_OK) return status;
    m->load_case_critical_min = fmin(m->load_case_critical_min, critical);
    if (c->snap_velocity_mps > 0) {
      m->load_case_margin = fmin(m->load_case_margin, critical / c->snap_velocity_mps);
    }
  }
  return TT_OK;
}

tt_status tt_design_evaluate(const tt_problem *problem, const tt_model_type *type,
                             const tt_chain *chain, double cells, tt_design_metrics *m) {
  /* a search model sees identical cells at a real count; a re-check model
   * whole cells and the problem's strength realisation */
  const int nominal = type->real_cells;
  if (!nominal) cells = (double)chain->cells;
  common_metrics(problem, chain, cells, m);
  tt_strengths *strengths = NULL;
  int untailored = 0;
  if (!nominal && problem->scatter.enabled) {
    tt_status status = tt_strengths_draw(chain, &problem->scatter, &strengths, NULL);
    if (status != TT_OK) return status;
    m->tailoring_margin_m =
        tt_chain_tailoring_margin(chain, strengths->primary_N[chain->cells - 1]);
    untailored = !(m->tailoring_margin_m > 0);
  }
  tt_model model;
  tt_model_capacity cap;
  tt_status status =
      tt_model_prepare(&model, type, chain, strengths, cells, &problem->models, NULL);
  if (status == TT_OK) status = tt_model_capacity_of(&model, &cap);
  if (status == TT_OK) {
    m->energy_to_failure_J = cap.energy_to_failure_J;
    m->elongation_at_failure_m = cap.elongation_at_failure_m;
    m->first_break_force_N = cap.first_break_force_N;
    m->ultimate_force_N = cap.ultimate_force_N;
    const tt_system *system = &problem->system;
    status = tt_model_critical_velocity(&model, tt_system_reduced_mass(system),
                                        tt_system_effective_force(system),
                                        &m->critical_velocity_mps);
    const double v = m->critical_velocity_mps;
    m->arrested_snap_energy_J = 0.5 * tt_system_reduced_mass(system) * v * v +
                                tt_system_effective_force(system) * m->elongation_at_failure_m;
  }
  tt_model_release(&model);
  tt_strengths_destroy(strengths);
  if (status != TT_OK) return status;
  status = check_metrics(m);
  /* the numbers are there, but the model does not hold for this chain */
  return status == TT_OK && untailored ? TT_ERR_TAILORING : status;
}

tt_status tt_design_evaluate_approx(const tt_problem *problem, const tt_chain *chain, double cells,
                                    tt_design_metrics *m) {
  return tt_design_evaluate(problem, tt_model_for_role(TT_ROLE_SEARCH), chain, cells, m);
}

tt_status tt_design_evaluate_exact(const tt_problem *problem, const tt_chain *chain,
                                   tt_design_metrics *m) {
  return tt_design_evaluate(problem, tt_model_for_role(TT_ROLE_REFERENCE), chain,
                            (double)chain->cells, m);
}

const tt_model_type *tt_design_model(const tt_design_spec *spec, tt_model_role role) {
  if (role == TT_ROLE_TRUTH && spec != NULL && spec->truth_model != NULL) return spec->truth_model;
  return tt_model_for_role(role);
}

const char *tt_design_constraint_judge(const tt_design_spec *spec, tt_constraint_kind kind,
                                       int truth_answered) {
  const int velocity = kind == TT_CON_CRITICAL_VELOCITY_MIN || kind == TT_CON_LOAD_CASES;
  if (velocity && tt_design_steered(spec)) {
    return truth_answered ? tt_design_model(spec, TT_ROLE_TRUTH)->title : "inertia rule";
  }
  if (kind == TT_CON_FIRST_BREAK_PROBABILITY_MAX) return "closed form (Weibull)";
  if (kind == TT_CON_ARREST_PROBABILITY_MIN || kind == TT_CON_ENERGY_QUANTILE_MIN ||
      kind == TT_CON_CRITICAL_VELOCITY_QUANTILE_MIN) {
    return "Monte Carlo (the re-check)";
  }
  return tt_design_model(spec, TT_ROLE_REFERENCE)->title;
}

int tt_design_steered(const tt_design_spec *spec) {
  return spec != NULL && spec->truth_model != NULL && spec->truth_model->needs_system;
}

double tt_design_truth_correction(const tt_design_spec *spec, size_t index) {
  const double c = spec->truth_correction[index];
  return c >= 1.0 ? c : 1.0;
}

/* The reduced mass of the relative motion with the tether's kinetic
 * energy in it: the tether moving with the linear profile between its
 * ends (the lumped model's starting state) adds m_t/3 to each end mass
 * and m_t/6 to their coupling, and the relative mode of the mass matrix
 * [[A, C], [C, B]] has the inertia (AB - C^2) / (A + B + 2C) (MODEL.md
 * section 14).  An infinite station mass leaves A - C^2/B -> A. */
static double rayleigh_reduced_mass(const tt_system *system, double tether_kg) {
  const double a = system->airborne_mass_kg + tether_kg / 3.0;
  const double c = tether_kg / 6.0;
  if (isinf(system->station_mass_kg)) return a;
  const double b = system->station_mass_kg + tether_kg / 3.0;
  return (a * b - c * c) / (a + b + 2.0 * c);
}

/* A load case's contribution to load_case_margin: critical / snap
 * velocity; a case at rest (snap 0) contributes 0 when its critical
 * velocity is 0 (the steady forces alone break it) and nothing (+inf)
 * otherwise. */
static double case_margin(double snap_mps, double critical_mps) {
  if (snap_mps > 0) return critical_mps / snap_mps;
  return critical_mps > 0 ? (double)INFINITY : 0.0;
}

double tt_design_truth_overshoot(const tt_design_spec *spec, size_t index) {
  const double d = spec->truth_overshoot[index];
  return d > 0 ? d : 2.0;
}

double tt_inertia_velocity(const tt_inertia_case *c, double overshoot) {
  const double d1 = c->f1_N * c->c0_mpn;
  const double d0 = c->d0_m;
  /* a just-taut start: the step of the steady force overshoots by
   * `overshoot` (2 massless); a tensioned one starts in equilibrium */
  const double work = c->slack ? d1 * d1 / (2.0 * c->c0_mpn) - 0.5 * overshoot * c->force_N * d1
                               : (d1 * d1 - d0 * d0) / (2.0 * c->c0_mpn) - c->force_N * (d1 - d0);
  return work > 0 ? sqrt(2.0 * work / c->mu_kg) : 0.0;
}

double tt_inertia_overshoot_for(const tt_inertia_case *c, double velocity) {
  if (!c->slack || !(c->force_N > 0)) return NAN;
  const double d1 = c->f1_N * c->c0_mpn;
  return (c->f1_N - c->mu_kg * velocity * velocity / d1) / c->force_N;
}

tt_status tt_design_inertia_cases(const tt_problem *problem, const tt_design_spec *spec,
                                  const tt_model_type *type, const tt_chain *chain, double cells,
                                  tt_inertia_case *out) {
  if (type->needs_system) return TT_ERR_RANGE;
  tt_strengths *strengths;
  const tt_status view = model_view(problem, type, chain, &cells, &strengths);
  if (view != TT_OK) return view;
  tt_design_metrics common;
  common_metrics(problem, chain, cells, &common);
  tt_stage first;
  tt_chain_stage(chain, strengths, 0, &first);
  tt_strengths_destroy(strengths);
  const double c0 = first_stage_compliance(chain, cells);
  for (size_t k = 0; k <= problem->load_case_count; ++k) {
    tt_system system = problem->system;
    int slack = 1;
    if (k > 0) {
      const tt_load_case *c = &problem->load_cases[k - 1];
      tt_load_case_system(problem, c, &system);
      slack = !c->tensioned;
    }
    tt_inertia_case *e = &out[k];
    e->slack = slack;
    e->f1_N = first.threshold_N;
    e->c0_mpn = c0;
    e->force_N = tt_system_effective_force(&system);
    e->mu_kg = rayleigh_reduced_mass(&system, common.mass_kg);
    /* a tensioned case starts in the steady forces' equilibrium; a force
     * at or above the threshold breaks a primary at rest */
    e->d0_m = slack ? 0.0 : fmin(e->force_N, e->f1_N) * c0;
    e->overshoot = slack && spec != NULL ? tt_design_truth_overshoot(spec, k) : 2.0;
    e->velocity_mps = tt_inertia_velocity(e, e->overshoot);
    if (!isfinite(e->velocity_mps)) return TT_ERR_NONFINITE;
  }
  return TT_OK;
}

/* The steered view of a massless evaluation: the inertia rule's critical
 * velocities, each divided by its correction, in place of the model's. */
static tt_status steer_metrics(const tt_problem *problem, const tt_design_spec *spec,
                               const tt_model_type *type, const tt_chain *chain, double cells,
                               tt_design_metrics *m) {
  tt_inertia_case cases[1 + TT_LOAD_CASES_MAX];
  const tt_status status = tt_design_inertia_cases(problem, spec, type, chain, cells, cases);
  if (status != TT_OK) return status;
  double critical[1 + TT_LOAD_CASES_MAX];
  for (size_t k = 0; k <= problem->load_case_count; ++k) {
    critical[k] = cases[k].velocity_mps / tt_design_truth_correction(spec, k);
  }
  tt_design_set_case_velocities(problem, critical, m);
  const double vc = critical[0];
  m->arrested_snap_energy_J =
      0.5 * tt_system_reduced_mass(&problem->system) * vc * vc +
      tt_system_effective_force(&problem->system) * cases[0].f1_N * cases[0].c0_mpn;
  return TT_OK;
}

void tt_design_set_case_velocities(const tt_problem *problem, const double *critical,
                                   tt_design_metrics *m) {
  m->inertia_critical_mps = critical[0];
  m->load_case_critical_min = INFINITY;
  m->load_case_margin = INFINITY;
  for (size_t k = 0; k < problem->load_case_count; ++k) {
    const double v = critical[k + 1];
    m->load_case_critical_min = fmin(m->load_case_critical_min, v);
    m->load_case_margin =
        fmin(m->load_case_margin, case_margin(problem->load_cases[k].snap_velocity_mps, v));
  }
}

int tt_design_needs_load_cases(const tt_design_spec *spec, const tt_problem *problem) {
  return problem->load_case_count > 0 &&
         (spec->enabled[TT_CON_LOAD_CASES] || spec->enabled[TT_CON_CRITICAL_VELOCITY_MIN]);
}

tt_status tt_design_evaluate_load_cases(const tt_problem *problem, const tt_model_type *type,
                                        const tt_chain *chain, double cells,
                                        tt_design_metrics *m) {
  tt_strengths *strengths;
  const tt_status view = model_view(problem, type, chain, &cells, &strengths);
  if (view != TT_OK) return view;
  tt_model model;
  tt_status status =
      tt_model_prepare(&model, type, chain, strengths, cells, &problem->models, NULL);
  if (status == TT_OK) status = load_case_margin(problem, &model, chain, strengths, cells, m);
  tt_model_release(&model);
  tt_strengths_destroy(strengths);
  return status;
}

tt_status tt_design_evaluate_for(const tt_problem *problem, const tt_design_spec *spec,
                                 const tt_model_type *type, const tt_chain *chain, double cells,
                                 tt_design_metrics *m) {
  tt_status status = tt_design_evaluate(problem, type, chain, cells, m);
  if (status != TT_OK && status != TT_ERR_TAILORING) return status;
  if (tt_design_steered(spec) && !type->needs_system) {
    const tt_status steered = steer_metrics(problem, spec, type, chain, cells, m);
    if (steered != TT_OK) return steered;
  } else if (tt_design_needs_load_cases(spec, problem)) {
    const tt_status cases = tt_design_evaluate_load_cases(problem, type, chain, cells, m);
    if (cases != TT_OK) return cases;
  }
  tt_design_reliability_closed_form(spec, chain, type->real_cells ? cells : (double)chain->cells,
                                    m);
  return status;
}

void tt_design_working_load(const tt_design_spec *spec, const tt_problem *problem,
                            double *load_N, double *safety_factor, const char **source) {
  if (spec != NULL && spec->present && spec->enabled[TT_CON_WORKING_LOAD]) {
    *load_N = spec->working_load_N;
    *safety_factor = spec->safety_factor;
    *source = "design.constraints.working_load";
    return;
  }
  *load_N = problem->system.airborne_force_N;
  *safety_factor = 1.0;
  *source = "system.airborne_force";
}

double tt_design_conventional_margin(const tt_design_spec *spec, const tt_problem *problem,
                                     const tt_chain *chain, double cells) {
  if (spec == NULL || !spec->present || !spec->enabled[TT_CON_FIRST_BREAK_PROBABILITY_MAX] ||
      !spec->reliability.present || !spec->enabled[TT_CON_WORKING_LOAD]) {
    return 1.0;
  }
  const double load = spec->limit[TT_CON_WORKING_LOAD];
  const double limit = spec->limit[TT_CON_FIRST_BREAK_PROBABILITY_MAX];
  /* the probability falls as the rod's nominal load rises: bisect the
   * factor on [1, 1e6] (in the logarithm) for the least that meets it */
  double low = 1.0, high = 1e6;
  tt_conventional rod;
  for (int k = 0; k < 200; ++k) {
    const double factor = k == 0 ? low : sqrt(low * high);
    tt_conventional_sized(problem, chain, cells, spec->working_load_N, spec->safety_factor,
                          factor, &rod);
    if (!rod.present) return 1.0;
    double means[3];
    tt_reliability_means(&rod.chain, &spec->reliability, means);
    const double p = tt_weakest_below(load, means[0], spec->reliability.modulus[0],
                                      (double)rod.chain.cells);
    if (k == 0) {
      if (p <= limit) return 1.0;
      continue;
    }
    if (p <= limit) {
      high = factor;
    } else {
      low = factor;
    }
    if (high / low - 1.0 < 1e-13) break;
  }
  return high;
}

double tt_design_rod_cap(const tt_design_spec *spec) {
  return spec != NULL && spec->present && spec->enabled[TT_CON_PEAK_FORCE_MAX]
             ? spec->limit[TT_CON_PEAK_FORCE_MAX]
             : (double)INFINITY;
}

tt_status tt_design_cost_compare(const tt_design_spec *spec, const tt_problem *problem,
                                 const tt_chain *chain, const tt_strengths *strengths,
                                 double cells, const tt_model_type *only,
                                 tt_cost_comparison *out, const char **source) {
  double load, safety;
  tt_design_working_load(spec, problem, &load, &safety, source);
  const double margin = tt_design_conventional_margin(spec, problem, chain, cells);
  return tt_cost_compare_sized(problem, chain, strengths, cells, load, safety, margin,
                               tt_design_rod_cap(spec), only, out);
}
