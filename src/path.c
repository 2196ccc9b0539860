/* path.c: the quasi-static path's start and the capacity it gives
 * (path.h). */
#include "path.h"

#include <assert.h>
#include <math.h>

void tt_path_init(tt_path *path, const tt_chain *chain, const tt_strengths *strengths) {
  assert(path != NULL && chain != NULL && chain->cells >= 1);
  path->chain = chain;
  path->strengths = strengths;
  path->next_stage = 0;
  path->elongation_m = 0.0;
  path->work_J = 0.0;
  path->done = 0;
  path->slack_m = tt_chain_slack(chain);
  path->primary_compliance_mpN = tt_element_compliance(&chain->primary);
  path->secondary_compliance_mpN = tt_element_compliance(&chain->secondary);
  path->connectors_compliance_mpN = tt_chain_connectors_compliance(chain);
  path->next_compliance_mpN = tt_chain_compliance(chain, 0);
  path->next_stiffness_Npm = 1.0 / path->next_compliance_mpN;
}

tt_status tt_chain_capacity(const tt_chain *chain,
                            const tt_strengths *strengths, tt_capacity *out) {
  assert(chain != NULL && out != NULL);
  tt_path path;
  tt_path_segment s;
  tt_path_init(&path, chain, strengths);
  out->ultimate_force_N = 0.0;
  out->stages = 0;
  while (tt_path_next(&path, &s)) {
    if (out->stages == 0) out->first_break_force_N = s.end_force_N;
    if (s.end_force_N > out->ultimate_force_N) out->ultimate_force_N = s.end_force_N;
    out->stages += 1;
    if (s.is_final) {
      out->elongation_at_failure_m = s.end_elongation_m;
      out->broken_primaries = s.stage.broken;
      out->final_break = s.stage.ends_with;
    }
  }
  out->energy_to_failure_J = path.work_J;
  out->mass_kg = tt_chain_mass(chain);
  out->length_m = tt_chain_length(chain);
  if (!isfinite(out->energy_to_failure_J) ||
      !isfinite(out->elongation_at_failure_m) || !isfinite(out->mass_kg)) {
    return TT_ERR_NONFINITE;
  }
  return TT_OK;
}
