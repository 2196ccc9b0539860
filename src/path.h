/* path.h: the quasi-static path of a chain, stage by stage.
 *
 * Under a slowly imposed elongation the chain force follows the zig-zag of
 * MODEL.md section 2.  Every model walks this same path: the capacity
 * (path.c) integrates it, the exact snap model (exact.c) traverses it at
 * the speed the dynamics give.  tt_path_next() is defined here, inline,
 * because it is the inner loop of every exact evaluation.  The iterator
 * allocates nothing; the chain and strengths must outlive it. */
#ifndef TT_PATH_H
#define TT_PATH_H

#include "chain.h"

/* One stage of the quasi-static path: the force rises along the stage's
 * line from (start_elongation_m, start_force_N), taut from
 * taut_elongation_m on (equal to the start unless the chain starts
 * slack), to (end_elongation_m, end_force_N), where the stage's element
 * breaks.  When the start force already meets the threshold (a cascade,
 * possible only with strength scatter) the segment has zero length and
 * end_force_N is the start force. */
typedef struct {
  tt_stage stage;
  double start_elongation_m;
  double start_force_N;
  double taut_elongation_m;
  double end_elongation_m;
  double end_force_N;
  double work_before_J;  /* work done on the chain before this stage [J] */
  double work_J;         /* work done on the chain during this stage [J] */
  double dissipated_J;   /* elastic energy released by the break ending it */
  int is_final;          /* 1 when the break is complete failure */
} tt_path_segment;

/* Iterator over the quasi-static path, stage by stage:
 *     tt_path path; tt_path_segment s;
 *     tt_path_init(&path, chain, strengths);
 *     while (tt_path_next(&path, &s)) { ... if (s.is_final) ... }
 * The chain and strengths must outlive the iterator. */
typedef struct {
  const tt_chain *chain;
  const tt_strengths *strengths;
  size_t next_stage;
  double elongation_m;   /* where the next stage starts */
  double work_J;         /* work done so far */
  int done;
  /* cached per chain, so that a stage costs one division */
  double slack_m;
  double primary_compliance_mpN, secondary_compliance_mpN, connectors_compliance_mpN;
  double next_compliance_mpN, next_stiffness_Npm;
} tt_path;

void tt_path_init(tt_path *path, const tt_chain *chain,
                  const tt_strengths *strengths);


/* Writes the next segment and returns 1, or returns 0 once the final
 * segment (complete failure) has been returned. */
static inline int tt_path_next(tt_path *path, tt_path_segment *s) {
  if (path->done) return 0;
  const size_t b = path->next_stage;
  s->stage.compliance_mpN = path->next_compliance_mpN;
  s->stage.stiffness_Npm = path->next_stiffness_Npm;
  tt_chain_stage_threshold(path->chain, path->strengths, b, path->slack_m, &s->stage);
  const double k = s->stage.stiffness_Npm;
  const double c = s->stage.compliance_mpN;
  const double offset = s->stage.slack_offset_m;
  const double d0 = path->elongation_m;

  s->start_elongation_m = d0;
  s->start_force_N = d0 > offset ? k * (d0 - offset) : 0.0;
  s->taut_elongation_m = d0 > offset ? d0 : offset;
  if (s->start_force_N >= s->stage.threshold_N) {
    /* Cascade: the stage's element breaks at the instant the stage starts. */
    s->end_elongation_m = d0;
    s->end_force_N = s->start_force_N;
    s->work_J = 0.0;
  } else {
    s->end_elongation_m = offset + s->stage.threshold_N * c;
    s->end_force_N = s->stage.threshold_N;
    s->work_J = 0.5 * c * (s->end_force_N - s->start_force_N) *
                (s->end_force_N + s->start_force_N);
  }
  s->work_before_J = path->work_J;
  s->is_final = s->stage.ends_with != TT_BREAK_PRIMARY;

  const double stored = 0.5 * c * s->end_force_N * s->end_force_N;
  if (s->is_final) {
    s->dissipated_J = stored;
    path->done = 1;
  } else {
    /* Energy left in the chain once the primary is gone. */
    path->next_compliance_mpN =
        tt_stage_compliance((double)path->chain->cells, (double)(b + 1),
                         path->primary_compliance_mpN, path->secondary_compliance_mpN,
                         path->connectors_compliance_mpN);
    path->next_stiffness_Npm = 1.0 / path->next_compliance_mpN;
    const double stretch = s->end_elongation_m - (double)(b + 1) * path->slack_m;
    const double kept = stretch > 0 ? 0.5 * path->next_stiffness_Npm * stretch * stretch : 0.0;
    s->dissipated_J = stored - kept;
  }
  path->work_J += s->work_J;
  path->elongation_m = s->end_elongation_m;
  path->next_stage = b + 1;
  return 1;
}

/* Quasi-static energy capacity (MODEL.md section 3). */
typedef struct {
  double energy_to_failure_J;     /* W: area under the zig-zag */
  double elongation_at_failure_m; /* d at complete failure */
  double first_break_force_N;     /* T_0: force at the first break */
  double ultimate_force_N;        /* largest force along the path */
  size_t stages;                  /* stages traversed, final one included */
  size_t broken_primaries;        /* primaries broken before failure */
  tt_break_kind final_break;      /* element whose break is complete failure */
  double mass_kg;
  double length_m;
} tt_capacity;

/* Walks the quasi-static path to complete failure: O(n).  Returns TT_OK,
 * or TT_ERR_NONFINITE when a result is not finite (out holds what was
 * computed). */
tt_status tt_chain_capacity(const tt_chain *chain,
                            const tt_strengths *strengths, tt_capacity *out);

#endif
