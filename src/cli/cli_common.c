/* cli_common.c: option parsing, diagnostics and loading for the commands. */
#define _POSIX_C_SOURCE 200809L
#include "cli.h"

#include "atomic_file.h"
#include "plausibility.h"
#include "problem_load.h"

#ifdef _OPENMP
#include <omp.h>
#endif

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <fnmatch.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>
#include <string.h>
#include <time.h>

int cli_usage_error(const char *command, const char *format, ...) {
  va_list args;
  fprintf(stderr, "tether%s%s: error: ", command ? " " : "", command ? command : "");
  va_start(args, format);
  vfprintf(stderr, format, args);
  va_end(args);
  fprintf(stderr, "\n(run 'tether %s%s--help' for usage)\n", command ? command : "",
          command ? " " : "");
  return TT_EXIT_INPUT;
}

void cli_print_diag(const tt_diag *diag) {
  if (diag->file[0] != '\0' && diag->line > 0) {
    fprintf(stderr, "%s:%zu:%zu: error: %s\n", diag->file, diag->line, diag->column,
            diag->message);
  } else if (diag->file[0] != '\0') {
    fprintf(stderr, "%s: error: %s\n", diag->file, diag->message);
  } else {
    fprintf(stderr, "tether: error: %s\n", diag->message);
  }
}

int cli_exit_code(tt_status status) {
  switch (status) {
    case TT_ERR_SYNTAX:
    case TT_ERR_SCHEMA:
    case TT_ERR_RANGE:
    case TT_ERR_TAILORING:
    case TT_ERR_USAGE:
    case TT_ERR_INVALID:
      return TT_EXIT_INPUT;
    default:
      return TT_EXIT_FAILED;
  }
}

int cli_load_exit_code(tt_status status) {
  return status == TT_ERR_IO ? TT_EXIT_INPUT : cli_exit_code(status);
}

/* Option matching: if argv[*i] is `--name VALUE` or `--name=VALUE`, sets
 * *value, advances *i past it and returns 1; returns -1 when the option is
 * given without a value (error printed); 0 when argv[*i] is not it. */
static int cli_option(const char *command, int argc, char **argv, int *i, const char *name,
                      const char **value) {
  const char *arg = argv[*i];
  const size_t length = strlen(name);
  if (strncmp(arg, name, length) != 0) return 0;
  if (arg[length] == '=') {
    *value = arg + length + 1;
    *i += 1;
    return 1;
  }
  if (arg[length] != '\0') return 0;
  if (*i + 1 >= argc) {
    cli_usage_error(command, "option %s needs a value", name);
    return -1;
  }
  *value = argv[*i + 1];
  *i += 2;
  return 1;
}

int cli_parse(const char *command, const char *help, int argc, char **argv,
              const cli_option_spec *options, size_t count, const char **file, int *code) {
  *file = NULL;
  for (int i = 1; i < argc;) {
    if (cli_is_help(argv[i])) {
      fputs(help, stdout);
      *code = cli_finish_stdout();
      return 1;
    }
    int matched = 0;
    for (size_t k = 0; k < count && !matched; ++k) {
      const cli_option_spec *o = &options[k];
      if (o->kind == CLI_OPTION_FLAG) {
        if (strcmp(argv[i], o->name) == 0) {
          *(int *)o->target = 1;
          ++i;
          matched = 1;
        }
        continue;
      }
      const char *value = NULL;
      const int r = cli_option(command, argc, argv, &i, o->name, &value);
      if (r == 0) continue;
      matched = 1;
      if (r < 0) {
        *code = TT_EXIT_INPUT;
        return 1;
      }
      switch (o->kind) {
        case CLI_OPTION_TEXT:
          if (value[0] == '\0') {
            *code = cli_usage_error(command, "%s: give a value", o->name);
            return 1;
          }
          *(const char **)o->target = value;
          break;
        case CLI_OPTION_SIZE: {
          size_t n = 0;
          if (cli_parse_size(value, &n) != 0 || n < o->min || n > o->max) {
            if (o->max == SIZE_MAX) {
              *code = cli_usage_error(command, "%s '%s': must be a whole number >= %zu", o->name,
                                      value, o->min);
            } else {
              *code = cli_usage_error(command, "%s '%s': must be a whole number from %zu to %zu",
                                      o->name, value, o->min, o->max);
            }
            return 1;
          }
          *(size_t *)o->target = n;
          break;
        }
        case CLI_OPTION_MODEL:
        case CLI_OPTION_MODEL_OR_BOTH:
          if (cli_parse_model(command, value, o->kind == CLI_OPTION_MODEL_OR_BOTH,
                              (cli_model *)o->target) != 0) {
            *code = TT_EXIT_INPUT;
            return 1;
          }
          break;
        case CLI_OPTION_FLAG: break;
      }
    }
    if (matched) continue;
    if (argv[i][0] == '-' && argv[i][1] != '\0') {
      *code = cli_usage_error(command, "unknown option '%s'", argv[i]);
      return 1;
    }
    if (*file != NULL) {
      *code = cli_usage_error(command, "more than one problem file given");
      return 1;
    }
    *file = argv[i++];
  }
  if (*file == NULL) {
    *code = cli_usage_error(command, "no problem file given");
    return 1;
  }
  return 0;
}

