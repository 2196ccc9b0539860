/* cmd_critical.c: `tether critical FILE`: the critical snap velocity. */
#include <stdio.h>

#include "cli.h"
#include "model.h"
#include "yaml_out.h"

static const char *critical_help =
    "usage: tether critical FILE [--model MODEL] [--progress]\n"
    "\n"
    "Critical snap velocity [m/s]: the smallest snap velocity at which the\n"
    "tether fails completely, and first_break_velocity, the smallest at which a\n"
    "primary breaks (the critical one where that break is complete failure).\n"
    "The massless models (every faster snap fails, every slower one is\n"
    "arrested) find both from the energy balance along the quasi-static path;\n"
    "a model with tether inertia, whose outcome need not change once with the\n"
    "velocity, by a scan whose resolution it states (resolution, beside\n"
    "relative_tolerance).  Prints YAML: model, critical_velocity,\n"
    "first_break_velocity, and the snap_velocity margin when the file gives\n"
    "one (critical / snap velocity).  With --model both: approx:, exact: and\n"
    "difference: (approx - exact, relative) mappings.  With a load_cases:\n"
    "list, also load_cases:, for each case its initial_state, snap_velocity,\n"
    "critical_velocity and first_break_velocity (from its own forces and\n"
    "start: a tensioned case from the steady forces' equilibrium) and\n"
    "velocity_margin (critical / snap velocity; not for a case at rest).\n"
    "\n"
    "  --model MODEL  ";
/* after the registered models' names */
static const char *critical_help_tail =
    ", or both (the search and the\n"
    "                 reference model); default: the reference model\n"
    "  --progress     the scan's progress on stderr even when it is not a\n"
    "                 terminal (on a terminal it is shown anyway)\n";

int tt_cmd_critical(int argc, char **argv) {
  const char *file = NULL;
  cli_model model = cli_model_reference();
  int progress = 0;
  const cli_option_spec flags[] = {
      {"--model", CLI_OPTION_MODEL_OR_BOTH, &model, 0, 0},
      {"--progress", CLI_OPTION_FLAG, &progress, 0, 0},
  };
  char names[256], help[2048];
  tt_model_names(names, sizeof names);
  snprintf(help, sizeof help, "%s%s%s", critical_help, names, critical_help_tail);
  int code = TT_EXIT_OK;
  if (cli_parse("critical", help, argc, argv, flags, sizeof flags / sizeof *flags, &file,
                &code) != 0) {
    return code;
  }
  return cli_critical(file, model, progress);
}

/* The progress line of a scan on stderr. */
typedef struct {
  cli_progress line;
  size_t before, last; /* responses of the searches before this one, and of this one */
} critical_progress;

static void show_progress(void *user, const tt_model_progress *p) {
  critical_progress *c = user;
  if (p->responses < c->last) c->before += c->last; /* the next case's search */
  c->last = p->responses;
  cli_progress_stage(&c->line, p->stage);
  cli_progress_show(&c->line, "critical: %s, arrested up to %.4g m/s (limit %.4g), %zu responses, "
                              "%.1f s",
                    p->stage, p->velocity_mps, p->limit_mps, c->before + p->responses,
                    cli_progress_elapsed_s(&c->line));
}

/* The critical velocity of the chosen model, or with both the search
 * model's in *approx and the reference model's in *exact; *failed names
 * the model that failed. */
static tt_status critical_of(const cli_case *c, cli_model model, const tt_system *system,
                             tt_start_state start, critical_progress *progress,
                             tt_model_critical *approx, tt_model_critical *exact,
                             const tt_model_type **failed) {
  tt_model_progress_fn fn = progress != NULL ? show_progress : NULL;
  if (!model.both) {
    *failed = model.model;
    return cli_case_critical_found(c, model.model, system, start, fn, progress, exact);
  }
  *failed = tt_model_for_role(TT_ROLE_SEARCH);
  tt_status status = cli_case_critical_found(c, *failed, system, start, fn, progress, approx);
  if (status == TT_OK) {
    *failed = tt_model_for_role(TT_ROLE_REFERENCE);
    status = cli_case_critical_found(c, *failed, system, start, fn, progress, exact);
  }
  return status;
}

/* One model's keys: critical and first-break velocity, and how a scanned
 * one was found. */
static void write_found(tt_yaml_out *y, const tt_model_type *type, const tt_model_critical *f) {
  tt_yaml_out_double(y, "critical_velocity", f->critical_mps);
  tt_yaml_out_double(y, "first_break_velocity", f->first_break_mps);
  if (type->critical_tolerance > 0) {
    /* found by a search on the outcome, to this tolerance */
    tt_yaml_out_double(y, "relative_tolerance", type->critical_tolerance);
  }
  if (f->resolution > 0) tt_yaml_out_double(y, "resolution", f->resolution);
  tt_model_discretisation_write(y, f->segments_per_element, f->segments_converged);
}

