// A tune run's search (tune_search.hpp): the evaluator, the search with its checkpoint and
// observer, the best candidate again and the report.
#include "tune_search.hpp"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <thread>

#include "checkpoint.hpp"
#include "margin_constraints.hpp"
#include "mpi_run.hpp"
#include "tune_report.hpp"
#include "tune_worker.hpp"
#include "tuner/lanes.hpp"

namespace tuner::app {

namespace {

using nlohmann::json;

// Integration steps of one candidate that stays up in every scenario.
std::size_t full_candidate_steps(const std::vector<ScenarioCase>& cases) {
  std::size_t steps = 0;
  for (const ScenarioCase& c : cases) steps += c.scenario.steps();
  return steps;
}

// Test hook TUNER_TEST_HOLD_FILE=F: after each iteration (its checkpoint written), the run waits
// while the file F exists, so a test signals a run that is certainly live, however fast the
// machine (docs/reliability.md). Never set it outside a test.
void hold_while_test_file_exists() {
  const char* path = std::getenv("TUNER_TEST_HOLD_FILE");
  std::error_code ignored;
  while (path != nullptr && std::filesystem::exists(path, ignored))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

SearchRun run_search(TunePlan& tune_plan, Evaluator& evaluator, TuneObserver& observer) {
  const TuneRequest& s = tune_plan.request;
  const TuneProblem& p = tune_plan.problem;
  const SearchSetup& plan = tune_plan.search;
  const std::optional<Checkpoint>& checkpoint = tune_plan.checkpoint;
  Optimizer& optimizer = *tune_plan.optimizer;
  MpiRun* mpi = tune_plan.mpi;
  const json run = tune_plan.identity.checkpoint_view();
  BatchSpec space{s.optimizer_name, plan.setup.box, {}};
  for (std::size_t i : p.layout.free_indices()) space.names.push_back(p.controller_params[i].name);
  TuningBudget budget;
  budget.max_evaluations = s.max_evaluations.value_or(0);
  budget.target_cost = s.target_cost;
  budget.time_limit_s = s.time_limit;

  std::optional<CheckpointWriter> checkpoint_writer;
  if (checkpoint) {
    check_same_run(*checkpoint, run);
    replay(optimizer, *checkpoint);
  }
  if (!s.checkpoint_path.empty())
    checkpoint_writer.emplace(s.checkpoint_path, run, checkpoint ? &*checkpoint : nullptr);
  SearchRun out;
  // A resumed run's first batch was checked when it was first run.
  bool first_batch = !checkpoint && !plan.start_rows.empty();
  TuningCallbacks callbacks;
  callbacks.on_batch = [&](const Batch& b, std::span<const double> costs) {
    if (first_batch) {
      first_batch = false;
      out.start = check_first_batch(plan.start_rows, plan.setup.initial, b);
      const std::string warning = out.start.warning(s.optimizer_name, plan.start_rows.size());
      if (!warning.empty()) observer.warning(warning);
    }
    if (checkpoint_writer) checkpoint_writer->record(b, costs);
    observer.batch_evaluated();
  };
  const TuningResult* resumed_state =
      checkpoint && !checkpoint->state.history.empty() ? &checkpoint->state : nullptr;
  const std::unique_ptr<TuneProgress> progress = observer.progress(
      {s.quiet, plan.setup.iterations, plan.planned_evaluations, p.problem.evaluation.cases.size(),
       full_candidate_steps(p.problem.evaluation.cases)});
  callbacks.on_iteration = [&](const HistoryEntry& h, const TuningResult& state) {
    if (progress) progress->update(h, state.steps);
    if (checkpoint_writer) {
      checkpoint_writer->write(state);
      observer.checkpoint_written(s.checkpoint_path, state);
    }
    observer.iteration_ended(history_entry_json(h));
    hold_while_test_file_exists();
  };
  out.result =
      tuner::tune(optimizer, space, evaluator, budget, callbacks, observer.stop(), resumed_state);
  if (progress) progress->finish();
  out.threads = evaluator.threads();
  out.backend = evaluator.backend();
  out.evaluator = mpi ? mpi->report_json()
                      : json{{"backend", "tbb"}, {"ranks", 1}, {"threads_per_rank", {out.threads}}};
  out.lanes = evaluator.problem().lanes && lanes_available(evaluator.problem());
  return out;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

// The evaluator of the run, prepared with its problem: oneTBB here, or MPI over the job's ranks
// (which sends the description to the workers).
std::unique_ptr<Evaluator> make_evaluator(const TunePlan& plan, std::ostream* err) {
  const TuneRequest& s = plan.request;
  MpiRun* mpi = plan.mpi;
  std::unique_ptr<Evaluator> evaluator;
  if (mpi) {
    MpiOptions options = s.mpi;
    options.worker_request = worker_request_json(s, plan.values);
    if (options.worker_timeout_s <= 0.0)
      options.worker_timeout_s =
          default_worker_timeout(full_candidate_steps(plan.problem.problem.evaluation.cases) *
                                 plan.search.setup.population);
    evaluator = mpi->make_evaluator(s.threads, options);
  } else {
    evaluator = make_tbb_evaluator(s.threads);
  }
  evaluator = constrain_margins(std::move(evaluator), s.margin_constraints);
  if (s.threads > evaluator->threads() && err)
    *err << "tuner: warning: --threads " << s.threads << " is more than the "
         << evaluator->threads() << " cores this run may use; it uses " << evaluator->threads()
         << "\n";
  evaluator->prepare(*plan.registry, plan.search.description);
  return evaluator;
}

TuneOutcome run(TunePlan& plan, Evaluator& evaluator, TuneObserver& observer) {
  TuneOutcome outcome;
  outcome.warnings = plan.search.warnings;
  outcome.phases.setup_s = seconds_since(plan.started);
  outcome.search = run_search(plan, evaluator, observer);
  const std::string start_warning =
      outcome.search.start.warning(plan.request.optimizer_name, plan.search.start_rows.size());
  if (!start_warning.empty()) outcome.warnings.push_back(start_warning);
  if (plan.mpi)
    for (const std::string& w : plan.mpi->loss_warnings()) outcome.warnings.push_back(w);
  const auto best_start = std::chrono::steady_clock::now();
  outcome.best =
      simulate_best(plan.problem, evaluator, plan.request, outcome.search.result, outcome.warnings);
  outcome.phases.best_s = seconds_since(best_start);
  outcome.report = report_json(plan, outcome);
  return outcome;
}

}  // namespace tuner::app