int cli_parse_double(const char *text, double *out) {
  char *end = NULL;
  errno = 0;
  if (text[0] == '\0' || strchr(" \t\n", text[0]) != NULL) return -1;
  for (const char *p = text; *p; ++p) {
    if (strchr("0123456789+-.eE", *p) == NULL) return -1;
  }
  double value = strtod(text, &end);
  if (end == text || *end != '\0' || errno == ERANGE || !isfinite(value)) return -1;
  *out = value;
  return 0;
}

int cli_parse_size(const char *text, size_t *out) {
  if (text[0] < '0' || text[0] > '9') return -1;
  for (const char *p = text; *p; ++p) {
    if (*p < '0' || *p > '9') return -1;
  }
  errno = 0;
  unsigned long long value = strtoull(text, NULL, 10);
  if (errno == ERANGE || value > (unsigned long long)SIZE_MAX) return -1;
  *out = (size_t)value;
  return 0;
}

int cli_is_help(const char *arg) {
  return strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0;
}

int cli_load_problem(const char *path, tt_problem **problem, tt_study *study) {
  tt_diag diag;
  tt_diag_init(&diag);
  /* valid but implausible values: said, never fatal, and before an error
   * they may explain (a modulus in GPa before the tailoring error) */
  tt_warning warnings[TT_WARNINGS_MAX];
  size_t count = 0;
  tt_status status =
      tt_problem_load_warned(path, problem, study, &diag, warnings, TT_WARNINGS_MAX, &count);
  cli_print_warnings(path, warnings, count);
  if (status != TT_OK) {
    cli_print_diag(&diag);
    return cli_load_exit_code(status);
  }
  return TT_EXIT_OK;
}

void cli_print_warnings(const char *path, const tt_warning *warnings, size_t count) {
  for (size_t i = 0; i < count; ++i) {
    fprintf(stderr, "%s:%zu:%zu: warning: %s\n", path, warnings[i].mark.line,
            warnings[i].mark.column, warnings[i].message);
  }
}

int cli_no_section(const char *path, const char *section, const char *keys, tt_problem *problem) {
  fprintf(stderr, "%s:1:1: error: the file has no %s (%s; see problems/README.md)\n", path,
          section, keys);
  tt_problem_destroy(problem);
  return TT_EXIT_INPUT;
}

int cli_results_folder(const char *command, const char *out, const char *name, char *folder,
                       size_t size) {
  const int w = out != NULL ? snprintf(folder, size, "%s", out)
                            : snprintf(folder, size, "results/%s", name);
  if (w < 0 || (size_t)w >= size) {
    return cli_usage_error(command, "--out: the path is longer than %zu bytes", size - 1);
  }
  return TT_EXIT_OK;
}

int cli_refuse_input_as_output(const char *command, const char *input, const char *option,
                               const char *output) {
  struct stat in, out;
  if (output == NULL || strcmp(output, "-") == 0 || stat(input, &in) != 0 ||
      stat(output, &out) != 0 || in.st_dev != out.st_dev || in.st_ino != out.st_ino) {
    return TT_EXIT_OK;
  }
  return cli_usage_error(command, "%s %s is the input file %s: writing it would destroy the "
                                  "problem; choose another %s",
                         option, output, input, option);
}

/* The folder part of `path` ("." when it has none), into `out`. */
static void folder_of(const char *path, char *out, size_t size) {
  const char *slash = strrchr(path, '/');
  if (slash == NULL) {
    snprintf(out, size, ".");
  } else if (slash == path) {
    snprintf(out, size, "/");
  } else {
    snprintf(out, size, "%.*s", (int)(slash - path), path);
  }
}

