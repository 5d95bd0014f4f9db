#pragma once
// A rank's process as the launcher sees it: a small parent that stays out of MPI and a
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

// On every launched rank, rank 0 too: forks. The child returns and does the rank's work; the
// parent never returns: it passes on the signals it gets (SIGINT, SIGTERM, SIGHUP, SIGUSR1,
// SIGUSR2) to the child, waits for it, and exits with its status, or with 128 + the signal that
// ended it (an exit, not a signal, so mpirun does not count it as an abnormal end). The child
// dies with its parent (PR_SET_PDEATHSIG), so it never outlives a killed job.
// Without a launcher rank it returns at once. Call it before anything starts a thread or
// initializes MPI. Rank 0 is supervised too: under orte_abort_on_non_zero_status 0 (the launch
// docs/distributed.md advises) mpirun waits for ever once a process it started dies by a signal,
// even after every other rank has ended; a killed rank 0 under its supervisor is an exit 137,
// after which the workers end on rank 0's silence (work_queue.hpp) and so does the job.
void supervise_worker_rank();

// In the supervised child, as it ends (at exit, and on any path that skips exit handlers): sends
// SIGCONT to the parent, so that a parent someone stopped (SIGSTOP) still reaps the child and
// exits, and mpirun does not wait for ever for a finished rank. Does nothing elsewhere.
void wake_supervisor();

}  // namespace tuner::mpi
