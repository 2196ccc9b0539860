/* figure.c: SVG line figures through PLplot. */
#define _POSIX_C_SOURCE 200809L
#include "figure.h"

#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"

/* Colour map 0 entries: 0 background, black for axes and text, then the
 * Okabe-Ito colours the lines use (Okabe and Ito 2008, "Color Universal
 * Design"): apart for every common colour-vision deficiency, and of
 * different lightness, so that with the dash patterns they stay apart in
 * grey. */
enum {
  COLOR_BACKGROUND = 0, COLOR_BLACK = 1, COLOR_VERMILLION = 2, COLOR_BLUE = 3,
  COLOR_GREEN = 4, COLOR_SKY = 5, COLOR_PURPLE = 6
};

static const struct {
  int color, dash;  /* PLplot line style 1 = solid, 2 = short dashes, ... */
  double width;
} styles[TT_LINE_STYLE_COUNT] = {
    {COLOR_BLACK, 1, 2.0},
    {COLOR_VERMILLION, 2, 2.0},
    {COLOR_BLUE, 8, 2.0},
    {COLOR_GREEN, 5, 2.0},
    {COLOR_SKY, 1, 3.5},
    {COLOR_PURPLE, 1, 1.5},
    {COLOR_BLACK, 1, 1.0},
};

static int is_marker(tt_line_style style) {
  return style == TT_MARKER_CIRCLE || style == TT_MARKER_DOT;
}

/* The marker glyph (Hershey) and its size. */
static const char *marker_glyph(tt_line_style style, double *scale) {
  *scale = style == TT_MARKER_CIRCLE ? 2.2 : 1.2;
  return style == TT_MARKER_CIRCLE ? "#(728)" : "#(727)";
}

static size_t drawable(const tt_series *series) {
  return is_marker(series->style) ? 1 : 2;
}

/* Widens a range too narrow to draw: PLplot's axis labelling does not end
 * on a span of a few ulps (values equal but for rounding, such as a
 * profile whose objective is the same at every cell count).  An empty
 * span gets 1 (or a thousandth of the values' size, when 1 would be lost
 * in rounding). */
static void widen_degenerate(double *lo, double *hi) {
  const double size = fmax(fabs(*lo), fabs(*hi));
  /* (the second bound: a span of subnormal numbers, where 1e-9 x size
   * rounds to 0) */
  if (*hi - *lo > 1e-9 * size && *hi - *lo > 1e-300) return;
  const double span = fmax(1.0, 1e-3 * size);
  if (isfinite(*lo + span)) {
    *hi = *lo + span;
  } else {
    *lo = *hi - span;
  }
}

static int panel_bounds(const tt_panel *p, double *x0, double *x1, double *y0, double *y1) {
  *x0 = *y0 = HUGE_VAL;
  *x1 = *y1 = -HUGE_VAL;
  int any = 0;
  for (size_t s = 0; s < p->series_count; ++s) {
    const tt_series *series = &p->series[s];
    if (series->count < drawable(series)) continue;
    for (size_t i = 0; i < series->count; ++i) {
      if (!isfinite(series->x[i]) || !isfinite(series->y[i])) return -1;
      *x0 = fmin(*x0, series->x[i]);
      *x1 = fmax(*x1, series->x[i]);
      *y0 = fmin(*y0, series->y[i]);
      *y1 = fmax(*y1, series->y[i]);
    }
    any = 1;
  }
  if (!any) return 0;
  widen_degenerate(x0, x1);
  for (size_t s = 0; s < p->series_count; ++s) {
    if (is_marker(p->series[s].style)) {
      /* room for a marker at the edge */
      const double dx = 0.02 * (*x1 - *x0);
      *x0 -= dx;
      *x1 += dx;
      break;
    }
  }
  widen_degenerate(y0, y1);
  const double dy = 0.05 * (*y1 - *y0);
  *y1 += dy;
  if (*y0 != 0.0) *y0 -= dy;
  return 1;
}

