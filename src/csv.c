/* csv.c: splitting a line of the tool's own CSV tables (csv.h). */
#include "csv.h"

#include <string.h>

size_t tt_csv_fields(char *line, char **fields, size_t max) {
  size_t n = 0;
  line[strcspn(line, "\r\n")] = '\0';
  for (char *p = line; n < max;) {
    fields[n++] = p;
    char *comma = strchr(p, ',');
    if (comma == NULL) break;
    *comma = '\0';
    p = comma + 1;
  }
  return n;
}
