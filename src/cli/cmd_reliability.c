/* cmd_reliability.c: `tether reliability FILE [--samples N] [--threads N]
 * [--out DIR] [--resume] [--progress] [--model MODEL]`. */
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "cli.h"
#include "model.h"
#include "reliability.h"
#include "reliability_report.h"
#include "yaml_out.h"

static const char *reliability_help =
    "usage: tether reliability FILE [--samples N] [--threads N] [--out DIR] [--resume]\n"
    "                          [--progress] [--model MODEL]\n"
    "\n"
    "Monte Carlo of the tether under the strength scatter of the file's\n"
    "reliability: section (src/MODEL.md section 10): every primary, secondary\n"
    "and connector drawn from its Weibull law, each realisation walked by the\n"
    "exact model.  Prints samples, seed, quantile; for energy_to_failure,\n"
    "elongation_at_failure, first_break_force and critical_velocity their mean,\n"
    "median, quantile and its 95 % interval (quantile_low, quantile_high);\n"
    "full_progression_probability, arrest_probability (at the snap velocity) and\n"
    "untailored_probability (the strongest drawn primary stretches past the\n"
    "slack, where the model does not hold) with 95 % Wilson intervals; and,\n"
    "with a design: working load, first_break_probability in closed form at\n"
    "first_break_load = safety_factor x working_load.  Writes\n"
    "DIR/reliability.csv (one row per realisation) and DIR/reliability.yaml\n"
    "(default DIR: results/<name>/).  tether.scatter (one realisation for the\n"
    "other commands) is not used: the section draws its own.\n"
    "\n"
    "With --model lumped (or the section's model: lumped) each realisation's\n"
    "critical_velocity (the fragility curve) and arrest_probability are the\n"
    "lumped-mass model's lowest failing snap (src/MODEL.md section 13), and\n"
    "load_cases: gives every load case's arrest_probability by it (its snap\n"
    "velocity below the case's own lumped critical velocity), with the\n"
    "model's settings; energy_to_failure, elongation_at_failure,\n"
    "first_break_force and the progression stay the exact walk's, and\n"
    "first_break_probability stays closed form.  A critical velocity search\n"
    "per load case and realisation: 0.1-5 s each on a 400-cell tether; Ctrl-C\n"
    "stops its block at the next realisation (the block is not kept).\n"
    "\n"
    "  --samples N   realisations (default: the section's samples, 10000 when\n"
    "                it gives none)\n"
    "  --threads N   realisations in parallel on N threads (default: OpenMP's,\n"
    "                OMP_NUM_THREADS or the processor count); the results do\n"
    "                not depend on N\n"
    "  --resume      reuse the blocks of realisations an earlier, interrupted\n"
    "                run of the same file saved in DIR/reliability-blocks/\n"
    "  --progress    progress on stderr even when it is not a terminal (under\n"
    "                mpirun, whose ranks write to a pipe)\n"
    "  --model MODEL the model of the critical velocity and the arrests: exact\n"
    "                (the default) or lumped; overrides reliability.model\n"
    "\n"
    "Realisations are drawn in blocks of 1024, each saved at once in\n"
    "DIR/reliability-blocks/ (removed when the run completes).  On a terminal,\n"
    "progress goes to stderr.  Ctrl-C stops at the next block and writes the\n"
    "statistics of the first blocks finished (exit 1); --resume then finishes\n"
    "the run with the files an uninterrupted one writes.  Under mpirun (a build\n"
    "with -DTETHER_MPI=ON) the blocks are spread over the ranks.\n";

static void show_progress(const tt_units_progress *p, void *user) {
  cli_show_units(user, "reliability", "blocks", p);
}

int tt_cmd_reliability(int argc, char **argv) {
  const char *file = NULL, *out = NULL, *model = NULL;
  size_t samples = 0, threads = 0;
  int resume = 0, progress = 0;
  const cli_option_spec flags[] = {
      {"--samples", CLI_OPTION_SIZE, &samples, 10, 1000000000},
      {"--threads", CLI_OPTION_SIZE, &threads, 1, 1024},
      {"--out", CLI_OPTION_TEXT, &out, 0, 0},
      {"--resume", CLI_OPTION_FLAG, &resume, 0, 0},
      {"--progress", CLI_OPTION_FLAG, &progress, 0, 0},
      {"--model", CLI_OPTION_TEXT, &model, 0, 0},
  };
  int code = TT_EXIT_OK;
  if (cli_parse("reliability", reliability_help, argc, argv, flags, sizeof flags / sizeof *flags,
                &file, &code) != 0) {
    return code;
  }
  return cli_reliability(file, out, samples, threads, resume, progress, model);
}

