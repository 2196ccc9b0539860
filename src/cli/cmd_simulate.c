/* cmd_simulate.c: `tether simulate FILE`: the snap response. */
#include <stdio.h>
#include <string.h>

#include "atomic_file.h"
#include "cli.h"
#include "history.h"
#include "model.h"
#include "yaml_out.h"

static const char *simulate_help =
    "usage: tether simulate FILE [--model M] [--velocity V] [--history PATH]\n"
    "                            [--events PATH] [--samples N]\n"
    "\n"
    "Snap response of the two-mass system (src/MODEL.md section 4): at t = 0 the\n"
    "tether has just become taut at the snap velocity.  Prints YAML: model,\n"
    "snap_velocity [m/s], outcome (arrested or failed), broken_primaries,\n"
    "peak_force [N], max_elongation [m], end_time [s], dissipated_energy [J],\n"
    "release_velocity [m/s] (0 when arrested).\n"
    "\n"
    "  --model M         exact (default): the closed-form event-driven model;\n"
    "                    approx: the three-stage work-equivalent model; both: both,\n"
    "                    as approx:, exact: and difference: (approx - exact,\n"
    "                    relative) mappings\n"
    "  --velocity V      snap velocity [m/s], overrides system.snap_velocity\n"
    "  --history PATH    CSV t_s,x_m,X_m,v_mps,V_mps,elongation_m,force_N,stage:\n"
    "                    every event instant, a uniform grid, and each stage's curve\n"
    "  --events PATH     CSV t_s,kind,stage,elongation_m,velocity_mps,force_N,\n"
    "                    one row per event (taut, break, failure, arrest)\n"
    "  --samples N       uniform grid points in the history, at least 2 (default 2000)\n";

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
  tt_history_writer writer;
  double step = end_time_s / (double)(samples - 1);
  if (!(step > 0)) step = 1.0;
  if (history != NULL) tt_history_begin(&writer, hfile.stream, setup, step);
  if (events != NULL) tt_events_begin(efile.stream);
  tt_model_sim sim;
  tt_phase phase;
  tt_model_sim_start(&sim, model, setup);
  while (tt_model_sim_next(&sim, &phase)) {
    if (history != NULL) tt_history_phase(&writer, &phase);
    if (events != NULL) tt_events_phase(efile.stream, &phase);
  }
  int code = TT_EXIT_OK;
  if (history != NULL && tt_atomic_file_commit(&hfile, &diag) != TT_OK) code = TT_EXIT_FAILED;
  if (events != NULL && tt_atomic_file_commit(&efile, &diag) != TT_OK) code = TT_EXIT_FAILED;
  if (code != TT_EXIT_OK) cli_print_diag(&diag);
  return code;
}

int tt_cmd_simulate(int argc, char **argv) {
  const char *file = NULL;
  cli_simulate_settings settings = CLI_SIMULATE_DEFAULTS;
  const cli_option_spec flags[] = {
      {"--model", CLI_OPTION_MODEL_OR_BOTH, &settings.model, 0, 0},
      {"--velocity", CLI_OPTION_TEXT, &settings.velocity_text, 0, 0},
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
  const cli_model model = settings->model;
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
  cli_case c;
  code = cli_case_load(file, &c);
  if (code != TT_EXIT_OK) return code;
  double velocity = 0;
  code = cli_snap_velocity("simulate", &c, velocity_text, &velocity);
  tt_snap_summary summary, exact;
  if (code == TT_EXIT_OK) {
    tt_status status = TT_OK;
    if (model.both) {
      status = cli_case_summary(&c, &tt_model_approx, velocity, &summary);
      if (status == TT_OK) status = cli_case_summary(&c, &tt_model_exact, velocity, &exact);
    } else {
      status = cli_case_summary(&c, model.model, velocity, &summary);
    }
    if (status != TT_OK) {
      fprintf(stderr, "%s: error: the response is not finite for this design\n", file);
      code = TT_EXIT_FAILED;
    }
  }
  if (code == TT_EXIT_OK && (history != NULL || events != NULL)) {
    const tt_chain *chain = &c.problem->chain;
    tt_snap_setup setup;
    tt_model prepared;
    tt_snap_setup_init(&setup, chain, c.strengths, &c.problem->system, velocity, NULL);
    if (tt_model_prepare(&prepared, model.model, chain, c.strengths, (double)chain->cells) ==
        TT_OK) {
      code = write_files(&setup, &prepared, summary.end_time_s, history, events, samples);
    } else {
      fprintf(stderr, "%s: error: the %s cannot be prepared for this design\n", file,
              model.model->title);
      code = TT_EXIT_FAILED;
    }
    tt_model_release(&prepared);
  }
  if (code == TT_EXIT_OK) {
    tt_yaml_out y;
    tt_yaml_out_start(&y, stdout);
    tt_yaml_out_string(&y, "model", cli_model_name(model));
    tt_yaml_out_double(&y, "snap_velocity", velocity);
    if (model.both) {
      tt_yaml_out_begin_map(&y, "approx");
      cli_write_summary(&y, &summary);
      tt_yaml_out_end_map(&y);
      tt_yaml_out_begin_map(&y, "exact");
      cli_write_summary(&y, &exact);
      tt_yaml_out_end_map(&y);
      tt_yaml_out_begin_map(&y, "difference");
      cli_write_difference(&y, &summary, &exact);
      tt_yaml_out_end_map(&y);
    } else {
      cli_write_summary(&y, &summary);
    }
    if (tt_yaml_out_finish(&y) != TT_OK) code = TT_EXIT_FAILED;
    if (code == TT_EXIT_OK) code = cli_finish_stdout();
  }
  cli_case_release(&c);
  return code;
}
