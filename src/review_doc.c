/* review_doc.c: the review's document builder (review_doc.h). */
#define _POSIX_C_SOURCE 200809L
#include "review_doc.h"

#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "utf8.h"

#define REPLACEMENT_CHARACTER TT_UTF8_REPLACEMENT

/* User text escaped for one of the two reports:
 *   TEXT_HTML     the HTML page (an XML document): the markup characters
 *                 as entities; control characters (which XML 1.0 forbids)
 *                 as U+FFFD;
 *   TEXT_MD       the Markdown file: <, > and & as entities (no raw HTML
 *                 such as <script> passes through a Markdown renderer), |
 *                 escaped (it would end a table cell), control characters
 *                 as U+FFFD;
 *   TEXT_MD_LINE  the same in a table cell or a heading: line ends and
 *                 tabs as spaces.
 * Bytes that are not UTF-8 become U+FFFD in all three. */
typedef enum { TEXT_HTML, TEXT_MD, TEXT_MD_LINE } text_format;

static void escaped_text(FILE *f, const char *text, text_format format) {
  const unsigned char *p = (const unsigned char *)text;
  while (*p) {
    const size_t n = tt_utf8_sequence(p);
    if (*p == '\n' || *p == '\t') {
      fputc(format == TEXT_MD_LINE ? ' ' : *p, f);
      p += 1;
      continue;
    }
    if (n == 0 || *p < 0x20 || *p == 0x7f) {
      fputs(REPLACEMENT_CHARACTER, f);
      p += n > 0 ? n : 1;
      continue;
    }
    switch (*p) {
      case '&': fputs("&amp;", f); break;
      case '<': fputs("&lt;", f); break;
      case '>': fputs("&gt;", f); break;
      case '"': fputs(format == TEXT_HTML ? "&quot;" : "\"", f); break;
      case '|': fputs(format == TEXT_HTML ? "|" : "\\|", f); break;
      default: fwrite(p, 1, n, f);
    }
    p += n;
  }
}

static void html_text(FILE *f, const char *text) { escaped_text(f, text, TEXT_HTML); }

static void md_text(FILE *f, const char *text, int one_line) {
  escaped_text(f, text, one_line ? TEXT_MD_LINE : TEXT_MD);
}

/* Cuts `text` (of size bytes, NUL-terminated) back to a whole UTF-8
 * character when vsnprintf truncated it. */
static void utf8_trim(char *text, size_t size) {
  size_t length = strnlen(text, size);
  if (length + 1 < size) return; /* not truncated */
  while (length > 0 && ((unsigned char)text[length - 1] & 0xc0) == 0x80) --length;
  if (length > 0 && (unsigned char)text[length - 1] >= 0xc0) --length;
  text[length] = '\0';
}

void tt_doc_heading(tt_doc *d, int level, const char *id, const char *text) {
  fprintf(d->md, "\n%.*s ", level, "####");
  md_text(d->md, text, 1);
  fprintf(d->md, "\n\n");
  fprintf(d->html, "<h%d id=\"%s\">", level, id);
  html_text(d->html, text);
  fprintf(d->html, "</h%d>\n", level);
}

void tt_doc_paragraph(tt_doc *d, const char *format, ...) {
  char text[2048];
  va_list args;
  va_start(args, format);
  vsnprintf(text, sizeof text, format, args);
  va_end(args);
  utf8_trim(text, sizeof text);
  md_text(d->md, text, 0);
  fprintf(d->md, "\n\n");
  fprintf(d->html, "<p>");
  html_text(d->html, text);
  fprintf(d->html, "</p>\n");
}

void tt_doc_table_start(tt_doc *d, const char *id, const char *const *headers, size_t n) {
  fprintf(d->md, "|");
  for (size_t i = 0; i < n; ++i) {
    fputc(' ', d->md);
    md_text(d->md, headers[i], 1);
    fputs(" |", d->md);
  }
  fprintf(d->md, "\n|");
  for (size_t i = 0; i < n; ++i) fprintf(d->md, i == 0 ? "---|" : "---:|");
  fprintf(d->md, "\n");
  fprintf(d->html, "<table id=\"%s\">\n<thead><tr>", id);
  for (size_t i = 0; i < n; ++i) {
    fprintf(d->html, "<th>");
    html_text(d->html, headers[i]);
    fprintf(d->html, "</th>");
  }
  fprintf(d->html, "</tr></thead>\n<tbody>\n");
}

void tt_doc_table_row(tt_doc *d, const char *const *cells, size_t n) {
  fprintf(d->md, "|");
  for (size_t i = 0; i < n; ++i) {
    fputc(' ', d->md);
    md_text(d->md, cells[i], 1);
    fputs(" |", d->md);
  }
  fprintf(d->md, "\n");
  fprintf(d->html, "<tr>");
  for (size_t i = 0; i < n; ++i) {
    fprintf(d->html, i == 0 ? "<th>" : "<td>");
    html_text(d->html, cells[i]);
    fprintf(d->html, i == 0 ? "</th>" : "</td>");
  }
  fprintf(d->html, "</tr>\n");
}

