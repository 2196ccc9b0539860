/* cmd_optimize.c: `tether optimize FILE [--out DIR]` and `tether run FILE`. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "job.h"
#include "optimize.h"
#include "optimize_report.h"
#include "yaml_out.h"

static const char *optimize_help =
    "usage: tether optimize FILE [--out DIR] [--threads N] [--progress]\n"
    "\n"
    "Optimizes the tether of FILE over its design: section (src/MODEL.md section\n"
    "6): the whole profile over the cell count, a global search and a local\n"
    "polish with the approximate model, every optimum re-checked with the exact\n"
    "model; with design.truth_model: lumped every round's optimum is checked by\n"
    "the lumped-mass model in every load case and corrected (section 14).\n"
    "Writes DIR/optimum.yaml (a problem file whose tether is the optimum),\n"
    "DIR/optimize.yaml, DIR/history.csv, DIR/profile.csv and DIR/optimize.md\n"
    "(default DIR: results/<name>/) and prints a YAML summary: status, the\n"
    "objective by both models and their gap, cells, evaluations, run_time.  On a\n"
    "terminal, progress goes to stderr.  Ctrl-C stops cleanly and writes the best\n"
    "design so far with status interrupted.  Exit code 0 when a feasible optimum\n"
    "was found, 1 when none was (infeasible) or the run was interrupted.  A design\n"
    "for reliability (energy_quantile, critical_velocity_quantile, arrest_probability_min,\n"
    "...) runs its Monte Carlo on N threads (default: all); results are identical\n"
    "for any N; under mpirun (a build with -DTETHER_MPI=ON) its re-check's blocks\n"
    "of realisations are spread over the ranks.  --progress shows progress on\n"
    "stderr even when it is not a terminal (under mpirun, whose ranks write to a\n"
    "pipe).\n";

static const char *run_help =
    "usage: tether run FILE\n"
    "\n"
    "Does what the file's job: key says: optimize (as `tether optimize FILE`, then\n"
    "the review of the optimum in results/<name>/review/), pareto (as `tether\n"
    "pareto FILE`, then the review with the front), review (as `tether review\n"
    "FILE`), capacity, simulate, critical or reliability (as those commands with\n"
    "no options).  The review follows an optimize job also when it found no\n"
    "feasible design (its verdict says so); the exit code is the job's.\n";

static void show_progress(const tt_optimize_progress *p, void *user) {
  char best[32] = "none yet", counts[48] = "";
  if (!isnan(p->best_objective)) snprintf(best, sizeof best, "%.6g", p->best_objective);
  if (p->counts_total > 0) {
    snprintf(counts, sizeof counts, "  counts %zu/%zu", p->counts_done, p->counts_total);
  }
  cli_progress_stage(user, p->stage);
  cli_progress_show(user, "%-12s %9zu evaluations (%zu exact)%s  best feasible %s  %.1f s",
                    p->stage, p->evaluations, p->exact_evaluations, counts, best, p->elapsed_s);
}

/* Runs the job and writes its files; *written says whether they were
 * written (so that a review can follow even when the job was infeasible
 * or interrupted), and `handoff` (NULL: none) receives the results for
 * that review. */