int cli_refuse_input_in_folder(const char *command, const char *input, const char *option,
                               const char *folder, const char *const *names) {
  char input_folder[4096], name_folder[8192];
  folder_of(input, input_folder, sizeof input_folder);
  const char *slash = strrchr(input, '/');
  const char *base = slash != NULL ? slash + 1 : input;
  struct stat in;
  if (stat(input_folder, &in) != 0) return TT_EXIT_OK;
  for (size_t k = 0; names[k] != NULL; ++k) {
    const char *name_slash = strrchr(names[k], '/');
    const char *pattern = name_slash != NULL ? name_slash + 1 : names[k];
    if (name_slash != NULL) {
      snprintf(name_folder, sizeof name_folder, "%s/%.*s", folder, (int)(name_slash - names[k]),
               names[k]);
    } else {
      snprintf(name_folder, sizeof name_folder, "%s", folder);
    }
    struct stat out;
    if (stat(name_folder, &out) != 0 || in.st_dev != out.st_dev || in.st_ino != out.st_ino ||
        fnmatch(pattern, base, 0) != 0) {
      continue;
    }
    return cli_usage_error(command, "%s %s would write %s/%s over the input file %s: choose "
                                    "another %s, or copy the input elsewhere first",
                           option, folder, name_folder, base, input, option);
  }
  return TT_EXIT_OK;
}

void cli_print_verdict(tt_yaml_out *y, const tt_review_summary *v) {
  if (v->verdict == NULL) return;
  tt_yaml_out_string(y, "verdict", v->verdict);
  tt_yaml_out_uint(y, "checks", v->checks);
  tt_yaml_out_uint(y, "failed", v->failed);
  tt_yaml_out_uint(y, "not_established", v->not_established);
  tt_yaml_out_uint(y, "warnings", v->warnings);
  if (v->first[0] != '\0') tt_yaml_out_string(y, "first", v->first);
}

int cli_progress_wanted(int forced) { return forced || isatty(STDERR_FILENO); }

void cli_write_units(tt_yaml_out *y, const tt_units_stats *stats) {
  const double n = stats->units > 0 ? (double)stats->units : 1;
  tt_yaml_out_begin_map(y, "units");
  tt_yaml_out_uint(y, "computed", stats->units);
  tt_yaml_out_double(y, "compute_mean", stats->compute_s / n);
  tt_yaml_out_double(y, "compute_max", stats->compute_max_s);
  tt_yaml_out_double(y, "owner_per_unit", stats->owner_s / n);
  tt_yaml_out_double(y, "idle_per_unit", stats->idle_s / n);
  tt_yaml_out_end_map(y);
}

void cli_show_units(cli_progress *p, const char *command, const char *what,
                    const tt_units_progress *units) {
  const double rate = units->elapsed_s > 0 ? (double)units->done / units->elapsed_s : 0;
  if (rate > 0 && units->done < units->total) {
    cli_progress_show(p, "%s: %zu of %zu %s, %.3g/s, %.0f s left", command, units->done,
                      units->total, what, rate, (double)(units->total - units->done) / rate);
  } else {
    cli_progress_show(p, "%s: %zu of %zu %s, %.3g/s, %.1f s", command, units->done, units->total,
                      what, rate, units->elapsed_s);
  }
}

size_t cli_threads(size_t requested) {
  if (requested > 0) return requested;
#ifdef _OPENMP
  /* the processors are shared by the ranks of an MPI job on this machine
   * (unless OMP_NUM_THREADS says how many each takes) */
  /* ... and unless the launcher bound each rank to its own processors,
   * which OpenMP's default already counts */
  const size_t all = (size_t)omp_get_max_threads();
  const int bound = (long)omp_get_num_procs() < sysconf(_SC_NPROCESSORS_ONLN);
  const size_t local = getenv("OMP_NUM_THREADS") != NULL || bound ? 1 : cli_cluster_local_processes();
  return all / local > 0 ? all / local : 1;
#else
  return 1; /* built without OpenMP: one thread */
#endif
}

int cli_finish_stdout(void) {
  if (fflush(stdout) != 0 || ferror(stdout)) {
    fprintf(stderr, "tether: error: cannot write to standard output: %s\n", strerror(errno));
    return TT_EXIT_FAILED;
  }
  return TT_EXIT_OK;
}

int cli_finish_summary(tt_yaml_out *summary) {
  const tt_status status = tt_yaml_out_finish(summary);
  if (status != TT_OK) {
    fprintf(stderr, "tether: error: cannot write the summary to standard output: %s\n",
            status == TT_ERR_IO ? strerror(errno) : tt_status_str(status));
    return TT_EXIT_FAILED;
  }
  return cli_finish_stdout();
}

