/* main.c: the tether command-line program: dispatch to the commands. */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "versions.h"

typedef struct {
  const char *name;
  int (*run)(int argc, char **argv);
  const char *summary;
} command_entry;

static const command_entry commands[] = {
    {"run", tt_cmd_run, "do what the file's job: says (optimize, capacity, ...)"},
    {"optimize", tt_cmd_optimize, "optimize the tether over the file's design: section"},
    {"pareto", tt_cmd_pareto, "Pareto front: sweep a limit, optimize at every point"},
    {"reliability", tt_cmd_reliability, "Monte Carlo under Weibull strength scatter: quantiles, probabilities"},
    {"review", tt_cmd_review, "design review report: HTML page and Markdown with figures"},
    {"check", tt_cmd_check, "validate a problem file and print its derived quantities"},
    {"capacity", tt_cmd_capacity, "quasi-static energy capacity and the zig-zag curve"},
    {"simulate", tt_cmd_simulate, "snap response at the snap velocity (summary, histories)"},
    {"critical", tt_cmd_critical, "critical snap velocity: the smallest that breaks the tether"},
    {"compare", tt_cmd_compare, "approximate against exact model over cells and velocities"},
    {"bench", tt_cmd_bench, "time repeated summary evaluations of a model"},
    {"awesio", tt_cmd_awesio, "awesIO system file of the tether: export, import"},
    {"keys", tt_cmd_keys, "the problem-file reference, problems/README.md (Markdown)"},
};

static void print_help(FILE *out) {
  fprintf(out,
          "tether %s: design tailored composite tethers for airborne wind energy\n"
          "\n"
          "usage: tether COMMAND FILE [options]\n"
          "       tether COMMAND --help\n"
          "       tether --help | --version\n"
          "       tether help --markdown   (every command's help: src/cli/COMMANDS.md)\n"
          "\n"
          "commands:\n",
          TT_VERSION);
  for (size_t i = 0; i < sizeof commands / sizeof commands[0]; ++i) {
    fprintf(out, "  %-12s %s\n", commands[i].name, commands[i].summary);
  }
  fprintf(out,
          "\n"
          "FILE is a problem in YAML (see problems/README.md).  Exit codes: 0 success,\n"
          "1 a run that failed, 2 bad input or usage.\n");
}

/* `tether help --markdown`: the generated part of src/cli/COMMANDS.md: an
 * index, then the program's help and every command's `--help` text, each
 * verbatim in a fenced block (tests/commands_doc.sh checks the file against
 * it).  Returns an exit code. */
static int print_markdown(void) {
  const size_t count = sizeof commands / sizeof commands[0];
  fputs("- [`tether --help`](#tether---help)\n", stdout);
  for (size_t i = 0; i < count; ++i) {
    printf("- [`tether %s`](#tether-%s): %s\n", commands[i].name, commands[i].name,
           commands[i].summary);
  }
  fputs("\n### `tether --help`\n\n```text\n", stdout);
  print_help(stdout);
  fputs("```\n", stdout);
  for (size_t i = 0; i < count; ++i) {
    printf("\n### `tether %s`\n\n```text\n", commands[i].name);
    if (fflush(stdout) != 0) return cli_finish_stdout();
    char name[32], help[] = "--help";
    snprintf(name, sizeof name, "%s", commands[i].name);
    char *args[] = {name, help, NULL};
    const int code = commands[i].run(2, args);
    if (code != TT_EXIT_OK) return code;
    fputs("```\n", stdout);
  }
  return cli_finish_stdout();
}

static int run_command(int argc, char **argv) {
  if (argc < 2) {
    print_help(stderr);
    return TT_EXIT_INPUT;
  }
  const char *name = argv[1];
  if (strcmp(name, "help") == 0 && argc == 3 && strcmp(argv[2], "--markdown") == 0) {
    return print_markdown();
  }
  if (cli_is_help(name) || strcmp(name, "help") == 0) {
    print_help(stdout);
    return cli_finish_stdout();
  }
  if (strcmp(name, "--version") == 0 || strcmp(name, "version") == 0) {
    int major, minor, bugfix;
    tt_version_nlopt(&major, &minor, &bugfix);
    printf("tether %s (NLopt %d.%d.%d, libyaml %s)\n", TT_VERSION, major, minor, bugfix,
           tt_version_yaml());
    return cli_finish_stdout();
  }
  for (size_t i = 0; i < sizeof commands / sizeof commands[0]; ++i) {
    if (strcmp(commands[i].name, name) == 0) return commands[i].run(argc - 1, argv + 1);
  }
  fprintf(stderr, "tether: error: unknown command '%s'\n\n", name);
  print_help(stderr);
  return TT_EXIT_INPUT;
}

int main(int argc, char **argv) {
  const int started = cli_cluster_start(&argc, &argv);
  if (started != TT_EXIT_OK) return started;
  if (cli_cluster_is_worker()) return cli_cluster_serve();
  cli_clean_up_on_signals();
  return cli_cluster_finish(run_command(argc, argv));
}
