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

/* The page's layout in SVG pixels (PLplot's svg driver: one pixel per
 * point of the viewBox).  A panel is its title, its axes over the full
 * width but for the tick labels, the x label, then its legend: rows of
 * entries in as many columns as the longest label leaves room for. */
enum {
  PAGE_WIDTH = 800,
  AXES_LEFT = 84, AXES_RIGHT = 776,  /* the frame of the axes, and of the legend */
  AXES_TOP = 34,                     /* below the title */
  AXES_HEIGHT = 214,
  AXES_BLOCK = 300,                  /* title, axes, tick labels and x label */
  LEGEND_ROW = 21,
  LEGEND_PAD = 8,
  LEGEND_SAMPLE = 40,                /* the line of an entry */
  LEGEND_GAP = 10,                   /* from the line to its text */
  LEGEND_COLUMNS_MAX = 3
};
/* The width of one character of the legend's text (13 px sans-serif):
 * generous, so that a label rendered in a wider font than PLplot's
 * metric stays inside its frame (the review's browser test measures it). */
#define LEGEND_CHAR_PX 7.9
/* A marker in the legend at most this size (its glyph's box fits a row). */
#define LEGEND_MARKER_SCALE 1.2

typedef struct {
  size_t entries, columns, rows;
  double column_px;
} legend_layout;

static int has_legend_entry(const tt_series *series) {
  return series->count >= drawable(series) && series->label != NULL && series->label[0] != '\0';
}

static legend_layout layout_legend(const tt_panel *p) {
  legend_layout g = {0, 1, 0, 0.0};
  size_t longest = 0;
  for (size_t s = 0; s < p->series_count; ++s) {
    if (!has_legend_entry(&p->series[s])) continue;
    g.entries += 1;
    const size_t n = strlen(p->series[s].label);
    if (n > longest) longest = n;
  }
  const double inner = (double)(AXES_RIGHT - AXES_LEFT - 2 * LEGEND_PAD);
  const double need = LEGEND_SAMPLE + LEGEND_GAP + LEGEND_CHAR_PX * (double)longest + 2 * LEGEND_PAD;
  g.columns = (size_t)(inner / need);
  if (g.columns < 1) g.columns = 1;
  if (g.columns > LEGEND_COLUMNS_MAX) g.columns = LEGEND_COLUMNS_MAX;
  if (g.entries > 0 && g.columns > g.entries) g.columns = g.entries;
  g.rows = (g.entries + g.columns - 1) / g.columns;
  g.column_px = inner / (double)g.columns;
  return g;
}

/* The height of a panel's block, legend included. */
static double panel_height(const tt_panel *p) {
  const legend_layout g = layout_legend(p);
  return AXES_BLOCK + (g.rows > 0 ? (double)g.rows * LEGEND_ROW + 2 * LEGEND_PAD + 12 : 0.0);
}

static void set_style(tt_line_style style) {
  const int st = style < TT_LINE_STYLE_COUNT ? (int)style : 0;
  plcol0(styles[st].color);
  pllsty(styles[st].dash);
  plwidth(styles[st].width);
}

static void plain_style(void) {
  plcol0(COLOR_BLACK);
  pllsty(1);
  plwidth(1.0);
}

/* Where the SVG text of the legend starts and ends: the figure's file
 * wraps it in <g class="legend"> and its frame in <g class="legend-frame">,
 * so that a test can measure them in a browser. */
typedef struct {
  FILE *memory;
  const size_t *size;    /* the memory stream's size after a flush */
  size_t marks[4 * 4];   /* per panel: legend start, frame start, frame end, legend end */
  size_t count;
} svg_marks;

static void mark(svg_marks *m) {
  fflush(m->memory);
  m->marks[m->count++] = *m->size;
}

/* The legend of panel p below its axes, its top `top_px` pixels from the
 * page's top (`page_px` high), in page pixels as world coordinates. */
static void draw_legend(const tt_panel *p, double top_px, double page_px, svg_marks *m) {
  const legend_layout g = layout_legend(p);
  if (g.entries == 0) return;
  plvpor(0.0, 1.0, 0.0, 1.0);
  plwind(0.0, PAGE_WIDTH, 0.0, page_px);
  const double y_top = page_px - top_px;
  const double height = (double)g.rows * LEGEND_ROW + 2 * LEGEND_PAD;
  mark(m);
  mark(m);
  plain_style();
  PLFLT fx[5] = {AXES_LEFT, AXES_RIGHT, AXES_RIGHT, AXES_LEFT, AXES_LEFT};
  PLFLT fy[5] = {y_top, y_top, y_top - height, y_top - height, y_top};
  plline(5, fx, fy);
  mark(m);
  size_t k = 0;
  for (size_t s = 0; s < p->series_count; ++s) {
    const tt_series *series = &p->series[s];
    if (!has_legend_entry(series)) continue;
    const size_t row = k / g.columns, column = k % g.columns;
    ++k;
    const double x0 = AXES_LEFT + LEGEND_PAD + (double)column * g.column_px + LEGEND_PAD;
    const double y = y_top - LEGEND_PAD - ((double)row + 0.5) * LEGEND_ROW;
    set_style(series->style);
    if (is_marker(series->style)) {
      double scale;
      const char *glyph = marker_glyph(series->style, &scale);
      PLFLT gx = x0 + 0.5 * LEGEND_SAMPLE, gy = y;
      /* no taller than its row: the glyph is text, inside the frame too */
      plschr(0.0, fmin(scale, LEGEND_MARKER_SCALE));
      plstring(1, &gx, &gy, glyph);
      plschr(0.0, 0.9);
    } else {
      PLFLT lx[2] = {x0, x0 + LEGEND_SAMPLE}, ly[2] = {y, y};
      plline(2, lx, ly);
    }
    plain_style();
    plptex(x0 + LEGEND_SAMPLE + LEGEND_GAP, y, 1.0, 0.0, 0.0, series->label);
  }
  mark(m);
}

