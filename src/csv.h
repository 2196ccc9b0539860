/* csv.h: the one CSV line splitter of the readers of the tool's own
 * tables (profile.csv, pareto.csv), which hold no quoted fields. */
#ifndef TT_CSV_H
#define TT_CSV_H

#include <stddef.h>

/* Splits `line` in place at its commas into at most `max` fields (the
 * line end removed); returns the count.  Fields beyond `max` are
 * dropped. */
size_t tt_csv_fields(char *line, char **fields, size_t max);

#endif
