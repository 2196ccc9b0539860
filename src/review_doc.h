/* review_doc.h: the document builder of the design review: one call per
 * heading, paragraph, table row or figure writes it to both documents,
 * the Markdown file and the self-contained HTML page, each with its own
 * escaping of the user's text (review_doc.c: the rules).
 *
 * The builder keeps the first failure (a figure that cannot be read back
 * into the page) in `status`, with `diag` set; writing goes on, and the
 * caller discards both files.  Paragraphs longer than 2047 bytes are cut
 * at a whole UTF-8 character; tt_doc_text writes any length.
 * Nothing here computes: it only formats what it is given. */
#ifndef TT_REVIEW_DOC_H
#define TT_REVIEW_DOC_H

#include <stddef.h>
#include <stdio.h>

#include "status.h"

typedef struct {
  FILE *md, *html;
  const char *folder; /* where the figures' SVG files are */
  tt_status status;   /* TT_OK, or the first failure, said in diag */
  tt_diag *diag;
} tt_doc;

#if defined(__GNUC__)
#define TT_DOC_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define TT_DOC_PRINTF(a, b)
#endif

/* The title (Markdown "# title"; the HTML head with its style sheet and
 * <h1>), and the end of the page. */
void tt_doc_start(tt_doc *d, const char *title);
void tt_doc_end(tt_doc *d);

/* A heading of `level` (2 or more) with the HTML id `id`. */
void tt_doc_heading(tt_doc *d, int level, const char *id, const char *text);

/* A paragraph of formatted text (cut to 2047 bytes), and one of user
 * text of any length. */
void tt_doc_paragraph(tt_doc *d, const char *format, ...) TT_DOC_PRINTF(2, 3);
void tt_doc_text(tt_doc *d, const char *text);

/* A block of the page with a CSS class (HTML only: Markdown has none). */
void tt_doc_block_start(tt_doc *d, const char *css_class);
void tt_doc_block_end(tt_doc *d);

/* A table: its header of n cells, rows of n cells (the first a row
 * header), its end. */
void tt_doc_table_start(tt_doc *d, const char *id, const char *const *headers, size_t n);
void tt_doc_table_row(tt_doc *d, const char *const *cells, size_t n);
void tt_doc_table_end(tt_doc *d);

/* A two-column row "label | value", the value formatted. */
void tt_doc_row2(tt_doc *d, const char *label, const char *format, ...);

/* A figure: in Markdown a link to `file` (in d->folder) with its caption,
 * in the HTML page the SVG itself inline, its ids prefixed with `id`. */
void tt_doc_figure(tt_doc *d, const char *id, const char *file, const char *caption);

#endif