/* Panel p with its block's top `top_px` pixels from the page's top. */
static void draw_panel(const tt_panel *p, double top_px, double page_px, double x0, double x1,
                       double y0, double y1, svg_marks *m) {
  const double axes_top = top_px + AXES_TOP, axes_bottom = axes_top + AXES_HEIGHT;
  plvpor((double)AXES_LEFT / PAGE_WIDTH, (double)AXES_RIGHT / PAGE_WIDTH,
         1.0 - axes_bottom / page_px, 1.0 - axes_top / page_px);
  plwind(x0, x1, y0, y1);
  plain_style();
  plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
  pllab(p->x_label, p->y_label, p->title);
  for (size_t s = 0; s < p->series_count; ++s) {
    const tt_series *series = &p->series[s];
    if (series->count < drawable(series)) continue;
    set_style(series->style);
    if (is_marker(series->style)) {
      double glyph_scale;
      const char *glyph = marker_glyph(series->style, &glyph_scale);
      plschr(0.0, glyph_scale);
      plstring((PLINT)series->count, series->x, series->y, glyph);
      plschr(0.0, 0.9);
    } else {
      plline((PLINT)series->count, series->x, series->y);
    }
  }
  plain_style();
  draw_legend(p, top_px + AXES_BLOCK, page_px, m);
}

/* Writes `svg` to `path` with the legends' groups opened and closed at
 * the marks (in pairs: <g class="legend"> ... <g class="legend-frame">
 * ... </g> ... </g>). */
static tt_status write_marked(const char *path, const char *svg, size_t size, const svg_marks *m,
                              tt_diag *diag) {
  static const char *const tags[4] = {"<g class=\"legend\">\n", "<g class=\"legend-frame\">\n",
                                      "</g>\n", "</g>\n"};
  tt_atomic_file out;
  tt_status status = tt_atomic_file_open(&out, path, diag);
  if (status != TT_OK) return status;
  size_t at = 0;
  for (size_t k = 0; k < m->count; ++k) {
    const size_t to = m->marks[k] < size ? m->marks[k] : size;
    fwrite(svg + at, 1, to - at, out.stream);
    fputs(tags[k % 4], out.stream);
    at = to;
  }
  fwrite(svg + at, 1, size - at, out.stream);
  return tt_atomic_file_commit(&out, diag);
}

tt_status tt_figure_write_svg(const char *path, const tt_panel *panels, size_t panel_count,
                              tt_diag *diag) {
  if (panel_count < 1 || panel_count > 4) {
    return tt_diag_set(diag, TT_ERR_INVALID, path, 0, 0, "a figure has 1 to 4 panels");
  }
  double bounds[4][4], top[4], page_px = 0.0;
  for (size_t k = 0; k < panel_count; ++k) {
    const int ok = panel_bounds(&panels[k], &bounds[k][0], &bounds[k][1], &bounds[k][2],
                                &bounds[k][3]);
    if (ok <= 0) {
      return tt_diag_set(diag, TT_ERR_INVALID, path, 0, 0,
                         ok < 0 ? "figure data is not finite" : "a panel has nothing to draw");
    }
    top[k] = page_px;
    page_px += panel_height(&panels[k]);
  }
  page_px = ceil(page_px);
  /* PLplot draws into memory (it closes the stream at plend1), and the
   * figure reaches its file through the one atomic writer: no temporary
   * file of PLplot's own, every write and the close checked, the previous
   * file left in place on failure */
  char *svg = NULL;
  size_t svg_size = 0;
  FILE *memory = open_memstream(&svg, &svg_size);
  if (memory == NULL) return tt_diag_set(diag, TT_ERR_NOMEM, path, 0, 0, "out of memory");
  svg_marks marks = {memory, &svg_size, {0}, 0};

  PLINT previous = 0, stream = 0;
  plgstrm(&previous);
  plmkstrm(&stream);
  plsdev("svg");
  plsfile(memory);
  plspage(0.0, 0.0, PAGE_WIDTH, (PLINT)page_px, 0, 0);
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
  /* PLplot scales its default character height with the page's size:
   * back to that of an 800 x 320 page, so that every figure's text has
   * the same size (13 px at 0.9) however tall its panels and legends */
  PLFLT default_mm, height_mm;
  plgchr(&default_mm, &height_mm);
  plschr(default_mm * (800.0 + 320.0) / (PAGE_WIDTH + page_px), 0.9);
  for (size_t k = 0; k < panel_count; ++k) {
    draw_panel(&panels[k], top[k], page_px, bounds[k][0], bounds[k][1], bounds[k][2],
               bounds[k][3], &marks);
  }
  plend1();
  plsstrm(previous);

  tt_status status = TT_OK;
  if (svg == NULL || svg_size == 0) {
    status = tt_diag_set(diag, TT_ERR_IO, path, 0, 0, "PLplot drew nothing for this figure");
  } else {
    status = write_marked(path, svg, svg_size, &marks, diag);
  }
  free(svg);
  return status;
}

char *tt_figure_energy_text(char *out, size_t size, double joules) {
  static const char *const units[] = {"J", "kJ", "MJ", "GJ"};
  double value = joules;
  size_t unit = 0;
  /* 999.95 and above round to 1000 at 4 digits: the next unit's 1 */
  while (unit + 1 < sizeof units / sizeof *units && fabs(value) >= 999.95) {
    value /= 1e3;
    ++unit;
  }
  snprintf(out, size, "%.4g %s", value, units[unit]);
  return out;
}
