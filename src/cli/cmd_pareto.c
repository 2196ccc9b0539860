/* cmd_pareto.c: `tether pareto FILE [--out DIR] [--resume] [--threads N]`. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "job.h"
#include "pareto.h"
#include "pareto_report.h"
#include "yaml_out.h"

static const char *pareto_help =
    "usage: tether pareto FILE [--out DIR] [--resume] [--threads N] [--progress]\n"
    "\n"
    "Sweeps the limit of the pareto: section's minimised quantity over its range\n"
    "and, at each of its points, optimizes the maximised quantity as `tether\n"
    "optimize` does (approximate model, exact re-check).  Writes DIR/pareto.csv,\n"
    "DIR/pareto.md, DIR/pareto.yaml, DIR/pareto-rejected.csv and every point as\n"
    "DIR/pareto/point-NN.yaml (default DIR: results/<name>/); points infeasible\n"
    "by the exact model, dominated, or repeating another's design are rejected\n"
    "with the reason (pareto-rejected.csv), never dropped (src/MODEL.md section\n"
    "7).  Prints status, points, finished, resumed, exported, rejected,\n"
    "processes, threads, run_time and units: (how the points ran).\n"
    "\n"
    "  --threads N   points run in parallel on N threads (default: OpenMP's\n"
    "                default, OMP_NUM_THREADS or the processor count); the\n"
    "                files do not depend on N.  Under mpirun (a build with\n"
    "                -DTETHER_MPI=ON) the points are spread over the ranks,\n"
    "                one at a time each, on N threads inside a point\n"
    "  --resume      reuse the points an earlier, interrupted sweep of the same\n"
    "                file finished in DIR (a sweep steered by the truth model,\n"
    "                design.truth_model: lumped, recomputes them)\n"
    "  --progress    progress on stderr even when it is not a terminal (under\n"
    "                mpirun, whose ranks write to a pipe)\n"
    "\n"
    "On a terminal, progress goes to stderr.  Ctrl-C keeps every finished point\n"
    "and writes the tables of those; --resume then finishes the sweep.  Exit\n"
    "code 0 when every point finished, 1 when interrupted.\n";

static void show_progress(const tt_pareto_progress *p, void *user) {
  const tt_units_progress units = {p->points_done, p->points_total, p->elapsed_s};
  cli_show_units(user, "pareto", "points finished", &units);
}

int tt_cmd_pareto(int argc, char **argv) {
  const char *file = NULL, *out = NULL;
  int resume = 0, progress = 0;
  size_t threads = 0;
  const cli_option_spec flags[] = {
      {"--out", CLI_OPTION_TEXT, &out, 0, 0},
      {"--threads", CLI_OPTION_SIZE, &threads, 1, 1024},
      {"--resume", CLI_OPTION_FLAG, &resume, 0, 0},
      {"--progress", CLI_OPTION_FLAG, &progress, 0, 0},
  };
  int code = TT_EXIT_OK;
  if (cli_parse("pareto", pareto_help, argc, argv, flags, sizeof flags / sizeof *flags, &file,
                &code) != 0) {
    return code;
  }
  char *chosen = NULL;
  code = cli_pareto(file, out, resume, threads, progress, &chosen, NULL);
  free(chosen);
  return code;
}

int cli_pareto(const char *file, const char *out, int resume, size_t threads, int progress,
               char **chosen, tt_job_handoff *handoff) {
  tt_problem *problem = NULL;
  tt_study study;
  int code = cli_load_problem(file, &problem, &study);
  if (code != TT_EXIT_OK) return code;
  if (!study.pareto.present) {
    return cli_no_section(file, "pareto: section", "minimize, maximize, points, range", problem);
  }
  char folder[4096];
  if (cli_results_folder("pareto", out, problem->name, folder, sizeof folder) != TT_EXIT_OK) {
    tt_problem_destroy(problem);
    return TT_EXIT_INPUT;
  }
  static const char *const written[] = {"pareto.csv", "pareto.md", "pareto.yaml",
                                        "pareto-rejected.csv", "pareto/point-*", NULL};
  if (cli_refuse_input_in_folder("pareto", file, "--out", folder, written) != TT_EXIT_OK) {
    tt_problem_destroy(problem);
    return TT_EXIT_INPUT;
  }
  threads = cli_threads(threads);
  cli_interrupt guard;
  tt_pareto_options options;
  options.stop = cli_interrupt_install(&guard);
  cli_progress shown;
  cli_progress_start(&shown, progress);
  options.progress = shown.wanted ? show_progress : NULL;
  options.progress_user = &shown;
  options.threads = (int)threads;
  options.resume = resume;
  options.folder = folder;
  options.runner = cli_cluster_runner();
  tt_pareto_result result;
  tt_diag diag;
  tt_diag_init(&diag);
  tt_status status = tt_job_pareto(problem, &study, &options, &result, chosen, handoff, &diag);
  cli_interrupt_restore(&guard);
  cli_progress_end(&shown);
  if (status == TT_OK && result.bad_records > 0) {
    const tt_diag *b = &result.first_bad_record;
    fprintf(stderr, "%s: warning: %zu saved run record%s did not read back and %s recomputed; the "
                    "first: %s:%zu:%zu: %s\n",
            file, result.bad_records, result.bad_records == 1 ? "" : "s",
            result.bad_records == 1 ? "its point was" : "their points were", b->file, b->line,
            b->column, b->message);
  }
  if (status != TT_OK) {
    cli_print_diag(&diag);
    code = TT_EXIT_FAILED;
  } else {
    tt_yaml_out y;
    tt_yaml_out_start(&y, stdout);
    tt_yaml_out_string(&y, "status", result.interrupted ? "interrupted" : "complete");
    tt_yaml_out_uint(&y, "points", result.count);
    tt_yaml_out_uint(&y, "finished", result.finished);
    tt_yaml_out_uint(&y, "resumed", result.resumed_count);
    tt_yaml_out_uint(&y, "exported", result.front_count);
    tt_yaml_out_uint(&y, "rejected", result.count - result.front_count);
    tt_yaml_out_uint(&y, "processes", cli_cluster_processes());
    tt_yaml_out_uint(&y, "threads", threads);
    tt_yaml_out_double(&y, "run_time", result.run_time_s);
    cli_write_units(&y, &result.units);
    tt_yaml_out_string(&y, "results", folder);
    const int finished = cli_finish_summary(&y);
    if (code == TT_EXIT_OK) code = finished;
    if (code == TT_EXIT_OK && !result.interrupted && result.front_count == 0) {
      fprintf(stderr, "%s: no point of the sweep is feasible by the exact model "
                      "(pareto-rejected.csv says why)\n", file);
      code = TT_EXIT_FAILED;
    }
    if (code == TT_EXIT_OK && result.interrupted) {
      fprintf(stderr, "%s: interrupted: %zu of %zu points finished and kept; run again with "
                      "--resume to finish the sweep\n", file, result.finished, result.count);
      code = TT_EXIT_FAILED;
    }
  }
  tt_pareto_result_release(&result);
  tt_problem_destroy(problem);
  return code;
}
