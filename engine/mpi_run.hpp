#pragma once
// `--evaluator mpi` in the tuner command: the MPI session, rank 0's work queue and the evaluator
// it drives, and the workers' side. Without an MPI build every entry point is a one-line usage
// error, so the rest of the command knows nothing of MPI.
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "tuner/evaluator.hpp"
#include "tuner/registry.hpp"

namespace tuner::app {

class MpiRun;

// Throws UsageError when the run's evaluator (resolved from the options, `where` its source) is
// mpi but wants_mpi did not start MPI: a config key is honoured or refused, never ignored.
void check_evaluator_started(const std::string& evaluator, const std::string& where,
                             const MpiRun* mpi);

struct MpiOptions {
  double worker_timeout_s = 0.0;  // 0: the default for the run (default_worker_timeout)
  bool root_evaluates = true;
  bool survive_loss = true;  // --on-worker-loss continue
  // What a worker rank needs of the run's request, as rank 0 resolved it (worker_request_json,
  // tune_worker.hpp): sent with the problem description, since a worker reads no command line.
  nlohmann::json worker_request = nlohmann::json::object();
};

// What a worker rank builds from the request rank 0 sends with the problem description.
struct WorkerPlugins {
  std::shared_ptr<const PluginRegistry> registry;  // the plugins it builds the problem with
  int threads = 0;  // its oneTBB arena's (0: the rank's share of its host's cores)
};
using WorkerRequestReader = std::function<WorkerPlugins(const nlohmann::json& request)>;

// 60 s plus 10 us per integration step of a whole batch of episodes that run their full
// duration: some 200 times what a step costs on one core today, so a long episode never trips
// it, while a dead worker is found within minutes.
double default_worker_timeout(std::size_t batch_steps);

// The exit status of this process, passed on: on rank 0 of an MPI job a non-zero one also ends
// the job with it (mpirun exits with it whatever its options; see mpi::Session). Without an MPI
// job, or without an MPI build, it only returns `status`.
int end_launched_job(int status);

// The MPI side of one tuner process. Starting it initializes MPI; the checks (built with MPI,
// started by a launcher, at least two ranks) are UsageErrors.
class MpiRun {
 public:
  static std::unique_ptr<MpiRun> start();
  virtual ~MpiRun();
  virtual int rank() const = 0;
  // Rank 0: the evaluator over the workers; its prepare() sends them the problem description.
  virtual std::unique_ptr<Evaluator> make_evaluator(int threads, const MpiOptions& options) = 0;
  // The report's "evaluator" object for the evaluator made here (with `lost_ranks`).
  virtual nlohmann::json report_json() const = 0;
  // Rank 0: one warning per worker lost and gone on without (--on-worker-loss continue).
  virtual std::vector<std::string> loss_warnings() const = 0;
  // Rank > 0: serves rank 0 until it says quit. At each setup, `read_request` makes this rank's
  // plugins and threads from the request rank 0 sent, and the problem is built from the
  // description with them; what it throws is sent back to rank 0, which reports it.
  // Returns the worker's exit status: 0, or 3 when rank 0 gave the run up after losing a rank
  // (then this rank leaves without MPI_Finalize, and a 0 would tell mpirun it ended improperly).
  virtual int serve(const WorkerRequestReader& read_request) = 0;
};

}  // namespace tuner::app
