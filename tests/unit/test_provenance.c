/* test_provenance.c: where a result came from (provenance.h), written
 * through the YAML writer and read back with libyaml's parser.
 *
 * - tt_provenance_write(): the optimizer settings of a file that sets each
 *   of them (tests/data/good/every-key.yaml), in their order, then the
 *   versions (the tool's as CMake's project() names it, NLopt's and
 *   libyaml's as the libraries report them), the input's path and its SHA-256, which is the
 *   file's as sha256sum computes it;
 * - tt_provenance_write_run(): the stop reasons of the four stages and the
 *   four evaluation counts. */
#include <nlopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "check.h"
#include "problem.h"
#include "provenance.h"
#include "study.h"

#define INPUT "tests/data/good/every-key.yaml"

typedef struct {
  char keys[32][64];
  char values[32][160];
  size_t count;
} flat_pairs;

/* The key/value pairs of `text`'s mappings, in document order (a nested
 * mapping's key with value "{"). */
static int flatten(const char *text, flat_pairs *out) {
  yaml_parser_t parser;
  yaml_parser_initialize(&parser);
  yaml_parser_set_input_string(&parser, (const unsigned char *)text, strlen(text));
  out->count = 0;
  int ok = 1, expect_key = 0, depth = 0;
  for (int done = 0; !done && ok;) {
    yaml_event_t event;
    if (!yaml_parser_parse(&parser, &event)) {
      ok = 0;
      break;
    }
    if (event.type == YAML_MAPPING_START_EVENT) {
      if (depth++ > 0 && out->count > 0) snprintf(out->values[out->count - 1], 160, "{");
      expect_key = 1;
    } else if (event.type == YAML_MAPPING_END_EVENT) {
      --depth;
      expect_key = 1;
    } else if (event.type == YAML_SCALAR_EVENT && out->count < 32) {
      const char *value = (const char *)event.data.scalar.value;
      if (expect_key) {
        snprintf(out->keys[out->count], 64, "%s", value);
        out->values[out->count][0] = '\0';
        out->count += 1;
      } else {
        snprintf(out->values[out->count - 1], 160, "%s", value);
      }
      expect_key = !expect_key;
    }
    done = event.type == YAML_STREAM_END_EVENT;
    yaml_event_delete(&event);
  }
  yaml_parser_delete(&parser);
  return ok;
}

typedef struct {
  const tt_design_spec *spec;
  const tt_problem *problem;
  const tt_run_summary *run;
} provenance_input;

static char *written(const provenance_input *in) {
  char *text = NULL;
  size_t size = 0;
  FILE *stream = open_memstream(&text, &size);
  tt_yaml_out y;
  tt_yaml_out_start(&y, stream);
  if (in->spec != NULL) tt_provenance_write(&y, in->spec, in->problem);
  if (in->run != NULL) tt_provenance_write_run(&y, in->run);
  const tt_status status = tt_yaml_out_finish(&y);
  fclose(stream);
  check_true(status == TT_OK, "the provenance is written");
  return text;
}

/* The SHA-256 of a file by the system's sha256sum ("" when there is none). */
static void sha256sum(const char *path, char out[65]) {
  out[0] = '\0';
  char command[256];
  snprintf(command, sizeof command, "sha256sum '%s' 2>/dev/null", path);
  FILE *pipe = popen(command, "r");
  if (pipe == NULL) return;
  if (fscanf(pipe, "%64s", out) != 1) out[0] = '\0';
  pclose(pipe);
}

