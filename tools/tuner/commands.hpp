#pragma once
// The tuner sub-commands. Each returns the process exit status and throws UsageError (exit 2)
// or RunError (exit 3) for bad input and failures.
//
// The overloads with hooks serve a caller inside the process (the Python module): the same
// parsing, defaults and validation as the command line, with the outputs handed back in memory.
#include <atomic>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "problem_builder.hpp"
#include "request_values.hpp"

namespace tuner::app {

// A run as tune would make it: what tells its checkpoint and its report from another run's.
struct PlannedRun {
  nlohmann::json checkpoint;  // as a checkpoint records it (checkpoint_run)
  nlohmann::json report;      // as its report records it (report_run)
};

struct TuneHooks {
  // Set by another thread: the run ends after the batch in flight with status interrupted.
  const std::atomic<bool>* stop = nullptr;
  // Set: receives the report; the file is written only when --report is given, and nothing is
  // printed on stdout.
  nlohmann::json* report = nullptr;
  // On the thread that runs the tuning loop: after every evaluated batch, and after every
  // iteration with its history entry as the report holds it.
  std::function<void()> on_batch;
  std::function<void(const nlohmann::json& entry)> on_iteration;
  // Set: the problem the options describe is built (every controller parameter in it, whatever
  // --bounds and --fix say) and handed here with the thread count, and nothing is tuned.
  std::function<void(const Problem& problem, int threads)> problem_only;
  // Set: loads the run's configuration (a campaign's run) where a --config file would be read;
  // with --resume, over the checkpoint's, so that a different one is refused. The command line
  // still wins.
  std::function<void(RequestValues& request)> configure;
  // Set: the run is checked and planned as it would run (plugins, problem, optimizer, starting
  // gains), handed here, and nothing is tuned or written.
  std::function<void(const PlannedRun& planned)> plan_only;
};

// One episode's outputs in memory: the summary JSON and the CSV's columns, by name.
struct SimulateCapture {
  nlohmann::json summary;
  std::vector<std::pair<std::string, std::vector<double>>> trajectory;
};

int run_simulate(std::vector<std::string> args);
// Writes no file and prints nothing; a failed episode throws RunError.
int run_simulate(std::vector<std::string> args, SimulateCapture& capture);
int run_tune(std::vector<std::string> args, const std::atomic<bool>* stop);
int run_tune(std::vector<std::string> args, const TuneHooks& hooks);
int run_plugins(std::vector<std::string> args);
// tuner campaign FILE.json: every run of a grid, in this process or over MPI ranks.
int run_campaign(std::vector<std::string> args, const std::atomic<bool>* stop);
// The listing `tuner plugins --json` prints, into `listing` instead.
int run_plugins(std::vector<std::string> args, nlohmann::json& listing);

}  // namespace tuner::app
