/* cmd_review.c: `tether review FILE [--out DIR] [--pareto CSV] [--profile CSV]
 * [--date TEXT]`. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "review.h"
#include "yaml_out.h"

static const char *review_help =
    "usage: tether review FILE [--out DIR] [--pareto CSV] [--profile CSV] [--date TEXT]\n"
    "\n"
    "Writes the design review of FILE (any problem file: a bundled problem, an\n"
    "optimum.yaml, a Pareto point): DIR/review.html, one self-contained page with\n"
    "its figures inline, and DIR/review.md with the SVG figures beside it\n"
    "(default DIR: results/<name>/review/).  The review shows the design, the\n"
    "system, provenance, the quasi-static zig-zag, the snap response at the snap\n"
    "velocity and near the critical velocity (exact and approximate), the model\n"
    "comparison, the constraints of a design: section, and a verdict.\n"
    "\n"
    "  --pareto CSV   also show a Pareto front (a pareto.csv of this problem);\n"
    "                 by default results/<name>/pareto.csv when the file has a\n"
    "                 pareto: section and that table exists\n"
    "  --profile CSV  also show the optimizer's profile over the cell count (a\n"
    "                 profile.csv of `tether optimize`); by default the\n"
    "                 profile.csv beside FILE when FILE is an optimum.yaml\n"
    "  --date TEXT    add a date line (the report is otherwise deterministic)\n";

/* The profile.csv beside an optimum.yaml, or NULL (owned by the caller). */
static char *default_profile(const char *file) {
  const char *slash = strrchr(file, '/');
  const char *base = slash != NULL ? slash + 1 : file;
  if (strcmp(base, "optimum.yaml") != 0) return NULL;
  const size_t dir = (size_t)(base - file);
  char *path = malloc(dir + sizeof "profile.csv");
  if (path == NULL) return NULL;
  memcpy(path, file, dir);
  memcpy(path + dir, "profile.csv", sizeof "profile.csv");
  if (access(path, R_OK) != 0) {
    free(path);
    return NULL;
  }
  return path;
}

int cli_run_review(const char *file, const char *out, const char *pareto, const char *profile,
                   const char *date) {
  tt_problem *problem = NULL;
  tt_study study;
  int code = cli_load_problem(file, &problem, &study);
  if (code != TT_EXIT_OK) return code;
  char *found_profile = profile == NULL ? default_profile(file) : NULL;
  if (found_profile != NULL) profile = found_profile;
  char folder[1024], default_pareto[1024];
  snprintf(folder, sizeof folder, out != NULL ? "%s" : "results/%s/review",
           out != NULL ? out : problem->name);
  if (pareto == NULL && study.pareto.present) {
    snprintf(default_pareto, sizeof default_pareto, "results/%s/pareto.csv", problem->name);
    if (access(default_pareto, R_OK) == 0) pareto = default_pareto;
  }
  tt_review_options options = {folder, date, pareto, profile, &study.design};
  tt_diag diag;
  tt_diag_init(&diag);
  if (tt_review_write(problem, &options, &diag) != TT_OK) {
    cli_print_diag(&diag);
    code = cli_exit_code(diag.code) == TT_EXIT_INPUT && diag.code != TT_ERR_TAILORING
               ? TT_EXIT_FAILED
               : cli_exit_code(diag.code);
  } else {
    tt_yaml_out y;
    tt_yaml_out_start(&y, stdout);
    tt_yaml_out_string(&y, "review", folder);
    tt_yaml_out_string(&y, "html", "review.html");
    tt_yaml_out_string(&y, "markdown", "review.md");
    if (pareto != NULL) tt_yaml_out_string(&y, "pareto", pareto);
    if (profile != NULL) tt_yaml_out_string(&y, "profile", profile);
    if (tt_yaml_out_finish(&y) != TT_OK) code = TT_EXIT_FAILED;
    if (code == TT_EXIT_OK) code = cli_finish_stdout();
  }
  tt_problem_destroy(problem);
  free(found_profile);
  return code;
}

int tt_cmd_review(int argc, char **argv) {
  const char *file = NULL, *out = NULL, *pareto = NULL, *profile = NULL, *date = NULL;
  for (int i = 1; i < argc;) {
    const char *value;
    int r;
    if (cli_is_help(argv[i])) {
      fputs(review_help, stdout);
      return cli_finish_stdout();
    }
    if ((r = cli_option("review", argc, argv, &i, "--out", &value)) != 0) {
      if (r < 0) return TT_EXIT_INPUT;
      out = value;
      continue;
    }
    if ((r = cli_option("review", argc, argv, &i, "--pareto", &value)) != 0) {
      if (r < 0) return TT_EXIT_INPUT;
      pareto = value;
      continue;
    }
    if ((r = cli_option("review", argc, argv, &i, "--profile", &value)) != 0) {
      if (r < 0) return TT_EXIT_INPUT;
      profile = value;
      continue;
    }
    if ((r = cli_option("review", argc, argv, &i, "--date", &value)) != 0) {
      if (r < 0) return TT_EXIT_INPUT;
      date = value;
      continue;
    }
    if (argv[i][0] == '-' && argv[i][1] != '\0') {
      return cli_usage_error("review", "unknown option '%s'", argv[i]);
    }
    if (file != NULL) return cli_usage_error("review", "more than one problem file given");
    file = argv[i++];
  }
  if (file == NULL) return cli_usage_error("review", "no problem file given");
  return cli_run_review(file, out, pareto, profile, date);
}
