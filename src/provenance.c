/* provenance.c: settings, versions and the input's hash in result files. */
#include "provenance.h"

#include <stddef.h>
#include <stdio.h>

#include "key_rows.h"
#include "study_load.h"

#include "versions.h"

void tt_provenance_write(tt_yaml_out *y, const tt_design_spec *spec, const tt_problem *problem) {
  /* the optimizer's settings by its rows, but recheck_tolerance: a result
   * file states it beside the re-check it decides */
  for (size_t i = 0; i < tt_optimizer_keys.count; ++i) {
    const tt_key_spec *row = &tt_optimizer_keys.rows[i];
    if (row->offset != offsetof(tt_design_spec, recheck_tolerance)) {
      tt_key_rows_write_one(y, row, spec);
    }
  }
  int major, minor, bugfix;
  tt_version_nlopt(&major, &minor, &bugfix);
  char nlopt[32];
  snprintf(nlopt, sizeof nlopt, "%d.%d.%d", major, minor, bugfix);
  tt_yaml_out_string(y, "tool_version", TT_VERSION);
  tt_yaml_out_string(y, "nlopt_version", nlopt);
  tt_yaml_out_string(y, "libyaml_version", tt_version_yaml());
  tt_yaml_out_string(y, "input", problem->path);
  tt_yaml_out_string(y, "input_sha256", problem->sha256);
}

void tt_provenance_write_run(tt_yaml_out *y, const tt_run_summary *run) {
  tt_yaml_out_begin_map(y, "stop_reason");
  for (int stage = 0; stage < TT_STAGE_COUNT; ++stage) {
    tt_yaml_out_string(y, tt_run_stage_key((tt_run_stage)stage), tt_stop_name(run->stop[stage]));
  }
  tt_yaml_out_end_map(y);
  tt_yaml_out_begin_map(y, "evaluations");
  tt_yaml_out_uint(y, "total", run->evaluations);
  tt_yaml_out_uint(y, "approx", run->approx_evaluations);
  tt_yaml_out_uint(y, "exact", run->exact_evaluations);
  tt_yaml_out_uint(y, "failed", run->failed_evaluations);
  tt_yaml_out_end_map(y);
}
