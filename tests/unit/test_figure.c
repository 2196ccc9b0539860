/* test_figure.c: SVG line figures (figure.h).
 *
 * - one and three panels: the file is well-formed XML (xmllint, when the
 *   machine has it), its root <svg> is 800 wide and, per panel, 300 high
 *   with 21 per legend row, 2 x 8 of padding and 12 below (figure.h; here
 *   every legend is one row: 349)
 *   (in points, as PLplot writes them) with the matching viewBox, it holds the titles, axis labels and
 *   legend texts, and the Okabe-Ito colours of the styles used;
 * - a series of equal values (a degenerate range) still draws;
 * - errors: 0 or 5 panels, no drawable series, a non-finite value
 *   (TT_ERR_INVALID), a missing folder (TT_ERR_IO); none of them leaves a
 *   file, and an earlier figure at the path is kept. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "figure.h"

static char folder[64];

static char *read_text(const char *path) {
  FILE *f = fopen(path, "rb");
  if (f == NULL) return NULL;
  fseek(f, 0, SEEK_END);
  const long size = ftell(f);
  rewind(f);
  char *text = calloc((size_t)size + 1, 1);
  if (fread(text, 1, (size_t)size, f) != (size_t)size) text[0] = '\0';
  fclose(f);
  return text;
}

/* The value of attribute `name` of the root <svg ...> element, or "". */
static void root_attribute(const char *svg, const char *name, char *out, size_t size) {
  out[0] = '\0';
  const char *root = strstr(svg, "<svg");
  if (root == NULL) return;
  const char *end = strchr(root, '>');
  char pattern[64];
  snprintf(pattern, sizeof pattern, " %s=\"", name);
  const char *at = strstr(root, pattern);
  if (at == NULL || (end != NULL && at > end)) return;
  at += strlen(pattern);
  const size_t length = strcspn(at, "\"");
  snprintf(out, size, "%.*s", (int)(length < size ? length : size - 1), at);
}

/* The text the SVG shows: its characters outside the tags, PLplot's
 * character references (&#x41;) decoded, ASCII only (caller frees). */
static char *shown_text(const char *svg) {
  char *out = malloc(strlen(svg) + 1);
  size_t n = 0;
  int in_tag = 0;
  for (const char *p = svg; *p; ++p) {
    if (*p == '<') in_tag = 1;
    if (in_tag) {
      if (*p == '>') in_tag = 0;
      continue;
    }
    if (p[0] == '&' && p[1] == '#') {
      char *end = NULL;
      const long code = p[2] == 'x' ? strtol(p + 3, &end, 16) : strtol(p + 2, &end, 10);
      if (end != NULL && *end == ';') {
        out[n++] = code > 0 && code < 128 ? (char)code : '?';
        p = end;
        continue;
      }
    }
    if (*p != '\n') out[n++] = *p;
  }
  out[n] = '\0';
  return out;
}

/* 1: xmllint finds the file well-formed, 0: it does not, -1: no xmllint. */
static int well_formed(const char *path) {
  if (system("command -v xmllint > /dev/null 2>&1") != 0) return -1;
  char command[256];
  snprintf(command, sizeof command, "xmllint --noout '%s'", path);
  return system(command) == 0;
}

static void check_svg(const char *path, size_t panels, const char *const *words, size_t count) {
  char *svg = read_text(path);
  if (!check_true(svg != NULL, "%zu panel(s): the file exists", panels)) return;
  const int xml = well_formed(path);
  check_true(xml != 0, "%zu panel(s): well-formed XML%s", panels,
             xml < 0 ? " (not checked: no xmllint)" : " (xmllint)");
  char width[32], height[32], view[64], expected_height[32], expected_view[64];
  root_attribute(svg, "width", width, sizeof width);
  root_attribute(svg, "height", height, sizeof height);
  root_attribute(svg, "viewBox", view, sizeof view);
  const size_t panel_px = 300 + 21 + 2 * 8 + 12; /* one legend row */
  snprintf(expected_height, sizeof expected_height, "%zu", panel_px * panels);
  snprintf(expected_view, sizeof expected_view, "0 0 800 %zu", panel_px * panels);
  /* (PLplot's svg driver gives the size in points: "800pt") */
  check_true(strtod(width, NULL) == 800 && strcmp(height + strspn(height, "0123456789"),
                                                  width + strspn(width, "0123456789")) == 0 &&
                 strtod(height, NULL) == (double)(panel_px * panels),
             "%zu panel(s): <svg width=\"%s\" height=\"%s\">", panels, width, height);
  check_true(strcmp(view, expected_view) == 0, "%zu panel(s): viewBox \"%s\"", panels, view);
  char *shown = shown_text(svg);
  for (size_t i = 0; i < count; ++i) {
    /* colours are attributes, texts are shown */
    const int found = words[i][0] == '#' ? strstr(svg, words[i]) != NULL
                                         : strstr(shown, words[i]) != NULL;
    check_true(found, "%zu panel(s): the figure holds '%s'", panels, words[i]);
  }
  free(shown);
  free(svg);
}

