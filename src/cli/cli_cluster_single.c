/* cli_cluster_single.c: the build without MPI: every process is a single
 * one (cli.h). */
#include "cli.h"

int cli_cluster_start(int *argc, char ***argv) {
  (void)argc;
  (void)argv;
  return TT_EXIT_OK;
}

int cli_cluster_is_worker(void) { return 0; }

int cli_cluster_serve(void) { return TT_EXIT_OK; }

const tt_unit_runner *cli_cluster_runner(void) { return NULL; }

size_t cli_cluster_processes(void) { return 1; }

size_t cli_cluster_local_processes(void) { return 1; }

int cli_cluster_finish(int code) { return code; }
