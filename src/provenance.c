/* provenance.c: settings, versions and the input's hash in result files. */
#include "provenance.h"

#include <stdio.h>

#include "versions.h"

void tt_provenance_write(tt_yaml_out *y, const tt_design_spec *spec, const tt_problem *problem) {
  tt_yaml_out_string(y, "algorithm", tt_algorithm_name(spec->algorithm));
  tt_yaml_out_string(y, "local_algorithm", tt_algorithm_name(spec->local_algorithm));
  tt_yaml_out_uint(y, "max_evaluations", spec->max_evaluations);
  tt_yaml_out_double(y, "relative_tolerance", spec->relative_tolerance);
  tt_yaml_out_uint(y, "seed", spec->seed);
  tt_yaml_out_double(y, "feasibility_tolerance", spec->feasibility_tolerance);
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