static int run_optimize(const char *file, const char *out, size_t threads, int progress,
                        int *written, tt_job_handoff *handoff) {
  tt_problem *problem = NULL;
  tt_study study;
  int code = cli_load_problem(file, &problem, &study);
  if (code != TT_EXIT_OK) return code;
  if (!study.design.present) {
    return cli_no_section(file, "design: section to optimize", "objective, variables, constraints",
                          problem);
  }
  if (!tt_design_objective_bounded(&study.design)) {
    const tt_mark m = study.design.objective_mark;
    fprintf(stderr, "%s:%zu:%zu: error: only the pareto sweep bounds the objective '%s': run "
                    "tether pareto, or give the design a limit such as mass_max\n",
            file, m.line, m.column, tt_objective_name(study.design.objective));
    tt_problem_destroy(problem);
    return TT_EXIT_INPUT;
  }
  char folder[4096];
  if (cli_results_folder("optimize", out, problem->name, folder, sizeof folder) != TT_EXIT_OK) {
    tt_problem_destroy(problem);
    return TT_EXIT_INPUT;
  }
  static const char *const outputs[] = {"optimum.yaml", "optimize.yaml", "history.csv",
                                        "profile.csv", "optimize.md", "review/*", NULL};
  if (cli_refuse_input_in_folder("optimize", file, "--out", folder, outputs) != TT_EXIT_OK) {
    tt_problem_destroy(problem);
    return TT_EXIT_INPUT;
  }
  cli_progress shown;
  cli_progress_start(&shown, progress);
  cli_interrupt guard;
  tt_optimize_options options = {cli_interrupt_install(&guard), shown.wanted ? show_progress : NULL,
                                 &shown, 0.2, (int)cli_threads(threads), 0, cli_cluster_runner()};
  tt_optimize_result result;
  tt_diag diag;
  tt_diag_init(&diag);
  tt_status status = tt_job_optimize(problem, &study, folder, &options, &result, handoff, &diag);
  cli_interrupt_restore(&guard);
  cli_progress_end(&shown);
  *written = status == TT_OK;
  if (status == TT_OK && result.sampling.ranks_failed.code != TT_OK) {
    const tt_diag *d = &result.sampling.ranks_failed;
    fprintf(stderr, "%s: warning: the MPI ranks could not run the reliability re-check, so rank "
                    "0 ran it alone (same result, slower): %s%s%s\n",
            file, d->file[0] ? d->file : "", d->file[0] ? ": " : "", d->message);
  }
  if (status != TT_OK) {
    cli_print_diag(&diag);
    code = TT_EXIT_FAILED;
  } else {
    const tt_design_spec *spec = &study.design;
    tt_yaml_out y;
    tt_yaml_out_start(&y, stdout);
    tt_yaml_out_string(&y, "status", tt_run_status_name(result.run.status));
    tt_yaml_out_string(&y, "objective", tt_objective_name(spec->objective));
    tt_yaml_out_double(&y, "exact", tt_design_objective_value(spec, &result.optimum.exact));
    tt_yaml_out_double(&y, "approx", tt_design_objective_value(spec, &result.optimum.approx));
    tt_yaml_out_double(&y, "gap", result.optimum.gap);
    tt_yaml_out_uint(&y, "cells", result.optimum.chain.cells);
    tt_yaml_out_uint(&y, "evaluations", result.run.evaluations);
    tt_yaml_out_uint(&y, "profile_counts", result.profile_count);
    /* timings go to standard output only: the result files are deterministic */
    tt_yaml_out_double(&y, "run_time", result.run_time_s);
    tt_yaml_out_double(&y, "profile_time", result.profile_time_s);
    tt_yaml_out_begin_map(&y, "evaluations_per_second");
    tt_yaml_out_double(&y, "approx", result.approx_time_s > 0
                                         ? (double)result.run.approx_evaluations / result.approx_time_s
                                         : 0.0);
    tt_yaml_out_double(&y, "exact", result.exact_time_s > 0
                                        ? (double)result.run.exact_evaluations / result.exact_time_s
                                        : 0.0);
    tt_yaml_out_end_map(&y);
    tt_yaml_out_string(&y, "results", folder);
    const int finished = cli_finish_summary(&y);
    if (code == TT_EXIT_OK) code = finished;
    const int truth_failed = result.lumped.judges && result.lumped.status != TT_OK;
    if (code == TT_EXIT_OK && result.run.status != TT_RUN_OPTIMIZED && truth_failed) {
      /* the truth model could not judge the optimum: no verdict on it */
      fprintf(stderr, "%s: %s: the optimum is written, but design.truth_model could not judge "
                      "it:\n", file, tt_run_status_name(result.run.status));
      cli_print_model_failure(file, result.lumped.model, result.lumped.status);
      code = TT_EXIT_FAILED;
    } else if (code == TT_EXIT_OK && result.run.status != TT_RUN_OPTIMIZED) {
      fprintf(stderr, "%s: %s: %s\n", file, tt_run_status_name(result.run.status),
              result.run.status == TT_RUN_INTERRUPTED
                  ? (result.steering.run && result.steering.adopted >= 0
                         ? "stopped by the user; the best design the truth model passed is written"
                         : "stopped by the user; the best design so far is written")
              : result.steering.run
                  ? "no round of the truth-steered search found a design that meets every "
                    "constraint with the truth model's critical velocities (truth_recheck: in "
                    "optimize.yaml); the last round's optimum is written"
                  : "no design meets every constraint by the exact model; the least violating "
                    "one is written");
      for (size_t i = 0; i < result.relaxation_count; ++i) {
        char text[1024];
        tt_optimize_relaxation_text(text, sizeof text, &study.design, &result.relaxations[i]);
        fprintf(stderr, "%s: %s\n", file, text);
      }
      code = TT_EXIT_FAILED;
    }
  }
  tt_optimize_result_release(&result);
  tt_problem_destroy(problem);
  return code;
}

