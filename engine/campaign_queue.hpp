#pragma once
// How a campaign's runs are handed out: one after the other in this process, or, under mpirun
// (or srun) with MPI built, whole runs to the ranks as they become free (campaign_mpi.cpp, on
// libtuner-mpi's work queue). The campaign's logic (what a run is, the index) is the same
// either way.
#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tuner::app {

// A run as rank 0 hands it out: its request, as JSON (run_request_json in campaign_run.cpp),
// enough to run it in a process that has not read the campaign file.
using RunRequest = std::function<nlohmann::json(std::size_t run)>;
// Runs one run from its request where it is called and returns its outcome (small JSON: status,
// best cost); its report and checkpoint it writes itself.
using RunOne = std::function<nlohmann::json(const nlohmann::json& request)>;
// Called as each run ends, in the process that writes the index.
using RunEnded = std::function<void(std::size_t run, const nlohmann::json& outcome)>;
// A worker: checks and plans the runs of these requests (a JSON array), throwing the first
// problem (a plugin missing on this node), before any run starts.
using PlanRuns = std::function<void(const nlohmann::json& requests)>;

// The one-process hand-out; the MPI one overrides every member.
class RunHandOut {
 public:
  virtual ~RunHandOut() = default;
  // True in the process that writes the index and prints: the only one, or MPI rank 0.
  virtual bool root() const { return true; }
  // A worker (not root): plans the runs rank 0 sends before any starts, then runs the runs it
  // is handed, each from its request, until rank 0 is done; it reads no campaign file. A
  // failed plan is sent to rank 0, which refuses the campaign with it.
  virtual void serve(const PlanRuns& /*plan*/, const RunOne& /*run_one*/) {}
  // Root: every worker planned the runs of these requests; throws RunError naming the rank and
  // host of one that failed to.
  virtual void check_workers(const nlohmann::json& /*requests*/) {}
  // Root: runs `todo` (run numbers, in order), each from its request, and calls `ended` as each
  // ends. `run_one` sees the stop flag itself: once it is set, the runs not started end at once
  // as not run.
  virtual void run(const std::vector<std::size_t>& todo, const RunRequest& request_of,
                   const RunOne& run_one, const RunEnded& ended);
  // In the process running a run, after each of its evaluated batches: a worker tells rank 0 it
  // is still at work (at most once a second), so a long run is not taken for a lost worker.
  virtual void at_work() {}
  // Root, after run(): one warning per worker lost and gone on without.
  virtual std::vector<std::string> loss_warnings() const { return {}; }
};

// Over the MPI ranks when this build has MPI and a launcher started this process; else local.
// Under MPI, a worker that holds a run and says nothing for `worker_timeout_s` is lost: with
// `survive_loss` its run is handed to another rank (or run by rank 0) and the campaign goes on,
// the rank named in loss_warnings(); without, the campaign ends with a line naming its rank and
// host (exit 3), and a rerun goes on.
std::unique_ptr<RunHandOut> make_run_hand_out(double worker_timeout_s, bool survive_loss);

}  // namespace tuner::app
