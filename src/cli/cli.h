/* cli.h: the command-line layer: one function per command, shared helpers.
 *
 * Only this layer prints to stderr and chooses exit codes:
 * TT_EXIT_OK (0) success, TT_EXIT_FAILED (1) a run that failed (for
 * example an unwritable output), TT_EXIT_INPUT (2) bad input or usage. */
#ifndef TT_CLI_H
#define TT_CLI_H

#include <signal.h>
#include <stddef.h>
#include <stdio.h>

#include "job.h"
#include "model.h"
#include "plausibility.h"
#include "problem.h"
#include "study.h"
#include "status.h"
#include "units.h"
#include "yaml_out.h"

enum { TT_EXIT_OK = 0, TT_EXIT_FAILED = 1, TT_EXIT_INPUT = 2 };

int tt_cmd_check(int argc, char **argv);
int tt_cmd_capacity(int argc, char **argv);
int tt_cmd_simulate(int argc, char **argv);
int tt_cmd_critical(int argc, char **argv);
int tt_cmd_bench(int argc, char **argv);
int tt_cmd_compare(int argc, char **argv);
int tt_cmd_optimize(int argc, char **argv);
int tt_cmd_run(int argc, char **argv);
int tt_cmd_pareto(int argc, char **argv);
int tt_cmd_review(int argc, char **argv);
int tt_cmd_reliability(int argc, char **argv);
int tt_cmd_keys(int argc, char **argv);
int tt_cmd_awesio(int argc, char **argv);

/* `tether reliability FILE` with its options (samples 0: the section's;
 * threads 0: OpenMP's default; model NULL: the section's reliability.model,
 * else the name of the model that judges, which overrides it). */
int cli_reliability(const char *file, const char *out, size_t samples, size_t threads,
                    int resume, int progress, const char *model);

/* Whether to show progress on stderr: `forced` (--progress: under mpirun
 * a rank's stderr is a pipe), or stderr is a terminal. */
int cli_progress_wanted(int forced);

/* `units: {computed, compute_mean, compute_max, owner_per_unit,
 * idle_per_unit}` [s]: how a run's units went (standard output only). */
void cli_write_units(tt_yaml_out *y, const tt_units_stats *stats);

/* A progress line on stderr (cli_progress.c).  On a terminal each update
 * rewrites the line in place ("\r"); into a file or a pipe (--progress),
 * each is a line of its own ("\n", never "\r"), at most one a second, and
 * the last one always (cli_progress_end).  Nothing is shown unless
 * cli_progress_wanted(forced). */
typedef struct {
  int wanted, terminal;
  int shown, pending;   /* a line was written; the latest is not yet */
  size_t shown_length;  /* of the line on the terminal */
  double started_s, last_s;
  char line[256];
  char stage[64];       /* of the last line written */
  int new_stage;        /* the next update opens a stage: written at once */
} cli_progress;

/* Starts a progress line (`forced`: --progress) and its clock. */
void cli_progress_start(cli_progress *p, int forced);

/* Seconds since cli_progress_start. */
double cli_progress_elapsed_s(const cli_progress *p);

/* Names the stage the next updates belong to ("scan", "profile"): the first
 * update of a new stage is written at once, past the rate limit. */
void cli_progress_stage(cli_progress *p, const char *stage);

