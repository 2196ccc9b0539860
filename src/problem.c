/* problem.c: problem lifetime and the derived quantities of the system. */
#include "problem.h"

#include <math.h>
#include <stdlib.h>

const char *tt_job_name(tt_job job) {
  switch (job) {
    case TT_JOB_OPTIMIZE: return "optimize";
    case TT_JOB_CAPACITY: return "capacity";
    case TT_JOB_SIMULATE: return "simulate";
    case TT_JOB_CRITICAL: return "critical";
    case TT_JOB_PARETO: return "pareto";
    case TT_JOB_REVIEW: return "review";
    case TT_JOB_NONE: break;
  }
  return "";
}

void tt_problem_destroy(tt_problem *problem) {
  if (problem == NULL) return;
  for (size_t i = 0; i < problem->material_count; ++i) {
    free(problem->materials[i].name);
  }
  free(problem->materials);
  free(problem->path);
  free(problem->name);
  free(problem->description);
  free(problem);
}

const tt_material *tt_problem_element_material(const tt_problem *problem,
                                               const tt_element_spec *spec) {
  if (spec->material_index < 0) return NULL;
  return &problem->materials[spec->material_index];
}

double tt_system_airborne_fraction(const tt_system *system) {
  if (isinf(system->station_mass_kg)) return 0.0;
  return system->airborne_mass_kg /
         (system->airborne_mass_kg + system->station_mass_kg);
}

double tt_system_reduced_mass(const tt_system *system) {
  return system->airborne_mass_kg * (1.0 - tt_system_airborne_fraction(system));
}

double tt_system_effective_force(const tt_system *system) {
  const double share_m = tt_system_airborne_fraction(system);
  return (1.0 - share_m) * system->airborne_force_N +
         share_m * system->station_force_N;
}

tt_status tt_problem_strengths(const tt_problem *problem, tt_strengths **out,
                               tt_diag *diag) {
  *out = NULL;
  if (!problem->scatter.enabled) return TT_OK;
  tt_diag local;
  tt_diag_init(&local);
  tt_status status = tt_strengths_create(&problem->chain, &problem->scatter, out, &local);
  if (status != TT_OK) {
    tt_diag_set(diag, status, problem->path, problem->scatter_mark.line,
                problem->scatter_mark.column, "%s", local.message);
  }
  return status;
}
