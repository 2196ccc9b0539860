/* history.h: time histories and event lists of a snap response, as CSV.
 *
 * Model-agnostic: the caller runs a model's response (model.h) and feeds
 * each of its samples to the writers, so that no model knows about files.
 * The writers only format (numbers in shortest round-trip form); the
 * caller owns the streams (normally tt_atomic_file streams).
 *
 * History columns: t_s,x_m,X_m,v_mps,V_mps,elongation_m,force_N,stage, and
 * for a model with two_end_forces force_station_N (the station end's
 * tension) before stage; one row per sample that is a row.  Which
 * instants are rows is the model's (model.h: tt_model_phase_samples for
 * the closed-form models; every step past each grid time and every event
 * for the lumped one).
 *
 * Event columns: t_s,kind,stage,elongation_m,velocity_mps,force_N, one row
 * per event sample (velocity_mps: the relative velocity d').  force_N is
 * the force that acts at the event: at a break or failure the breaking
 * element's tension, at the other events the airborne end's; a model with
 * two_end_forces adds force_airborne_N and force_station_N, the tensions
 * at the two ends at that instant. */
#ifndef TT_HISTORY_H
#define TT_HISTORY_H

#include <stdio.h>

#include "model.h"

typedef struct {
  FILE *stream;
  int two_end_forces;    /* the force_station_N column */
  size_t rows;
} tt_history_writer;

/* Writes the header of a history of model `type`. */
void tt_history_begin(tt_history_writer *writer, FILE *stream, const tt_model_type *type);

/* Writes `sample` when it is a row. */
void tt_history_sample(tt_history_writer *writer, const tt_model_sample *sample);

typedef struct {
  FILE *stream;
  int two_end_forces;    /* the force_airborne_N and force_station_N columns */
} tt_events_writer;

/* Writes the header of an event file of model `type`. */
void tt_events_begin(tt_events_writer *writer, FILE *stream, const tt_model_type *type);

/* Writes `sample` when it is an event. */
void tt_events_sample(const tt_events_writer *writer, const tt_model_sample *sample);

#endif