int cli_run_optimize(const char *file, const char *out, size_t threads, int progress);
int cli_run_optimize(const char *file, const char *out, size_t threads, int progress) {
  int written = 0;
  return run_optimize(file, out, threads, progress, &written, NULL);
}

int tt_cmd_optimize(int argc, char **argv) {
  const char *file = NULL, *out = NULL;
  size_t threads = 0;
  int progress = 0;
  const cli_option_spec flags[] = {
      {"--out", CLI_OPTION_TEXT, &out, 0, 0},
      {"--threads", CLI_OPTION_SIZE, &threads, 1, 1024},
      {"--progress", CLI_OPTION_FLAG, &progress, 0, 0},
  };
  int code = TT_EXIT_OK;
  if (cli_parse("optimize", optimize_help, argc, argv, flags, sizeof flags / sizeof *flags,
                &file, &code) != 0) {
    return code;
  }
  return cli_run_optimize(file, out, threads, progress);
}

int tt_cmd_run(int argc, char **argv) {
  const char *file = NULL;
  int code = TT_EXIT_OK;
  if (cli_parse("run", run_help, argc, argv, NULL, 0, &file, &code) != 0) return code;
  tt_problem *problem = NULL;
  tt_study study;
  code = cli_load_problem(file, &problem, &study);
  if (code != TT_EXIT_OK) return code;
  const tt_job job = study.job;
  char name[128];
  snprintf(name, sizeof name, "%s", problem->name);
  tt_problem_destroy(problem);
  switch (job) {
    case TT_JOB_OPTIMIZE: {
      /* the optimum, then its review (also of an infeasible or interrupted
       * job's least violating design, which its verdict marks) */
      int written = 0;
      tt_job_handoff handoff;
      memset(&handoff, 0, sizeof handoff);
      code = run_optimize(file, NULL, 0, 0, &written, &handoff);
      if (!written) {
        tt_job_handoff_release(&handoff);
        return code;
      }
      char optimum[1024], review[1024], profile[1024];
      snprintf(optimum, sizeof optimum, "results/%s/optimum.yaml", name);
      snprintf(review, sizeof review, "results/%s/review", name);
      snprintf(profile, sizeof profile, "results/%s/profile.csv", name);
      fflush(stdout);
      const int reviewed = cli_run_review(optimum, review, NULL, profile, NULL, &handoff);
      tt_job_handoff_release(&handoff);
      return code != TT_EXIT_OK ? code : reviewed;
    }
    case TT_JOB_PARETO: {
      /* the front, then the review of its best point within the file's
       * own limit, with the front beside it */
      char *chosen = NULL;
      tt_job_handoff handoff;
      memset(&handoff, 0, sizeof handoff);
      code = cli_pareto(file, NULL, 0, 0, 0, &chosen, &handoff);
      if (code != TT_EXIT_OK) {
        free(chosen);
        tt_job_handoff_release(&handoff);
        return code;
      }
      char table[1024], review[1024];
      snprintf(table, sizeof table, "results/%s/pareto.csv", name);
      snprintf(review, sizeof review, "results/%s/review", name);
      if (chosen == NULL) {
        fprintf(stderr, "%s: no point of the front meets the file's own limit; the review shows "
                        "the file's tether beside the front\n", file);
      }
      fflush(stdout);
      code = cli_run_review(chosen != NULL ? chosen : file, review, table, NULL, NULL, &handoff);
      free(chosen);
      tt_job_handoff_release(&handoff);
      return code;
    }
    case TT_JOB_REVIEW: return cli_run_review(file, NULL, NULL, NULL, NULL, NULL);
    case TT_JOB_CAPACITY: return cli_capacity(file, NULL, NULL);
    case TT_JOB_SIMULATE: {
      const cli_simulate_settings defaults = CLI_SIMULATE_DEFAULTS;
      return cli_simulate(file, &defaults);
    }
    case TT_JOB_CRITICAL: return cli_critical(file, cli_model_reference(), 0);
    case TT_JOB_RELIABILITY: return cli_reliability(file, NULL, 0, 0, 0, 0, NULL);
    case TT_JOB_NONE: break;
  }
  fprintf(stderr, "%s:1:1: error: the file has no 'job:' key; add one of: optimize, pareto, "
                  "review, capacity, simulate, critical, reliability\n", file);
  return TT_EXIT_INPUT;
}
