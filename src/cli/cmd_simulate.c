/* cmd_simulate.c: `tether simulate FILE`: the snap response. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "atomic_file.h"
#include "cli.h"
#include "history.h"
#include "model.h"
#include "yaml_out.h"

static const char *simulate_help =
    "usage: tether simulate FILE [--model M] [--velocity V] [--case NAME]\n"
    "                            [--history PATH] [--events PATH] [--samples N]\n"
    "\n"
    "Snap response of the two-mass system (src/MODEL.md section 4): at t = 0 the\n"
    "tether has just become taut at the snap velocity.  Prints YAML: model,\n"
    "snap_velocity [m/s], outcome (arrested or failed), broken_primaries,\n"
    "peak_force [N], max_elongation [m], end_time [s], dissipated_energy [J],\n"
    "release_velocity [m/s] (0 when arrested).  --model lumped also prints\n"
    "settings: (its lumped: section, initial_velocity the starting state) and\n"
    "after the summary segments_per_element, the k used (auto: the first k that\n"
    "twice as many agree with; segments_converged: false where the doubling\n"
    "stopped before two agreed) and end_time_step_difference, how far the end\n"
    "time moved when the step was halved (relative; events_converged: false\n"
    "where it stayed above sqrt(lumped.tolerance)).  With a load_cases: list and\n"
    "neither --velocity nor --case, every case: load_cases:, for each its\n"
    "initial_state, snap_velocity and the summary (a tensioned case starts in the\n"
    "steady forces' equilibrium, src/MODEL.md section 12).\n"
    "\n"
    "  --model M         exact (default): the closed-form event-driven model;\n"
    "                    approx: the three-stage work-equivalent model; lumped: the\n"
    "                    lumped-mass tether with its inertia and stress waves (the\n"
    "                    file's lumped: section, src/MODEL.md section 13); both:\n"
    "                    approx and exact, as approx:, exact: and difference:\n"
    "                    mappings (approx - exact, relative; broken_primaries\n"
    "                    as a count; outcome_match)\n"
    "  --velocity V      snap velocity [m/s], overrides system.snap_velocity (with\n"
    "                    --case, the case's)\n"
    "  --case NAME       the load case NAME only (its forces, start and velocity)\n"
    "  --history PATH    CSV t_s,x_m,X_m,v_mps,V_mps,elongation_m,force_N,stage:\n"
    "                    every event instant, a uniform grid, and each stage's curve\n"
    "                    (lumped: force_station_N, the station end's tension, before\n"
    "                    stage; a row every step past each grid time and every event);\n"
    "                    one model and one case: not with --model both, nor with\n"
    "                    every load case (give --case or --velocity)\n"
    "  --events PATH     CSV t_s,kind,stage,elongation_m,velocity_mps,force_N,\n"
    "                    one row per event (taut, break, failure, arrest, and\n"
    "                    yield where the approximate model enters or leaves its\n"
    "                    yield line); one model and one case, as --history;\n"
    "                    force_N at a break or failure the breaking element's\n"
    "                    tension (lumped: also force_airborne_N,force_station_N,\n"
    "                    the tensions at the two ends then)\n"
    "  --samples N       uniform grid points in the history, at least 2 (default 2000)\n";

/* The open files of one response: every row sample a history row, every
 * event sample an event row. */
typedef struct {
  tt_history_writer history;
  int has_history;
  tt_events_writer events;
  int has_events;
} response_files;

static int write_sample(void *user, const tt_model_sample *sample) {
  response_files *f = user;
  if (f->has_history) tt_history_sample(&f->history, sample);
  if (f->has_events) tt_events_sample(&f->events, sample);
  return 1;
}

