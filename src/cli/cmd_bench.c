/* cmd_bench.c: `tether bench FILE`: timing of repeated summary evaluations. */
#include <stdio.h>

#include "cli.h"
#include "model.h"
#include "yaml_out.h"

static const char *bench_help =
    "usage: tether bench FILE [--model exact|approx|lumped] [--repeat K] [--cells N]\n"
    "                         [--velocity V]\n"
    "\n"
    "Times five batches of K summary evaluations of the snap response in-process\n"
    "and prints YAML: model, cells, velocity [m/s], outcome, evaluations (5 K),\n"
    "seconds_per_evaluation (the fastest batch's mean) and\n"
    "seconds_per_evaluation_median (the median batch's mean).  `bash\n"
    "tests/bench/bench.sh` prints the figures quoted in closing notes (both\n"
    "massless models from 10 to 10^6 cells, the jobs, the lumped model).\n"
    "\n"
    "  --model M      exact (default), or approx: one evaluation is then the\n"
    "                 closed-form law plus the three-stage response, as the\n"
    "                 optimizer's objective does it; or lumped: one evaluation\n"
    "                 builds the lumped tether and integrates the response (also\n"
    "                 prints nodes, steps, step and runs)\n"
    "  --repeat K     evaluations per batch (default: about 0.1 s worth)\n"
    "  --cells N      replace tether.cells by N (strength scatter is redrawn)\n"
    "  --velocity V   snap velocity [m/s]; default 1.05 x the critical velocity,\n"
    "                 a failing snap that walks every stage (the worst case); for\n"
    "                 lumped its own critical velocity (not timed): the longest\n"
    "                 response\n";

/* One timed evaluation: the model prepared for the chain and its summary
 * (for the approximate model preparing is computing its law, the part
 * that would be O(n) if done by a path walk; with identical cells it is
 * closed-form). */
static tt_status evaluate(const tt_model_type *type, const cli_case *c,
                          const tt_snap_setup *setup, tt_snap_summary *summary) {
  const tt_chain *chain = &c->problem->chain;
  tt_model model;
  tt_status status = tt_model_prepare(&model, type, chain, c->strengths, (double)chain->cells,
                                      &c->problem->models, NULL);
  if (status == TT_OK) status = tt_model_summary(&model, setup, summary);
  tt_model_release(&model);
  return status;
}