void tt_doc_table_end(tt_doc *d) {
  fprintf(d->md, "\n");
  fprintf(d->html, "</tbody></table>\n");
}

/* A two-column row "label | value". */
void tt_doc_row2(tt_doc *d, const char *label, const char *format, ...) {
  char value[256];
  va_list args;
  va_start(args, format);
  vsnprintf(value, sizeof value, format, args);
  va_end(args);
  const char *cells[2] = {label, value};
  tt_doc_table_row(d, cells, 2);
}

void tt_doc_figure(tt_doc *d, const char *id, const char *file, const char *caption) {
  fprintf(d->md, "![%s](%s)\n\n*%s*\n\n", caption, file, caption);
  fprintf(d->html, "<figure id=\"%s\">\n", id);
  char *path = tt_path_join(d->folder, file);
  FILE *svg = path ? fopen(path, "r") : NULL;
  if (svg == NULL && d->status == TT_OK) {
    /* the page would lack the figure just written: the review fails */
    d->status = path == NULL ? tt_diag_set(d->diag, TT_ERR_NOMEM, d->folder, 0, 0, "out of memory")
                             : tt_diag_set(d->diag, TT_ERR_IO, path, 0, 0,
                                           "cannot read the figure back into review.html: %s",
                                           strerror(errno));
  }
  free(path);
  if (svg != NULL) {
    /* the SVG element itself: drop the XML declaration and the DOCTYPE
     * (which may span lines), which have no place inside HTML */
    char line[4096];
    int in_doctype = 0, started = 0;
    while (fgets(line, sizeof line, svg) != NULL) {
      if (!started && strncmp(line, "<?xml", 5) == 0) continue;
      if (!started && strncmp(line, "<!DOCTYPE", 9) == 0) in_doctype = 1;
      if (in_doctype) {
        if (strchr(line, '>') != NULL) in_doctype = 0;
        continue;
      }
      started = 1;
      /* ids are global to the page: give this figure's its own prefix */
      for (const char *q = line; *q; ++q) {
        if (strncmp(q, "id=\"", 4) == 0) {
          fprintf(d->html, "id=\"%s-", id);
          q += 3;
        } else if (strncmp(q, "url(#", 5) == 0) {
          fprintf(d->html, "url(#%s-", id);
          q += 4;
        } else if (strncmp(q, "href=\"#", 7) == 0) {
          fprintf(d->html, "href=\"#%s-", id);
          q += 6;
        } else {
          fputc(*q, d->html);
        }
      }
    }
    if (ferror(svg) && d->status == TT_OK) {
      d->status = tt_diag_set(d->diag, TT_ERR_IO, d->folder, 0, 0,
                              "cannot read the figure %s back into review.html", file);
    }
    fclose(svg);
  }
  fprintf(d->html, "<figcaption>");
  html_text(d->html, caption);
  fprintf(d->html, "</figcaption>\n</figure>\n");
}

void tt_doc_text(tt_doc *d, const char *text) {
  md_text(d->md, text, 0);
  fprintf(d->md, "\n\n");
  fprintf(d->html, "<p>");
  html_text(d->html, text);
  fprintf(d->html, "</p>\n");
}

void tt_doc_block_start(tt_doc *d, const char *css_class) {
  fprintf(d->html, "<div class=\"%s\">\n", css_class);
}

void tt_doc_block_end(tt_doc *d) { fprintf(d->html, "</div>\n"); }

void tt_doc_start(tt_doc *d, const char *title) {
  fprintf(d->md, "# ");
  md_text(d->md, title, 1);
  fprintf(d->md, "\n\n");
  fprintf(d->html,
          "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n<title>");
  html_text(d->html, title);
  fprintf(d->html,
          "</title>\n<style>\nbody { font-family: sans-serif; max-width: 860px; margin: 2em auto; "
          "color: #111; }\ntable { border-collapse: collapse; margin: 1em 0; font-size: 0.9em; }\nth, td { border: "
          "1px solid #888; padding: 0.25em 0.6em; text-align: right; }\nth:first-child { "
          "text-align: left; }\nfigure { margin: 1.5em 0; }\nfigure svg { width: 100%%; height: "
          "auto; }\nfigcaption { font-style: italic; }\n.verdict { border-left: 4px solid #333; "
          "padding-left: 1em; }\n</style>\n</head>\n<body>\n<h1>");
  html_text(d->html, title);
  fprintf(d->html, "</h1>\n");
}

void tt_doc_end(tt_doc *d) { fprintf(d->html, "</body>\n</html>\n"); }
