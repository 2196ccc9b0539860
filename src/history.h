/* history.h: time histories and event lists of a snap response, as CSV.
 *
 * Model-agnostic: the caller iterates a model's phases (model.h) and feeds
 * each to the writer, so that no model knows
 * about files.  The writers only format; the caller owns the streams
 * (normally tt_atomic_file streams).
 *
 * History columns: t_s,x_m,X_m,v_mps,V_mps,elongation_m,force_N,stage.
 * Rows: every phase's end instant, the start of the phase after a break
 * (same time, the force after the drop), a uniform time grid of spacing
 * `step_s`, and at least `TT_HISTORY_MIN_INTERIOR` interior points of
 * every timed taut or yield phase so each stage's curve shows.
 *
 * Event columns: t_s,kind,stage,elongation_m,velocity_mps,force_N, one row
 * per phase end (the event that ends it). */
#ifndef TT_HISTORY_H
#define TT_HISTORY_H

#include <stdio.h>

#include "snap.h"

#define TT_HISTORY_MIN_INTERIOR 4

typedef struct {
  FILE *stream;
  const tt_snap_setup *setup;
  double step_s;         /* grid spacing, > 0 */
  int previous_was_break;
  int first;
  size_t rows;
} tt_history_writer;

/* Writes the header.  `step_s` is the uniform grid spacing, normally
 * end_time / (samples - 1); it must be > 0 and finite. */
void tt_history_begin(tt_history_writer *writer, FILE *stream, const tt_snap_setup *setup,
                      double step_s);

/* Writes the rows of one phase. */
void tt_history_phase(tt_history_writer *writer, const tt_phase *phase);

/* Writes the header of an event file. */
void tt_events_begin(FILE *stream);

/* Writes the event that ends `phase`. */
void tt_events_phase(FILE *stream, const tt_phase *phase);

#endif
