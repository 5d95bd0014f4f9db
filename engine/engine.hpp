#pragma once
// The engine's entry points: a tune run and a simulated episode, each from a request store (the
// values given, with where each came from; request_values.hpp), never from command-line text.
// tune() is plan() (tune_plan.hpp), make_evaluator() and run() (tune_search.hpp), the report
// file and the summary; a caller that needs one step alone (a campaign's identity, Python's
// Evaluation) calls that step.
// Each returns the process exit status and throws UsageError (exit 2) or RunError (exit 3) for
// bad input and failures. The front ends (tools/tuner, python/, a campaign's runner) build the
// store and choose what is shown: every hook left unset shows nothing.
#include <atomic>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "problem_builder.hpp"
#include "request_values.hpp"
#include "tune_plan.hpp"
#include "tune_search.hpp"
#include "tuner/tuning.hpp"

namespace tuner::app {

struct TuneHooks {
  // Set: the summary a run ends with (stdout for the command line).
  std::ostream* out = nullptr;
  // Set: a request with several problems is refused with all of them, one per line (validate(),
  // tune_request.hpp); unset, with the first only, as the command's one-line errors are.
  bool every_problem = false;
  // Set: warnings and the line that says why a run ended badly (stderr for the command line).
  std::ostream* err = nullptr;
  // Set: makes the display of the search's progress.
  std::function<std::unique_ptr<TuneProgress>(const ProgressPlan& plan)> progress;
  // Set: rank 0 of the MPI job the front end started for `--evaluator mpi` (mpi_run.hpp).
  MpiRun* mpi = nullptr;
  // Set by another thread: the run ends after the batch in flight with status interrupted.
  const std::atomic<bool>* stop = nullptr;
  // Set: receives the report; the file is written only when --report is given, and nothing is
  // printed on stdout.
  nlohmann::json* report = nullptr;
  // On the thread that runs the tuning loop: after every evaluated batch, and after every
  // iteration with its history entry as the report holds it.
  std::function<void()> on_batch;
  std::function<void(const nlohmann::json& entry)> on_iteration;
  // Set: loads the run's configuration (a campaign's run) where a --config file would be read;
  // with --resume, over the checkpoint's, so that a different one is refused. The command line
  // still wins.
  std::function<void(RequestValues& request)> configure;
};

// One episode's outputs in memory: the summary JSON and the CSV's columns, by name.
struct SimulateCapture {
  nlohmann::json summary;
  std::vector<std::pair<std::string, std::vector<double>>> trajectory;
};

// A tune run from the values given (over a --config file, a checkpoint's configuration or the
// hooks' configure, which they win over).
int tune(const RequestValues& given, const TuneHooks& hooks);
// Rank > 0 of an `--evaluator mpi` job: serves rank 0 with the plugins and threads of the
// request rank 0 sends with the problem (tune_worker.hpp), never its own command line; a
// failure to load them is sent to rank 0, which reports it.
int serve_tune_worker(MpiRun& mpi);

// One episode from the values given, its files written and its summary on `out`; with
// `capture`, the outputs go there instead (no file, nothing shown; a failed episode throws
// RunError). `err`: the line that says why a failed episode stopped.
int simulate(const RequestValues& given, SimulateCapture* capture, std::ostream* out,
             std::ostream* err);
// The same from the typed request (simulate_request.hpp), which the one above resolves first.
struct SimulateRequest;
int simulate(const SimulateRequest& request, SimulateCapture* capture, std::ostream* out,
             std::ostream* err);

}  // namespace tuner::app
