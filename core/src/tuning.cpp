#include "tuner/tuning.hpp"

#include <chrono>
#include <ctime>
#include <limits>

#include "tuner/error.hpp"

namespace tuner {

const char* to_string(TuningStatus status) {
  switch (status) {
    case TuningStatus::completed:
      return "completed";
    case TuningStatus::interrupted:
      return "interrupted";
    case TuningStatus::failed:
      return "failed";
  }
  return "unknown";
}

TuningResult tune(Optimizer& optimizer, const BatchSpec& space, Evaluator& evaluator,
                  const TuningBudget& budget, const TuningCallbacks& callbacks,
                  const std::atomic<bool>* stop, const TuningResult* resume) {
  const EvaluationProblem& problem = evaluator.problem();
  if (problem.cases.empty())
    throw UsageError("tune(): the problem has no scenario to evaluate candidates in");
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const std::clock_t cpu_start = std::clock();
  const double wall_before = resume ? resume->wall_s : 0.0;
  const double cpu_before = resume ? resume->cpu_s : 0.0;
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };

  TuningResult out;
  out.best_cost = std::numeric_limits<double>::infinity();
  std::size_t last_iteration = kNoIteration;
  std::size_t asks_in_iteration = 0;
  if (resume) {
    out = *resume;
    out.status = TuningStatus::completed;
    out.stop_reason.clear();
    if (!out.history.empty()) last_iteration = out.history.back().iteration;
    evaluator.set_lane_forecast(out.lane_forecast);
  }
  BatchResult batch_result;
  double iteration_sum = 0.0, iteration_best = std::numeric_limits<double>::infinity();
  std::size_t iteration_count = 0, iteration_fallen = 0;

  while (!optimizer.finished()) {
    if (budget.max_evaluations != 0 && out.evaluations >= budget.max_evaluations) {
      out.stop_reason = "evaluations";
      break;
    }
    check_progress(space, asks_in_iteration, last_iteration);
    const Batch& batch = optimizer.ask();
    ++asks_in_iteration;
    check_batch(batch, space, last_iteration == kNoIteration ? 0 : last_iteration + 1);
    if (budget.max_evaluations != 0 && out.evaluations + batch.size() > budget.max_evaluations) {
      if (out.evaluations == 0)
        throw UsageError("the evaluation budget of " + std::to_string(budget.max_evaluations) +
                         " is below the first batch of optimizer '" + space.optimizer + "' (" +
                         std::to_string(batch.size()) + " candidates)");
      out.stop_reason = "evaluations";  // whole batches only: short of the budget, never over
      break;
    }
    const auto evaluation_start = Clock::now();
    evaluator.evaluate_batch(batch, batch_result);
    out.evaluation_s += std::chrono::duration<double>(Clock::now() - evaluation_start).count();
    const std::size_t cases = problem.cases.size();
    // Serial bookkeeping in candidate order: the result does not depend on the thread count.
    for (std::size_t i = 0; i < batch.size(); ++i) {
      const double cost = batch_result.costs[i];
      if (cost < out.best_cost) {
        out.best_cost = cost;
        out.best_gains.assign(batch.row(i).begin(), batch.row(i).end());
      }
      iteration_sum += cost;
      iteration_best = std::min(iteration_best, cost);
      bool fell = false;
      for (std::size_t j = 0; j < cases; ++j) {
        const EpisodeResult& e = batch_result.episodes[i * cases + j];
        fell = fell || e.status == EpisodeStatus::fell || e.status == EpisodeStatus::non_finite;
        if (e.status == EpisodeStatus::failed) {
          ++out.failed_episodes;
          if (out.failures.size() < 10) out.failures.push_back(e.message);
        }
      }
      iteration_fallen += fell ? 1 : 0;
    }
    iteration_count += batch.size();
    out.evaluations += batch.size();
    out.episodes += batch.size() * cases;
    out.steps += batch_result.steps;
    out.lane_steps += batch_result.lane_steps;
    optimizer.tell(batch_result.costs);
    if (callbacks.on_batch) callbacks.on_batch(batch, batch_result.costs);

    if (const std::size_t now = optimizer.iteration(); now != last_iteration) {
      check_iteration_order(space, last_iteration, now);
      last_iteration = now;
      asks_in_iteration = 0;
      HistoryEntry h;
      h.iteration = last_iteration;
      h.evaluations = out.evaluations;
      h.best_cost = out.best_cost;
      h.iteration_best = iteration_best;
      h.mean_cost = iteration_sum / static_cast<double>(iteration_count);
      h.fallen = iteration_fallen;
      h.wall_s = wall_before + elapsed();
      out.history.push_back(h);
      out.wall_s = h.wall_s;
      out.cpu_s = cpu_before + static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
      iteration_sum = 0.0;
      iteration_best = std::numeric_limits<double>::infinity();
      iteration_count = iteration_fallen = 0;
      out.lane_forecast = evaluator.lane_forecast();
      if (callbacks.on_iteration) callbacks.on_iteration(h, out);
      if (budget.target_cost && out.best_cost <= *budget.target_cost) {
        out.stop_reason = "target_cost";
        break;
      }
      if (budget.time_limit_s > 0.0 && elapsed() >= budget.time_limit_s) {
        out.stop_reason = "time_limit";
        break;
      }
    }
    if (stop && stop->load()) {
      out.status = TuningStatus::interrupted;
      out.stop_reason = "signal";
      break;
    }
  }
  if (out.best_gains.empty())
    throw RunError("optimizer '" + space.optimizer +
                   "' finished before evaluating any candidate (iteration() " +
                   std::to_string(optimizer.iteration()) + " of total_iterations() " +
                   std::to_string(optimizer.total_iterations()) + ")");
  if (out.stop_reason.empty()) out.stop_reason = "iterations";
  if (out.status == TuningStatus::completed && out.episodes > 0 &&
      out.failed_episodes == out.episodes)
    out.status = TuningStatus::failed;
  out.wall_s = wall_before + elapsed();
  out.cpu_s = cpu_before + static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return out;
}

}  // namespace tuner
