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
  // The session, if get() has made one; never initializes MPI.
  static Session* current();

  int rank() const { return rank_; }
  int size() const { return size_; }
  const std::string& host() const { return hosts_[static_cast<std::size_t>(rank_)]; }
  const std::string& host_of(int rank) const { return hosts_[static_cast<std::size_t>(rank)]; }
  const std::vector<std::string>& hosts() const { return hosts_; }
  // The distinct host names, in rank order of their first rank.
  std::vector<std::string> distinct_hosts() const;
  // How many ranks of the job run on this rank's host (this one included).
  int ranks_on_host() const;

  // After a rank was lost: MPI_Finalize would wait for it for ever. Rank 0 then ends the job at
  // exit with MPI_Abort(exit status, 3 unless set); a worker exits without finalizing.
  // abandon(): the run failed with the loss; leave_without_finalize(): the run went on without
  // the lost rank (its work done by the others), and may still end well.
  void abandon() { abandoned_ = failed_ = true; }
  void leave_without_finalize() { abandoned_ = true; }
  bool abandoned() const { return abandoned_; }
  bool failed() const { return failed_; }
  bool left_without_finalize() const { return abandoned_ && !failed_; }
  // The status rank 0's process exits with. A non-zero one ends the job with MPI_Abort at exit
  // even when no rank was lost: mpirun exits with the status of a rank that aborts, whatever its
  // options, while under orte_abort_on_non_zero_status 0 (the launch docs/distributed.md
  // advises) a rank 0 that merely exits 2 or 3 would leave mpirun at 0.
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
  bool failed_ = false;
  static constexpr int kUnset = -1;
  int exit_status_ = kUnset;
};

}  // namespace tuner::mpi
