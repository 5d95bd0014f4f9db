#pragma once
// A tune run's plan, the first of its two steps: the request resolved from the values given (over
// a config file, a report's configuration, a checkpoint's or a campaign's), the plugins loaded,
// the problem built and checked once, the optimizer's setup and the run's identity. The second
// step, run() (tune_search.hpp), searches the plan on an evaluator. tune() (engine.hpp) is the two,
// the report file and the summary; a campaign plans each run to compare it with what its output
// folder holds; Python's Evaluation plans to the problem only.
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "checkpoint.hpp"
#include "gain_layout.hpp"
#include "problem_builder.hpp"
#include "request_values.hpp"
#include "run_identity.hpp"
#include "tune_request.hpp"
#include "tuner/optimizer.hpp"
#include "warm_start.hpp"

namespace tuner::app {

class MpiRun;

// What plan() is told besides the values given.
struct PlanHooks {
  // Set: a request with several problems is refused with all of them, one per line (validate());
  // unset, with the first only, as the command's one-line errors are.
  bool every_problem = false;
  // Set: the caller keeps the report in memory (Python, a campaign's run): a file is written
  // only when --report is given.
  bool report_in_memory = false;
  // Set: loads the run's configuration (a campaign's run) where a --config file would be read;
  // with --resume, over the checkpoint's, so that a different one is refused. The values given
  // still win.
  std::function<void(RequestValues& request)> configure;
  // Set: rank 0 of the MPI job the front end started for `--evaluator mpi` (mpi_run.hpp).
  MpiRun* mpi = nullptr;
};

// The problem a plan searches: the plugins' problem, the gains searched and the scenarios.
struct TuneProblem {
  Problem problem;  // as searched: with --vary, every scenario on every set
  // The plant without --vary (the same as `problem` without it): the report's scenarios, plant
  // values, metrics and time responses are its, so `tuner simulate --from-report` repeats them.
  Problem nominal;
  std::vector<std::vector<Setting>> variations;  // the sets (plant_variations.hpp)
  std::shared_ptr<const OptimizerFactory> optimizer_factory;
  ParameterList controller_params;
  GainLayout layout;
  std::vector<Scenario> scenarios;
};

// The optimizer's setup (options, population, starting batch, iterations) and the evaluation
// counts.
struct SearchSetup {
  OptimizerSetup setup;
  ParameterList option_params;
  std::vector<StartRow> start_rows;  // the defaults (unless skipped) and the user's
  bool defaults_start = false;       // the defaults are the first of them
  std::vector<std::string> warnings;
  std::size_t planned_evaluations = 0;
  // The problem the search evaluates, with the start rows pinned: what the evaluator is prepared
  // with and the checkpoint records.
  ProblemDescription description;
};

// How deep plan() goes: to the problem (every controller parameter in it, whatever --bounds and
// --fix say; nothing of the search checked), or to a run.
enum class PlanDepth { problem, run };

struct TunePlan {
  std::chrono::steady_clock::time_point started;  // when planning began (the report's setup_s)
  RequestValues values{tune_options()};           // as loaded: the given over the files'
  std::optional<Checkpoint> checkpoint;           // the one --resume names
  TuneRequest request;
  std::shared_ptr<const PluginRegistry> registry;
  TuneProblem problem;
  SearchSetup search;                    // at PlanDepth::run
  std::unique_ptr<Optimizer> optimizer;  // at PlanDepth::run: made with search.setup
  RunIdentity identity;                  // at PlanDepth::run
  // The report file the run is to write: none with --report none, or in memory without
  // --report. Not checked here: a campaign plans runs before their output folder exists.
  std::optional<std::filesystem::path> report_file;
  MpiRun* mpi = nullptr;  // PlanHooks::mpi
};

// The values a run is planned from: `given` over a --config file or a report's configuration,
// a campaign's (PlanHooks::configure), or the configuration of the checkpoint a --resume names
// (read into `checkpoint`).
RequestValues load_request(const RequestValues& given, const PlanHooks& hooks,
                           std::optional<Checkpoint>& checkpoint);

// Plans a tune run; throws UsageError (exit 2) for a refused request and RunError (exit 3) for a
// plugin's failure, having written nothing.
TunePlan plan(const RequestValues& given, const PlanHooks& hooks, PlanDepth depth = PlanDepth::run);

}  // namespace tuner::app