/* load_cases: every case's critical velocity by the chosen model (or both). */
static tt_status write_load_cases(tt_yaml_out *y, const cli_case *c, cli_model model,
                                  critical_progress *progress, const tt_model_type **failed) {
  const tt_problem *p = c->problem;
  tt_yaml_out_begin_map(y, "load_cases");
  for (size_t k = 0; k < p->load_case_count; ++k) {
    const tt_load_case *lc = &p->load_cases[k];
    tt_system system;
    tt_load_case_system(p, lc, &system);
    const tt_start_state start = lc->tensioned ? TT_START_TENSIONED : TT_START_SLACK;
    tt_model_critical approx = {0, 0, 0, 0, -1}, exact = {0, 0, 0, 0, -1};
    const tt_status status =
        critical_of(c, model, &system, start, progress, &approx, &exact, failed);
    if (status != TT_OK) return status;
    tt_yaml_out_begin_map(y, lc->name);
    tt_yaml_out_string(y, "initial_state", tt_start_state_str(start));
    tt_yaml_out_double(y, "snap_velocity", lc->snap_velocity_mps);
    if (model.both) {
      tt_yaml_out_double(y, "critical_velocity_approx", approx.critical_mps);
      tt_yaml_out_double(y, "critical_velocity_exact", exact.critical_mps);
      tt_yaml_out_double(y, "difference",
                         cli_relative_difference(approx.critical_mps, exact.critical_mps));
      tt_yaml_out_double(y, "first_break_velocity_approx", approx.first_break_mps);
      tt_yaml_out_double(y, "first_break_velocity_exact", exact.first_break_mps);
    } else {
      tt_yaml_out_double(y, "critical_velocity", exact.critical_mps);
      tt_yaml_out_double(y, "first_break_velocity", exact.first_break_mps);
      /* the case's own discretisation (auto may choose another k per case) */
      tt_model_discretisation_write(y, exact.segments_per_element, exact.segments_converged);
    }
    /* a case at rest has no margin to state */
    if (lc->snap_velocity_mps > 0) {
      tt_yaml_out_double(y, "velocity_margin", exact.critical_mps / lc->snap_velocity_mps);
    }
    tt_yaml_out_end_map(y);
  }
  tt_yaml_out_end_map(y);
  return TT_OK;
}

/* The summary of the system's case (and, after it, the load cases). */
static void write_system(tt_yaml_out *y, const cli_case *c, cli_model model,
                         const tt_system *system, const tt_model_critical *approx,
                         const tt_model_critical *exact) {
  tt_yaml_out_string(y, "model", cli_model_name(model));
  cli_write_model_settings(y, c, model);
  if (model.both) {
    tt_yaml_out_begin_map(y, "approx");
    write_found(y, tt_model_for_role(TT_ROLE_SEARCH), approx);
    tt_yaml_out_end_map(y);
    tt_yaml_out_begin_map(y, "exact");
    write_found(y, tt_model_for_role(TT_ROLE_REFERENCE), exact);
    tt_yaml_out_end_map(y);
    tt_yaml_out_begin_map(y, "difference");
    tt_yaml_out_double(y, "critical_velocity",
                       cli_relative_difference(approx->critical_mps, exact->critical_mps));
    tt_yaml_out_end_map(y);
    return;
  }
  write_found(y, model.model, exact); /* the chosen model's */
  if (system->has_snap_velocity) {
    tt_yaml_out_double(y, "snap_velocity", system->snap_velocity_mps);
    tt_yaml_out_double(y, "velocity_margin", exact->critical_mps / system->snap_velocity_mps);
  }
}

int cli_critical(const char *file, cli_model model, int progress) {
  int code = TT_EXIT_OK;
  cli_case c;
  code = cli_case_load(file, &c);
  if (code != TT_EXIT_OK) return code;
  if (!model.both && (code = cli_model_check(&c, model.model)) != TT_EXIT_OK) {
    cli_case_release(&c);
    return code;
  }
  critical_progress shown = {.before = 0, .last = 0};
  cli_progress_start(&shown.line, progress);
  critical_progress *watch = shown.line.wanted ? &shown : NULL;
  const tt_system *system = &c.problem->system;
  tt_model_critical approx = {0, 0, 0, 0, -1}, exact = {0, 0, 0, 0, -1};
  const tt_model_type *failed = NULL;
  const tt_status status =
      critical_of(&c, model, system, TT_START_SLACK, watch, &approx, &exact, &failed);
  if (status != TT_OK) {
    cli_progress_end(&shown.line);
    cli_print_model_failure(file, failed, status);
    code = TT_EXIT_FAILED;
  } else {
    tt_yaml_out y;
    tt_yaml_out_start(&y, stdout);
    write_system(&y, &c, model, system, &approx, &exact);
    const tt_status cases = c.problem->load_case_count > 0
                                ? write_load_cases(&y, &c, model, watch, &failed)
                                : TT_OK;
    cli_progress_end(&shown.line);
    if (cases != TT_OK) {
      if (cases == TT_ERR_BUDGET || cases == TT_ERR_NOMEM) {
        cli_print_model_failure(file, failed, cases);
      } else {
        fprintf(stderr, "%s: error: a load case's critical velocity is not finite\n", file);
      }
      code = TT_EXIT_FAILED;
    }
    const int finished = cli_finish_summary(&y);
    if (code == TT_EXIT_OK) code = finished;
    if (code == TT_EXIT_OK && !model.both) {
      cli_warn_domain(file, &c, model.model, exact.critical_mps);
    }
  }
  cli_case_release(&c);
  return code;
}
