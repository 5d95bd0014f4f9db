// The worker rank's supervisor, without MPI: each case runs the supervised pair in a process of
// its own, with the launcher's rank variable set as mpirun sets it, and checks what the launcher
// would see of the parent.
#include "tuner/mpi/rank_supervisor.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <thread>

namespace {

using tuner::mpi::launcher_rank;
using tuner::mpi::supervise_worker_rank;

// Forks a process that leads a process group, sets OMPI_COMM_WORLD_RANK=rank, calls
// supervise_worker_rank() and runs `child` in what returns from it (the worker process), then exits
// 0. Returns the pid of the process the launcher would have started.
template <class Child>
pid_t start_rank(const char* rank, Child child) {
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);  // as Open MPI starts a rank: the leader of a process group of its own
    setenv("OMPI_COMM_WORLD_RANK", rank, 1);
    supervise_worker_rank();
    child();
    _exit(0);
  }
  return pid;
}

// A pipe from the worker process back to the test, closed however the case ends.
struct Pipe {
  int fd[2] = {-1, -1};
  Pipe() { EXPECT_EQ(pipe(fd), 0); }
  ~Pipe() {
    close(fd[0]);
    close(fd[1]);
  }
  Pipe(const Pipe&) = delete;
  Pipe& operator=(const Pipe&) = delete;
  template <class T>
  void send(const T& value) const {
    EXPECT_EQ(write(fd[1], &value, sizeof value), static_cast<ssize_t>(sizeof value));
  }
  template <class T>
  bool receive(T& value) const {
    return read(fd[0], &value, sizeof value) == static_cast<ssize_t>(sizeof value);
  }
};

int wait_status(pid_t pid) {
  int status = 0;
  EXPECT_EQ(waitpid(pid, &status, 0), pid);
  return status;
}

TEST(RankSupervisor, ReadsTheLaunchersRank) {
  unsetenv("PMIX_RANK");
  unsetenv("PMI_RANK");
  unsetenv("SLURM_PROCID");
  setenv("OMPI_COMM_WORLD_RANK", "7", 1);
  EXPECT_EQ(launcher_rank(), 7);
  setenv("OMPI_COMM_WORLD_RANK", "7x", 1);  // not a number: the next variable, here none
  EXPECT_EQ(launcher_rank(), std::nullopt);
  setenv("SLURM_PROCID", "2", 1);
  EXPECT_EQ(launcher_rank(), 2);
  unsetenv("OMPI_COMM_WORLD_RANK");
  unsetenv("SLURM_PROCID");
  EXPECT_EQ(launcher_rank(), std::nullopt);
}

TEST(RankSupervisor, AKilledWorkerIsAnExitOfItsSupervisor) {
  // mpirun must see a normal end with status 128 + 9, not a death by a signal
  const int status = wait_status(start_rank("1", [] { raise(SIGKILL); }));
  ASSERT_TRUE(WIFEXITED(status)) << "the supervisor itself died of signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGKILL);
}

TEST(RankSupervisor, PassesOnTheWorkersExitStatus) {
  const int status = wait_status(start_rank("2", [] { _exit(3); }));
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
}

// Rank 0 too (rank_supervisor.hpp says why): its work runs in a child of the process the
// launcher started, and a SIGKILL of that child is a normal exit 137 of the rank.
TEST(RankSupervisor, RankZeroIsSupervisedToo) {
  const Pipe back;
  const pid_t pid = start_rank("0", [&] {
    const pid_t parent = getppid();  // the supervisor, not the test
    back.send(parent);
    ::kill(getpid(), SIGKILL);
  });
  pid_t parent = 0;
  ASSERT_TRUE(back.receive(parent));
  EXPECT_NE(parent, getpid());
  EXPECT_EQ(parent, pid);
  const int status = wait_status(pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGKILL);
}

// A signal the launcher sends the supervisor reaches the worker once, and the worker's own exit
// status comes back out.
TEST(RankSupervisor, PassesOnASignalOnce) {
  const Pipe back;
  const pid_t pid = start_rank("1", [&] {
    static volatile sig_atomic_t heard = 0;
    signal(SIGTERM, [](int) { heard = heard + 1; });
    const char ready = 'r';
    back.send(ready);
    for (int i = 0; i < 100 && heard == 0; ++i) usleep(10000);
    usleep(100000);  // a second copy, if one were sent, arrives meanwhile
    _exit(40 + heard);
  });
  char ready = 0;
  ASSERT_TRUE(back.receive(ready));
  kill(-pid, SIGTERM);  // as Open MPI does: to the process group of the process it started
  const int status = wait_status(pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 41)
      << "the worker heard SIGTERM " << WEXITSTATUS(status) - 40 << " times";
}

// The launcher's SIGKILL reaches only the supervisor; the worker must not outlive it.
TEST(RankSupervisor, TheWorkerDiesWithItsSupervisor) {
  const Pipe back;
  const pid_t pid = start_rank("1", [&] {
    const pid_t self = getpid();
    back.send(self);
    for (;;) pause();
  });
  pid_t worker = 0;
  ASSERT_TRUE(back.receive(worker));
  ASSERT_NE(worker, pid);
  kill(pid, SIGKILL);
  const int status = wait_status(pid);
  EXPECT_TRUE(WIFSIGNALED(status));
  bool gone = false;  // the worker is not this test's child: it ends without a zombie here
  for (int i = 0; i < 200 && !gone; ++i) {
    gone = kill(worker, 0) != 0;
    if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(gone) << "worker " << worker << " outlived its supervisor";
  if (!gone) kill(worker, SIGKILL);
}

}  // namespace