static int write_files(const tt_snap_setup *setup, const tt_model *model, double end_time_s,
                       const char *history, const char *events, size_t samples) {
  tt_diag diag;
  tt_diag_init(&diag);
  tt_atomic_file hfile = {0}, efile = {0};
  if (history != NULL && tt_atomic_file_open(&hfile, history, &diag) != TT_OK) {
    cli_print_diag(&diag);
    return TT_EXIT_FAILED;
  }
  if (events != NULL && tt_atomic_file_open(&efile, events, &diag) != TT_OK) {
    cli_print_diag(&diag);
    if (history != NULL) tt_atomic_file_abort(&hfile);
    return TT_EXIT_FAILED;
  }
  double step = end_time_s / (double)(samples - 1);
  if (!(step > 0)) step = 1.0;
  int code = TT_EXIT_OK;
  response_files files = {{0}, history != NULL, {0}, events != NULL};
  if (files.has_history) tt_history_begin(&files.history, hfile.stream, model->type);
  if (files.has_events) tt_events_begin(&files.events, efile.stream, model->type);
  tt_snap_summary ignored;
  const tt_status status =
      tt_model_response(model, setup, step, write_sample, &files, &ignored, NULL);
  if (status != TT_OK) {
    tt_diag_set(&diag, status, NULL, 0, 0, "the %s's response failed to complete%s",
                model->type->title, status == TT_ERR_NOMEM ? ": out of memory" : "");
    cli_print_diag(&diag);
    if (history != NULL) tt_atomic_file_abort(&hfile);
    if (events != NULL) tt_atomic_file_abort(&efile);
    return TT_EXIT_FAILED;
  }
  if (history != NULL && tt_atomic_file_commit(&hfile, &diag) != TT_OK) code = TT_EXIT_FAILED;
  if (events != NULL && tt_atomic_file_commit(&efile, &diag) != TT_OK) code = TT_EXIT_FAILED;
  if (code != TT_EXIT_OK) cli_print_diag(&diag);
  return code;
}

/* The summary of one response and the discretisation it used (`stats`:
 * its model's), or with both models both and their difference. */
static void write_response(tt_yaml_out *y, cli_model model, const tt_snap_summary *summary,
                           const tt_model_stats *stats, const tt_snap_summary *exact) {
  if (model.both) {
    tt_yaml_out_begin_map(y, "approx");
    cli_write_summary(y, summary);
    tt_yaml_out_end_map(y);
    tt_yaml_out_begin_map(y, "exact");
    cli_write_summary(y, exact);
    tt_yaml_out_end_map(y);
    tt_yaml_out_begin_map(y, "difference");
    cli_write_difference(y, summary, exact);
    tt_yaml_out_end_map(y);
  } else {
    cli_write_summary(y, summary);
    tt_model_discretisation_write(y, stats->segments_per_element, stats->segments_converged);
    if (stats->integrated && stats->events_converged >= 0) {
      /* how far the end time moved when the step was halved */
      if (stats->event_time_difference >= 0) {
        tt_yaml_out_double(y, "end_time_step_difference", stats->event_time_difference);
      }
      if (stats->events_converged == 0) tt_yaml_out_bool(y, "events_converged", 0);
    }
  }
}

/* The summary of the chosen model with its stats, or with both the
 * search model's in `summary` (and `stats`) and the reference model's in
 * `exact`; *failed names the model that failed. */
static tt_status response_of(const cli_case *c, cli_model model, const tt_system *system,
                             double velocity, tt_start_state start, tt_snap_summary *summary,
                             tt_model_stats *stats, tt_snap_summary *exact,
                             const tt_model_type **failed) {
  const tt_model_type *first = model.both ? tt_model_for_role(TT_ROLE_SEARCH) : model.model;
  *failed = first;
  tt_status status = cli_case_summary_from(c, first, system, velocity, start, summary, stats);
  if (status == TT_OK && model.both) {
    *failed = tt_model_for_role(TT_ROLE_REFERENCE);
    status = cli_case_summary_from(c, *failed, system, velocity, start, exact, NULL);
  }
  return status;
}

/* Every load case of the file: load_cases: name -> its start, velocity and
 * response. */
