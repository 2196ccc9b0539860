/* lumped.h: the lumped-mass tether: tether inertia and stress waves
 * (MODEL.md section 13).
 *
 * The chain of chain.h with its mass: a node at every joint (and, with
 * `segments_per_element` k, k - 1 more inside every element), each
 * carrying half of the mass of every segment it ends; the airborne mass m
 * at the top node, the station mass M at the bottom one (fixed for an
 * anchor).  Every segment is a tension-only spring of stiffness EA / l
 * (the dynamic EA where one is given) with the material's Kelvin-Voigt
 * dashpot tau EA / l while taut, and the declared numerical damping
 * (damping_ratio) if any; the dashpots are integrated implicitly.  A
 * primary is removed the instant the tension of any of its segments
 * reaches its breaking load; a secondary or connector reaching its
 * breaking load is complete failure.  Velocity Verlet integrates the
 * nodes; break instants are located inside the step; the step is refined
 * until the energy balance holds to `tolerance`.
 *
 * Cells are numbered from the airborne end: cell 0 is loaded first.  With
 * a strength realisation, cell i's primary and secondary take the loads
 * the realisation drew for cell i; connectors keep their nominal load.
 * Nothing here prints or exits. */
#ifndef TT_LUMPED_H
#define TT_LUMPED_H

#include <stddef.h>

#include "chain.h"
#include "model.h"
#include "snap.h"
#include "status.h"

/* The problem file's lumped: section. */
/* How the tether's nodes move at the start of a just-taut snap
 * (lumped.initial_velocity): linearly from the station's velocity at the
 * bottom to the airborne mass's at the top, or at rest with the station
 * but the airborne node. */
typedef enum { TT_LUMPED_VELOCITY_REST = 0, TT_LUMPED_VELOCITY_LINEAR = 1 } tt_lumped_velocity;

typedef struct tt_lumped_options {
  size_t segments_per_element; /* k >= 1; 0: auto (doubled until converged) */
  double damping_ratio;        /* declared numerical damping: zeta in [0, 1] of every segment's axial mode */
  double tolerance;            /* largest relative energy-balance residual, (0, 0.1] */
  int initial_velocity;        /* a tt_lumped_velocity */
} tt_lumped_options;

#define TT_LUMPED_SEGMENTS_DEFAULT 0 /* auto */
#define TT_LUMPED_SEGMENTS_AUTO 0
#define TT_LUMPED_DAMPING_DEFAULT 0.0
#define TT_LUMPED_TOLERANCE_DEFAULT 1e-4
#define TT_LUMPED_SEGMENTS_MAX 1000
/* segments_per_element: auto doubles k from 1 up to this, until twice as
 * many segments change the outcome, broken primaries, peak force or
 * critical velocity by less than TT_LUMPED_AUTO_AGREEMENT. */
#define TT_LUMPED_AUTO_MAX 8
#define TT_LUMPED_AUTO_AGREEMENT 0.01
/* relative tolerance of the critical velocity's bracketing */
#define TT_LUMPED_CRITICAL_TOLERANCE 1e-3
/* The critical velocity's search (MODEL.md section 13): the first break
 * bisected from TT_LUMPED_SCAN_START x the massless velocity of the first
 * break (divided by 10 while that breaks a primary), then an upward scan
 * from it on a geometric grid of factor 1 + TT_LUMPED_SCAN_RESOLUTION (every
 * failing interval at least that wide holds a grid point), each interval
 * where fewer primaries break at the faster end refined into TT_LUMPED_SCAN_REFINE,
 * up to TT_LUMPED_SCAN_LIMIT x the massless critical velocity; the grid
 * runs in batches of TT_LUMPED_SCAN_BATCH snaps (in parallel with OpenMP),
 * whose lowest failing point is taken, so the answer is the same on any
 * number of threads. */
#define TT_LUMPED_SCAN_START 0.5
#define TT_LUMPED_SCAN_RESOLUTION 0.005
#define TT_LUMPED_SCAN_REFINE 4
#define TT_LUMPED_SCAN_BATCH 8
#define TT_LUMPED_SCAN_LIMIT 100.0
/* A run's budget: at most this many steps, and node or segment updates. */
#define TT_LUMPED_STEPS_MAX 2e8
#define TT_LUMPED_UPDATES_MAX 4e9

/* The defaults: those of the lumped: key rows (lumped.c). */
void tt_lumped_options_default(tt_lumped_options *options);

/* The prepared tether: nodes and segments (opaque). */
typedef struct tt_lumped tt_lumped;

/* Builds the lumped tether of `chain` (strengths may be NULL).  Returns
 * TT_OK, TT_ERR_NOMEM, or TT_ERR_RANGE with the reason in `diag` (an
 * element without mass, a zero-length connector, too many nodes). */
tt_status tt_lumped_create(const tt_chain *chain, const tt_strengths *strengths,
                           const tt_lumped_options *options, tt_lumped **out, tt_diag *diag);
void tt_lumped_destroy(tt_lumped *lumped);

/* The response of `lumped` under `setup` (its system and start): the
 * summary of snap.h.  With `sample` non-NULL it receives the state every
 * `sample_step_s` (> 0) and at every event.  `stats` may be NULL.
 * Returns TT_OK, TT_ERR_BUDGET (the tolerance could not be met, or the
 * response did not end within the step budget), TT_ERR_NONFINITE, or
 * TT_ERR_IO when `sample` stopped it. */
tt_status tt_lumped_response(const tt_lumped *lumped, const tt_snap_setup *setup,
                             double sample_step_s, tt_model_sample_fn sample, void *user,
                             tt_snap_summary *out, tt_model_stats *stats);

/* The elements of `lumped`: 2 x cells (the primaries by cell, then the
 * secondaries). */
size_t tt_lumped_element_count(const tt_lumped *lumped);

/* The response of tt_lumped_response() (the same steps and samples) with
 * the tension envelope: every element's largest tension into `peaks`
 * (tt_lumped_element_count entries, in that order), checked every step
 * (a broken element's is its load).  Returns as tt_lumped_response, or
 * TT_ERR_NOMEM. */
tt_status tt_lumped_envelope(const tt_lumped *lumped, const tt_snap_setup *setup,
                             double sample_step_s, tt_model_sample_fn sample, void *user,
                             tt_model_element_peak *peaks, tt_snap_summary *out);

/* The critical snap velocity under `setup` (its velocity is ignored):
 * the highest velocity found to arrest below the lowest failing snap the
 * search above finds, within TT_LUMPED_CRITICAL_TOLERANCE relative of it,
 * with the first break's velocity found the same way (out->resolution:
 * TT_LUMPED_SCAN_RESOLUTION).  `progress` (may be NULL) receives how far
 * it has come after every batch, on the calling thread.  Returns TT_OK,
 * TT_ERR_BUDGET (no failing snap below the scan's limit, or a response's
 * budget), TT_ERR_NOMEM or TT_ERR_NONFINITE. */
tt_status tt_lumped_critical_velocity(const tt_lumped *lumped, const tt_snap_setup *setup,
                                      tt_model_progress_fn progress, void *user,
                                      tt_model_critical *out);

#endif