/* Panel k of n, stacked top to bottom on one page. */
static void draw_panel(const tt_panel *p, size_t k, size_t n, double x0, double x1, double y0,
                       double y1) {
  const double top = 1.0 - (double)k / (double)n, height = 1.0 / (double)n;
  /* the axes on the left, the legend to their right: outside the data */
  plvpor(0.11, 0.55, top - height + 0.16 * height, top - 0.12 * height);
  plwind(x0, x1, y0, y1);
  plcol0(COLOR_BLACK);
  pllsty(1);
  plwidth(1.0);
  plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
  pllab(p->x_label, p->y_label, p->title);
  PLINT opt[8], line_colors[8], line_styles[8], text_colors[8], symbol_colors[8];
  PLINT symbol_numbers[8];
  PLFLT line_widths[8], symbol_scales[8];
  const char *text[8], *symbols[8];
  PLINT count = 0;
  for (size_t s = 0; s < p->series_count; ++s) {
    const tt_series *series = &p->series[s];
    if (series->count < drawable(series)) continue;
    const int st = series->style < TT_LINE_STYLE_COUNT ? (int)series->style : 0;
    plcol0(styles[st].color);
    pllsty(styles[st].dash);
    plwidth(styles[st].width);
    const int marker = is_marker(series->style);
    double glyph_scale;
    const char *glyph = marker_glyph(series->style, &glyph_scale);
    if (marker) {
      plschr(0.0, glyph_scale);
      plstring((PLINT)series->count, series->x, series->y, glyph);
      plschr(0.0, 0.9);
    } else {
      plline((PLINT)series->count, series->x, series->y);
    }
    if (count < 8 && series->label != NULL && series->label[0] != '\0') {
      opt[count] = marker ? PL_LEGEND_SYMBOL : PL_LEGEND_LINE;
      symbol_colors[count] = styles[st].color;
      symbol_scales[count] = glyph_scale;
      symbol_numbers[count] = 1;
      symbols[count] = glyph;
      line_colors[count] = styles[st].color;
      line_styles[count] = styles[st].dash;
      line_widths[count] = styles[st].width;
      text_colors[count] = COLOR_BLACK;
      text[count] = series->label != NULL ? series->label : "";
      ++count;
    }
  }
  pllsty(1);
  plwidth(1.0);
  PLFLT legend_width, legend_height;
  /* right of the axes: outside the data */
  pllegend(&legend_width, &legend_height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
           PL_POSITION_RIGHT | PL_POSITION_OUTSIDE, 0.03, 0.0, 0.08,
           COLOR_BACKGROUND, COLOR_BLACK, 1, 0, 0, count, opt, 1.0, 0.8, 2.0, 0.0, text_colors,
           text, NULL, NULL, NULL, NULL, line_colors, line_styles, line_widths, symbol_colors,
           symbol_scales, symbol_numbers, symbols);
}

tt_status tt_figure_write_svg(const char *path, const tt_panel *panels, size_t panel_count,
                              tt_diag *diag) {
  if (panel_count < 1 || panel_count > 4) {
    return tt_diag_set(diag, TT_ERR_INVALID, path, 0, 0, "a figure has 1 to 4 panels");
  }
  double bounds[4][4];
  for (size_t k = 0; k < panel_count; ++k) {
    const int ok = panel_bounds(&panels[k], &bounds[k][0], &bounds[k][1], &bounds[k][2],
                                &bounds[k][3]);
    if (ok <= 0) {
      return tt_diag_set(diag, TT_ERR_INVALID, path, 0, 0,
                         ok < 0 ? "figure data is not finite" : "a panel has nothing to draw");
    }
  }
  /* PLplot draws into memory (it closes the stream at plend1), and the
   * figure reaches its file through the one atomic writer: no temporary
   * file of PLplot's own, every write and the close checked, the previous
   * file left in place on failure */
  char *svg = NULL;
  size_t svg_size = 0;
  FILE *memory = open_memstream(&svg, &svg_size);
  if (memory == NULL) return tt_diag_set(diag, TT_ERR_NOMEM, path, 0, 0, "out of memory");

  PLINT previous = 0, stream = 0;
  plgstrm(&previous);
  plmkstrm(&stream);
  plsdev("svg");
  plsfile(memory);
  plspage(0.0, 0.0, 800, (PLINT)(320 * panel_count), 0, 0);
  plscolbg(255, 255, 255);
  plscol0(COLOR_BACKGROUND, 255, 255, 255);
  plscol0(COLOR_BLACK, 0, 0, 0);
  plscol0(COLOR_VERMILLION, 213, 94, 0);
  plscol0(COLOR_BLUE, 0, 114, 178);
  plscol0(COLOR_GREEN, 0, 158, 115);
  plscol0(COLOR_SKY, 86, 180, 233);
  plscol0(COLOR_PURPLE, 204, 121, 167);
  plinit();
  pladv(0);
  plschr(0.0, 0.9);
  for (size_t k = 0; k < panel_count; ++k) {
    draw_panel(&panels[k], k, panel_count, bounds[k][0], bounds[k][1], bounds[k][2], bounds[k][3]);
  }
  plend1();
  plsstrm(previous);

  tt_status status = TT_OK;
  if (svg == NULL || svg_size == 0) {
    status = tt_diag_set(diag, TT_ERR_IO, path, 0, 0, "PLplot drew nothing for this figure");
  } else {
    tt_atomic_file out;
    status = tt_atomic_file_open(&out, path, diag);
    if (status == TT_OK) {
      fwrite(svg, 1, svg_size, out.stream);
      status = tt_atomic_file_commit(&out, diag);
    }
  }
  free(svg);
  return status;
}
