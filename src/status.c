/* status.c: status texts and the first-error-wins diagnostic record. */
#include "status.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

const char *tt_status_str(tt_status status) {
  switch (status) {
#define TT_STATUS_CASE(code, value, text) \
  case code:                              \
    return text;
    TT_STATUS_LIST(TT_STATUS_CASE)
#undef TT_STATUS_CASE
  }
  return "unknown status";
}

void tt_diag_init(tt_diag *diag) {
  if (diag == NULL) return;
  diag->code = TT_OK;
  diag->message[0] = '\0';
  diag->file[0] = '\0';
  diag->line = 0;
  diag->column = 0;
}

tt_status tt_diag_set(tt_diag *diag, tt_status code, const char *file,
                      size_t line, size_t column, const char *format, ...) {
  if (diag == NULL || diag->code != TT_OK) return code;
  diag->code = code;
  diag->line = line;
  diag->column = column;
  if (file != NULL) {
    snprintf(diag->file, sizeof diag->file, "%s", file);
  } else {
    diag->file[0] = '\0';
  }
  va_list args;
  va_start(args, format);
  vsnprintf(diag->message, sizeof diag->message, format, args);
  va_end(args);
  return code;
}