static void test_panels(void) {
  double x[50], y1[50], y2[50], flat[50];
  for (int i = 0; i < 50; ++i) {
    x[i] = 0.1 * i;
    y1[i] = sin(x[i]) * 1e4;
    y2[i] = cos(x[i]) * 1e4;
    flat[i] = 42.0; /* a degenerate range */
  }
  const double marker_x[1] = {2.5}, marker_y[1] = {5e3};
  const tt_series top[] = {{x, y1, 50, "exact model", TT_LINE_FIRST},
                           {x, y2, 50, "approximate model", TT_LINE_SECOND},
                           {marker_x, marker_y, 1, "chosen design", TT_MARKER_CIRCLE}};
  const tt_series middle[] = {{x, flat, 50, "constant", TT_LINE_THIRD}};
  const tt_series bottom[] = {{x, y2, 50, "band", TT_LINE_BAND}, {x, y1, 1, "too short", TT_LINE_FOURTH}};
  const tt_panel panels[] = {{"Force against elongation", "elongation [m]", "force [N]", top, 3},
                             {"A flat line", "time [s]", "mass [kg]", middle, 1},
                             {"Third panel", "x [m]", "y [N]", bottom, 2}};
  char path[128];
  snprintf(path, sizeof path, "%s/one.svg", folder);
  tt_diag diag;
  tt_diag_init(&diag);
  tt_status status = tt_figure_write_svg(path, panels, 1, &diag);
  check_true(status == TT_OK, "one panel is drawn (%s)", diag.message);
  /* the Okabe-Ito colours of the first two styles: black and vermillion (213, 94, 0) */
  const char *one_words[] = {"Force against elongation", "elongation [m]", "force [N]",
                             "exact model", "approximate model", "chosen design", "#D55E00"};
  check_svg(path, 1, one_words, sizeof one_words / sizeof one_words[0]);
  snprintf(path, sizeof path, "%s/three.svg", folder);
  status = tt_figure_write_svg(path, panels, 3, &diag);
  check_true(status == TT_OK, "three panels are drawn (%s)", diag.message);
  const char *three_words[] = {"A flat line", "mass [kg]", "constant", "Third panel", "band",
                               "#0072B2", "#56B4E9"};
  check_svg(path, 3, three_words, sizeof three_words / sizeof three_words[0]);
  char *svg = read_text(path);
  char *shown = svg != NULL ? shown_text(svg) : NULL;
  check_true(shown != NULL && strstr(shown, "too short") == NULL,
             "a series of one point is not drawn, nor in the legend");
  free(shown);
  free(svg);
}

static void test_errors(void) {
  double x[3] = {0, 1, 2}, y[3] = {0, 1, 4}, bad[3] = {0, NAN, 4};
  const tt_series good[] = {{x, y, 3, "good", TT_LINE_FIRST}};
  const tt_series short_series[] = {{x, y, 1, "one point", TT_LINE_FIRST}};
  const tt_series nan_series[] = {{x, bad, 3, "nan", TT_LINE_FIRST}};
  const tt_panel ok = {"t", "x", "y", good, 1};
  const tt_panel empty = {"t", "x", "y", short_series, 1};
  const tt_panel nan_panel = {"t", "x", "y", nan_series, 1};
  const tt_panel five[] = {ok, ok, ok, ok, ok};
  char path[128];
  snprintf(path, sizeof path, "%s/kept.svg", folder);
  tt_diag diag;
  tt_diag_init(&diag);
  check_true(tt_figure_write_svg(path, &ok, 1, &diag) == TT_OK, "a figure to keep");
  char *before = read_text(path);
  const struct {
    const tt_panel *panels;
    size_t count;
    const char *words;
  } cases[] = {{&ok, 0, "1 to 4 panels"},
               {five, 5, "1 to 4 panels"},
               {&empty, 1, "nothing to draw"},
               {&nan_panel, 1, "not finite"}};
  for (size_t k = 0; k < sizeof cases / sizeof cases[0]; ++k) {
    tt_diag_init(&diag);
    const tt_status status = tt_figure_write_svg(path, cases[k].panels, cases[k].count, &diag);
    char *after = read_text(path);
    check_true(status == TT_ERR_INVALID && strstr(diag.message, cases[k].words) != NULL &&
                   after != NULL && before != NULL && strcmp(after, before) == 0,
               "TT_ERR_INVALID (%s); the earlier figure is kept", diag.message);
    free(after);
  }
  free(before);
  unlink(path);
  snprintf(path, sizeof path, "%s/missing/figure.svg", folder);
  tt_diag_init(&diag);
  const tt_status status = tt_figure_write_svg(path, &ok, 1, &diag);
  check_true(status == TT_ERR_IO && strstr(diag.message, "does not exist") != NULL &&
                 access(path, F_OK) != 0,
             "a missing folder: TT_ERR_IO, no file (%s)", diag.message);
}

int main(void) {
  snprintf(folder, sizeof folder, "/tmp/tether-test-figure-XXXXXX");
  if (mkdtemp(folder) == NULL) return 1;
  test_panels();
  test_errors();
  char path[128];
  snprintf(path, sizeof path, "%s/one.svg", folder);
  unlink(path);
  snprintf(path, sizeof path, "%s/three.svg", folder);
  unlink(path);
  check_true(rmdir(folder) == 0, "no other file was left in the folder");
  return check_report();
}