/* The latest progress, printf-style, without a line end. */
void cli_progress_show(cli_progress *p, const char *format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Writes the latest update if the rate limit held it back, and ends the
 * terminal's line; call before anything else goes to stderr. */
void cli_progress_end(cli_progress *p);

/* Progress of a run's units on `p`: "COMMAND: 12 of 98 WHAT, 3.4/s, 25 s
 * left". */
void cli_show_units(cli_progress *p, const char *command, const char *what,
                    const tt_units_progress *units);

/* `tether pareto FILE` with its options (threads 0: OpenMP's default);
 * *chosen (malloc'ed, or NULL) receives the point file a review of the
 * sweep shows, and `handoff` (NULL: none) the sweep's table for it.
 * Returns an exit code; free *chosen and release the handoff in every
 * case. */
int cli_pareto(const char *file, const char *out, int resume, size_t threads, int progress,
               char **chosen, tt_job_handoff *handoff);

/* The review of FILE into OUT (NULL: results/<name>/review), with a
 * Pareto table (NULL: the default one if it exists), a profile table, a
 * date line (NULL: none) and the results of the job just run (NULL: read
 * the tables' files).  Returns an exit code. */
int cli_run_review(const char *file, const char *out, const char *pareto, const char *profile,
                   const char *date, const tt_job_handoff *handoff);

/* ---- the MPI job this process may be one rank of ----------------------------
 *
 * Built with -DTETHER_MPI=ON (cli_cluster_mpi.c) and started by mpirun or
 * srun on several processes, rank 0 runs the command and hands the units
 * of its Pareto sweeps and Monte Carlo runs to every rank; the other ranks
 * serve those units until rank 0 is done, print nothing and write no file.
 * Otherwise (cli_cluster_single.c, or a process started alone) this is a
 * single process and nothing changes.  The MPI state is the process's own
 * (MPI_COMM_WORLD): it lives in that one file, set up once by main(). */

/* Joins the MPI job when the process was started as one of its ranks.
 * Returns TT_EXIT_OK or an exit code after printing why not. */
int cli_cluster_start(int *argc, char ***argv);

/* 1 on a rank other than 0 (then call cli_cluster_serve instead of the
 * command). */
int cli_cluster_is_worker(void);

/* Serves rank 0's units until it is done; returns the exit code. */
int cli_cluster_serve(void);

/* The runner that spreads units over the ranks; NULL for a single
 * process. */
const tt_unit_runner *cli_cluster_runner(void);

/* The ranks that compute units (1 for a single process). */
size_t cli_cluster_processes(void);

/* Processes sharing this machine with this one (1 for a single process):
 * the default thread count is divided among them. */
size_t cli_cluster_local_processes(void);

/* Rank 0: ends the job on every rank (they return from
 * cli_cluster_serve) with this exit code.  Returns the exit code. */
int cli_cluster_finish(int code);

/* Refuses an output that is the input file itself, by device and inode
 * (so ./m.yaml, a hard link or a symbolic link to the input count too):
 * prints "tether COMMAND: error: OPTION OUTPUT is the input file FILE ..."
 * and returns TT_EXIT_INPUT; TT_EXIT_OK otherwise, also when the output
 * does not exist yet. */
int cli_refuse_input_as_output(const char *command, const char *input, const char *option,
                               const char *output);

/* The same for the files a command writes into FOLDER: `names` (NULL
 * ended) are file names or shell patterns, with a folder part relative to
 * FOLDER ("optimum.yaml", "*.svg", "pareto/point-*"); the input is refused
 * when it lies in that folder and its name matches. */
int cli_refuse_input_in_folder(const char *command, const char *input, const char *option,
                               const char *folder, const char *const *names);

/* Prints "tether COMMAND: error: ..." and returns TT_EXIT_INPUT. */
int cli_usage_error(const char *command, const char *format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Prints a diagnostic as "file:line:column: error: message" (or shorter
 * forms when the place is unknown). */
void cli_print_diag(const tt_diag *diag);

/* Exit code for a library status: TT_EXIT_INPUT for input errors,
 * TT_EXIT_FAILED otherwise. */
int cli_exit_code(tt_status status);

/* Exit code for a problem file that did not load: as cli_exit_code, and
 * TT_EXIT_INPUT also for a file that cannot be read (TT_ERR_IO); running
 * out of memory stays a failed run. */
int cli_load_exit_code(tt_status status);

/* A command's options, one table per command:
 *   const cli_option_spec options[] = {
 *       {"--out", CLI_OPTION_TEXT, &out, 0, 0},
 *       {"--threads", CLI_OPTION_SIZE, &threads, 1, 1024},
 *       {"--resume", CLI_OPTION_FLAG, &resume, 0, 0},
 *       {"--model", CLI_OPTION_MODEL_OR_BOTH, &model, 0, 0}};
 * and cli_parse() reads argv against it. */
typedef enum {
  CLI_OPTION_FLAG,          /* int *: set to 1 */
  CLI_OPTION_TEXT,          /* const char **: the value as given */
  CLI_OPTION_SIZE,          /* size_t *: a whole number in [min, max] */
  CLI_OPTION_MODEL,         /* cli_model *: a registered model */
  CLI_OPTION_MODEL_OR_BOTH  /* cli_model *: a registered model, or both */
} cli_option_kind;

typedef struct {
  const char *name;         /* "--out" */
  cli_option_kind kind;
  void *target;
  size_t min, max;          /* CLI_OPTION_SIZE */
} cli_option_spec;

/* Reads argv[1..] of `command`: -h/--help prints `help` (and *code is the
 * exit code of printing it), every option of the table (`--name VALUE` or
 * `--name=VALUE`), and exactly one problem file into *file.  Returns 0 to
 * go on, or 1 with *code the exit code to return (help printed, or a usage
 * error printed: an unknown option, a bad value, no file or two). */
int cli_parse(const char *command, const char *help, int argc, char **argv,
              const cli_option_spec *options, size_t count, const char **file, int *code);


/* Strict number parsing: the whole text must be a finite decimal.
 * Return 0 on success, -1 otherwise (nothing printed). */
int cli_parse_double(const char *text, double *out);
int cli_parse_size(const char *text, size_t *out);

/* True when `argv[i]` asks for help. */
int cli_is_help(const char *arg);

/* Loads a problem file, printing any error.  Returns TT_EXIT_OK and the
 * problem (and its study when `study` is not NULL), or the exit code to
 * return. */
int cli_load_problem(const char *path, tt_problem **problem, tt_study *study);

/* Prints plausibility warnings as "path:line:column: warning: message". */
void cli_print_warnings(const char *path, const tt_warning *warnings, size_t count);

/* For a command whose study section the file lacks: says so at the file's
 * 1:1, naming the section and its keys, destroys the problem and returns
 * TT_EXIT_INPUT. */
int cli_no_section(const char *path, const char *section, const char *keys, tt_problem *problem);

/* The results folder of `command`: `out`, or results/<name> when it is
 * NULL, into folder[size].  Returns TT_EXIT_OK, or TT_EXIT_INPUT after a
 * usage error when the path does not fit. */
int cli_results_folder(const char *command, const char *out, const char *name, char *folder,
                       size_t size);

/* The threads to run on: `requested`, or when 0 OpenMP's default
 * (OMP_NUM_THREADS, or the processor count shared among the ranks of an
 * MPI job on this machine; 1 in a build without OpenMP). */
size_t cli_threads(size_t requested);

/* Finishes stdout: returns TT_EXIT_OK, or TT_EXIT_FAILED with a message
 * when it could not be written. */
int cli_finish_stdout(void);

/* Finishes a YAML summary written to standard output (tt_yaml_out_finish,
 * which also releases it), then flushes standard output: TT_EXIT_OK, or
 * TT_EXIT_FAILED with what failed said on stderr. */
int cli_finish_summary(tt_yaml_out *summary);

/* The review's verdict in a summary: verdict (PASS, FAIL, NOT
 * ESTABLISHED), checks, failed, not_established, warnings and, when the
 * verdict is not PASS, first (the first failing or undecided check). */
void cli_print_verdict(tt_yaml_out *summary, const tt_review_summary *verdict);

/* A --model choice: one registered model (model.h), or with `both` the
 * search model (approx) against the reference model (exact). */
typedef struct {
  const tt_model_type *model; /* NULL with both */
  int both;
} cli_model;

/* Parses a --model value: any registered model's name, and when
 * `allow_both` "both".  Returns 0, or -1 after printing a usage error that
 * lists them. */
int cli_parse_model(const char *command, const char *value, int allow_both, cli_model *model);

/* The model's name, or "both". */
const char *cli_model_name(cli_model model);

/* The default choice: the reference model (exact). */
cli_model cli_model_reference(void);

/* `tether capacity FILE [--curve PATH] [--model NAME]` (curve may be
 * NULL; only: the one model whose critical velocities are given, NULL:
 * every model). */
int cli_capacity(const char *file, const char *curve, const tt_model_type *only);

/* `tether critical FILE` with one model, or both. */
/* `progress`: show the scan's progress on stderr even when it is not a
 * terminal (cli_progress_wanted). */
int cli_critical(const char *file, cli_model model, int progress);

/* The options of `tether simulate`. */
typedef struct {
  cli_model model;
  const char *velocity_text;  /* NULL: system.snap_velocity */
  const char *load_case;      /* NULL: every load case (or the system's without any) */
  const char *history, *events; /* NULL: none */
  size_t samples;
} cli_simulate_settings;
/* model {NULL, 0}: the reference model */
#define CLI_SIMULATE_DEFAULTS {{NULL, 0}, NULL, NULL, NULL, NULL, 2000}

/* `tether simulate FILE` with its settings. */
int cli_simulate(const char *file, const cli_simulate_settings *settings);


/* A loaded problem with its strength realisation, ready for the models. */
typedef struct {
  tt_problem *problem;
  tt_strengths *strengths;  /* NULL: identical cells */
} cli_case;

/* Loads FILE and draws its strengths, printing any error.  Returns
 * TT_EXIT_OK or the exit code to return (nothing to release then). */
int cli_case_load(const char *path, cli_case *c);
void cli_case_release(cli_case *c);

/* Replaces the case's cell count and redraws its strength scatter.
 * Returns TT_EXIT_OK, or an exit code after printing the error. */
int cli_case_set_cells(cli_case *c, size_t cells);

/* With a --model whose tether lies outside the model's validated domain
 * (its record's domain operation) and whose critical velocity is more
 * than TT_DOMAIN_WARNING_GAP off the reference model's: a warning on
 * stderr with the measured ratios, the bounds and both critical
 * velocities (`critical`, the model's, when known, else NAN: computed
 * here). */
void cli_warn_domain(const char *file, const cli_case *c, const tt_model_type *type,
                     double critical);


/* The snap velocity to use: --velocity's text when given (must be a finite
 * number > 0), else system.snap_velocity (an error pointing at the system
 * section when the file has none).  Returns TT_EXIT_OK or an exit code. */
int cli_snap_velocity(const char *command, const cli_case *c, const char *override_text,
                      double *velocity);

/* Summary of one model at `velocity` (the model prepared for the case's
 * chain, strengths and model settings, at its whole cell count); TT_OK,
 * TT_ERR_BUDGET, TT_ERR_NOMEM or TT_ERR_NONFINITE. */
tt_status cli_case_summary(const cli_case *c, const tt_model_type *model, double velocity,
                           tt_snap_summary *out);
/* The same for the system `system` (a load case's) from start state
 * `start` (snap.h), with what an integrated model measured beside it in
 * `stats` (may be NULL; its discretisation among them). */
tt_status cli_case_summary_from(const cli_case *c, const tt_model_type *model,
                                const tt_system *system, double velocity, tt_start_state start,
                                tt_snap_summary *out, tt_model_stats *stats);

/* Whether `type` can be prepared for the case (the lumped model needs the
 * elements' mass): prints the located reason the model gives; exit code
 * (2 for a tether the model cannot take), TT_EXIT_OK when it can. */
int cli_model_check(const cli_case *c, const tt_model_type *type);

/* Prints why model `type`'s summary or critical velocity failed (a
 * status of cli_case_summary_from / cli_case_critical_from):
 * TT_ERR_BUDGET, the model did not finish (which budget, and what to
 * change, from the model's record), out of memory, or not finite. */
void cli_print_model_failure(const char *file, const tt_model_type *type, tt_status status);

/* Critical velocity of one model. */
tt_status cli_case_critical(const cli_case *c, const tt_model_type *model, double *critical);
/* The same for `system` from `start`; TT_ERR_RANGE when a tensioned start
 * has no equilibrium (the setup's only failure). */
tt_status cli_case_critical_from(const cli_case *c, const tt_model_type *model,
                                 const tt_system *system, tt_start_state start,
                                 double *critical);
/* The same with the first break's velocity and how it was found;
 * `progress` (may be NULL) follows a scanning model's search. */
tt_status cli_case_critical_found(const cli_case *c, const tt_model_type *model,
                                  const tt_system *system, tt_start_state start,
                                  tt_model_progress_fn progress, void *user,
                                  tt_model_critical *out);

/* Writes the summary keys of MODEL.md section 4 into the current mapping. */
/* The chosen model's settings as settings: (its section's keys, the
 * discretisation and starting state of an integrated model among them);
 * nothing for a model without settings or for --model both. */
void cli_write_model_settings(tt_yaml_out *y, const cli_case *c, cli_model model);
void cli_write_summary(tt_yaml_out *y, const tt_snap_summary *s);

/* Writes the differences approx - exact: outcome_match, broken_primaries
 * (signed count) and relative differences of the numeric keys. */
void cli_write_difference(tt_yaml_out *y, const tt_snap_summary *approx,
                          const tt_snap_summary *exact);

/* (a - b) / |b|; 0 when both are 0, +-inf when only b is. */
double cli_relative_difference(double a, double b);

/* Ctrl-C handling for long jobs: install returns the flag that SIGINT,
 * SIGTERM and SIGHUP set (the one piece of process state, read by the
 * library through its stop options), so that a job stopped by any of them
 * keeps its best result; restore puts the previous handlers back. */
#define CLI_ENDING_SIGNALS 3
typedef struct {
  struct sigaction previous[CLI_ENDING_SIGNALS];
} cli_interrupt;

/* Every command: SIGINT, SIGTERM and SIGHUP remove the temporary files of
 * outputs being written before they end the process (jobs override this
 * with cli_interrupt_install while they run). */
void cli_clean_up_on_signals(void);

const volatile sig_atomic_t *cli_interrupt_install(cli_interrupt *guard);
void cli_interrupt_restore(cli_interrupt *guard);

/* Seconds on a monotonic clock. */
double cli_now_s(void);

#endif
