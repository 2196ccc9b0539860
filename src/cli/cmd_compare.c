/* cmd_compare.c: `tether compare FILE`: the approximate model against the
 * exact one over cell counts and snap velocities, as CSV and Markdown. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "cli.h"
#include "numfmt.h"

static const char *compare_help =
    "usage: tether compare FILE [--model approx|lumped] [--velocities V1,V2,...]\n"
    "                           [--cells N1,N2,...] [--out PATH]\n"
    "\n"
    "Compares the approximate three-stage model (or with --model lumped the\n"
    "lumped-mass tether, its columns named _lumped) with the exact one for every\n"
    "combination of cell count and snap velocity: outcome, broken_primaries,\n"
    "peak_force, max_elongation, end_time, dissipated_energy and\n"
    "critical_velocity by both models, with relative differences\n"
    "(approx - exact) / |exact|, and the stage (I, II, III) in which the\n"
    "approximate response ends.\n"
    "\n"
    "  --velocities L  snap velocities [m/s]; default: the file's snap_velocity\n"
    "                  and 0.5, 0.8, 0.95, 1.05, 1.2 x each cell count's exact\n"
    "                  critical velocity\n"
    "  --cells L       cell counts; default: the file's (scatter is redrawn)\n"
    "  --out PATH      write PATH.csv and PATH.md (a .csv or .md suffix is\n"
    "                  dropped); without it the Markdown table goes to stdout\n";

#define MAX_LIST 64

/* Parses "a,b,c" into values; returns the count, or -1 on a bad item. */
static int parse_list(const char *text, double *values, int integers) {
  int count = 0;
  const char *p = text;
  while (*p != '\0') {
    const char *comma = strchr(p, ',');
    const size_t length = comma ? (size_t)(comma - p) : strlen(p);
    char item[64];
    if (length == 0 || length >= sizeof item || count >= MAX_LIST) return -1;
    memcpy(item, p, length);
    item[length] = '\0';
    if (integers) {
      size_t n;
      if (cli_parse_size(item, &n) != 0 || n < 1 || n > 10000000) return -1;
      values[count++] = (double)n;
    } else {
      double v;
      if (cli_parse_double(item, &v) != 0 || !(v > 0)) return -1;
      values[count++] = v;
    }
    p = comma ? comma + 1 : p + length;
    if (comma && *p == '\0') return -1;
  }
  return count;
}

typedef struct {
  size_t cells;
  double velocity, critical_exact, critical_approx;
  tt_snap_summary exact, approx;
  int approx_stage;
} compare_row;

/* Whether `other` is the three-stage search model, whose table names the
 * stage its response ends in. */
static int staged(const tt_model_type *other) {
  return (other->roles & TT_ROLE_SEARCH) != 0 && other->sim_start != NULL;
}

static const char *stage_name(int stage) {
  return stage == 0 ? "I" : stage == 1 ? "II" : "III";
}

static void csv_number(FILE *f, double x, int last) {
  char text[TT_NUMFMT_SIZE];
  fprintf(f, "%s%s", tt_numfmt_double(text, x), last ? "\n" : ",");
}