int cli_parse_model(const char *command, const char *value, int allow_both, cli_model *model) {
  model->both = allow_both && strcmp(value, "both") == 0;
  model->model = model->both ? NULL : tt_model_find(value);
  if (!model->both && model->model == NULL) {
    char names[256];
    tt_model_names(names, sizeof names);
    cli_usage_error(command, "unknown model '%s'; allowed: %s%s", value, names,
                    allow_both ? ", both" : "");
    return -1;
  }
  return 0;
}

const char *cli_model_name(cli_model model) {
  return model.both ? "both" : model.model->name;
}

int cli_case_load(const char *path, cli_case *c) {
  c->problem = NULL;
  c->strengths = NULL;
  int code = cli_load_problem(path, &c->problem, NULL);
  if (code != TT_EXIT_OK) return code;
  tt_diag diag;
  tt_diag_init(&diag);
  if (tt_problem_strengths(c->problem, &c->strengths, &diag) != TT_OK) {
    cli_print_diag(&diag);
    tt_problem_destroy(c->problem);
    c->problem = NULL;
    return cli_exit_code(diag.code);
  }
  return TT_EXIT_OK;
}

int cli_case_set_cells(cli_case *c, size_t cells) {
  c->problem->chain.cells = cells;
  tt_strengths_destroy(c->strengths);
  c->strengths = NULL;
  tt_diag diag;
  tt_diag_init(&diag);
  if (tt_problem_strengths(c->problem, &c->strengths, &diag) != TT_OK) {
    cli_print_diag(&diag);
    return cli_exit_code(diag.code);
  }
  return TT_EXIT_OK;
}

void cli_case_release(cli_case *c) {
  tt_strengths_destroy(c->strengths);
  tt_problem_destroy(c->problem);
  c->strengths = NULL;
  c->problem = NULL;
}

int cli_snap_velocity(const char *command, const cli_case *c, const char *override_text,
                      double *velocity) {
  if (override_text != NULL) {
    if (cli_parse_double(override_text, velocity) != 0 || !(*velocity > 0)) {
      return cli_usage_error(command, "--velocity '%s': must be a finite number > 0 [m/s]",
                             override_text);
    }
    return TT_EXIT_OK;
  }
  const tt_problem *p = c->problem;
  if (!p->system.has_snap_velocity) {
    fprintf(stderr,
            "%s:%zu:%zu: error: 'system.snap_velocity' is not given: add it [m/s, > 0] or "
            "pass --velocity V\n",
            p->path, p->system_mark.line, p->system_mark.column);
    return TT_EXIT_INPUT;
  }
  *velocity = p->system.snap_velocity_mps;
  return TT_EXIT_OK;
}

static volatile sig_atomic_t interrupted;

static void on_interrupt(int signal_number) {
  (void)signal_number;
  interrupted = 1;
}

/* The signals that end a run: Ctrl-C, what `timeout`, `kill` and batch
 * schedulers send, and a closed terminal. */
static const int ending_signals[CLI_ENDING_SIGNALS] = {SIGINT, SIGTERM, SIGHUP};

const volatile sig_atomic_t *cli_interrupt_install(cli_interrupt *guard) {
  struct sigaction action;
  memset(&action, 0, sizeof action);
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  interrupted = 0;
  for (int k = 0; k < CLI_ENDING_SIGNALS; ++k) {
    sigaction(ending_signals[k], &action, &guard->previous[k]);
  }
  return &interrupted;
}

void cli_interrupt_restore(cli_interrupt *guard) {
  for (int k = 0; k < CLI_ENDING_SIGNALS; ++k) {
    sigaction(ending_signals[k], &guard->previous[k], NULL);
  }
}

/* Removes the temporary files, then lets the signal end the process as
 * it would have (its exit status says which signal). */
static void on_ending_signal(int signal_number) {
  tt_atomic_file_remove_temporaries();
  signal(signal_number, SIG_DFL);
  raise(signal_number);
}

void cli_clean_up_on_signals(void) {
  struct sigaction action;
  memset(&action, 0, sizeof action);
  action.sa_handler = on_ending_signal;
  sigemptyset(&action.sa_mask);
  for (int k = 0; k < CLI_ENDING_SIGNALS; ++k) {
    struct sigaction previous;
    /* a signal the caller ignores (nohup) stays ignored */
    if (sigaction(ending_signals[k], NULL, &previous) == 0 && previous.sa_handler == SIG_IGN) {
      continue;
    }
    sigaction(ending_signals[k], &action, NULL);
  }
}

double cli_now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