int tt_cmd_bench(int argc, char **argv) {
  const char *file = NULL, *velocity_text = NULL;
  cli_model model = cli_model_reference();
  size_t repeat = 0, cells = 0;
  const cli_option_spec flags[] = {
      {"--model", CLI_OPTION_MODEL, &model, 0, 0},
      {"--repeat", CLI_OPTION_SIZE, &repeat, 1, SIZE_MAX},
      {"--cells", CLI_OPTION_SIZE, &cells, 1, 10000000},
      {"--velocity", CLI_OPTION_TEXT, &velocity_text, 0, 0},
  };
  int code = TT_EXIT_OK;
  if (cli_parse("bench", bench_help, argc, argv, flags, sizeof flags / sizeof *flags, &file,
                &code) != 0) {
    return code;
  }
  cli_case c;
  code = cli_case_load(file, &c);
  if (code != TT_EXIT_OK) return code;
  if ((cells > 0 && (code = cli_case_set_cells(&c, cells)) != TT_EXIT_OK) ||
      (code = cli_model_check(&c, model.model)) != TT_EXIT_OK) {
    cli_case_release(&c);
    return code;
  }
  const tt_system *system = &c.problem->system;
  const tt_chain *chain = &c.problem->chain;
  double velocity = 0;
  if (velocity_text != NULL) {
    code = cli_snap_velocity("bench", &c, velocity_text, &velocity);
  } else {
    /* a model whose critical velocity is a search (an integrated one)
     * at its own, the longest response; a closed-form one 5 % above the
     * reference model's, a failing snap that walks every stage */
    double critical = 0;
    const int searched = model.model->critical_tolerance > 0;
    const tt_model_type *judge = searched ? model.model : tt_model_for_role(TT_ROLE_REFERENCE);
    const tt_status status = cli_case_critical(&c, judge, &critical);
    if (status != TT_OK) {
      cli_print_model_failure(file, judge, status);
      code = TT_EXIT_FAILED;
    }
    velocity = critical > 0 ? (searched ? 1.0 : 1.05) * critical : 1.0;
  }
  if (code == TT_EXIT_OK) {
    tt_snap_setup setup;
    tt_snap_summary summary;
    double start = cli_now_s();
    tt_status status = tt_snap_setup_init(&setup, chain, c.strengths, system, velocity, NULL);
    if (status == TT_OK) status = evaluate(model.model, &c, &setup, &summary);
    double once = cli_now_s() - start;
    if (status != TT_OK) {
      cli_print_model_failure(file, model.model, status);
      cli_case_release(&c);
      return TT_EXIT_FAILED;
    }
    if (repeat == 0) {
      double target = 0.1 / (once > 1e-9 ? once : 1e-9);
      repeat = target < 1 ? 1 : target > 1e8 ? 100000000 : (size_t)target;
    }
    /* Five timed batches of `repeat` evaluations each: the fastest batch is
     * the figure (least disturbed by the rest of the machine), the median
     * shows the spread. */
    enum { BATCHES = 5 };
    double batch[BATCHES];
    volatile double sink = 0;
    for (int j = 0; j < BATCHES; ++j) {
      start = cli_now_s();
      for (size_t k = 0; k < repeat; ++k) {
        evaluate(model.model, &c, &setup, &summary);
        sink += summary.end_time_s;
      }
      batch[j] = (cli_now_s() - start) / (double)repeat;
    }
    (void)sink;
    for (int j = 1; j < BATCHES; ++j) { /* insertion sort of five numbers */
      const double x = batch[j];
      int i = j - 1;
      while (i >= 0 && batch[i] > x) {
        batch[i + 1] = batch[i];
        --i;
      }
      batch[i + 1] = x;
    }
    tt_yaml_out y;
    tt_yaml_out_start(&y, stdout);
    tt_yaml_out_string(&y, "model", cli_model_name(model));
    tt_yaml_out_uint(&y, "cells", chain->cells);
    tt_yaml_out_double(&y, "velocity", velocity);
    tt_yaml_out_string(&y, "outcome", tt_outcome_str(summary.outcome));
    tt_yaml_out_uint(&y, "evaluations", (uint64_t)repeat * BATCHES);
    tt_yaml_out_double(&y, "seconds_per_evaluation", batch[0]);
    tt_yaml_out_double(&y, "seconds_per_evaluation_median", batch[BATCHES / 2]);
    /* an integrated model: its settings and what the run measured */
    tt_model prepared;
    tt_model_stats stats;
    if (tt_model_prepare(&prepared, model.model, chain, c.strengths, (double)chain->cells,
                         &c.problem->models, NULL) == TT_OK &&
        tt_model_response(&prepared, &setup, 0.0, NULL, NULL, &summary, &stats) == TT_OK &&
        stats.integrated) {
      if (model.model->options != NULL) {
        tt_model_options_write(&y, model.model, tt_model_settings_of(&c.problem->models, model.model));
      }
      tt_yaml_out_uint(&y, "steps", stats.steps);
      tt_yaml_out_double(&y, "step", stats.step_s);
      tt_yaml_out_uint(&y, "runs", stats.runs);
      tt_yaml_out_double(&y, "energy_residual", stats.energy_residual);
    }
    tt_model_release(&prepared);
    const int finished = cli_finish_summary(&y);
    if (code == TT_EXIT_OK) code = finished;
  }
  cli_case_release(&c);
  return code;
}