static int simulate_cases(const cli_case *c, cli_model model) {
  const tt_problem *p = c->problem;
  tt_yaml_out y;
  tt_yaml_out_start(&y, stdout);
  tt_yaml_out_string(&y, "model", cli_model_name(model));
  cli_write_model_settings(&y, c, model);
  tt_yaml_out_begin_map(&y, "load_cases");
  int code = TT_EXIT_OK;
  for (size_t k = 0; k < p->load_case_count && code == TT_EXIT_OK; ++k) {
    const tt_load_case *lc = &p->load_cases[k];
    tt_system system;
    tt_load_case_system(p, lc, &system);
    const tt_start_state start = lc->tensioned ? TT_START_TENSIONED : TT_START_SLACK;
    tt_snap_summary summary, exact;
    tt_model_stats stats;
    const tt_model_type *failed = NULL;
    const tt_status status = response_of(c, model, &system, lc->snap_velocity_mps, start,
                                         &summary, &stats, &exact, &failed);
    if (status != TT_OK) {
      if (status == TT_ERR_RANGE) {
        fprintf(stderr, "%s: error: load case '%s': its steady forces alone break the tether: no "
                        "tensioned equilibrium\n",
                p->path, lc->name);
      } else {
        fprintf(stderr, "%s: load case '%s':\n", p->path, lc->name);
        cli_print_model_failure(p->path, failed, status);
      }
      code = TT_EXIT_FAILED;
      break;
    }
    tt_yaml_out_begin_map(&y, lc->name);
    tt_yaml_out_string(&y, "initial_state", tt_start_state_str(start));
    tt_yaml_out_double(&y, "snap_velocity", lc->snap_velocity_mps);
    write_response(&y, model, &summary, &stats, &exact);
    tt_yaml_out_end_map(&y);
  }
  tt_yaml_out_end_map(&y);
  const int finished = cli_finish_summary(&y);
  if (code == TT_EXIT_OK) code = finished;
  return code;
}

int tt_cmd_simulate(int argc, char **argv) {
  const char *file = NULL;
  cli_simulate_settings settings = CLI_SIMULATE_DEFAULTS;
  const cli_option_spec flags[] = {
      {"--model", CLI_OPTION_MODEL_OR_BOTH, &settings.model, 0, 0},
      {"--velocity", CLI_OPTION_TEXT, &settings.velocity_text, 0, 0},
      {"--case", CLI_OPTION_TEXT, &settings.load_case, 0, 0},
      {"--history", CLI_OPTION_TEXT, &settings.history, 0, 0},
      {"--events", CLI_OPTION_TEXT, &settings.events, 0, 0},
      {"--samples", CLI_OPTION_SIZE, &settings.samples, 2, 100000000},
  };
  int code = TT_EXIT_OK;
  if (cli_parse("simulate", simulate_help, argc, argv, flags, sizeof flags / sizeof *flags, &file,
                &code) != 0) {
    return code;
  }
  return cli_simulate(file, &settings);
}

