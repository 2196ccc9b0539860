/* history.c: CSV time histories and event lists from model phases. */
#include "history.h"

#include <math.h>

#include "numfmt.h"

static void write_row(tt_history_writer *w, const tt_phase *phase, double t) {
  tt_snap_state s;
  char a[TT_NUMFMT_SIZE], b[TT_NUMFMT_SIZE], c[TT_NUMFMT_SIZE], d[TT_NUMFMT_SIZE];
  char e[TT_NUMFMT_SIZE], f[TT_NUMFMT_SIZE], g[TT_NUMFMT_SIZE];
  tt_phase_state(w->setup, phase, t, &s);
  fprintf(w->stream, "%s,%s,%s,%s,%s,%s,%s,%zu\n", tt_numfmt_double(a, s.time_s),
          tt_numfmt_double(b, s.airborne_position_m), tt_numfmt_double(c, s.station_position_m),
          tt_numfmt_double(d, s.airborne_velocity_mps),
          tt_numfmt_double(e, s.station_velocity_mps), tt_numfmt_double(f, s.elongation_m),
          tt_numfmt_double(g, s.force_N), s.stage);
  w->rows += 1;
}

void tt_history_begin(tt_history_writer *writer, FILE *stream, const tt_snap_setup *setup,
                      double step_s) {
  writer->stream = stream;
  writer->setup = setup;
  writer->step_s = step_s;
  writer->previous_was_break = 0;
  writer->first = 1;
  writer->rows = 0;
  fprintf(stream, "t_s,x_m,X_m,v_mps,V_mps,elongation_m,force_N,stage\n");
}

void tt_history_phase(tt_history_writer *w, const tt_phase *phase) {
  if (w->first || w->previous_was_break) write_row(w, phase, phase->start_s);
  w->first = 0;
  const double t0 = phase->start_s, t1 = phase->end_s;
  if (t1 > t0) {
    /* Uniform grid points strictly inside the phase. */
    double k = floor(t0 / w->step_s) + 1.0;
    const int curved = phase->kind != TT_PHASE_SLACK;
    const double fine = (t1 - t0) / (TT_HISTORY_MIN_INTERIOR + 1);
    const int use_fine = curved && (t1 - t0) < w->step_s * (TT_HISTORY_MIN_INTERIOR + 1);
    if (use_fine) {
      for (int i = 1; i <= TT_HISTORY_MIN_INTERIOR; ++i) write_row(w, phase, t0 + i * fine);
    } else {
      for (double t = k * w->step_s; t < t1; t = (++k) * w->step_s) {
        if (t > t0) write_row(w, phase, t);
      }
    }
  }
  write_row(w, phase, t1);
  w->previous_was_break = phase->ends_with == TT_EVENT_BREAK;
}

void tt_events_begin(FILE *stream) {
  fprintf(stream, "t_s,kind,stage,elongation_m,velocity_mps,force_N\n");
}

void tt_events_phase(FILE *stream, const tt_phase *phase) {
  char a[TT_NUMFMT_SIZE], b[TT_NUMFMT_SIZE], c[TT_NUMFMT_SIZE], d[TT_NUMFMT_SIZE];
  fprintf(stream, "%s,%s,%zu,%s,%s,%s\n", tt_numfmt_double(a, phase->end_s),
          tt_event_kind_str(phase->ends_with), phase->stage,
          tt_numfmt_double(b, phase->end_elongation_m),
          tt_numfmt_double(c, phase->end_velocity_mps), tt_numfmt_double(d, phase->end_force_N));
}
