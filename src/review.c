/* review.c: the design review report (contents in review.h). */
#define _POSIX_C_SOURCE 200809L
#include "review.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "atomic_file.h"
#include "figure.h"
#include "model.h"
#include "optimize.h"
#include "path.h"
#include "plausibility.h"
#include "reliability.h"
#include "schema.h"
#include "strength.h"
#include "utf8.h"
#include "versions.h"

/* ---- time histories as arrays ------------------------------------------ */

typedef struct {
  double *t, *d, *p; /* time [s], elongation [m], force [kN] */
  size_t count, capacity;
  int failed;
} trace;

static int trace_add(trace *tr, double t, double d, double p) {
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

static void trace_free(trace *tr) {
  free(tr->t);
  free(tr->d);
  free(tr->p);
  memset(tr, 0, sizeof *tr);
}

/* Samples one phase: its start when the force jumped there, `interior`
 * points inside, its end. */
static int sample_phase(trace *tr, const tt_snap_setup *setup, const tt_phase *ph, int jumped,
                        int interior) {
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
static int collect(const tt_model *model, const tt_snap_setup *setup, trace *tr) {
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

/* ---- the data of a review ------------------------------------------------ */

typedef struct {
  const tt_problem *problem;
  tt_strengths *strengths;
  tt_capacity capacity;
  tt_model_capacity approx_capacity; /* the approximate model's view of the capacity */
  tt_model models[2];        /* [REVIEW_EXACT], [REVIEW_APPROX], prepared for the chain */
  int models_prepared;
  double critical_exact, critical_approx;
  double conventional;      /* NaN without a primary material */
  double conventional_stretch_m;
  double mu, feff;
  int has_snap;
  double u0, u_below, u_above;
  tt_snap_summary at_exact, at_approx, below_exact, below_approx, above_exact, above_approx;
  int has_design;
  const tt_design_spec *design; /* NULL without a design section */
  tt_design_metrics design_exact, design_approx;
  /* pareto rows: point, min, max exact, max approx, marginal */
  double *pareto;
  size_t pareto_rows;
  char pareto_min[32], pareto_max[32];
  /* profile rows: cells, objective approx, objective exact (NaN: not
   * evaluated or infeasible) of the feasible counts */
  int has_reliability;
  const tt_reliability_spec *reliability;
  tt_reliability_result mc;      /* the Monte Carlo of the reliability section */
  double *profile;
  size_t profile_rows;
  size_t profile_counts;         /* every row, feasible or not */
  double profile_min_cells, profile_max_cells;
  char profile_objective[48];
  /* the load cases (problem.h), by both models: the response at the case's
   * snap velocity and its critical velocity (no_equilibrium: a tensioned
   * case whose steady forces alone break the tether) */
  /* the optimization job behind it (its optimize.yaml): its status, the
   * messages that say what would make it feasible, and the starting design
   * by both models */
  int has_job;
  char job_status[32];
  char job_messages[8][512];
  size_t job_message_count;
  int has_start;
  tt_design_point start;
  /* the lumped-mass truth check (lumped.h): its critical velocity and its
   * response at the snap velocity, or why it could not run */
  int has_lumped;
  char lumped_reason[TT_DIAG_MESSAGE_SIZE + 64];
  double critical_lumped;
  tt_snap_summary at_lumped;
  tt_model_stats lumped_stats;
  double transit_s;
  size_t case_count;
  struct {
    int no_equilibrium;
    tt_snap_summary exact, approx;
    double critical_exact, critical_approx;
  } cases[TT_LOAD_CASES_MAX];
} review_data;

enum { REVIEW_EXACT = 0, REVIEW_APPROX = 1 };
enum { REVIEW_PARETO_COLUMNS = 5 };

static tt_status summary_at(const review_data *r, double u, int which, tt_snap_summary *out) {
  tt_snap_setup setup;
  tt_status s = tt_snap_setup_init(&setup, &r->problem->chain, r->strengths, &r->problem->system,
                                   u, NULL);
  if (s != TT_OK) return s;
  return tt_model_summary(&r->models[which], &setup, out);
}

/* Appends one row of `width` doubles to a growing row-major table;
 * 0 when memory runs out (the table is left as it was). */
static int table_append(double **rows, size_t *count, size_t *capacity, size_t width,
                        const double *values) {
  if (*count == *capacity) {
    const size_t grown = *capacity ? 2 * *capacity : 64;
    double *bigger = realloc(*rows, grown * width * sizeof *bigger);
    if (bigger == NULL) return 0;
    *rows = bigger;
    *capacity = grown;
  }
  memcpy(&(*rows)[width * *count], values, width * sizeof *values);
  *count += 1;
  return 1;
}

/* Splits a CSV line in place into at most `max` fields; returns the count. */
static size_t csv_fields(char *line, char **fields, size_t max) {
  size_t n = 0;
  line[strcspn(line, "\r\n")] = '\0';
  for (char *p = line; n < max;) {
    fields[n++] = p;
    char *comma = strchr(p, ',');
    if (comma == NULL) break;
    *comma = '\0';
    p = comma + 1;
  }
  return n;
}

/* pareto.csv: point, <minimized>, <maximized>, <maximized>_approx, gap,
 * marginal, ...: the first four and the marginal (NaN where empty, the
 * first point). */
static tt_status read_pareto(review_data *r, const char *path, tt_diag *diag) {
  FILE *f = fopen(path, "r");
  if (f == NULL) return tt_diag_set(diag, TT_ERR_IO, path, 0, 0, "cannot read this Pareto table");
  char line[8192];
  size_t capacity = 0;
  int header = 1;
  tt_status status = TT_OK;
  while (fgets(line, sizeof line, f) != NULL) {
    char *fields[8];
    const size_t n = csv_fields(line, fields, 8);
    if (header) {
      if (n < 6) {
        status = tt_diag_set(diag, TT_ERR_INVALID, path, 1, 1, "not a pareto.csv header");
        break;
      }
      snprintf(r->pareto_min, sizeof r->pareto_min, "%s", fields[1]);
      snprintf(r->pareto_max, sizeof r->pareto_max, "%s", fields[2]);
      header = 0;
      continue;
    }
    if (n < 6) continue;
    double v[REVIEW_PARETO_COLUMNS];
    int ok = 1;
    for (int k = 0; k < 4; ++k) ok &= sscanf(fields[k], "%lf", &v[k]) == 1;
    if (!ok) continue;
    if (sscanf(fields[5], "%lf", &v[4]) != 1) v[4] = NAN;
    if (!table_append(&r->pareto, &r->pareto_rows, &capacity, REVIEW_PARETO_COLUMNS, v)) {
      status = tt_diag_set(diag, TT_ERR_NOMEM, path, 0, 0, "out of memory");
      break;
    }
  }
  fclose(f);
  return status;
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
  return node != NULL && node->type == YAML_SCALAR_NODE ? (const char *)node->data.scalar.value
                                                        : NULL;
}

/* optimize.yaml (what optimize_report.c writes) beside the reviewed
 * optimum: the status, the infeasibility messages and the start's
 * variables (all of the design's, or no start).  A file that does not
 * parse is an error; missing keys just leave the parts out. */
static tt_status read_job(review_data *r, const char *path, tt_diag *diag) {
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
  yaml_node_t *root = yaml_document_get_root_node(&doc);
  const char *job_status = yaml_text(yaml_value(&doc, root, "status"));
  if (job_status != NULL) {
    r->has_job = 1;
    snprintf(r->job_status, sizeof r->job_status, "%s", job_status);
  }
  yaml_node_t *infeasibility = yaml_value(&doc, root, "infeasibility");
  if (infeasibility != NULL && infeasibility->type == YAML_MAPPING_NODE) {
    for (yaml_node_pair_t *pair = infeasibility->data.mapping.pairs.start;
         pair < infeasibility->data.mapping.pairs.top && r->job_message_count < 8; ++pair) {
      const char *message = yaml_text(yaml_value(&doc, yaml_document_get_node(&doc, pair->value),
                                                 "message"));
      if (message != NULL) {
        snprintf(r->job_messages[r->job_message_count++], sizeof r->job_messages[0], "%s",
                 message);
      }
    }
  }
  yaml_node_t *vars = yaml_value(&doc, yaml_value(&doc, root, "start"), "variables");
  if (r->has_design && vars != NULL) {
    const tt_design_spec *spec = r->design;
    double x[TT_VAR_COUNT] = {0};
    size_t found = 0;
    for (size_t k = 0; k < spec->variable_count; ++k) {
      const char *text = yaml_text(yaml_value(&doc, vars, tt_var_name(spec->variables[k].kind)));
      char *end = NULL;
      if (text != NULL) x[k] = strtod(text, &end);
      if (text != NULL && end != text && *end == '\0' && isfinite(x[k])) ++found;
    }
    if (found == spec->variable_count) {
      status = tt_design_point_assess(r->problem, spec, x, &r->start);
      r->has_start = status == TT_OK && r->start.exact_ok;
    }
  }
  yaml_document_delete(&doc);
  yaml_parser_delete(&parser);
  free(data);
  if (status != TT_OK) return tt_diag_set(diag, status, path, 0, 0, "out of memory assessing its start");
  return TT_OK;
}

/* profile.csv: cells, <objective>_approx, <objective>_exact, ...,
 * feasible_approx, feasible_exact.  Keeps the counts feasible by the exact
 * model where it was evaluated, else by the approximate one. */
static tt_status read_profile(review_data *r, const char *path, tt_diag *diag) {
  FILE *f = fopen(path, "r");
  if (f == NULL) return tt_diag_set(diag, TT_ERR_IO, path, 0, 0, "cannot read this profile table");
  char line[16384];
  char *fields[64];
  size_t capacity = 0, columns = 0, row = 0;
  tt_status status = TT_OK;
  while (status == TT_OK && fgets(line, sizeof line, f) != NULL) {
    ++row;
    const size_t n = csv_fields(line, fields, 64);
    if (row == 1) {
      const size_t len = n >= 2 ? strlen(fields[1]) : 0;
      if (n < 5 || strcmp(fields[0], "cells") != 0 || len < 8 ||
          strcmp(fields[1] + len - 7, "_approx") != 0 ||
          strcmp(fields[n - 1], "feasible_exact") != 0) {
        status = tt_diag_set(diag, TT_ERR_INVALID, path, 1, 1, "not a profile.csv header");
        break;
      }
      snprintf(r->profile_objective, sizeof r->profile_objective, "%.*s", (int)(len - 7), fields[1]);
      columns = n;
      continue;
    }
    if (n != columns) {
      status = tt_diag_set(diag, TT_ERR_INVALID, path, row, 1, "%zu fields where the header has %zu",
                           n, columns);
      break;
    }
    const double row_cells = strtod(fields[0], NULL);
    if (r->profile_counts == 0 || row_cells < r->profile_min_cells) r->profile_min_cells = row_cells;
    if (r->profile_counts == 0 || row_cells > r->profile_max_cells) r->profile_max_cells = row_cells;
    r->profile_counts += 1;
    const int exact_known = fields[n - 1][0] != '\0';
    const int feasible = exact_known ? strcmp(fields[n - 1], "true") == 0
                                     : strcmp(fields[n - 2], "true") == 0;
    if (!feasible || fields[1][0] == '\0') continue;
    const double v[3] = {row_cells, strtod(fields[1], NULL),
                         fields[2][0] != '\0' ? strtod(fields[2], NULL) : (double)NAN};
    if (!table_append(&r->profile, &r->profile_rows, &capacity, 3, v)) {
      status = tt_diag_set(diag, TT_ERR_NOMEM, path, 0, 0, "out of memory");
      break;
    }
  }
  fclose(f);
  return status;
}

static tt_status gather(review_data *r, const tt_problem *problem, const tt_review_options *options,
                        tt_diag *diag) {
  memset(r, 0, sizeof *r);
  r->problem = problem;
  tt_status s = tt_problem_strengths(problem, &r->strengths, diag);
  if (s != TT_OK) return s;
  const tt_chain *chain = &problem->chain;
  if ((s = tt_chain_capacity(chain, r->strengths, &r->capacity)) != TT_OK) return s;
  r->mu = tt_system_reduced_mass(&problem->system);
  r->feff = tt_system_effective_force(&problem->system);
  r->models_prepared = 1;
  if ((s = tt_model_prepare(&r->models[REVIEW_EXACT], tt_model_for_role(TT_ROLE_REFERENCE), chain,
                            r->strengths, (double)chain->cells, &problem->models, NULL)) != TT_OK ||
      (s = tt_model_prepare(&r->models[REVIEW_APPROX], tt_model_for_role(TT_ROLE_SEARCH), chain,
                            r->strengths, (double)chain->cells, &problem->models, NULL)) != TT_OK ||
      (s = tt_model_critical_velocity(&r->models[REVIEW_EXACT], r->mu, r->feff,
                                      &r->critical_exact)) != TT_OK ||
      (s = tt_model_critical_velocity(&r->models[REVIEW_APPROX], r->mu, r->feff,
                                      &r->critical_approx)) != TT_OK ||
      (s = tt_model_capacity_of(&r->models[REVIEW_APPROX], &r->approx_capacity)) != TT_OK) {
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
  r->u_below = 0.98 * uc;
  r->u_above = 1.02 * uc;
  if ((s = summary_at(r, r->u_below, REVIEW_EXACT, &r->below_exact)) != TT_OK ||
      (s = summary_at(r, r->u_below, REVIEW_APPROX, &r->below_approx)) != TT_OK ||
      (s = summary_at(r, r->u_above, REVIEW_EXACT, &r->above_exact)) != TT_OK ||
      (s = summary_at(r, r->u_above, REVIEW_APPROX, &r->above_approx)) != TT_OK) {
    return s;
  }
  r->has_snap = problem->system.has_snap_velocity;
  if (r->has_snap) {
    r->u0 = problem->system.snap_velocity_mps;
    if ((s = summary_at(r, r->u0, REVIEW_EXACT, &r->at_exact)) != TT_OK ||
        (s = summary_at(r, r->u0, REVIEW_APPROX, &r->at_approx)) != TT_OK) {
      return s;
    }
  }
  /* the truth check with the tether's inertia */
  r->transit_s = tt_chain_transit_time(chain);
  {
    const tt_model_type *truth = tt_design_model(options->design, TT_ROLE_TRUTH);
    tt_model lumped;
    tt_diag local;
    tt_diag_init(&local);
    s = tt_model_prepare(&lumped, truth, chain, r->strengths, (double)chain->cells,
                         &problem->models, &local);
    if (s == TT_OK) {
      tt_snap_setup setup;
      const double u = r->has_snap ? r->u0 : r->u_below;
      s = tt_snap_setup_init(&setup, chain, r->strengths, &problem->system, u, NULL);
      if (s == TT_OK) s = tt_model_critical_velocity_for(&lumped, &setup, &r->critical_lumped);
      if (s == TT_OK) {
        s = tt_model_response(&lumped, &setup, 0.0, NULL, NULL, &r->at_lumped, &r->lumped_stats);
      }
      if (s == TT_OK) {
        r->has_lumped = 1;
      } else {
        snprintf(r->lumped_reason, sizeof r->lumped_reason,
                 "the lumped model did not complete (%s)", tt_status_str(s));
      }
    } else {
      snprintf(r->lumped_reason, sizeof r->lumped_reason, "%s", local.message);
    }
    tt_model_release(&lumped);
    if (s == TT_ERR_NOMEM) return s;
    s = TT_OK;
  }
  /* every load case, by both models */
  r->case_count = problem->load_case_count;
  for (size_t k = 0; k < r->case_count; ++k) {
    const tt_load_case *lc = &problem->load_cases[k];
    tt_system system;
    tt_load_case_system(problem, lc, &system);
    const tt_start_state start = lc->tensioned ? TT_START_TENSIONED : TT_START_SLACK;
    tt_snap_setup setup;
    if (tt_snap_setup_init_state(&setup, &problem->chain, r->strengths, &system,
                                 lc->snap_velocity_mps, start, NULL) != TT_OK) {
      r->cases[k].no_equilibrium = 1;
      continue;
    }
    const double mu = tt_system_reduced_mass(&system), feff = tt_system_effective_force(&system);
    if ((s = tt_model_summary(&r->models[REVIEW_EXACT], &setup, &r->cases[k].exact)) != TT_OK ||
        (s = tt_model_summary(&r->models[REVIEW_APPROX], &setup, &r->cases[k].approx)) != TT_OK ||
        (s = tt_model_critical_velocity_from(&r->models[REVIEW_EXACT], mu, feff,
                                             setup.initial_elongation_m,
                                             &r->cases[k].critical_exact)) != TT_OK ||
        (s = tt_model_critical_velocity_from(&r->models[REVIEW_APPROX], mu, feff,
                                             setup.initial_elongation_m,
                                             &r->cases[k].critical_approx)) != TT_OK) {
      return s;
    }
  }
  if (options->design != NULL && options->design->present) {
    r->has_design = 1;
    r->design = options->design;
    /* both models' view of the design, as the optimizer reports it (with a
     * reliability section: the closed-form first-break probability, and
     * for a design for reliability the sampled quantities on the polish
     * and the re-check samples) */
    double x[TT_VAR_COUNT] = {0};
    tt_design_values(problem, r->design, x);
    tt_design_point point;
    if ((s = tt_design_point_assess(problem, r->design, x, &point)) != TT_OK) {
      return tt_diag_set(diag, s, problem->path, 0, 0, "out of memory assessing the design");
    }
    r->design_approx = point.approx;
    r->design_exact = point.exact;
  }
  if (options->optimize_yaml != NULL && (s = read_job(r, options->optimize_yaml, diag)) != TT_OK) {
    return s;
  }
  if (options->reliability != NULL && options->reliability->present) {
    tt_study study;
    tt_study_init(&study);
    study.reliability = *options->reliability;
    if (r->has_design) study.design = *r->design;
    tt_reliability_options mc = {.threads = 1};
    if ((s = tt_reliability_run(problem, &study, &mc, &r->mc, diag)) != TT_OK) return s;
    r->has_reliability = 1;
    r->reliability = options->reliability;
  }
  if (options->pareto_csv != NULL && (s = read_pareto(r, options->pareto_csv, diag)) != TT_OK) {
    return s;
  }
  if (options->profile_csv != NULL && (s = read_profile(r, options->profile_csv, diag)) != TT_OK) {
    return s;
  }
  if (options->profile_csv != NULL) {
    const double cells = (double)problem->chain.cells;
    if (r->profile_counts == 0 || cells < r->profile_min_cells || cells > r->profile_max_cells) {
      return tt_diag_set(diag, TT_ERR_INVALID, options->profile_csv, 0, 0,
                         "this profile spans %.0f to %.0f cells, not the reviewed design's %zu: "
                         "give the profile.csv of the job whose optimum this is",
                         r->profile_min_cells, r->profile_max_cells, problem->chain.cells);
    }
  }
  return TT_OK;
}

static void release(review_data *r) {
  if (r->models_prepared) {
    tt_model_release(&r->models[REVIEW_EXACT]);
    tt_model_release(&r->models[REVIEW_APPROX]);
  }
  tt_strengths_destroy(r->strengths);
  tt_reliability_result_release(&r->mc);
  free(r->pareto);
  free(r->profile);
}

/* ---- figures ---------------------------------------------------------------- */


static int trace_point(void *user, double elongation_m, double force_N) {
  return trace_add(user, 0, elongation_m, force_N);
}

static tt_status figure_quasi_static(const review_data *r, const char *folder, tt_diag *diag) {
  trace zig = {0}, approx = {0}, conv = {0};
  int ok = tt_model_quasi_static(&r->models[REVIEW_EXACT], trace_point, &zig) &&
           tt_model_quasi_static(&r->models[REVIEW_APPROX], trace_point, &approx);
  char label_exact[96], label_approx[96], label_conv[96];
  snprintf(label_exact, sizeof label_exact, "%s, W = %.4g kJ",
           tt_model_for_role(TT_ROLE_REFERENCE)->curve_label, r->capacity.energy_to_failure_J / 1e3);
  snprintf(label_approx, sizeof label_approx, "%s, W = %.4g kJ",
           tt_model_for_role(TT_ROLE_SEARCH)->curve_label,
           r->approx_capacity.energy_to_failure_J / 1e3);
  tt_series series[3] = {{zig.d, zig.p, zig.count, label_exact, TT_LINE_FIRST},
                         {approx.d, approx.p, approx.count, label_approx, TT_LINE_SECOND},
                         {NULL, NULL, 0, label_conv, TT_LINE_THIRD}};
  size_t count = 2;
  if (ok && isfinite(r->conventional)) {
    const double f = 2.0 * r->conventional / r->conventional_stretch_m; /* W = F e / 2 */
    ok = trace_add(&conv, 0, 0, 0) && trace_add(&conv, 0, r->conventional_stretch_m, f) &&
         trace_add(&conv, 0, r->conventional_stretch_m, 0);
    snprintf(label_conv, sizeof label_conv, "conventional, same mass, W = %.4g kJ",
             r->conventional / 1e3);
    series[2].x = conv.d;
    series[2].y = conv.p;
    series[2].count = conv.count;
    count = 3;
  }
  tt_status status = ok ? TT_OK : tt_diag_set(diag, TT_ERR_NOMEM, folder, 0, 0, "out of memory");
  if (status == TT_OK) {
    tt_panel panel = {"Quasi-static force against elongation", "elongation [m]", "force [kN]",
                      series, count};
    char *path_svg = tt_path_join(folder, "quasi-static.svg");
    status = path_svg ? tt_figure_write_svg(path_svg, &panel, 1, diag) : TT_ERR_NOMEM;
    free(path_svg);
  }
  trace_free(&zig);
  trace_free(&approx);
  trace_free(&conv);
  return status;
}

/* Force and elongation against time at the given velocities, both models. */
static tt_status figure_snap(const review_data *r, const char *folder, const char *file,
                             const char *title, const double *velocities, size_t count,
                             tt_diag *diag) {
  trace traces[4];
  memset(traces, 0, sizeof traces);
  char labels[4][96];
  tt_series force[4], elongation[4];
  size_t n = 0;
  int ok = 1;
  for (size_t v = 0; v < count && ok; ++v) {
    tt_snap_setup setup;
    tt_snap_setup_init(&setup, &r->problem->chain, r->strengths, &r->problem->system,
                       velocities[v], NULL);
    for (int model = 0; model < 2 && ok; ++model) {
      trace *tr = &traces[n];
      ok = collect(&r->models[model ? REVIEW_APPROX : REVIEW_EXACT], &setup, tr);
      snprintf(labels[n], sizeof labels[n], "%s, %.4g m/s%s", model ? "approximate" : "exact",
               velocities[v], tr->failed ? " (fails)" : " (arrested)");
      const tt_line_style style = (tt_line_style)(v == 0 ? (model ? 1 : 0) : (model ? 3 : 2));
      force[n] = (tt_series){tr->t, tr->p, tr->count, labels[n], style};
      elongation[n] = (tt_series){tr->t, tr->d, tr->count, labels[n], style};
      ++n;
    }
  }
  tt_status status = ok ? TT_OK : tt_diag_set(diag, TT_ERR_NOMEM, folder, 0, 0, "out of memory");
  if (status == TT_OK) {
    char top[160];
    snprintf(top, sizeof top, "%s: tether force", title);
    tt_panel panels[2] = {{top, "time [s]", "force [kN]", force, n},
                          {"elongation", "time [s]", "elongation [m]", elongation, n}};
    char *path = tt_path_join(folder, file);
    status = path ? tt_figure_write_svg(path, panels, 2, diag) : TT_ERR_NOMEM;
    free(path);
  }
  for (size_t k = 0; k < 4; ++k) trace_free(&traces[k]);
  return status;
}

/* The label with its unit and the display scale of a Pareto or profile
 * quantity. */
static double quantity_unit(const char *quantity, const char **label) {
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

/* The reviewed design's value of a Pareto or profile quantity (NaN when
 * unknown). */
static double reviewed_value(const review_data *r, const char *quantity) {
  if (strcmp(quantity, "mass") == 0) return r->capacity.mass_kg;
  if (strcmp(quantity, "length") == 0) return r->capacity.length_m;
  if (strcmp(quantity, "elongation_at_failure") == 0) return r->capacity.elongation_at_failure_m;
  if (strcmp(quantity, "energy_to_failure") == 0) return r->capacity.energy_to_failure_J;
  if (strcmp(quantity, "critical_velocity") == 0) return r->critical_exact;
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
static double own_limit(const review_data *r, const char *quantity) {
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

/* The front by both models with its points marked, the file's own limit
 * on the swept quantity and the reviewed design, and the region left of
 * the lightest feasible point, where no design is feasible, marked. */
static tt_status figure_pareto(const review_data *r, const char *folder, tt_diag *diag) {
  const size_t n = r->pareto_rows;
  const char *xl, *yl;
  const double sx = quantity_unit(r->pareto_min, &xl), sy = quantity_unit(r->pareto_max, &yl);
  double *x = malloc(n * sizeof *x), *ye = malloc(n * sizeof *ye), *ya = malloc(n * sizeof *ya);
  tt_status status = TT_OK;
  if (x == NULL || ye == NULL || ya == NULL) {
    status = tt_diag_set(diag, TT_ERR_NOMEM, folder, 0, 0, "out of memory");
  } else {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (size_t i = 0; i < n; ++i) {
      x[i] = sx * r->pareto[REVIEW_PARETO_COLUMNS * i + 1];
      ye[i] = sy * r->pareto[REVIEW_PARETO_COLUMNS * i + 2];
      ya[i] = sy * r->pareto[REVIEW_PARETO_COLUMNS * i + 3];
      lo = fmin(lo, fmin(ye[i], ya[i]));
      hi = fmax(hi, fmax(ye[i], ya[i]));
    }
    tt_series series[6];
    size_t count = 0;
    series[count++] = (tt_series){x, ye, n, "front, exact model", TT_LINE_FIRST};
    series[count++] = (tt_series){x, ya, n, "front, approximate model", TT_LINE_SECOND};
    series[count++] = (tt_series){x, ye, n, "optimized points", TT_MARKER_DOT};
    /* left of the lightest point no design meets the other constraints */
    double wall_x[2] = {x[0], x[0]}, wall_y[2] = {lo, hi};
    char wall[96];
    snprintf(wall, sizeof wall, "below %.4g: no feasible design", x[0]);
    series[count++] = (tt_series){wall_x, wall_y, 2, wall, TT_LINE_FOURTH};
    const double limit = sx * own_limit(r, r->pareto_min);
    double limit_x[2] = {limit, limit}, limit_y[2] = {lo, hi};
    char limit_label[96];
    if (isfinite(limit)) {
      snprintf(limit_label, sizeof limit_label, "the file's limit, %.4g", limit);
      series[count++] = (tt_series){limit_x, limit_y, 2, limit_label, TT_LINE_THIRD};
    }
    double mark_x = sx * reviewed_value(r, r->pareto_min), mark_y = sy * reviewed_value(r, r->pareto_max);
    if (isfinite(mark_x) && isfinite(mark_y)) {
      series[count++] = (tt_series){&mark_x, &mark_y, 1, "the reviewed design", TT_MARKER_CIRCLE};
    }
    tt_panel panel = {"Pareto front", xl, yl, series, count};
    char *path = tt_path_join(folder, "pareto-front.svg");
    status = path ? tt_figure_write_svg(path, &panel, 1, diag) : TT_ERR_NOMEM;
    free(path);
  }
  free(x);
  free(ye);
  free(ya);
  return status;
}

/* The objective of a profile in the units of its figure and table. */
static double profile_scale(const review_data *r, const char **label) {
  return quantity_unit(r->profile_objective, label);
}

/* The reviewed design's objective (exact model; a quantile: the
 * reliability section's Monte Carlo, while the profile is on the search's
 * common sample). */
static double reviewed_objective(const review_data *r) {
  return reviewed_value(r, r->profile_objective);
}

static tt_status figure_profile(const review_data *r, const char *folder, tt_diag *diag) {
  const size_t n = r->profile_rows;
  double *x = malloc(n * sizeof *x), *ya = malloc(n * sizeof *ya);
  double *xe = malloc(n * sizeof *xe), *ye = malloc(n * sizeof *ye);
  tt_status status = TT_OK;
  if (x == NULL || ya == NULL || xe == NULL || ye == NULL) {
    status = tt_diag_set(diag, TT_ERR_NOMEM, folder, 0, 0, "out of memory");
  } else {
    const char *label;
    const double scale = profile_scale(r, &label);
    size_t ne = 0;
    for (size_t i = 0; i < n; ++i) {
      x[i] = r->profile[3 * i];
      ya[i] = scale * r->profile[3 * i + 1];
      if (isfinite(r->profile[3 * i + 2])) {
        xe[ne] = x[i];
        ye[ne++] = scale * r->profile[3 * i + 2];
      }
    }
    double cx = (double)r->problem->chain.cells, cy = scale * reviewed_objective(r);
    double lo = cy, hi = cy;
    for (size_t i = 0; i < n; ++i) {
      lo = fmin(lo, ya[i]);
      hi = fmax(hi, ya[i]);
    }
    double vx[2] = {cx, cx}, vy[2] = {lo, hi};
    char marked[96];
    snprintf(marked, sizeof marked, "the reviewed design (%zu cells)", r->problem->chain.cells);
    tt_series series[4] = {{x, ya, n, "best design at each count, approximate", TT_LINE_SECOND},
                           {xe, ye, ne, "the same designs, exact", TT_LINE_FIRST},
                           {&cx, &cy, 1, marked, TT_MARKER_CIRCLE},
                           {vx, vy, 2, "", TT_LINE_THIRD}};
    tt_panel panel = {"Best objective against the number of cells", "cells", label, series, 4};
    char *path = tt_path_join(folder, "profile.svg");
    status = path ? tt_figure_write_svg(path, &panel, 1, diag) : TT_ERR_NOMEM;
    free(path);
  }
  free(x);
  free(ya);
  free(xe);
  free(ye);
  return status;
}

/* The empirical distribution of one quantity of the Monte Carlo at 201
 * evenly spaced probabilities (x: the value scaled, y: the probability). */
static int empirical(const review_data *r, int which, double scale, double *x, double *y) {
  const size_t n = r->mc.samples;
  double *v = malloc(n * sizeof *v);
  if (v == NULL) return 0;
  for (size_t k = 0; k < n; ++k) {
    const tt_realisation *z = &r->mc.realisations[k];
    v[k] = which == 0 ? z->energy_to_failure_J : z->critical_velocity_mps;
  }
  tt_values_sort(v, n);
  for (int j = 0; j <= 200; ++j) {
    y[j] = j / 200.0;
    x[j] = scale * tt_empirical_quantile(v, n, y[j]);
  }
  free(v);
  return 1;
}

static tt_status figure_reliability(const review_data *r, const char *folder, tt_diag *diag) {
  double x[201], y[201], fx[201], fy[201];
  if (!empirical(r, 0, 1e-6, x, y) || !empirical(r, 1, 1.0, fx, fy)) {
    return tt_diag_set(diag, TT_ERR_NOMEM, folder, 0, 0, "out of memory");
  }
  /* the nominal energy and the quantile as vertical lines */
  const double nominal = 1e-6 * r->capacity.energy_to_failure_J;
  const double quantile = 1e-6 * r->mc.energy_to_failure.quantile;
  double nx[2] = {nominal, nominal}, qx[2] = {quantile, quantile}, vy[2] = {0, 1};
  char nominal_label[96], quantile_label[96], curve_label[96];
  snprintf(curve_label, sizeof curve_label, "%zu realisations, Weibull modulus %.3g",
           r->mc.samples, r->reliability->modulus[0]);
  snprintf(nominal_label, sizeof nominal_label, "nominal (no scatter), %.4g MJ", nominal);
  snprintf(quantile_label, sizeof quantile_label, "%.3g quantile, %.4g MJ", r->mc.quantile, quantile);
  /* a marker on the nominal line, so that it stands clear of the frame */
  double mx = nominal, my = 0.9;
  tt_series energy[4] = {{x, y, 201, curve_label, TT_LINE_FIRST},
                         {nx, vy, 2, nominal_label, TT_LINE_SECOND},
                         {qx, vy, 2, quantile_label, TT_LINE_THIRD},
                         {&mx, &my, 1, "", TT_MARKER_CIRCLE}};
  tt_panel panel = {"Energy to failure under strength scatter (empirical distribution)",
                    "energy to failure [MJ]", "probability of less", energy, 4};
  char *path = tt_path_join(folder, "reliability.svg");
  tt_status status = path ? tt_figure_write_svg(path, &panel, 1, diag) : TT_ERR_NOMEM;
  free(path);
  if (status != TT_OK) return status;
  /* fragility: the probability that a snap at v fails = P(critical velocity < v) */
  tt_series fragility[2] = {{fx, fy, 201, curve_label, TT_LINE_FIRST},
                            {NULL, NULL, 0, "", TT_LINE_SECOND}};
  double sx[2], sy[2] = {0, 1};
  char snap_label[96];
  size_t count = 1;
  if (r->has_snap) {
    sx[0] = sx[1] = r->u0;
    snprintf(snap_label, sizeof snap_label, "snap velocity %.4g m/s", r->u0);
    fragility[1] = (tt_series){sx, sy, 2, snap_label, TT_LINE_SECOND};
    count = 2;
  }
  tt_panel fpanel = {"Fragility: probability that the tether fails against the snap velocity",
                     "snap velocity [m/s]", "probability of failure", fragility, count};
  path = tt_path_join(folder, "fragility.svg");
  status = path ? tt_figure_write_svg(path, &fpanel, 1, diag) : TT_ERR_NOMEM;
  free(path);
  return status;
}

/* ---- the documents ------------------------------------------------------------ */

typedef struct {
  FILE *md, *html;
  const char *folder;
  tt_status status; /* TT_OK, or the first failure, said in diag */
  tt_diag *diag;
} doc;

#define REPLACEMENT_CHARACTER TT_UTF8_REPLACEMENT

/* User text escaped for one of the two reports:
 *   TEXT_HTML     the HTML page (an XML document): the markup characters
 *                 as entities; control characters (which XML 1.0 forbids)
 *                 as U+FFFD;
 *   TEXT_MD       the Markdown file: <, > and & as entities (no raw HTML
 *                 such as <script> passes through a Markdown renderer), |
 *                 escaped (it would end a table cell), control characters
 *                 as U+FFFD;
 *   TEXT_MD_LINE  the same in a table cell or a heading: line ends and
 *                 tabs as spaces.
 * Bytes that are not UTF-8 become U+FFFD in all three. */
typedef enum { TEXT_HTML, TEXT_MD, TEXT_MD_LINE } text_format;

static void escaped_text(FILE *f, const char *text, text_format format) {
  const unsigned char *p = (const unsigned char *)text;
  while (*p) {
    const size_t n = tt_utf8_sequence(p);
    if (*p == '\n' || *p == '\t') {
      fputc(format == TEXT_MD_LINE ? ' ' : *p, f);
      p += 1;
      continue;
    }
    if (n == 0 || *p < 0x20 || *p == 0x7f) {
      fputs(REPLACEMENT_CHARACTER, f);
      p += n > 0 ? n : 1;
      continue;
    }
    switch (*p) {
      case '&': fputs("&amp;", f); break;
      case '<': fputs("&lt;", f); break;
      case '>': fputs("&gt;", f); break;
      case '"': fputs(format == TEXT_HTML ? "&quot;" : "\"", f); break;
      case '|': fputs(format == TEXT_HTML ? "|" : "\\|", f); break;
      default: fwrite(p, 1, n, f);
    }
    p += n;
  }
}

static void html_text(FILE *f, const char *text) { escaped_text(f, text, TEXT_HTML); }

static void md_text(FILE *f, const char *text, int one_line) {
  escaped_text(f, text, one_line ? TEXT_MD_LINE : TEXT_MD);
}

/* Cuts `text` (of size bytes, NUL-terminated) back to a whole UTF-8
 * character when vsnprintf truncated it. */
static void utf8_trim(char *text, size_t size) {
  size_t length = strnlen(text, size);
  if (length + 1 < size) return; /* not truncated */
  while (length > 0 && ((unsigned char)text[length - 1] & 0xc0) == 0x80) --length;
  if (length > 0 && (unsigned char)text[length - 1] >= 0xc0) --length;
  text[length] = '\0';
}

static void heading(doc *d, int level, const char *id, const char *text) {
  fprintf(d->md, "\n%.*s ", level, "####");
  md_text(d->md, text, 1);
  fprintf(d->md, "\n\n");
  fprintf(d->html, "<h%d id=\"%s\">", level, id);
  html_text(d->html, text);
  fprintf(d->html, "</h%d>\n", level);
}

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static void paragraph(doc *d, const char *format, ...) {
  char text[2048];
  va_list args;
  va_start(args, format);
  vsnprintf(text, sizeof text, format, args);
  va_end(args);
  utf8_trim(text, sizeof text);
  md_text(d->md, text, 0);
  fprintf(d->md, "\n\n");
  fprintf(d->html, "<p>");
  html_text(d->html, text);
  fprintf(d->html, "</p>\n");
}

static void table_start(doc *d, const char *id, const char *const *headers, size_t n) {
  fprintf(d->md, "|");
  for (size_t i = 0; i < n; ++i) {
    fputc(' ', d->md);
    md_text(d->md, headers[i], 1);
    fputs(" |", d->md);
  }
  fprintf(d->md, "\n|");
  for (size_t i = 0; i < n; ++i) fprintf(d->md, i == 0 ? "---|" : "---:|");
  fprintf(d->md, "\n");
  fprintf(d->html, "<table id=\"%s\">\n<thead><tr>", id);
  for (size_t i = 0; i < n; ++i) {
    fprintf(d->html, "<th>");
    html_text(d->html, headers[i]);
    fprintf(d->html, "</th>");
  }
  fprintf(d->html, "</tr></thead>\n<tbody>\n");
}

static void table_row(doc *d, const char *const *cells, size_t n) {
  fprintf(d->md, "|");
  for (size_t i = 0; i < n; ++i) {
    fputc(' ', d->md);
    md_text(d->md, cells[i], 1);
    fputs(" |", d->md);
  }
  fprintf(d->md, "\n");
  fprintf(d->html, "<tr>");
  for (size_t i = 0; i < n; ++i) {
    fprintf(d->html, i == 0 ? "<th>" : "<td>");
    html_text(d->html, cells[i]);
    fprintf(d->html, i == 0 ? "</th>" : "</td>");
  }
  fprintf(d->html, "</tr>\n");
}

static void table_end(doc *d) {
  fprintf(d->md, "\n");
  fprintf(d->html, "</tbody></table>\n");
}

/* A two-column row "label | value". */
static void row2(doc *d, const char *label, const char *format, ...) {
  char value[256];
  va_list args;
  va_start(args, format);
  vsnprintf(value, sizeof value, format, args);
  va_end(args);
  const char *cells[2] = {label, value};
  table_row(d, cells, 2);
}

static void figure(doc *d, const char *id, const char *file, const char *caption) {
  fprintf(d->md, "![%s](%s)\n\n*%s*\n\n", caption, file, caption);
  fprintf(d->html, "<figure id=\"%s\">\n", id);
  char *path = tt_path_join(d->folder, file);
  FILE *svg = path ? fopen(path, "r") : NULL;
  if (svg == NULL && d->status == TT_OK) {
    /* the page would lack the figure just written: the review fails */
    d->status = path == NULL ? tt_diag_set(d->diag, TT_ERR_NOMEM, d->folder, 0, 0, "out of memory")
                             : tt_diag_set(d->diag, TT_ERR_IO, path, 0, 0,
                                           "cannot read the figure back into review.html: %s",
                                           strerror(errno));
  }
  free(path);
  if (svg != NULL) {
    /* the SVG element itself: drop the XML declaration and the DOCTYPE
     * (which may span lines), which have no place inside HTML */
    char line[4096];
    int in_doctype = 0, started = 0;
    while (fgets(line, sizeof line, svg) != NULL) {
      if (!started && strncmp(line, "<?xml", 5) == 0) continue;
      if (!started && strncmp(line, "<!DOCTYPE", 9) == 0) in_doctype = 1;
      if (in_doctype) {
        if (strchr(line, '>') != NULL) in_doctype = 0;
        continue;
      }
      started = 1;
      /* ids are global to the page: give this figure's its own prefix */
      for (const char *q = line; *q; ++q) {
        if (strncmp(q, "id=\"", 4) == 0) {
          fprintf(d->html, "id=\"%s-", id);
          q += 3;
        } else if (strncmp(q, "url(#", 5) == 0) {
          fprintf(d->html, "url(#%s-", id);
          q += 4;
        } else if (strncmp(q, "href=\"#", 7) == 0) {
          fprintf(d->html, "href=\"#%s-", id);
          q += 6;
        } else {
          fputc(*q, d->html);
        }
      }
    }
    if (ferror(svg) && d->status == TT_OK) {
      d->status = tt_diag_set(d->diag, TT_ERR_IO, d->folder, 0, 0,
                              "cannot read the figure %s back into review.html", file);
    }
    fclose(svg);
  }
  fprintf(d->html, "<figcaption>");
  html_text(d->html, caption);
  fprintf(d->html, "</figcaption>\n</figure>\n");
}

static double rel(double a, double e) {
  if (a == e) return 0.0;
  return e != 0 ? (a - e) / fabs(e) : HUGE_VAL;
}

static void compare_row(doc *d, const char *label, double exact, double approx) {
  char e[64], a[64], g[64];
  snprintf(e, sizeof e, "%.6g", exact);
  snprintf(a, sizeof a, "%.6g", approx);
  snprintf(g, sizeof g, "%+.2e", rel(approx, exact));
  const char *cells[4] = {label, e, a, g};
  table_row(d, cells, 4);
}

static void element_rows(doc *d, const review_data *r, const char *name,
                         const tt_element_spec *spec, const tt_element *e) {
  const tt_material *m = tt_problem_element_material(r->problem, spec);
  char label[64];
  snprintf(label, sizeof label, "%s", name);
  char value[256];
  if (m != NULL) {
    snprintf(value, sizeof value, "%s, area %.6g m², length %.6g m", m->name, spec->area_m2, e->length_m);
  } else {
    snprintf(value, sizeof value, "given directly, length %.6g m", e->length_m);
  }
  row2(d, label, "%s; EA %.6g N, breaking load %.6g N, %.6g kg/m", value, e->axial_rigidity_N,
       e->breaking_load_N, e->linear_density_kgpm);
}

static void write_documents(doc *d, const review_data *r, const tt_review_options *options) {
  const tt_problem *p = r->problem;
  const tt_chain *c = &p->chain;
  const tt_system *s = &p->system;
  char title[256];
  snprintf(title, sizeof title, "Design review: %s", p->name);
  fprintf(d->md, "# ");
  md_text(d->md, title, 1);
  fprintf(d->md, "\n\n");
  fprintf(d->html,
          "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n<title>");
  html_text(d->html, title);
  fprintf(d->html,
          "</title>\n<style>\nbody { font-family: sans-serif; max-width: 860px; margin: 2em auto; "
          "color: #111; }\ntable { border-collapse: collapse; margin: 1em 0; font-size: 0.9em; }\nth, td { border: "
          "1px solid #888; padding: 0.25em 0.6em; text-align: right; }\nth:first-child { "
          "text-align: left; }\nfigure { margin: 1.5em 0; }\nfigure svg { width: 100%%; height: "
          "auto; }\nfigcaption { font-style: italic; }\n.verdict { border-left: 4px solid #333; "
          "padding-left: 1em; }\n</style>\n</head>\n<body>\n<h1>");
  html_text(d->html, title);
  fprintf(d->html, "</h1>\n");
  if (p->description != NULL) {
    /* whole, however long: the user's text */
    md_text(d->md, p->description, 0);
    fprintf(d->md, "\n\n");
    fprintf(d->html, "<p>");
    html_text(d->html, p->description);
    fprintf(d->html, "</p>\n");
  }
  /* the revision line: what exactly is reviewed, by what */
  paragraph(d, "Revision: %s, SHA-256 %.16s, reviewed with tether %s%s%s.", p->path, p->sha256,
            TT_VERSION, options->date != NULL ? " on " : "",
            options->date != NULL ? options->date : "");

  /* verdict first: what the board reads */
  heading(d, 2, "verdict", "Verdict");
  fprintf(d->html, "<div class=\"verdict\">\n");
  const double uc = r->critical_exact;
  if (r->has_snap) {
    const int arrests = r->at_exact.outcome == TT_OUTCOME_ARRESTED;
    paragraph(d,
              "At its snap velocity of %.6g m/s the tether %s (exact model): %zu of %zu primaries "
              "break, the peak force is %.6g N and the elongation reaches %.6g m. The critical "
              "velocity is %.6g m/s, %.3g times the snap velocity%s.",
              r->u0, arrests ? "arrests the kite" : "does NOT arrest the kite: it fails completely",
              r->at_exact.broken_primaries, c->cells, r->at_exact.peak_force_N,
              r->at_exact.max_elongation_m, uc, uc / r->u0,
              arrests ? "" : ", so the design is not safe for this snap");
  } else {
    paragraph(d, "The file gives no snap velocity. The critical velocity is %.6g m/s: every faster "
                 "snap breaks the tether, every slower one is arrested.", uc);
  }
  const double slack_ratio = tt_chain_slack(c) / c->primary.length_m;
  const double gap_critical = rel(r->critical_approx, uc);
  double gap_response = 0;
  if (r->has_snap) {
    gap_response = fmax(fabs(rel(r->at_approx.max_elongation_m, r->at_exact.max_elongation_m)),
                        fabs(rel(r->at_approx.end_time_s, r->at_exact.end_time_s)));
  }
  /* the validated domain of the approximate model, and the 2 % the
   * command line's --model approx warning allows outside it */
  tt_model_domain validity;
  tt_model_domain_of(tt_model_for_role(TT_ROLE_SEARCH), &r->problem->chain, &r->problem->system,
                     &validity);
  const int outside = validity.outside;
  const int off = !(fabs(gap_critical) <= TT_DOMAIN_WARNING_GAP);
  char domain[300];
  snprintf(domain, sizeof domain,
           "This tether lies outside the approximate model's validated domain (%s)", validity.why);
  char agreement[128];
  if (fabs(gap_critical) < 1e-9) {
    snprintf(agreement, sizeof agreement, "agrees with the exact one (both put the energy "
                                          "barrier at complete failure)");
  } else {
    snprintf(agreement, sizeof agreement, "differs from the exact one by %+.2g %%",
             100 * gap_critical);
  }
  const int close = fabs(gap_critical) <= 0.01 && gap_response <= 0.05;
  if (outside) {
    paragraph(d, "The approximate model's critical velocity %s. %s%s", agreement, domain,
              off ? ", and here the model is off: trust the exact model, not the approximate one."
                  : "; for this design the two models agree, but the numbers to use are the exact "
                    "model's.");
  } else {
    paragraph(d, "The approximate model's critical velocity %s. %s", agreement,
              close ? "The approximate model can be trusted for this design's critical velocity "
                      "and response (its elongation and end time at the snap velocity within 5 % "
                      "of the exact ones); any other quantity beyond 5 % is named below."
                    : "Use the exact model's numbers for this design.");
  }
  if (r->has_snap) {
    paragraph(d, "At the snap velocity the approximate model's elongation and end time are "
                 "within %.2g %% of the exact model's.", 100 * gap_response);
  }
  {
    /* every quantity of the comparison table beyond the approximate
     * model's stated accuracy, 5 %, named with its difference */
    const tt_model_capacity *ac = &r->approx_capacity;
    const struct {
      const char *label;
      double exact, approx;
      int shown;
    } rows[] = {
        {"the critical velocity", uc, r->critical_approx, 1},
        {"the energy to failure", r->capacity.energy_to_failure_J, ac->energy_to_failure_J, 1},
        {"the elongation at failure", r->capacity.elongation_at_failure_m,
         ac->elongation_at_failure_m, 1},
        {"the first break force", r->capacity.first_break_force_N, ac->first_break_force_N, 1},
        {"the ultimate force", r->capacity.ultimate_force_N, ac->ultimate_force_N, 1},
        {"the peak force at the snap velocity", r->at_exact.peak_force_N,
         r->at_approx.peak_force_N, r->has_snap},
        {"the elongation at the snap velocity", r->at_exact.max_elongation_m,
         r->at_approx.max_elongation_m, r->has_snap},
        {"the end time at the snap velocity", r->at_exact.end_time_s, r->at_approx.end_time_s,
         r->has_snap},
        {"the dissipated energy at the snap velocity", r->at_exact.dissipated_energy_J,
         r->at_approx.dissipated_energy_J, r->has_snap},
    };
    char list[1024] = "";
    size_t used = 0;
    for (size_t k = 0; k < sizeof rows / sizeof *rows; ++k) {
      if (!rows[k].shown) continue;
      const double gap = rel(rows[k].approx, rows[k].exact);
      if (!(fabs(gap) > 0.05)) continue;
      const int w = isfinite(gap) ? snprintf(list + used, sizeof list - used, "%s%s (%+.2g %%)",
                                             used ? ", " : "", rows[k].label, 100 * gap)
                                  : snprintf(list + used, sizeof list - used, "%s%s",
                                             used ? ", " : "", rows[k].label);
      if (w > 0 && (size_t)w < sizeof list - used) used += (size_t)w;
    }
    if (used > 0) {
      paragraph(d, "Beyond its stated accuracy of 5 %% the approximate model differs from the "
                   "exact one in %s: take %s from the exact model.",
                list, strchr(list, ',') != NULL ? "these" : "it");
    }
  }
  if (r->has_design) {
    const tt_design_spec *spec = r->design;
    char violated[512] = "";
    size_t used = 0;
    for (int k = 0; k < TT_CON_COUNT; ++k) {
      if (!spec->enabled[k]) continue;
      const tt_constraint_kind kind = (tt_constraint_kind)k;
      if (!(tt_design_excess(spec, kind, tt_design_constraint(spec, kind, &r->design_exact)) > 0)) continue;
      const int w = snprintf(violated + used, sizeof violated - used, "%s%s", used ? ", " : "",
                             tt_constraint_name(kind));
      if (w > 0 && (size_t)w < sizeof violated - used) used += (size_t)w;
    }
    if (used == 0) {
      paragraph(d, "The design meets every constraint of its design section by the exact model "
                   "(feasibility tolerance %.3g relative to each limit).",
                spec->feasibility_tolerance);
    } else {
      paragraph(d, "The design is INFEASIBLE: by the exact model it violates %s (see Constraints). "
                   "Where it comes from an optimization, it is the least violating design found, "
                   "not a design to build; optimize.md says what would make the problem feasible.",
                violated);
    }
  }
  if (r->case_count > 0) {
    size_t arrested = 0, closest = r->case_count, damaged = r->case_count;
    double worst = -1;
    char failing[512] = "";
    size_t used = 0;
    for (size_t k = 0; k < r->case_count; ++k) {
      const tt_load_case *lc = &p->load_cases[k];
      const int ok = !r->cases[k].no_equilibrium &&
                     r->cases[k].exact.outcome == TT_OUTCOME_ARRESTED;
      if (ok) {
        arrested += 1;
        if (damaged == r->case_count ||
            r->cases[k].exact.broken_primaries > r->cases[damaged].exact.broken_primaries) {
          damaged = k;
        }
      } else {
        const int w = snprintf(failing + used, sizeof failing - used, "%s%s", used ? ", " : "",
                               lc->name);
        if (w > 0 && (size_t)w < sizeof failing - used) used += (size_t)w;
      }
      const double u = r->cases[k].no_equilibrium ? (double)INFINITY
                       : r->cases[k].critical_exact > 0
                           ? lc->snap_velocity_mps / r->cases[k].critical_exact
                           : (double)INFINITY;
      if (u > worst) {
        worst = u;
        closest = k;
      }
    }
    char damage[256] = "";
    if (damaged < r->case_count) {
      snprintf(damage, sizeof damage, " The worst damage a survived case leaves: %zu of %zu "
               "primaries broken (%s), peak force %.6g N.",
               r->cases[damaged].exact.broken_primaries, c->cells, p->load_cases[damaged].name,
               r->cases[damaged].exact.peak_force_N);
    }
    char nearest[192] = "";
    if (closest < r->case_count && isfinite(worst)) {
      snprintf(nearest, sizeof nearest, "; the closest to failure is %s, at %.3g of its critical "
               "velocity", p->load_cases[closest].name, worst);
    }
    paragraph(d, "Of its %zu load cases the tether arrests %zu by the exact model%s%s%s%s.%s",
              r->case_count, arrested, used ? " (it FAILS in " : "", failing, used ? ")" : "",
              nearest, damage);
  }
  if (r->has_reliability) {
    const tt_reliability_result *m = &r->mc;
    const double w = r->capacity.energy_to_failure_J;
    char arrest[160] = "", first[160] = "";
    if (m->has_arrest) {
      snprintf(arrest, sizeof arrest, " the snap at %.6g m/s is arrested with probability %.4g "
               "(95 %%: %.4g to %.4g);", r->u0, m->arrest.value, m->arrest.low, m->arrest.high);
    }
    if (m->has_first_break) {
      snprintf(first, sizeof first, " the weakest primary breaks below %.6g N with probability "
               "%.3g.", m->first_break_load_N, m->first_break_probability);
    }
    paragraph(d, "Under strength scatter (Weibull modulus %.3g, %zu realisations) the median tether "
                 "absorbs %.3g %% of the nominal energy to failure and the %.3g quantile %.3g %%;"
                 "%s%s",
              r->reliability->modulus[0], m->samples, 100 * m->energy_to_failure.median / w,
              m->quantile, 100 * m->energy_to_failure.quantile / w, arrest, first[0] ? first : "");
  }
  fprintf(d->html, "</div>\n");

  /* one table of every requirement: the design's constraints and the load
   * cases, by the exact model */
  if (r->has_design || r->case_count > 0) {
    heading(d, 2, "requirements", "Requirements");
    if (r->case_count > 0) {
      paragraph(d, "Every %s load case, by the exact model.  Utilisation is how much of the "
                   "limit is used (value / limit for an upper limit, limit / value for a lower "
                   "one): at most 1 passes.  A load case's limit is its critical velocity, so it "
                   "passes when its snap is arrested; beside it the damage a survived snap "
                   "leaves (the primaries broken) and its peak force; \"no equilibrium\": the "
                   "steady forces alone break a tensioned tether.",
                r->has_design ? "constraint of the design section and every" : "");
    } else {
      paragraph(d, "Every constraint of the design section, by the exact model.  Utilisation is "
                   "how much of the limit is used (value / limit for an upper limit, limit / "
                   "value for a lower one): at most 1 passes.");
    }
    const char *h[8] = {"requirement", "quantity", "value", "limit", "utilisation", "pass",
                        "primaries broken", "peak force [N]"};
    const size_t columns = r->case_count > 0 ? 8 : 6;
    table_start(d, "requirements-table", h, columns);
    if (r->has_job) {
      const int optimized = strcmp(r->job_status, "optimized") == 0;
      const char *cells[8] = {"the optimization job", "status", r->job_status, "optimized", "-",
                              optimized ? "pass" : "FAIL", "", ""};
      table_row(d, cells, columns);
    }
    if (r->has_design) {
      const tt_design_spec *spec = r->design;
      for (int k = 0; k < TT_CON_COUNT; ++k) {
        if (!spec->enabled[k]) continue;
        const tt_constraint_kind kind = (tt_constraint_kind)k;
        double margin;
        tt_design_constraint_state(spec, kind, &r->design_exact, &margin);
        const double value = tt_design_constraint_value(kind, &r->design_exact);
        const double limit = tt_design_constraint_limit(spec, kind);
        const int pass = tt_design_excess(spec, kind, tt_design_constraint(spec, kind,
                                                                            &r->design_exact)) <= 0;
        char vtext[64], ltext[64], utext[64], quantity[80];
        const char *unit = tt_constraint_unit(kind);
        snprintf(quantity, sizeof quantity, "%s%s%s%s", tt_constraint_quantity(kind),
                 unit[0] ? " [" : "", unit, unit[0] ? "]" : "");
        snprintf(vtext, sizeof vtext, "%.6g", value);
        snprintf(ltext, sizeof ltext, "%.6g", limit);
        if (kind == TT_CON_TAILORING || limit == 0 || value == 0) {
          snprintf(utext, sizeof utext, "%s", "-");
        } else {
          snprintf(utext, sizeof utext, "%.4g",
                   tt_constraint_upper(kind) ? value / limit : limit / value);
        }
        const char *cells[8] = {tt_constraint_name(kind), quantity, vtext, ltext, utext,
                                pass ? "pass" : "FAIL", "", ""};
        table_row(d, cells, columns);
      }
    }
    for (size_t k = 0; k < r->case_count; ++k) {
      const tt_load_case *lc = &p->load_cases[k];
      char name[96], vtext[64], ltext[64], utext[64], broken[32], peak[64];
      snprintf(name, sizeof name, "load case %s (%s)", lc->name,
               lc->tensioned ? "tensioned" : "slack");
      snprintf(vtext, sizeof vtext, "%.6g", lc->snap_velocity_mps);
      if (r->cases[k].no_equilibrium) {
        const char *cells[8] = {name, "snap velocity [m/s]", vtext, "no equilibrium", "-",
                                "FAIL", "-", "-"};
        table_row(d, cells, columns);
        continue;
      }
      const tt_snap_summary *e = &r->cases[k].exact;
      snprintf(ltext, sizeof ltext, "%.6g", r->cases[k].critical_exact);
      snprintf(utext, sizeof utext, "%.4g",
               r->cases[k].critical_exact > 0 ? lc->snap_velocity_mps / r->cases[k].critical_exact
                                              : (double)INFINITY);
      snprintf(broken, sizeof broken, "%zu", e->broken_primaries);
      snprintf(peak, sizeof peak, "%.6g", e->peak_force_N);
      const char *cells[8] = {name, "snap velocity [m/s]", vtext, ltext, utext,
                              e->outcome == TT_OUTCOME_ARRESTED ? "pass" : "FAIL",
                              broken, peak};
      table_row(d, cells, columns);
    }
    table_end(d);
    for (size_t k = 0; k < r->job_message_count; ++k) {
      paragraph(d, "What would make it feasible: %s.", r->job_messages[k]);
    }
  }

  /* against the starting design of the job behind it */
  if (r->has_start) {
    heading(d, 2, "start", "Against the starting design");
    paragraph(d, "The optimization job's starting tether (optimize.yaml: start) and the reviewed "
                 "design, by the exact model.");
    const char *hs[3] = {"quantity", "start", "reviewed design"};
    table_start(d, "start-table", hs, 3);
    const tt_design_metrics *a = &r->start.exact;
    const struct {
      const char *label;
      double start, reviewed;
    } rows[] = {
        {"cells", (double)r->start.chain.cells, (double)c->cells},
        {"energy to failure [J]", a->energy_to_failure_J, r->capacity.energy_to_failure_J},
        {"critical velocity [m/s]", a->critical_velocity_mps, r->critical_exact},
        {"mass [kg]", a->mass_kg, r->capacity.mass_kg},
        {"length [m]", a->length_m, r->capacity.length_m},
        {"elongation at failure [m]", a->elongation_at_failure_m,
         r->capacity.elongation_at_failure_m},
        {"first break force [N]", a->first_break_force_N, r->capacity.first_break_force_N},
        {"ultimate force [N]", a->ultimate_force_N, r->capacity.ultimate_force_N},
    };
    for (size_t k = 0; k < sizeof rows / sizeof *rows; ++k) {
      char st[64], rv[64];
      snprintf(st, sizeof st, "%.6g", rows[k].start);
      snprintf(rv, sizeof rv, "%.6g", rows[k].reviewed);
      const char *cells[3] = {rows[k].label, st, rv};
      table_row(d, cells, 3);
    }
    const char *cells[3] = {"meets the design section", tt_design_point_feasible(&r->start) ? "yes" : "no",
                            "see Requirements"};
    table_row(d, cells, 3);
    table_end(d);
  }

  heading(d, 2, "design", "Design");
  const char *h2[2] = {"item", "value"};
  table_start(d, "design-table", h2, 2);
  row2(d, "cells", "%zu", c->cells);
  element_rows(d, r, "primary", &p->primary_spec, &c->primary);
  element_rows(d, r, "secondary", &p->secondary_spec, &c->secondary);
  if (c->has_connector) element_rows(d, r, "connector", &p->connector_spec, &c->connector);
  else row2(d, "connector", "rigid, unbreakable, massless, zero length");
  row2(d, "mass [kg]", "%.6g", r->capacity.mass_kg);
  row2(d, "length [m]", "%.6g", r->capacity.length_m);
  row2(d, "slack D [m]", "%.6g (%.3g %% of the primary's length)", tt_chain_slack(c), 100 * slack_ratio);
  row2(d, "tailoring margin [m]", "%.6g",
       tt_chain_tailoring_margin(c, r->strengths ? r->strengths->primary_N[c->cells - 1]
                                                 : c->primary.breaking_load_N));
  if (p->scatter.enabled) {
    row2(d, "strength scatter", "Weibull modulus %.6g, seed %llu", p->scatter.weibull_modulus,
         (unsigned long long)p->scatter.seed);
  }
  table_end(d);

  heading(d, 2, "system", "System");
  table_start(d, "system-table", h2, 2);
  row2(d, "airborne mass [kg]", "%.6g", s->airborne_mass_kg);
  row2(d, "station mass [kg]", isinf(s->station_mass_kg) ? "fixed anchor" : "%.6g", s->station_mass_kg);
  row2(d, "airborne force [N]", "%.6g", s->airborne_force_N);
  row2(d, "station force [N]", "%.6g", s->station_force_N);
  if (r->has_snap) row2(d, "snap velocity [m/s]", "%.6g", s->snap_velocity_mps);
  row2(d, "station velocity [m/s]", "%.6g", s->station_velocity_mps);
  table_end(d);

  heading(d, 2, "comparison", "Exact and approximate models");
  const char *h4[4] = {"quantity", "exact", "approximate", "difference"};
  table_start(d, "comparison-table", h4, 4);
  compare_row(d, "critical velocity [m/s]", uc, r->critical_approx);
  const tt_model_capacity *ac = &r->approx_capacity;
  compare_row(d, "energy to failure [J]", r->capacity.energy_to_failure_J, ac->energy_to_failure_J);
  if (isfinite(r->conventional)) {
    compare_row(d, "energy gain", r->capacity.energy_to_failure_J / r->conventional,
                ac->energy_to_failure_J / r->conventional);
  }
  compare_row(d, "elongation at failure [m]", r->capacity.elongation_at_failure_m,
              ac->elongation_at_failure_m);
  compare_row(d, "first break force [N]", r->capacity.first_break_force_N, ac->first_break_force_N);
  compare_row(d, "ultimate force [N]", r->capacity.ultimate_force_N,
              ac->ultimate_force_N);
  if (r->has_snap) {
    compare_row(d, "peak force at the snap velocity [N]", r->at_exact.peak_force_N, r->at_approx.peak_force_N);
    compare_row(d, "max elongation at the snap velocity [m]", r->at_exact.max_elongation_m,
                r->at_approx.max_elongation_m);
    compare_row(d, "end time at the snap velocity [s]", r->at_exact.end_time_s, r->at_approx.end_time_s);
    compare_row(d, "dissipated energy at the snap velocity [J]", r->at_exact.dissipated_energy_J,
                r->at_approx.dissipated_energy_J);
  }
  table_end(d);
  if (isfinite(r->conventional)) {
    paragraph(d, "The conventional tether is one uniform rod of the primary's material with the "
                 "same mass and length: it absorbs %.6g J before it breaks.", r->conventional);
  }

  heading(d, 2, "inertia", "Tether inertia");
  {
    const double tether_mass = r->capacity.mass_kg, airborne = p->system.airborne_mass_kg;
    const double response = r->has_snap ? r->at_exact.end_time_s : r->below_exact.end_time_s;
    paragraph(d, "The two models above treat the tether as massless. The lumped-mass model "
                 "(src/MODEL.md section 13) gives every element its mass, so that a snap "
                 "travels along the tether as a stress wave and the energy released at a break "
                 "stays in the chain as waves and vibration. The tether weighs %.4g kg, %.3g x "
                 "the airborne mass; a tension wave needs L/c = %.4g s to cross it, against a "
                 "response time of %.4g s (%.3g crossings).",
              tether_mass, tether_mass / airborne, r->transit_s, response,
              r->transit_s > 0 ? response / r->transit_s : 0.0);
    if (!r->has_lumped) {
      paragraph(d, "The lumped-mass model could not run for this design: %s.", r->lumped_reason);
    } else {
      const char *h3[4] = {"quantity", "massless (exact)", "lumped", "difference"};
      table_start(d, "inertia-table", h3, 4);
      compare_row(d, "critical velocity [m/s]", uc, r->critical_lumped);
      const tt_snap_summary *e = r->has_snap ? &r->at_exact : &r->below_exact;
      const tt_snap_summary *l = &r->at_lumped;
      char ev[64], lv[64];
      snprintf(ev, sizeof ev, "%s", tt_outcome_str(e->outcome));
      snprintf(lv, sizeof lv, "%s", tt_outcome_str(l->outcome));
      const char *out_cells[4] = {r->has_snap ? "outcome at the snap velocity"
                                              : "outcome at 0.98 x the critical velocity",
                                  ev, lv, e->outcome == l->outcome ? "same" : "DIFFERS"};
      table_row(d, out_cells, 4);
      snprintf(ev, sizeof ev, "%zu", e->broken_primaries);
      snprintf(lv, sizeof lv, "%zu", l->broken_primaries);
      const char *b_cells[4] = {"broken primaries", ev, lv, ""};
      table_row(d, b_cells, 4);
      compare_row(d, "peak force [N]", e->peak_force_N, l->peak_force_N);
      compare_row(d, "max elongation [m]", e->max_elongation_m, l->max_elongation_m);
      table_end(d);
      const double dv = rel(r->critical_lumped, uc);
      const double dp = rel(l->peak_force_N, e->peak_force_N);
      const double worst = fmax(fabs(dv), fabs(dp));
      if (e->outcome == l->outcome && worst <= 0.05) {
        paragraph(d, "Verdict: the massless answer holds within %.2g %% (critical velocity %+.2g "
                     "%%, peak force %+.2g %%).",
                  100 * worst, 100 * dv, 100 * dp);
      } else {
        paragraph(d, "Verdict: the massless answer does NOT hold: with its inertia the tether's "
                     "critical velocity is %.4g m/s, %+.3g %% against the massless %.4g m/s%s, "
                     "and the peak force %+.3g %%.",
                  r->critical_lumped, 100 * dv, uc,
                  e->outcome == l->outcome ? ""
                                           : l->outcome == TT_OUTCOME_FAILED
                                               ? "; the snap the massless model arrests fails"
                                               : "; the snap the massless model fails is arrested",
                  100 * dp);
      }
      const tt_model_type *truth = tt_design_model(options->design, TT_ROLE_TRUTH);
      char settings[256] = "", method[256] = "";
      if (truth->options != NULL) {
        tt_model_options_describe(settings, sizeof settings, truth,
                                  tt_model_settings_of(&p->models, truth));
      }
      if (truth->describe_critical != NULL) truth->describe_critical(method, sizeof method);
      paragraph(d, "Lumped model settings: %s (step %.4g s, largest energy-balance residual "
                   "%.2g); the critical velocity is %s (the lumped outcome need not change only "
                   "once with the velocity). Undamped, the energy the massless model loses at a "
                   "break stays in the chain, and its impact on the engaging secondary can break "
                   "it: the damping ratio of a real tether decides how much of the massless "
                   "answer survives.",
                settings, r->lumped_stats.step_s, r->lumped_stats.energy_residual, method);
    }
  }

  heading(d, 2, "figures", "Figures");
  figure(d, "figure-quasi-static", "quasi-static.svg",
         "Quasi-static force against elongation: the exact zig-zag, the approximate three-stage "
         "line and the conventional equal-mass tether, with their energies to failure.");
  if (r->has_snap) {
    figure(d, "figure-snap-velocity", "snap-velocity.svg",
           "Snap response at the snap velocity: tether force and elongation against time, exact "
           "and approximate.");
  }
  figure(d, "figure-snap-critical", "snap-critical.svg",
         "Snap response just below (0.98) and just above (1.02) the critical velocity, exact and "
         "approximate.");

  if (r->pareto_rows > 0) {
    heading(d, 2, "pareto", "Pareto front");
    figure(d, "figure-pareto", "pareto-front.svg",
           "The Pareto front: each point optimized at its limit, by the exact and the approximate "
           "model, with the file's own limit and the reviewed design marked; left of the "
           "lightest point no design meets the other constraints.");
    const char *xl, *yl;
    const double sx = quantity_unit(r->pareto_min, &xl), sy = quantity_unit(r->pareto_max, &yl);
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
    table_start(d, "pareto-table", hp, 5);
    for (size_t i = 0; i < r->pareto_rows; ++i) {
      const double *row = &r->pareto[REVIEW_PARETO_COLUMNS * i];
      char a[32], b[64], e[64], f[64], g[64];
      snprintf(a, sizeof a, "%.0f", row[0]);
      snprintf(b, sizeof b, "%.6g", sx * row[1]);
      snprintf(e, sizeof e, "%.6g", sy * row[2]);
      snprintf(f, sizeof f, "%.6g", sy * row[3]);
      if (isfinite(row[4])) snprintf(g, sizeof g, "%.6g", sy / sx * row[4]);
      else snprintf(g, sizeof g, "%s", "-");
      const char *cells[5] = {a, b, e, f, g};
      table_row(d, cells, 5);
    }
    table_end(d);
  }

  if (r->profile_counts > 0 && r->profile_rows == 0) {
    heading(d, 2, "profile", "Profile over the number of cells");
    paragraph(d, "The optimizer profiled %zu cell counts (%.0f to %.0f) and found no feasible "
                 "design at any of them, so there is no profile to draw.",
              r->profile_counts, r->profile_min_cells, r->profile_max_cells);
  }
  if (r->profile_rows > 0) {
    heading(d, 2, "profile", "Profile over the number of cells");
    figure(d, "figure-profile", "profile.svg",
           "The best objective the optimizer found at every whole cell count (feasible counts "
           "only), by the approximate model and by the exact model, with the reviewed design "
           "marked: how flat or sharp the optimum is.");
    const char *label;
    const double scale = profile_scale(r, &label);
    const double own = scale * reviewed_objective(r);
    if (strstr(r->profile_objective, "quantile") != NULL) {
      paragraph(d, "The objective is a quantile under strength scatter: the profile's values are "
                   "the search's estimates on its common sample of realisations, and lie above "
                   "the truth where the search picked a design for its luck on that sample; the "
                   "reviewed design's value is the re-check's on the reliability section's %zu "
                   "realisations (optimize.yaml: reliability_recheck).",
                r->mc.samples);
    }
    /* the bounds, the reviewed count and the round counts (1, 2, 5 x 10^k)
     * between them, at most 10 rows */
    const size_t n = r->profile_rows;
    size_t rows[16];
    size_t count = 0;
    const double lo = r->profile[0], hi = r->profile[3 * (n - 1)];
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
    targets[nt++] = (double)c->cells;
    for (size_t t = 0; t < nt && count < 10; ++t) {
      size_t best = 0;
      for (size_t i = 1; i < n; ++i) {
        if (fabs(r->profile[3 * i] - targets[t]) < fabs(r->profile[3 * best] - targets[t])) best = i;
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
    char approx_head[96], exact_head[96];
    snprintf(approx_head, sizeof approx_head, "%s, approximate model", label);
    snprintf(exact_head, sizeof exact_head, "%s, exact model", label);
    const char *hq[4] = {"cells", approx_head, exact_head, "exact, against the reviewed design"};
    table_start(d, "profile-table", hq, 4);
    for (size_t k = 0; k < count; ++k) {
      const double *v = &r->profile[3 * rows[k]];
      char a[32], b[64], e[64], f[64];
      snprintf(a, sizeof a, v[0] == (double)c->cells ? "%.0f (reviewed)" : "%.0f", v[0]);
      snprintf(b, sizeof b, "%.6g", scale * v[1]);
      snprintf(e, sizeof e, isfinite(v[2]) ? "%.6g" : "not evaluated", scale * v[2]);
      snprintf(f, sizeof f, isfinite(v[2]) && own != 0 ? "%+.2f %%" : "", 100 * (scale * v[2] - own) / fabs(own));
      const char *cells[4] = {a, b, e, f};
      table_row(d, cells, 4);
    }
    table_end(d);
    if (r->profile_counts > r->profile_rows) {
      paragraph(d, "%zu of the %zu counts profiled (%.0f to %.0f) have no feasible design and are "
                   "left out.",
                r->profile_counts - r->profile_rows, r->profile_counts, r->profile_min_cells,
                r->profile_max_cells);
    }
  }

  if (r->has_reliability) {
    const tt_reliability_result *m = &r->mc;
    const tt_reliability_spec *rs = r->reliability;
    heading(d, 2, "reliability", "Reliability under strength scatter");
    paragraph(d, "%zu realisations (seed %llu): every primary, secondary and connector drawn from "
                 "its Weibull law (moduli %.3g, %.3g, %.3g; mean = the nominal load%s), each walked "
                 "by the exact model.",
              m->samples, (unsigned long long)m->seed, rs->modulus[0], rs->modulus[1],
              rs->modulus[2], rs->reference_length_m > 0 ? ", at the reference length" : "");
    char qhead[64];
    snprintf(qhead, sizeof qhead, "%.3g quantile [95 %%]", m->quantile);
    const char *hr[5] = {"quantity", "nominal", "mean", "median", qhead};
    table_start(d, "reliability-table", hr, 5);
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
      table_row(d, cells, 5);
    }
    table_end(d);
    const char *hp[4] = {"probability", "value", "95 % low", "95 % high"};
    table_start(d, "reliability-probabilities", hp, 4);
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
      table_row(d, cells, 4);
    }
    if (m->has_first_break) {
      char name[128], a[32];
      snprintf(name, sizeof name, "the weakest primary breaks below %.6g N (closed form)",
               m->first_break_load_N);
      snprintf(a, sizeof a, "%.4g", m->first_break_probability);
      const char *cells[4] = {name, a, "", ""};
      table_row(d, cells, 4);
    }
    table_end(d);
    figure(d, "figure-reliability", "reliability.svg",
           "The energy to failure under strength scatter: the empirical distribution of the "
           "realisations, with the nominal value and the quantile marked.");
    figure(d, "figure-fragility", "fragility.svg",
           "Fragility curve: the fraction of realisations whose critical velocity is below a snap "
           "velocity, the probability that a snap at that velocity breaks the tether.");
  }

  /* what the numbers above rest on */
  heading(d, 2, "assumptions", "Assumptions and limits");
  {
    const double tether_mass = r->capacity.mass_kg, airborne = p->system.airborne_mass_kg;
    char mass_note[320];
    snprintf(mass_note, sizeof mass_note,
             "here it weighs %.4g kg, %.3g x the airborne mass%s", tether_mass,
             tether_mass / airborne,
             tether_mass / airborne > 0.1
                 ? ": enough for the tether's own inertia and its stress waves to matter (see "
                   "Tether inertia for the lumped-mass model's check)"
                 : "");
    paragraph(d, "Massless tether: the exact and approximate models carry one force along the "
                 "whole chain at every instant, with no stress waves and no inertia of the tether "
                 "itself (%s).",
              mass_note);
    paragraph(d, "Constant forces: the traction and the brake stay at their values during the "
                 "snap (no aerodynamic damping or control response); a tensioned load case starts "
                 "in the static equilibrium of those forces.");
    paragraph(d, "No damping, creep or splice efficiency: every element is linear elastic up to "
                 "its breaking load as given (terminations and splices at full strength), and "
                 "energy leaves the chain only at breaks.");
    if (r->has_reliability) {
      paragraph(d, "Strength: the numbers above are for nominal breaking loads; the reliability "
                   "section gives the distribution under Weibull scatter (modulus %.3g for the "
                   "primaries, %zu realisations, seed %llu).",
                r->reliability->modulus[0], r->mc.samples,
                (unsigned long long)r->reliability->seed);
    } else if (p->scatter.enabled) {
      paragraph(d, "Strength: one realisation of Weibull scatter (modulus %.3g, seed %llu), not a "
                   "distribution; add a reliability: section for quantiles and probabilities.",
                p->scatter.weibull_modulus, (unsigned long long)p->scatter.seed);
    } else {
      paragraph(d, "Strength: deterministic, every primary breaking at exactly its nominal load; "
                   "real sub-ropes scatter (a reliability: section says by how much that costs).");
    }
    paragraph(d, "The approximate model is the seed's three stages of equal work, validated "
                 "against the exact model for %s (beyond, it has been measured 45 %% off on the "
                 "critical velocity at 20 %% and 0.6 P_p): this design lies %s that domain (%s).",
              validity.limits, outside ? "OUTSIDE" : "inside", validity.measured);
  }

  heading(d, 2, "provenance", "Provenance");
  int major, minor, bugfix;
  tt_version_nlopt(&major, &minor, &bugfix);
  table_start(d, "provenance-table", h2, 2);
  row2(d, "input", "%s", p->path);
  row2(d, "input SHA-256", "%s", p->sha256);
  row2(d, "tool", "tether %s", TT_VERSION);
  row2(d, "libraries", "NLopt %d.%d.%d, libyaml %s", major, minor, bugfix, tt_version_yaml());
  if (r->has_design) row2(d, "optimizer seed", "%llu", (unsigned long long)r->design->seed);
  if (p->scatter.enabled) row2(d, "scatter seed", "%llu", (unsigned long long)p->scatter.seed);
  table_end(d);
  fprintf(d->html, "</body>\n</html>\n");
}

tt_status tt_review_write(const tt_problem *problem, const tt_review_options *options,
                          tt_diag *diag) {
  review_data r;
  /* read everything (the tables beside it included) before making the folder */
  tt_status status = gather(&r, problem, options, diag);
  if (status == TT_OK) status = tt_make_directories(options->folder, diag);
  if (status == TT_OK) status = figure_quasi_static(&r, options->folder, diag);
  if (status == TT_OK && r.has_snap) {
    status = figure_snap(&r, options->folder, "snap-velocity.svg", "At the snap velocity", &r.u0, 1, diag);
  }
  if (status == TT_OK) {
    const double v[2] = {r.u_below, r.u_above};
    status = figure_snap(&r, options->folder, "snap-critical.svg", "Near the critical velocity", v, 2,
                         diag);
  }
  if (status == TT_OK && r.pareto_rows > 0) status = figure_pareto(&r, options->folder, diag);
  if (status == TT_OK && r.profile_rows > 0) status = figure_profile(&r, options->folder, diag);
  if (status == TT_OK && r.has_reliability) status = figure_reliability(&r, options->folder, diag);
  char *md_path = tt_path_join(options->folder, "review.md");
  char *html_path = tt_path_join(options->folder, "review.html");
  if (status == TT_OK && (md_path == NULL || html_path == NULL)) {
    status = tt_diag_set(diag, TT_ERR_NOMEM, options->folder, 0, 0, "out of memory");
  }
  if (status == TT_OK) {
    tt_atomic_file md, html;
    if ((status = tt_atomic_file_open(&md, md_path, diag)) == TT_OK) {
      if ((status = tt_atomic_file_open(&html, html_path, diag)) == TT_OK) {
        doc d = {md.stream, html.stream, options->folder, TT_OK, diag};
        write_documents(&d, &r, options);
        status = tt_atomic_file_finish(&md, d.status, diag);
        if (status == TT_OK) status = tt_atomic_file_commit(&html, diag);
        else tt_atomic_file_abort(&html);
      } else {
        tt_atomic_file_abort(&md);
      }
    }
  }
  free(md_path);
  free(html_path);
  release(&r);
  if (status != TT_OK && diag != NULL && diag->code == TT_OK) {
    tt_diag_set(diag, status, problem->path, 0, 0, "the review could not be computed (%s)",
                tt_status_str(status));
  }
  return status;
}
