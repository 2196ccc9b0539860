/* test_history.c: time histories and event lists as CSV (history.h).
 *
 * - the header of a history of a closed-form model (exact) and of one with
 *   two end forces (lumped): the columns in the documented order;
 * - a row per sample that is a row, appended in order, written byte for
 *   byte as expected here, every number reading back bit for bit; a sample
 *   that is only an event writes no row; the row count;
 * - the event file: its header, a row per event sample with the kind's
 *   name and the relative velocity, nothing for a sample without one. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "history.h"
#include "model.h"
#include "snap.h"

/* The text a stream received (caller frees). */
static char *text_of(FILE *stream) {
  fflush(stream);
  const long size = ftell(stream);
  char *text = calloc((size_t)size + 1, 1);
  rewind(stream);
  if (fread(text, 1, (size_t)size, stream) != (size_t)size) text[0] = '\0';
  return text;
}

static tt_model_sample sample(double t, double force, size_t stage, int row, int event) {
  tt_model_sample s;
  memset(&s, 0, sizeof s);
  s.time_s = t;
  s.airborne_position_m = 100.0 + t;
  s.station_position_m = -0.0;
  s.airborne_velocity_mps = 12.5;
  s.station_velocity_mps = 1e-300;
  s.relative_velocity_mps = 0.1 + 0.2;
  s.elongation_m = 1.0 / 3.0;
  s.force_N = force;
  s.force_station_N = force / 2;
  s.stage = stage;
  s.row = row;
  s.event = event;
  return s;
}

static void test_history(const char *model_name, int two_end_forces) {
  const tt_model_type *type = tt_model_find(model_name);
  if (!check_true(type != NULL && type->two_end_forces == two_end_forces,
                  "the %s model %s two end forces", model_name, two_end_forces ? "has" : "has no")) {
    return;
  }
  FILE *stream = tmpfile();
  tt_history_writer writer;
  tt_history_begin(&writer, stream, type);
  const tt_model_sample first = sample(0, 0, 0, 1, -1);
  const tt_model_sample event_only = sample(0.25, 5, 0, 0, TT_EVENT_TAUT);
  const tt_model_sample second = sample(0.5, 1234.5, 2, 1, TT_EVENT_BREAK);
  tt_history_sample(&writer, &first);
  tt_history_sample(&writer, &event_only);
  const size_t rows_after_two = writer.rows;
  tt_history_sample(&writer, &second); /* appended after the first rows */
  char *text = text_of(stream);
  const char *expected = two_end_forces
      ? "t_s,x_m,X_m,v_mps,V_mps,elongation_m,force_N,force_station_N,stage\n"
        "0,100,-0,12.5,1e-300,0.3333333333333333,0,0,0\n"
        "0.5,100.5,-0,12.5,1e-300,0.3333333333333333,1234.5,617.25,2\n"
      : "t_s,x_m,X_m,v_mps,V_mps,elongation_m,force_N,stage\n"
        "0,100,-0,12.5,1e-300,0.3333333333333333,0,0\n"
        "0.5,100.5,-0,12.5,1e-300,0.3333333333333333,1234.5,2\n";
  check_true(strcmp(text, expected) == 0, "%s: the history as expected:\n%s", model_name, text);
  check_true(rows_after_two == 1 && writer.rows == 2, "%s: rows counted (%zu, then %zu)",
             model_name, rows_after_two, writer.rows);
  /* the elongation column reads back as the same double */
  const char *second_row = strchr(strchr(text, '\n') + 1, '\n') + 1;
  const char *field = second_row;
  for (int k = 0; k < 5; ++k) field = strchr(field, ',') + 1;
  check_true(strtod(field, NULL) == 1.0 / 3.0, "%s: numbers read back bit for bit", model_name);
  free(text);
  fclose(stream);
}

static void test_events(void) {
  FILE *stream = tmpfile();
  tt_events_writer writer;
  tt_events_begin(&writer, stream, tt_model_find("exact"));
  const int kinds[] = {TT_EVENT_TAUT, -1, TT_EVENT_BREAK, TT_EVENT_FAILURE, TT_EVENT_ARREST,
                       TT_EVENT_YIELD};
  for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; ++k) {
    const tt_model_sample s = sample((double)k * 0.125, 1e5 + (double)k, k, 1, kinds[k]);
    tt_events_sample(&writer, &s);
  }
  char *text = text_of(stream);
  const char *expected =
      "t_s,kind,stage,elongation_m,velocity_mps,force_N\n"
      "0,taut,0,0.3333333333333333,0.30000000000000004,100000\n"
      "0.25,break,2,0.3333333333333333,0.30000000000000004,100002\n"
      "0.375,failure,3,0.3333333333333333,0.30000000000000004,100003\n"
      "0.5,arrest,4,0.3333333333333333,0.30000000000000004,100004\n"
      "0.625,yield,5,0.3333333333333333,0.30000000000000004,100005\n";
  check_true(strcmp(text, expected) == 0,
             "events: one row per event sample, the kind's name, the relative velocity:\n%s", text);
  free(text);
  fclose(stream);
}

int main(void) {
  test_history("exact", 0);
  test_history("lumped", 1);
  test_events();
  return check_report();
}