int cli_simulate(const char *file, const cli_simulate_settings *settings) {
  cli_model model = settings->model;
  if (!model.both && model.model == NULL) model = cli_model_reference();
  const char *history = settings->history, *events = settings->events;
  const char *velocity_text = settings->velocity_text;
  const size_t samples = settings->samples;
  int code = TT_EXIT_OK;
  if (model.both && (history != NULL || events != NULL)) {
    return cli_usage_error("simulate", "--history and --events write one model: choose "
                                       "--model exact or --model approx");
  }
  if (history != NULL && events != NULL && strcmp(history, events) == 0) {
    return cli_usage_error("simulate", "--history and --events name the same file");
  }
  if ((code = cli_refuse_input_as_output("simulate", file, "--history", history)) != TT_EXIT_OK ||
      (code = cli_refuse_input_as_output("simulate", file, "--events", events)) != TT_EXIT_OK) {
    return code;
  }
  cli_case c;
  code = cli_case_load(file, &c);
  if (code != TT_EXIT_OK) return code;
  if (!model.both && (code = cli_model_check(&c, model.model)) != TT_EXIT_OK) {
    cli_case_release(&c);
    return code;
  }
  const tt_problem *problem = c.problem;
  /* which case: the system's (with --velocity, or without load cases), one
   * load case (--case), or every load case */
  const tt_load_case *chosen = NULL;
  if (settings->load_case != NULL) {
    for (size_t k = 0; k < problem->load_case_count; ++k) {
      if (strcmp(problem->load_cases[k].name, settings->load_case) == 0) {
        chosen = &problem->load_cases[k];
      }
    }
    if (chosen == NULL) {
      cli_case_release(&c);
      return cli_usage_error("simulate", "--case '%s': the file has no such load case",
                             settings->load_case);
    }
  }
  const int all_cases = chosen == NULL && velocity_text == NULL && problem->load_case_count > 0;
  if (all_cases && (history != NULL || events != NULL)) {
    cli_case_release(&c);
    return cli_usage_error("simulate", "--history and --events write one response: choose a "
                                       "load case with --case NAME (or give --velocity)");
  }
  if (all_cases) {
    code = simulate_cases(&c, model);
    cli_case_release(&c);
    return code;
  }
  tt_system system = problem->system;
  tt_start_state start = TT_START_SLACK;
  double velocity = 0;
  if (chosen != NULL) {
    tt_load_case_system(problem, chosen, &system);
    start = chosen->tensioned ? TT_START_TENSIONED : TT_START_SLACK;
    velocity = chosen->snap_velocity_mps;
    /* --velocity with --case: the case's forces and start at that velocity */
    if (velocity_text != NULL) code = cli_snap_velocity("simulate", &c, velocity_text, &velocity);
  } else {
    code = cli_snap_velocity("simulate", &c, velocity_text, &velocity);
  }
  tt_snap_summary summary, exact;
  tt_model_stats stats;
  if (code == TT_EXIT_OK) {
    const tt_model_type *failed = NULL;
    const tt_status status =
        response_of(&c, model, &system, velocity, start, &summary, &stats, &exact, &failed);
    if (status != TT_OK) {
      cli_print_model_failure(file, failed, status);
      code = TT_EXIT_FAILED;
    }
  }
  if (code == TT_EXIT_OK && (history != NULL || events != NULL)) {
    const tt_chain *chain = &problem->chain;
    tt_snap_setup setup;
    tt_model prepared;
    tt_snap_setup_init_state(&setup, chain, c.strengths, &system, velocity, start, NULL);
    const tt_status prepared_status = tt_model_prepare(
        &prepared, model.model, chain, c.strengths, (double)chain->cells, &problem->models, NULL);
    if (prepared_status == TT_OK) {
      code = write_files(&setup, &prepared, summary.end_time_s, history, events, samples);
    } else {
      fprintf(stderr, "%s: error: the %s cannot be prepared for this design%s\n", file,
              model.model->title, prepared_status == TT_ERR_NOMEM ? ": out of memory" : "");
      code = TT_EXIT_FAILED;
    }
    tt_model_release(&prepared);
  }
  if (code == TT_EXIT_OK) {
    tt_yaml_out y;
    tt_yaml_out_start(&y, stdout);
    tt_yaml_out_string(&y, "model", cli_model_name(model));
    cli_write_model_settings(&y, &c, model);
    if (chosen != NULL) {
      tt_yaml_out_string(&y, "load_case", chosen->name);
      tt_yaml_out_string(&y, "initial_state", tt_start_state_str(start));
    }
    tt_yaml_out_double(&y, "snap_velocity", velocity);
    write_response(&y, model, &summary, &stats, &exact);
    const int finished = cli_finish_summary(&y);
    if (code == TT_EXIT_OK) code = finished;
    if (code == TT_EXIT_OK && !model.both) cli_warn_domain(file, &c, model.model, (double)NAN);
  }
  cli_case_release(&c);
  return code;
}
