#pragma once
// A worker rank's process as the launcher sees it: a small parent that stays out of MPI and a
// child that does the rank's work.
//
// Open MPI's mpirun exits with the first abnormal status it sees: a worker killed by a signal
// would make it exit 128 + signal before rank 0 can say which rank was lost. Under the
// supervisor, the launcher's process ends normally whatever happens to the child, so the
// status of the job is rank 0's (3 for a lost worker) and rank 0's line is the one the user
// reads.
#include <optional>

namespace tuner::mpi {

// This process's rank as its launcher's environment gives it (Open MPI, PMIx, PMI, Slurm), or
// none. Reads only the environment.
std::optional<int> launcher_rank();

// On a worker rank (launcher_rank() > 0): forks. The child returns and does the rank's work; the
// parent never returns: it passes on the signals it gets (SIGINT, SIGTERM, SIGHUP, SIGUSR1,
// SIGUSR2) to the child, waits for it, and exits with its status, or with 128 + the signal that
// ended it (an exit, not a signal, so mpirun does not count it as an abnormal end). The child
// dies with its parent (PR_SET_PDEATHSIG), so it never outlives a killed job.
// On rank 0, or without a launcher rank, it returns at once. Call it before anything starts a
// thread or initializes MPI.
void supervise_worker_rank();

}  // namespace tuner::mpi
