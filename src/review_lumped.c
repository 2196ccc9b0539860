/* review_lumped.c: the lumped-mass response of a review (review_lumped.h). */
#include "review_lumped.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>


/* Samples per response: the end forces at this many even instants
 * (besides every event). */
#define REVIEW_LUMPED_SAMPLES 600

/* Makes room for `size` values in *array; 0 when out of memory. */
static int grow(double **array, size_t size) {
  double *grown = realloc(*array, size * sizeof *grown);
  if (grown != NULL) *array = grown;
  return grown != NULL;
}

/* One sample of the ends' tensions; returns 0 when out of memory. */
static int keep_sample(void *user, const tt_model_sample *sample) {
  tt_review_lumped_response *r = user;
  if (r->count == r->capacity) {
    const size_t size = r->capacity ? 2 * r->capacity : 1024;
    if (!grow(&r->time_s, size) || !grow(&r->airborne_kN, size) || !grow(&r->station_kN, size)) {
      return 0;
    }
    r->capacity = size;
  }
  r->time_s[r->count] = sample->time_s;
  r->airborne_kN[r->count] = 1e-3 * sample->force_N;
  r->station_kN[r->count] = 1e-3 * sample->force_station_N;
  r->count += 1;
  return 1;
}

/* The envelope's rows from the lumped model's, in kN. */
static tt_status keep_envelope(tt_review_lumped_response *out, const tt_model_element_peak *peaks,
                               size_t n) {
  out->top_m = malloc(n * sizeof *out->top_m);
  out->bottom_m = malloc(n * sizeof *out->bottom_m);
  out->peak_kN = malloc(n * sizeof *out->peak_kN);
  out->load_kN = malloc(n * sizeof *out->load_kN);
  out->secondary = malloc(n * sizeof *out->secondary);
  if (!out->top_m || !out->bottom_m || !out->peak_kN || !out->load_kN || !out->secondary) {
    return TT_ERR_NOMEM;
  }
  for (size_t e = 0; e < n; ++e) {
    out->top_m[e] = peaks[e].top_m;
    out->bottom_m[e] = peaks[e].bottom_m;
    out->peak_kN[e] = 1e-3 * peaks[e].peak_N;
    out->load_kN[e] = 1e-3 * peaks[e].load_N;
    out->secondary[e] = peaks[e].secondary;
  }
  out->elements = n;
  return TT_OK;
}

tt_status tt_review_lumped_sample(const tt_problem *problem, const tt_strengths *strengths,
                                  const tt_model_type *truth, double velocity_mps, double span_s,
                                  tt_review_lumped_response *out) {
  memset(out, 0, sizeof *out);
  out->velocity_mps = velocity_mps;
  if (truth == NULL || truth->envelope == NULL || !(velocity_mps > 0)) return TT_OK;
  tt_snap_setup setup;
  if (tt_snap_setup_init(&setup, &problem->chain, strengths, &problem->system, velocity_mps,
                         NULL) != TT_OK) {
    return TT_OK; /* no snap to draw */
  }
  tt_model model;
  tt_status s = tt_model_prepare(&model, truth, &problem->chain, strengths,
                                 (double)problem->chain.cells, &problem->models, NULL);
  const size_t n = 2 * problem->chain.cells;
  tt_model_element_peak *peaks = s == TT_OK ? malloc(n * sizeof *peaks) : NULL;
  if (s == TT_OK && peaks == NULL) s = TT_ERR_NOMEM;
  if (s == TT_OK) {
    const double span = span_s > 0 && isfinite(span_s) ? span_s : 1.0;
    s = tt_model_envelope(&model, &setup, span / REVIEW_LUMPED_SAMPLES, keep_sample, out, peaks,
                          &out->summary);
    if (s == TT_ERR_IO) s = TT_ERR_NOMEM; /* keep_sample stops only when out of memory */
  }
  if (s == TT_OK) s = keep_envelope(out, peaks, n);
  out->present = s == TT_OK;
  free(peaks);
  tt_model_release(&model);
  /* a response the model cannot finish is left out of the review's figures */
  return s == TT_ERR_NOMEM ? s : TT_OK;
}

void tt_review_lumped_release(tt_review_lumped_response *r) {
  free(r->time_s);
  free(r->airborne_kN);
  free(r->station_kN);
  free(r->top_m);
  free(r->bottom_m);
  free(r->peak_kN);
  free(r->load_kN);
  free(r->secondary);
  memset(r, 0, sizeof *r);
}
