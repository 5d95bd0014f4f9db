#include "tuner/mpi/session.hpp"

#include <mpi.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "tuner/error.hpp"

namespace tuner::mpi {

bool started_by_launcher() {
  // Open MPI's mpirun, PMIx launchers (srun --mpi=pmix, prterun), and the PMI-1/2 ones.
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

namespace {
Session* g_current = nullptr;
}

Session& Session::get() {
  static Session session;
  return session;
}

Session* Session::current() { return g_current; }

Session::Session() {
  int provided = 0;
  // Only the thread that runs the tuning loop calls MPI; oneTBB's threads never do.
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw RunError("MPI_Init_thread failed");
  // Errors come back as codes (a lost rank is reported by name), never as an abort.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  char name[MPI_MAX_PROCESSOR_NAME] = {};
  int length = 0;
  MPI_Get_processor_name(name, &length);
  std::vector<char> all(static_cast<std::size_t>(size_) * MPI_MAX_PROCESSOR_NAME);
  MPI_Allgather(name, MPI_MAX_PROCESSOR_NAME, MPI_CHAR, all.data(), MPI_MAX_PROCESSOR_NAME,
                MPI_CHAR, MPI_COMM_WORLD);
  for (int r = 0; r < size_; ++r) {
    const char* host = all.data() + static_cast<std::size_t>(r) * MPI_MAX_PROCESSOR_NAME;
    hosts_.emplace_back(host, std::find(host, host + MPI_MAX_PROCESSOR_NAME, '\0'));
  }
  g_current = this;
}

std::vector<std::string> Session::distinct_hosts() const {
  std::vector<std::string> out;
  for (const std::string& h : hosts_)
    if (std::find(out.begin(), out.end(), h) == out.end()) out.push_back(h);
  return out;
}

int Session::ranks_on_host() const {
  return static_cast<int>(std::count(hosts_.begin(), hosts_.end(), host()));
}

Session::~Session() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (finalized) return;
  const bool abort_job = abandoned_ || (rank_ == 0 && exit_status_ != 0 && exit_status_ != kUnset);
  if (!abort_job) {
    MPI_Finalize();
    return;
  }
  // The lost rank cannot take part in MPI_Finalize; a failed run must reach mpirun's status.
  std::fflush(nullptr);
  // Interrupted by a signal (exit 130 or 143), which mpirun forwards to every rank as it ends the
  // job itself: an MPI_Abort racing that shutdown can leave Open MPI 4.1's mpirun deadlocked in
  // PMIx_server_finalize with every rank gone (one run in three of mpi_cli_interrupted). Rank 0
  // leaves without it: mpirun sees a rank end without finalizing and ends the job, non-zero.
  if (rank_ == 0 && (exit_status_ == 130 || exit_status_ == 143)) std::_Exit(exit_status_);
  if (rank_ == 0) MPI_Abort(MPI_COMM_WORLD, exit_status_ == kUnset ? 3 : exit_status_);
}

}  // namespace tuner::mpi