static void write_csv(FILE *f, const tt_model_type *other, const compare_row *rows,
                      size_t count) {
  const char *o = other->name;
  const int approx = staged(other);
  fprintf(f, "cells,velocity_mps,velocity_ratio,outcome_exact,outcome_%s,outcome_match,%s", o,
          approx ? "approx_stage," : "");
  fprintf(f, "broken_primaries_exact,broken_primaries_%s,", o);
  const char *quantities[] = {"peak_force", "max_elongation", "end_time", "dissipated_energy",
                              "critical_velocity"};
  const char *units[] = {"N", "m", "s", "J", "mps"};
  for (int k = 0; k < 5; ++k) {
    fprintf(f, "%s_exact_%s,%s_%s_%s,%s_rel_diff%s", quantities[k], units[k], quantities[k], o,
            units[k], quantities[k], k == 4 ? "\n" : ",");
  }
  for (size_t i = 0; i < count; ++i) {
    const compare_row *r = &rows[i];
    fprintf(f, "%zu,", r->cells);
    csv_number(f, r->velocity, 0);
    csv_number(f, r->velocity / r->critical_exact, 0);
    fprintf(f, "%s,%s,%s,", tt_outcome_str(r->exact.outcome), tt_outcome_str(r->approx.outcome),
            r->exact.outcome == r->approx.outcome ? "true" : "false");
    if (approx) fprintf(f, "%s,", stage_name(r->approx_stage));
    fprintf(f, "%zu,%zu,", r->exact.broken_primaries, r->approx.broken_primaries);
    const double pairs[][2] = {
        {r->exact.peak_force_N, r->approx.peak_force_N},
        {r->exact.max_elongation_m, r->approx.max_elongation_m},
        {r->exact.end_time_s, r->approx.end_time_s},
        {r->exact.dissipated_energy_J, r->approx.dissipated_energy_J},
        {r->critical_exact, r->critical_approx},
    };
    for (int k = 0; k < 5; ++k) {
      csv_number(f, pairs[k][0], 0);
      csv_number(f, pairs[k][1], 0);
      csv_number(f, cli_relative_difference(pairs[k][1], pairs[k][0]), k == 4);
    }
  }
}

static void write_markdown(FILE *f, const tt_model_type *other, const char *name,
                           const compare_row *rows, size_t count) {
  const char *o = other->name;
  const int approx = staged(other);
  if (approx) {
    fprintf(f, "# Approximate against exact model: %s\n\n", name);
    fprintf(f,
            "Relative differences are (approx - exact) / |exact|.  `u/u_c` is the snap\n"
            "velocity over the exact critical velocity; `stage` is where the approximate\n"
            "response ends (I elastic, II yield line, III last elastic stage).\n\n");
  } else {
    fprintf(f, "# %c%s against exact model: %s\n\n", other->title[0] - 32, other->title + 1,
            name);
    fprintf(f,
            "Relative differences are (%s - exact) / |exact|.  `u/u_c` is the snap\n"
            "velocity over the exact (massless) critical velocity.\n\n",
            o);
  }
  fprintf(f, "| cells | velocity [m/s] | u/u_c | outcome exact | outcome %s |%s broken "
             "exact / %s | peak force [N] | diff | max elongation [m] | diff | end time [s] | "
             "diff | dissipated [J] | diff | critical velocity exact / %s [m/s] | diff |\n",
          o, approx ? " stage |" : "", o, o);
  fprintf(f, "|---:|---:|---:|---|---|%s---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
          approx ? "---|" : "");
  for (size_t i = 0; i < count; ++i) {
    const compare_row *r = &rows[i];
    fprintf(f, "| %zu | %.6g | %.4f | %s | %s%s |", r->cells, r->velocity,
            r->velocity / r->critical_exact, tt_outcome_str(r->exact.outcome),
            tt_outcome_str(r->approx.outcome),
            r->exact.outcome == r->approx.outcome ? "" : " **(differs)**");
    if (approx) fprintf(f, " %s |", stage_name(r->approx_stage));
    fprintf(f,
            " %zu / %zu | %.6g | %+.2e | %.6g | %+.2e | "
            "%.6g | %+.2e | %.6g | %+.2e | %.6g / %.6g | %+.2e |\n",
            r->exact.broken_primaries, r->approx.broken_primaries, r->exact.peak_force_N,
            cli_relative_difference(r->approx.peak_force_N, r->exact.peak_force_N),
            r->exact.max_elongation_m,
            cli_relative_difference(r->approx.max_elongation_m, r->exact.max_elongation_m),
            r->exact.end_time_s, cli_relative_difference(r->approx.end_time_s, r->exact.end_time_s),
            r->exact.dissipated_energy_J,
            cli_relative_difference(r->approx.dissipated_energy_J, r->exact.dissipated_energy_J),
            r->critical_exact, r->critical_approx,
            cli_relative_difference(r->critical_approx, r->critical_exact));
  }
}

