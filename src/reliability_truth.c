/* reliability_truth.c: a realisation judged by a truth model
 * (reliability_truth.h). */
#include "reliability_truth.h"

#include <math.h>

#include "model.h"
#include "sampling.h"
#include "snap.h"
#include "strength.h"

/* A slack case whose steady forces are the system's has the system's
 * critical velocity (the critical velocity ignores the snap velocity). */
static int same_as_system(const tt_load_case *c, const tt_system *system,
                          const tt_system *base) {
  return !c->tensioned && system->airborne_force_N == base->airborne_force_N &&
         system->station_force_N == base->station_force_N;
}

/* The critical velocity of every load case of `problem` by `model`, its
 * verdict in out->cases_failed. */
static tt_status judge_cases(const tt_model *model, const tt_problem *problem,
                             const tt_system *base, double system_critical_mps,
                             tt_realisation *out) {
  for (size_t k = 0; k < problem->load_case_count; ++k) {
    const tt_load_case *c = &problem->load_cases[k];
    tt_system system;
    tt_load_case_system(problem, c, &system);
    double critical = 0.0; /* a tensioned start without equilibrium fails */
    if (same_as_system(c, &system, base)) {
      critical = system_critical_mps;
    } else {
      tt_snap_setup setup;
      if (tt_snap_setup_init_state(&setup, model->chain, model->strengths, &system, 1.0,
                                   c->tensioned ? TT_START_TENSIONED : TT_START_SLACK,
                                   NULL) == TT_OK) {
        const tt_status status = tt_model_critical_velocity_for(model, &setup, &critical);
        if (status != TT_OK) return status;
      }
    }
    if (!(c->snap_velocity_mps < critical)) out->cases_failed |= (uint64_t)1 << k;
  }
  return TT_OK;
}

tt_status tt_reliability_truth_realise(const tt_realisation_job *job, size_t index,
                                       tt_realisation *out) {
  tt_chain chain;
  tt_strengths *strengths = NULL;
  tt_status status = tt_sample_draw(&job->chain, &job->spec, job->spec.seed, index, &chain,
                                    &strengths);
  if (status == TT_OK) status = tt_sample_walk(&chain, strengths, job->system, out);
  tt_model model;
  model.type = NULL;
  if (status == TT_OK) {
    status = tt_model_prepare(&model, job->spec.model, &chain, strengths, (double)chain.cells,
                              &job->problem->models, NULL);
  }
  tt_snap_setup setup;
  if (status == TT_OK) {
    status = tt_snap_setup_init(&setup, &chain, strengths, job->system, 1.0, NULL);
  }
  double critical = 0.0;
  if (status == TT_OK) status = tt_model_critical_velocity_for(&model, &setup, &critical);
  if (status == TT_OK) {
    out->critical_velocity_mps = critical;
    out->arrested = !job->system->has_snap_velocity || job->system->snap_velocity_mps < critical;
    if (!isfinite(critical)) status = TT_ERR_NONFINITE;
  }
  if (status == TT_OK) status = judge_cases(&model, job->problem, job->system, critical, out);
  tt_model_release(&model);
  tt_strengths_destroy(strengths);
  return status;
}
