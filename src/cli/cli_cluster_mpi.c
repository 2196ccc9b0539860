/* cli_cluster_mpi.c: the build with MPI (-DTETHER_MPI=ON): a process
 * started by mpirun or srun joins its MPI job; rank 0 runs the command
 * and the others serve its units (cli.h).
 *
 * The one piece of process-wide state of the CLI lives here: the MPI job
 * is the process's own (MPI_COMM_WORLD), set up once by main() before any
 * command runs and ended once after. */
#include <fcntl.h>
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <signal.h>
#include <unistd.h>
#if defined(__linux__)
#include <sys/prctl.h>
#endif

#include "cli.h"
#include "farm.h"
#include "job_units.h"

static struct {
  int joined;            /* MPI_Init_thread was called */
  tt_farm *farm;         /* NULL for a single process */
  size_t local;          /* ranks on this machine */
} cluster = {0, NULL, 1};

/* Whether this process was started as a rank of an MPI job: the launchers
 * (Open MPI's mpirun, PMIx, Slurm's srun through PMI) say so in the
 * environment.  A process started alone stays a plain program and never
 * initialises MPI. */
static int launched_by_mpi(void) {
  return getenv("OMPI_COMM_WORLD_SIZE") != NULL || getenv("PMIX_RANK") != NULL ||
         getenv("PMI_RANK") != NULL || getenv("PMI_SIZE") != NULL;
}

/* A rank never outlives the process that launched it (mpirun, its
 * daemon, or Slurm's step daemon): when that one is killed, even by
 * SIGKILL, the rank is killed too, so that a killed job stops writing
 * (what rank 0 saved before survives, for --resume).  Linux only; Open
 * MPI's own clean-up covers the orderly cases elsewhere. */
static void die_with_launcher(void) {
#if defined(__linux__)
  const pid_t launcher = getppid();
  /* gone between our start and here: the parent changed */
  if (prctl(PR_SET_PDEATHSIG, SIGKILL) == 0 && getppid() != launcher) raise(SIGKILL);
#endif
}

int cli_cluster_start(int *argc, char ***argv) {
  if (!launched_by_mpi()) return TT_EXIT_OK;
  die_with_launcher();
  int provided = 0;
  if (MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
    fprintf(stderr, "tether: error: cannot join the MPI job\n");
    return TT_EXIT_FAILED;
  }
  cluster.joined = 1;
  int size = 1, rank = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (size > 1 && provided < MPI_THREAD_FUNNELED) {
    if (rank == 0) {
      fprintf(stderr, "tether: error: this MPI library gives no thread support "
                      "(MPI_THREAD_FUNNELED); run on one process\n");
    }
    MPI_Finalize();
    cluster.joined = 0;
    return TT_EXIT_FAILED;
  }
  /* a launcher whose MPI this build does not speak starts N processes
   * that each see a job of one: they would all be rank 0 and all write */
  const char *launched = getenv("OMPI_COMM_WORLD_SIZE");
  if (launched == NULL) launched = getenv("PMI_SIZE");
  if (launched != NULL && atoi(launched) > 1 && size != atoi(launched)) {
    fprintf(stderr, "tether: error: the launcher started %s processes but MPI sees a job of %d: "
                    "this build's MPI does not match the launcher (use its mpirun, or srun with "
                    "the matching --mpi= plugin)\n",
            launched, size);
    MPI_Finalize();
    cluster.joined = 0;
    return TT_EXIT_FAILED;
  }
  MPI_Comm local;
  if (MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &local) ==
      MPI_SUCCESS) {
    int local_size = 1;
    MPI_Comm_size(local, &local_size);
    cluster.local = local_size > 0 ? (size_t)local_size : 1;
    MPI_Comm_free(&local);
  }
  if (size == 1) return TT_EXIT_OK;
  tt_diag diag;
  tt_diag_init(&diag);
  if (tt_farm_create(&cluster.farm, &diag) != TT_OK) {
    fprintf(stderr, "tether: error: %s\n", diag.message);
    MPI_Abort(MPI_COMM_WORLD, TT_EXIT_FAILED);
  }
  if (rank != 0) {
    /* rank 0 speaks for the job: the others print nothing */
    const int quiet = open("/dev/null", O_WRONLY);
    if (quiet >= 0) {
      dup2(quiet, STDOUT_FILENO);
      dup2(quiet, STDERR_FILENO);
      close(quiet);
    }
  }
  return TT_EXIT_OK;
}

int cli_cluster_is_worker(void) {
  return cluster.farm != NULL && tt_farm_rank(cluster.farm) != 0;
}

static int end(int code) {
  tt_farm_destroy(cluster.farm);
  cluster.farm = NULL;
  if (cluster.joined) MPI_Finalize();
  cluster.joined = 0;
  return code;
}

int cli_cluster_serve(void) {
  tt_job_units units;
  tt_job_units_init(&units);
  const int code = tt_farm_serve(cluster.farm, tt_job_units_open, tt_job_units_close, &units);
  tt_job_units_release(&units);
  return end(code);
}

const tt_unit_runner *cli_cluster_runner(void) {
  return cluster.farm != NULL ? tt_farm_runner(cluster.farm) : NULL;
}

size_t cli_cluster_processes(void) {
  return cluster.farm != NULL ? (size_t)tt_farm_size(cluster.farm) : 1;
}

size_t cli_cluster_local_processes(void) { return cluster.local; }

int cli_cluster_finish(int code) {
  if (cluster.farm != NULL) tt_farm_finish(cluster.farm, code);
  return end(code);
}