/* The stage in which the response of the staged model `other` ends. */
static int approx_end_stage(const cli_case *c, const tt_model_type *other, double velocity) {
  const tt_chain *chain = &c->problem->chain;
  tt_snap_setup setup;
  tt_model model;
  tt_model_sim sim;
  tt_phase phase;
  int stage = 0;
  tt_snap_setup_init(&setup, chain, c->strengths, &c->problem->system, velocity, NULL);
  if (tt_model_prepare(&model, other, chain, c->strengths, (double)chain->cells,
                       &c->problem->models, NULL) == TT_OK) {
    tt_model_sim_start(&sim, &model, &setup);
    while (tt_model_sim_next(&sim, &phase)) stage = (int)phase.stage;
  }
  tt_model_release(&model);
  return stage;
}

static int write_outputs(const char *out, const tt_model_type *other, const char *name,
                         const compare_row *rows, size_t count) {
  if (out == NULL) {
    write_markdown(stdout, other, name, rows, count);
    return cli_finish_stdout();
  }
  size_t length = strlen(out);
  char *stem = malloc(length + 5);
  if (stem == NULL) return TT_EXIT_FAILED;
  memcpy(stem, out, length + 1);
  if (length > 4 && strcmp(stem + length - 4, ".csv") == 0) stem[length - 4] = '\0';
  if (length > 3 && strcmp(stem + length - 3, ".md") == 0) stem[length - 3] = '\0';
  char *csv = malloc(strlen(stem) + 5), *md = malloc(strlen(stem) + 4);
  int code = TT_EXIT_OK;
  tt_diag diag;
  tt_diag_init(&diag);
  if (csv == NULL || md == NULL) {
    code = TT_EXIT_FAILED;
  } else {
    sprintf(csv, "%s.csv", stem);
    sprintf(md, "%s.md", stem);
    tt_atomic_file fc = {0}, fm = {0};
    if (tt_atomic_file_open(&fc, csv, &diag) != TT_OK) {
      code = TT_EXIT_FAILED;
    } else if (tt_atomic_file_open(&fm, md, &diag) != TT_OK) {
      tt_atomic_file_abort(&fc);
      code = TT_EXIT_FAILED;
    } else {
      write_csv(fc.stream, other, rows, count);
      write_markdown(fm.stream, other, name, rows, count);
      if (tt_atomic_file_commit(&fc, &diag) != TT_OK) code = TT_EXIT_FAILED;
      if (tt_atomic_file_commit(&fm, &diag) != TT_OK) code = TT_EXIT_FAILED;
    }
    if (code != TT_EXIT_OK) cli_print_diag(&diag);
  }
  free(stem);
  free(csv);
  free(md);
  return code;
}

