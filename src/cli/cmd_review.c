/* cmd_review.c: `tether review FILE [--out DIR] [--pareto CSV] [--profile CSV]
 * [--date TEXT]`. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "job.h"
#include "yaml_out.h"

static const char *review_help =
    "usage: tether review FILE [--out DIR] [--pareto CSV] [--profile CSV] [--date TEXT]\n"
    "\n"
    "Writes the design review of FILE (any problem file: a bundled problem, an\n"
    "optimum.yaml, a Pareto point): DIR/review.html, one self-contained page with\n"
    "its figures inline, and DIR/review.md with the SVG figures beside it\n"
    "(default DIR: results/<name>/review/).  The review shows the verdict, the\n"
    "requirements (the constraints of a design: section and every load case),\n"
    "the design, the system, the model comparison, the quasi-static zig-zag, the\n"
    "snap response at the snap velocity and near the critical velocity (exact\n"
    "and approximate), the reliability under strength scatter (with a\n"
    "reliability: section), the tether inertia (the lumped-mass model), the\n"
    "system cost (the design beside the conventional tether at equal working\n"
    "load, as `tether capacity` prints it, with what tailoring buys and costs;\n"
    "with a system.kite section the power loss and system-cost.svg), the\n"
    "assumptions and limits, and provenance.\n"
    "\n"
    "  --pareto CSV   also show a Pareto front (a pareto.csv of this problem);\n"
    "                 by default results/<name>/pareto.csv when the file has a\n"
    "                 pareto: section and that table exists\n"
    "  --profile CSV  also show the optimizer's profile over the cell count (a\n"
    "                 profile.csv of `tether optimize`); by default the\n"
    "                 profile.csv beside FILE when FILE is an optimum.yaml\n"
    "  --date TEXT    add a date line (the report is otherwise deterministic)\n";

int cli_run_review(const char *file, const char *out, const char *pareto, const char *profile,
                   const char *date, const tt_job_handoff *handoff) {
  static const char *const written[] = {"review.html", "review.md", "*.svg", NULL};
  if (out != NULL && cli_refuse_input_in_folder("review", file, "--out", out, written) != TT_EXIT_OK) {
    return TT_EXIT_INPUT;
  }
  tt_job_review_options options = {out, pareto, profile, date, handoff};
  tt_job_review_result result;
  char checked[sizeof result.folder]; /* a folder path too long: a usage error, as elsewhere */
  if (out != NULL && cli_results_folder("review", out, "", checked, sizeof checked) != TT_EXIT_OK) {
    return TT_EXIT_INPUT;
  }
  tt_diag diag;
  tt_diag_init(&diag);
  const tt_status status = tt_job_review(file, &options, &result, &diag);
  /* valid but implausible values, before an error they may explain (a
   * job that hands its results over has said its input's already) */
  if (handoff == NULL) cli_print_warnings(file, result.warnings, result.warning_count);
  if (status != TT_OK) {
    cli_print_diag(&diag);
    /* a file that does not load is bad input; a review that cannot be
     * written or computed is a failed run */
    if (!result.loaded) {
      return cli_load_exit_code(status);
    }
    return cli_exit_code(status) == TT_EXIT_INPUT && status != TT_ERR_TAILORING
               ? TT_EXIT_FAILED
               : cli_exit_code(status);
  }
  tt_yaml_out y;
  tt_yaml_out_start(&y, stdout);
  tt_yaml_out_string(&y, "review", result.folder);
  tt_yaml_out_string(&y, "html", "review.html");
  tt_yaml_out_string(&y, "markdown", "review.md");
  cli_print_verdict(&y, &result.verdict);
  if (result.pareto_csv[0]) tt_yaml_out_string(&y, "pareto", result.pareto_csv);
  if (result.profile_csv[0]) tt_yaml_out_string(&y, "profile", result.profile_csv);
  return cli_finish_summary(&y);
}

int tt_cmd_review(int argc, char **argv) {
  const char *file = NULL, *out = NULL, *pareto = NULL, *profile = NULL, *date = NULL;
  const cli_option_spec flags[] = {
      {"--out", CLI_OPTION_TEXT, &out, 0, 0},
      {"--pareto", CLI_OPTION_TEXT, &pareto, 0, 0},
      {"--profile", CLI_OPTION_TEXT, &profile, 0, 0},
      {"--date", CLI_OPTION_TEXT, &date, 0, 0},
  };
  int code = TT_EXIT_OK;
  if (cli_parse("review", review_help, argc, argv, flags, sizeof flags / sizeof *flags, &file,
                &code) != 0) {
    return code;
  }
  return cli_run_review(file, out, pareto, profile, date, NULL);
}
