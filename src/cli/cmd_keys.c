/* cmd_keys.c: `tether keys`: the problem file's key reference, generated
 * from the key rows the loader reads (docs/problem-file.md is its
 * output). */
#include <stdio.h>

#include "cli.h"
#include "key_rows.h"
#include "problem_load.h"

static const char *keys_help =
    "usage: tether keys\n"
    "\n"
    "Prints the reference of every key a problem file may give, as Markdown: a\n"
    "section per mapping (system, tether, tether.scatter, design, ...), each key\n"
    "with its type, whether it is required, what is allowed, its default, unit\n"
    "and meaning.  Generated from the tables the loader reads, so it is what the\n"
    "loader accepts; docs/problem-file.md is this output.\n";

int tt_cmd_keys(int argc, char **argv) {
  if (argc > 1) {
    if (argc == 2 && cli_is_help(argv[1])) {
      fputs(keys_help, stdout);
      return cli_finish_stdout();
    }
    return cli_usage_error("keys", "'%s': takes no file or option", argv[1]);
  }
  tt_problem_key_table top;
  tt_problem_keys(&top);
  if (tt_key_rows_markdown(stdout, &top.table) != 0) {
    fprintf(stderr, "tether: error: writing the key reference failed\n");
  }
  return cli_finish_stdout();
}
