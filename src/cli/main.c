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
    {"keys", tt_cmd_keys, "the reference of every problem-file key (Markdown)"},
};

static void print_help(FILE *out) {
  fprintf(out,
          "tether %s: design tailored composite tethers for airborne wind energy\n"
          "\n"
          "usage: tether COMMAND FILE [options]\n"
          "       tether COMMAND --help\n"
          "       tether --help | --version\n"
          "\n"
          "commands:\n",
          TT_VERSION);
  for (size_t i = 0; i < sizeof commands / sizeof commands[0]; ++i) {
    fprintf(out, "  %-10s %s\n", commands[i].name, commands[i].summary);
  }
  fprintf(out,
          "\n"
          "FILE is a problem in YAML (see problems/README.md).  Exit codes: 0 success,\n"
          "1 a run that failed, 2 bad input or usage.\n");
}

static int run_command(int argc, char **argv) {
  if (argc < 2) {
    print_help(stderr);
    return TT_EXIT_INPUT;
  }
  const char *name = argv[1];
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