int cli_reliability(const char *file, const char *out, size_t samples, size_t threads,
                    int resume, int progress, const char *model) {
  const tt_model_type *judge = NULL;
  if (model != NULL && !tt_model_find_judge(model, &judge)) {
    char names[256];
    tt_model_judge_names(names, sizeof names);
    return cli_usage_error("reliability", "unknown model '%s'; allowed: %s", model, names);
  }
  int code = TT_EXIT_OK;
  tt_problem *problem = NULL;
  tt_study study;
  code = cli_load_problem(file, &problem, &study);
  if (code != TT_EXIT_OK) return code;
  if (model != NULL) study.reliability.model = judge;
  if (!study.reliability.present) {
    return cli_no_section(file, "reliability: section", "weibull_modulus, seed", problem);
  }
  char folder[4096];
  if (cli_results_folder("reliability", out, problem->name, folder, sizeof folder) != TT_EXIT_OK) {
    tt_problem_destroy(problem);
    return TT_EXIT_INPUT;
  }
  static const char *const written[] = {"reliability.csv", "reliability.yaml",
                                        "reliability-blocks/*", NULL};
  if (cli_refuse_input_in_folder("reliability", file, "--out", folder, written) != TT_EXIT_OK) {
    tt_problem_destroy(problem);
    return TT_EXIT_INPUT;
  }
  threads = cli_threads(threads);
  cli_interrupt guard;
  cli_progress shown;
  cli_progress_start(&shown, progress);
  tt_reliability_options options = {cli_interrupt_install(&guard), (int)threads, samples,
                                    cli_cluster_runner(), folder, resume,
                                    shown.wanted ? show_progress : NULL, &shown};
  tt_reliability_result result;
  tt_diag diag;
  tt_diag_init(&diag);
  tt_status status = tt_reliability_run(problem, &study, &options, &result, &diag);
  cli_interrupt_restore(&guard);
  cli_progress_end(&shown);
  if (status == TT_OK) status = tt_reliability_write(problem, &study, &result, folder, &diag);
  if (status == TT_OK && !result.interrupted && tt_reliability_forget_blocks(folder) != TT_OK) {
    fprintf(stderr, "%s: warning: out of memory removing the saved blocks in %s/reliability-blocks/: "
                    "the results are complete; the blocks are whole and --resume would reuse them\n",
            file, folder);
  }
  if (status == TT_OK && result.bad_blocks > 0) {
    const tt_diag *b = &result.first_bad_block;
    fprintf(stderr, "%s: warning: %zu saved block%s of realisations did not read back and %s "
                    "recomputed; the first: %s:%zu:%zu: %s\n",
            file, result.bad_blocks, result.bad_blocks == 1 ? "" : "s",
            result.bad_blocks == 1 ? "it was" : "they were", b->file, b->line, b->column,
            b->message);
  }
  if (status != TT_OK) {
    cli_print_diag(&diag);
    /* TT_ERR_RANGE: the tether does not suit the model (no mass) */
    code = status == TT_ERR_RANGE ? TT_EXIT_INPUT : TT_EXIT_FAILED;
  } else {
    tt_yaml_out y;
    tt_yaml_out_start(&y, stdout);
    tt_yaml_out_string(&y, "status", result.interrupted ? "interrupted" : "complete");
    tt_reliability_write_summary(&y, problem, &result);
    tt_yaml_out_uint(&y, "blocks", result.blocks);
    tt_yaml_out_uint(&y, "blocks_computed", result.blocks_computed);
    tt_yaml_out_uint(&y, "blocks_resumed", result.blocks_resumed);
    tt_yaml_out_uint(&y, "processes", cli_cluster_processes());
    tt_yaml_out_uint(&y, "threads", threads);
    tt_yaml_out_double(&y, "run_time", result.run_time_s);
    cli_write_units(&y, &result.units);
    tt_yaml_out_string(&y, "results", folder);
    const int finished = cli_finish_summary(&y);
    if (code == TT_EXIT_OK) code = finished;
    if (code == TT_EXIT_OK && result.untailored.value > 0) {
      fprintf(stderr, "%s: warning: in %.3g %% of the realisations the strongest primary stretches "
                      "past the slack before it breaks, so its secondary takes load first and the "
                      "waiting-link model does not hold there; their numbers are included: lengthen "
                      "the secondary or raise weibull_modulus\n",
              file, 100 * result.untailored.value);
    }
    if (code == TT_EXIT_OK && result.interrupted) {
      fprintf(stderr, "%s: interrupted: the statistics of the first %zu realisations are "
                      "written and every finished block is kept; run again with --resume to "
                      "finish\n", file, result.samples);
      code = TT_EXIT_FAILED;
    }
  }
  tt_reliability_result_release(&result);
  tt_problem_destroy(problem);
  return code;
}
