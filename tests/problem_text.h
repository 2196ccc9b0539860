/* problem_text.h: loading a problem the test wrote as text, through the
 * real loader and a temporary file (include after check.h: a file that
 * does not load is a failed check, with the loader's message). */
#ifndef TT_TEST_PROBLEM_TEXT_H
#define TT_TEST_PROBLEM_TEXT_H

#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "problem.h"
#include "study.h"

__attribute__((unused)) static tt_problem *load_problem_text(const char *text, tt_study *study) {
  char path[] = "/tmp/tether-test-problem-XXXXXX";
  const int fd = mkstemp(path);
  if (!check_true(fd >= 0, "a temporary problem file can be made")) return NULL;
  FILE *f = fdopen(fd, "w");
  fputs(text, f);
  fclose(f);
  tt_problem *p = NULL;
  tt_diag diag;
  tt_diag_init(&diag);
  const tt_status status = tt_problem_load(path, &p, study, &diag);
  unlink(path);
  if (!check_true(status == TT_OK, "the test's problem loads (%s:%zu:%zu: %s)\n%s", diag.file,
                  diag.line, diag.column, diag.message, text)) {
    return NULL;
  }
  return p;
}

#endif
