/* history.c: CSV time histories and event lists from model samples. */
#include "history.h"

#include <assert.h>

#include "numfmt.h"

void tt_history_begin(tt_history_writer *writer, FILE *stream, const tt_model_type *type) {
  assert(writer != NULL && stream != NULL && type != NULL);
  writer->stream = stream;
  writer->two_end_forces = type->two_end_forces;
  writer->rows = 0;
  fprintf(stream, "t_s,x_m,X_m,v_mps,V_mps,elongation_m,force_N,%sstage\n",
          writer->two_end_forces ? "force_station_N," : "");
}

void tt_history_sample(tt_history_writer *w, const tt_model_sample *s) {
  assert(w != NULL && s != NULL);
  if (!s->row) return;
  char a[TT_NUMFMT_SIZE], b[TT_NUMFMT_SIZE], c[TT_NUMFMT_SIZE], d[TT_NUMFMT_SIZE];
  char e[TT_NUMFMT_SIZE], f[TT_NUMFMT_SIZE], g[TT_NUMFMT_SIZE], h[TT_NUMFMT_SIZE];
  fprintf(w->stream, "%s,%s,%s,%s,%s,%s,%s,", tt_numfmt_double(a, s->time_s),
          tt_numfmt_double(b, s->airborne_position_m), tt_numfmt_double(c, s->station_position_m),
          tt_numfmt_double(d, s->airborne_velocity_mps),
          tt_numfmt_double(e, s->station_velocity_mps), tt_numfmt_double(f, s->elongation_m),
          tt_numfmt_double(g, s->force_N));
  if (w->two_end_forces) fprintf(w->stream, "%s,", tt_numfmt_double(h, s->force_station_N));
  fprintf(w->stream, "%zu\n", s->stage);
  w->rows += 1;
}

void tt_events_begin(tt_events_writer *writer, FILE *stream, const tt_model_type *type) {
  assert(writer != NULL && stream != NULL && type != NULL);
  writer->stream = stream;
  writer->two_end_forces = type->two_end_forces;
  fprintf(stream, "t_s,kind,stage,elongation_m,velocity_mps,force_N%s\n",
          writer->two_end_forces ? ",force_airborne_N,force_station_N" : "");
}

void tt_events_sample(const tt_events_writer *w, const tt_model_sample *s) {
  assert(w != NULL && s != NULL);
  if (s->event < 0) return;
  char a[TT_NUMFMT_SIZE], b[TT_NUMFMT_SIZE], c[TT_NUMFMT_SIZE], d[TT_NUMFMT_SIZE];
  char e[TT_NUMFMT_SIZE], f[TT_NUMFMT_SIZE];
  /* the force acting at the event: the breaking element's where known */
  const double force = s->has_element_force ? s->element_force_N : s->force_N;
  fprintf(w->stream, "%s,%s,%zu,%s,%s,%s", tt_numfmt_double(a, s->time_s),
          tt_event_kind_str((tt_event_kind)s->event), s->stage,
          tt_numfmt_double(b, s->elongation_m), tt_numfmt_double(c, s->relative_velocity_mps),
          tt_numfmt_double(d, force));
  if (w->two_end_forces) {
    fprintf(w->stream, ",%s,%s", tt_numfmt_double(e, s->force_N),
            tt_numfmt_double(f, s->force_station_N));
  }
  fputc('\n', w->stream);
}
