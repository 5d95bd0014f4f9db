#include "tuner/mpi/rank_supervisor.hpp"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tuner/error.hpp"

namespace tuner::mpi {

namespace {

constexpr int kPassedOn[] = {SIGINT, SIGTERM, SIGHUP, SIGUSR1, SIGUSR2};

// The supervising parent, in the child; 0 elsewhere.
pid_t& supervisor_pid() {
  static pid_t pid = 0;
  return pid;
}

sigset_t supervised_signals() {
  sigset_t set;
  sigemptyset(&set);
  for (int s : kPassedOn) sigaddset(&set, s);
  sigaddset(&set, SIGCHLD);
  return set;
}

[[noreturn]] void supervise(pid_t child, const sigset_t& set) {
  for (;;) {
    siginfo_t info{};
    if (sigwaitinfo(&set, &info) < 0) continue;  // EINTR: a signal outside the set
    if (info.si_signo != SIGCHLD) {
      kill(child, info.si_signo);
      continue;
    }
    int status = 0;
    const pid_t done = waitpid(child, &status, WNOHANG);
    if (done != child) continue;  // a stop or a continue, not an end
    if (WIFEXITED(status)) _exit(WEXITSTATUS(status));
    if (WIFSIGNALED(status)) _exit(128 + WTERMSIG(status));
  }
}

}  // namespace

std::optional<int> launcher_rank() {
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK", "SLURM_PROCID"}) {
    const char* value = std::getenv(name);
    if (value == nullptr || *value == '\0') continue;
    char* end = nullptr;
    const long rank = std::strtol(value, &end, 10);
    if (*end == '\0' && rank >= 0) return static_cast<int>(rank);
  }
  return std::nullopt;
}

void supervise_worker_rank() {
  const std::optional<int> rank = launcher_rank();
  if (!rank) return;
  const sigset_t set = supervised_signals();
  sigset_t before;
  sigprocmask(SIG_BLOCK, &set, &before);
  std::fflush(nullptr);  // the child must not print what the parent already holds
  const pid_t parent = getpid();
  const pid_t child = fork();
  if (child < 0) {
    sigprocmask(SIG_SETMASK, &before, nullptr);
    throw RunError("MPI rank " + std::to_string(*rank) + ": cannot fork its worker process");
  }
  if (child > 0) supervise(child, set);
  // The launcher signals the parent's process group; in a group of its own the child hears each
  // signal once, from the parent.
  setpgid(0, 0);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(128 + SIGKILL);  // the parent died before the line above
  sigprocmask(SIG_SETMASK, &before, nullptr);
  supervisor_pid() = parent;
  std::atexit(wake_supervisor);
}

void wake_supervisor() {
  if (supervisor_pid() > 0) kill(supervisor_pid(), SIGCONT);
}

}  // namespace tuner::mpi
