/* figure.h: line figures as SVG files, drawn with PLplot's svg driver.
 *
 * A figure is one or more panels stacked vertically, each with labelled
 * axes over the page's width (units in the labels), a title and a legend
 * framed below the axes (never over the data, never beyond the page: in
 * the file it is the group <g class="legend">, its frame <g
 * class="legend-frame">, for a browser test to measure), and lines in the
 * Okabe-Ito palette (distinguishable with the common colour-vision
 * deficiencies) with distinct dash patterns and widths, so that they stay
 * apart when printed in grey.  The file is written to a temporary name
 * and renamed, so it appears whole or not at all.
 *
 * PLplot keeps its state in the library (its "current stream"); this
 * module makes a stream of its own for every figure and ends it before
 * returning, so no state leaks between figures.  It is not thread-safe:
 * call it from one thread at a time. */
#ifndef TT_FIGURE_H
#define TT_FIGURE_H

#include <stddef.h>

#include "status.h"

/* Line styles, in the order a figure's series usually need them (the
 * exact model first, the approximate one second): */
typedef enum {
  TT_LINE_FIRST = 0,        /* black, solid */
  TT_LINE_SECOND = 1,       /* vermillion, dashed */
  TT_LINE_THIRD = 2,        /* blue, dotted */
  TT_LINE_FOURTH = 3,       /* bluish green, dash-dot */
  TT_LINE_BAND = 4,         /* sky blue, solid and wide */
  TT_MARKER_CIRCLE = 5,     /* reddish purple stars, no line: e.g. the chosen design */
  TT_MARKER_DOT = 6,        /* black crosses, no line: e.g. computed points */
  TT_LINE_STYLE_COUNT
} tt_line_style;

typedef struct {
  const double *x, *y;
  size_t count;             /* >= 2 to be drawn (a marker series: >= 1) */
  const char *label;        /* legend text */
  tt_line_style style;
} tt_series;

typedef struct {
  const char *title;
  const char *x_label, *y_label;  /* with units, e.g. "elongation [m]" */
  const tt_series *series;
  size_t series_count;
} tt_panel;

/* Draws `panel_count` panels (1 to 4) into an SVG file at `path`, 800
 * pixels wide (its viewBox: it scales to the width it is shown at), 300
 * high per panel and 21 per row of its legend, the text 13 px high in
 * every figure.  Axis ranges cover every series, with 5 % of room.  Returns TT_OK, TT_ERR_INVALID (no drawable series,
 * or a non-finite value), or TT_ERR_IO with `diag` naming the file. */
tt_status tt_figure_write_svg(const char *path, const tt_panel *panels, size_t panel_count,
                              tt_diag *diag);

/* An energy as a figure's legend writes it: 4 significant digits in J,
 * kJ, MJ or GJ chosen by its magnitude ("5.822 MJ", "41.63 kJ",
 * "950 J"), into `out` of `size` bytes (32 suffice).  Returns `out`. */
char *tt_figure_energy_text(char *out, size_t size, double joules);

#endif