static void test_provenance(void) {
  tt_study study;
  tt_study_init(&study);
  tt_problem *problem = NULL;
  tt_diag diag;
  tt_diag_init(&diag);
  if (!check_true(tt_problem_load(INPUT, &problem, &study, &diag) == TT_OK, "%s loads (%s)", INPUT,
                  diag.message)) {
    return;
  }
  const provenance_input in = {&study.design, problem, NULL};
  char *text = written(&in);
  flat_pairs pairs;
  check_true(flatten(text, &pairs), "it parses");
  int major, minor, bugfix;
  nlopt_version(&major, &minor, &bugfix);
  char nlopt[32], hash[65];
  snprintf(nlopt, sizeof nlopt, "%d.%d.%d", major, minor, bugfix);
  int yaml_major, yaml_minor, yaml_patch;
  yaml_get_version(&yaml_major, &yaml_minor, &yaml_patch);
  char libyaml[32];
  snprintf(libyaml, sizeof libyaml, "%d.%d.%d", yaml_major, yaml_minor, yaml_patch);
  sha256sum(INPUT, hash);
  const char *expected[][2] = {{"algorithm", "GN_ORIG_DIRECT"},
                               {"local_algorithm", "none"},
                               {"max_evaluations", "500"},
                               {"relative_tolerance", "1e-05"},
                               {"seed", "3"},
                               {"feasibility_tolerance", "1e-08"},
                               {"tool_version", PROJECT_VERSION},
                               {"nlopt_version", nlopt},
                               {"libyaml_version", libyaml},
                               {"input", INPUT},
                               {"input_sha256", hash[0] ? hash : problem->sha256}};
  const size_t n = sizeof expected / sizeof expected[0];
  check_true(pairs.count == n, "%zu keys written (expected %zu: recheck_tolerance is not one)",
             pairs.count, n);
  for (size_t i = 0; i < n && i < pairs.count; ++i) {
    check_true(strcmp(pairs.keys[i], expected[i][0]) == 0 &&
                   strcmp(pairs.values[i], expected[i][1]) == 0,
               "key %zu: %s: %s (expected %s: %s)", i + 1, pairs.keys[i], pairs.values[i],
               expected[i][0], expected[i][1]);
  }
  check_true(hash[0] != '\0', "the hash is checked against sha256sum");
  check_true(strcmp(problem->sha256, hash) == 0, "the loaded problem's hash is the file's");
  free(text);
  tt_problem_destroy(problem);
}

static void test_run(void) {
  tt_run_summary run;
  tt_run_summary_init(&run);
  run.stop[TT_STAGE_GLOBAL] = NLOPT_MAXEVAL_REACHED;
  run.stop[TT_STAGE_LOCAL] = NLOPT_XTOL_REACHED;
  run.stop[TT_STAGE_INTEGER] = TT_STOP_PROFILED;
  run.evaluations = 1234;
  run.approx_evaluations = 1200;
  run.exact_evaluations = 34;
  run.failed_evaluations = 5;
  const provenance_input in = {NULL, NULL, &run};
  char *text = written(&in);
  flat_pairs pairs;
  check_true(flatten(text, &pairs), "it parses");
  const char *expected[][2] = {{"stop_reason", "{"},
                               {"global", tt_stop_name(NLOPT_MAXEVAL_REACHED)},
                               {"local", tt_stop_name(NLOPT_XTOL_REACHED)},
                               {"integer", "whole counts profiled"},
                               {"exact_polish", "not run"},
                               {"evaluations", "{"},
                               {"total", "1234"},
                               {"approx", "1200"},
                               {"exact", "34"},
                               {"failed", "5"}};
  const size_t n = sizeof expected / sizeof expected[0];
  check_true(pairs.count == n, "%zu keys written (expected %zu)", pairs.count, n);
  for (size_t i = 0; i < n && i < pairs.count; ++i) {
    check_true(strcmp(pairs.keys[i], expected[i][0]) == 0 &&
                   strcmp(pairs.values[i], expected[i][1]) == 0,
               "run key %zu: %s: %s (expected %s: %s)", i + 1, pairs.keys[i], pairs.values[i],
               expected[i][0], expected[i][1]);
  }
  check_true(strcmp(tt_stop_name(NLOPT_MAXEVAL_REACHED), "MAXEVAL_REACHED") == 0,
             "NLopt's stop reasons by their names (%s)", tt_stop_name(NLOPT_MAXEVAL_REACHED));
  free(text);
}

int main(void) {
  test_provenance();
  test_run();
  return check_report();
}
