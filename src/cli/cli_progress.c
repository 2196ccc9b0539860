/* cli_progress.c: progress lines on stderr (cli.h): rewritten in place on a
 * terminal, one line per update, rate-limited, anywhere else. */
#define _POSIX_C_SOURCE 200809L
#include "cli.h"

#include <stdarg.h>
#include <string.h>
#include <unistd.h>

/* The least time between two lines written into a file or a pipe [s]. */
#define PROGRESS_LINE_INTERVAL_S 1.0

void cli_progress_start(cli_progress *p, int forced) {
  memset(p, 0, sizeof *p);
  p->wanted = cli_progress_wanted(forced);
  p->terminal = isatty(STDERR_FILENO);
  p->started_s = cli_now_s();
}

double cli_progress_elapsed_s(const cli_progress *p) { return cli_now_s() - p->started_s; }

/* Writes the pending line: on a terminal over the one shown (padded with
 * spaces where the new one is shorter), elsewhere as a line of its own. */
static void flush_line(cli_progress *p) {
  const size_t length = strlen(p->line);
  if (p->terminal) {
    const int pad = p->shown_length > length ? (int)(p->shown_length - length) : 0;
    fprintf(stderr, "\r%s%*s", p->line, pad, "");
    p->shown_length = length;
  } else {
    fprintf(stderr, "%s\n", p->line);
  }
  fflush(stderr);
  p->shown = 1;
  p->pending = 0;
  p->last_s = cli_now_s();
}

void cli_progress_stage(cli_progress *p, const char *stage) {
  if (strncmp(p->stage, stage, sizeof p->stage - 1) == 0) return;
  snprintf(p->stage, sizeof p->stage, "%s", stage);
  p->new_stage = 1;
}

void cli_progress_show(cli_progress *p, const char *format, ...) {
  if (!p->wanted) return;
  va_list args;
  va_start(args, format);
  vsnprintf(p->line, sizeof p->line, format, args);
  va_end(args);
  p->pending = 1;
  /* a file or a pipe: at most a line a second (the last one at the end),
   * and the first of each stage */
  if (!p->terminal && p->shown && !p->new_stage &&
      cli_now_s() - p->last_s < PROGRESS_LINE_INTERVAL_S) {
    return;
  }
  p->new_stage = 0;
  flush_line(p);
}

void cli_progress_end(cli_progress *p) {
  if (!p->wanted) return;
  if (p->pending) flush_line(p);
  if (p->terminal && p->shown) fputc('\n', stderr);
  fflush(stderr);
  p->shown = 0;
  p->shown_length = 0;
}