int tt_cmd_compare(int argc, char **argv) {
  const char *file = NULL, *out = NULL;
  double velocities[MAX_LIST], cells_list[MAX_LIST];
  int velocity_count = 0, cells_count = 0;
  const char *velocities_text = NULL, *cells_text = NULL;
  const cli_model search = {tt_model_for_role(TT_ROLE_SEARCH), 0};
  cli_model model = search;
  const cli_option_spec flags[] = {
      {"--model", CLI_OPTION_MODEL, &model, 0, 0},
      {"--velocities", CLI_OPTION_TEXT, &velocities_text, 0, 0},
      {"--cells", CLI_OPTION_TEXT, &cells_text, 0, 0},
      {"--out", CLI_OPTION_TEXT, &out, 0, 0},
  };
  int code = TT_EXIT_OK;
  if (cli_parse("compare", compare_help, argc, argv, flags, sizeof flags / sizeof *flags,
                &file, &code) != 0) {
    return code;
  }
  if (velocities_text != NULL && (velocity_count = parse_list(velocities_text, velocities, 0)) <= 0) {
    return cli_usage_error("compare", "--velocities '%s': give up to %d numbers > 0 [m/s], "
                           "separated by commas", velocities_text, MAX_LIST);
  }
  if (cells_text != NULL && (cells_count = parse_list(cells_text, cells_list, 1)) <= 0) {
    return cli_usage_error("compare", "--cells '%s': give up to %d whole numbers from 1 to "
                           "1e7, separated by commas", cells_text, MAX_LIST);
  }
  if (out != NULL) {
    char csv[4200], md[4200];
    snprintf(csv, sizeof csv, "%s.csv", out);
    snprintf(md, sizeof md, "%s.md", out);
    if ((code = cli_refuse_input_as_output("compare", file, "--out", csv)) != TT_EXIT_OK ||
        (code = cli_refuse_input_as_output("compare", file, "--out", md)) != TT_EXIT_OK) {
      return code;
    }
  }
  cli_case c;
  code = cli_case_load(file, &c);
  if (code != TT_EXIT_OK) return code;
  const tt_model_type *other = model.model;
  const tt_model_type *reference = tt_model_for_role(TT_ROLE_REFERENCE);
  if (other == reference) {
    cli_case_release(&c);
    return cli_usage_error("compare", "--model exact: compare another model (approx or lumped) "
                                      "with the exact one");
  }
  if (cells_count == 0) {
    cells_list[0] = (double)c.problem->chain.cells;
    cells_count = 1;
  }
  const size_t capacity = (size_t)cells_count * (MAX_LIST + 6);
  compare_row *rows = calloc(capacity, sizeof *rows);
  size_t count = 0;
  if (rows == NULL) code = TT_EXIT_FAILED;
  for (int ci = 0; code == TT_EXIT_OK && ci < cells_count; ++ci) {
    if ((code = cli_case_set_cells(&c, (size_t)cells_list[ci])) != TT_EXIT_OK ||
        (code = cli_model_check(&c, other)) != TT_EXIT_OK) {
      break;
    }
    double critical_exact = 0, critical_approx = 0;
    const tt_model_type *failed = reference;
    tt_status status = cli_case_critical(&c, reference, &critical_exact);
    if (status == TT_OK) {
      failed = other;
      status = cli_case_critical(&c, other, &critical_approx);
    }
    if (status != TT_OK) {
      fprintf(stderr, "%s: %zu cells: the critical velocity:\n", file, c.problem->chain.cells);
      cli_print_model_failure(file, failed, status);
      code = TT_EXIT_FAILED;
      break;
    }
    double list[MAX_LIST + 6];
    int n = 0;
    if (velocity_count > 0) {
      for (int k = 0; k < velocity_count; ++k) list[n++] = velocities[k];
    } else {
      if (c.problem->system.has_snap_velocity) list[n++] = c.problem->system.snap_velocity_mps;
      const double factors[] = {0.5, 0.8, 0.95, 1.05, 1.2};
      for (int k = 0; k < 5; ++k) {
        if (critical_exact > 0) list[n++] = factors[k] * critical_exact;
      }
    }
    for (int k = 0; k < n && code == TT_EXIT_OK; ++k) {
      compare_row *r = &rows[count++];
      r->cells = c.problem->chain.cells;
      r->velocity = list[k];
      r->critical_exact = critical_exact;
      r->critical_approx = critical_approx;
      const tt_model_type *failing = reference;
      tt_status responded = cli_case_summary(&c, reference, list[k], &r->exact);
      if (responded == TT_OK) {
        failing = other;
        responded = cli_case_summary(&c, other, list[k], &r->approx);
      }
      if (responded != TT_OK) {
        fprintf(stderr, "%s: %zu cells, %.17g m/s: the response:\n", file, r->cells, list[k]);
        cli_print_model_failure(file, failing, responded);
        code = TT_EXIT_FAILED;
      }
      if (staged(other)) r->approx_stage = approx_end_stage(&c, other, list[k]);
    }
  }
  if (code == TT_EXIT_OK) code = write_outputs(out, other, c.problem->name, rows, count);
  free(rows);
  cli_case_release(&c);
  return code;
}
