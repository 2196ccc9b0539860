/* algorithm.c: the table of the NLopt algorithms offered (algorithm.h). */
#include "algorithm.h"

#include <nlopt.h>
#include <string.h>

typedef struct {
  const char *name;
  int nlopt;
  int global, local;
} algorithm_row;

#define TT_ALGORITHM_ROW(id, name, nlopt, global, local) {name, (int)(nlopt), global, local},
static const algorithm_row rows[TT_ALGORITHM_COUNT] = {TT_ALGORITHM_TABLE(TT_ALGORITHM_ROW)};
#undef TT_ALGORITHM_ROW

static int in_table(tt_algorithm algorithm) {
  return (int)algorithm >= 0 && algorithm < TT_ALGORITHM_COUNT;
}

const char *tt_algorithm_name(tt_algorithm algorithm) {
  return in_table(algorithm) ? rows[algorithm].name : "?";
}

int tt_algorithm_from_name(const char *name, tt_algorithm *out) {
  for (int a = 0; a < TT_ALGORITHM_COUNT; ++a) {
    if (strcmp(name, rows[a].name) == 0) {
      *out = (tt_algorithm)a;
      return 1;
    }
  }
  return 0;
}

int tt_algorithm_offered(tt_algorithm algorithm, tt_algorithm_use use) {
  if (!in_table(algorithm)) return 0;
  return use == TT_ALGORITHM_FOR_GLOBAL ? rows[algorithm].global : rows[algorithm].local;
}

int tt_algorithm_nlopt(tt_algorithm algorithm) {
  return in_table(algorithm) ? rows[algorithm].nlopt : -1;
}
