#pragma once
// The MPI process this tuner runs in: initialized once, on first use, and finalized at exit.
//
// Only libtuner-mpi includes <mpi.h>; libtuner-core and the plugins never link MPI.
#include <string>
#include <vector>

namespace tuner::mpi {

// True when a launcher (mpirun, mpiexec, srun) started this process as one rank of a job: its
// environment says so. Reads only the environment; MPI is not initialized by it.
bool started_by_launcher();

class Session {
 public:
  // Initializes MPI (one thread calls it) on the first call and learns every rank's host.
  static Session& get();

  int rank() const { return rank_; }
  int size() const { return size_; }
  const std::string& host() const { return hosts_[static_cast<std::size_t>(rank_)]; }
  const std::string& host_of(int rank) const { return hosts_[static_cast<std::size_t>(rank)]; }
  const std::vector<std::string>& hosts() const { return hosts_; }
  // The distinct host names, in rank order of their first rank.
  std::vector<std::string> distinct_hosts() const;

  // After a rank was lost: MPI_Finalize would wait for it for ever. Rank 0 then ends the job at
  // exit with MPI_Abort(`exit_status`); a worker exits without finalizing. Open MPI's mpirun exits
  // with that status unless a rank died first: then with the dead rank's (137 for a SIGKILL).
  void abandon() { abandoned_ = true; }
  bool abandoned() const { return abandoned_; }
  void set_exit_status(int status) { exit_status_ = status; }

  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

 private:
  Session();
  int rank_ = 0;
  int size_ = 1;
  std::vector<std::string> hosts_;
  bool abandoned_ = false;
  int exit_status_ = 3;
};

}  // namespace tuner::mpi
