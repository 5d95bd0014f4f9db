#pragma once
// The optimizer interface: batch ask/tell over a box.
//
// When the engine calls what: everything below runs on the one thread that runs the tuning loop
// (tuning.hpp), never concurrently; only the episodes of a batch run in parallel, between ask()
// and tell().
// - OptimizerFactory::parameters(), default_population(), default_iterations(),
//   initial_evaluations(), evaluations_per_iteration(): when `tuner` starts, to fill
//   OptimizerSetup, turn --max-evaluations into iterations and plan the progress line; also by
//   `tuner plugins`. Options given with --opt are already checked against [lower, upper].
// - create(): once per run, with the setup.
// - The loop: while !finished(): ask() for a batch, evaluate every candidate, tell() the costs
//   in the same order. An iteration may take several ask/tell rounds (cuckoo search spends two
//   per nest), so iteration() tells the engine when one has completed; it is read after every
//   tell(), and a change of value closes an iteration (a history entry, the target-cost and
//   time-limit checks). The run also stops when the evaluation budget is spent, possibly in the
//   middle of an iteration: the optimizer is then destroyed without a last tell().
// Determinism: all random draws happen inside the optimizer, on the engine's thread, from the
// seed in OptimizerSetup, never from a thread id or the clock: a run is a pure function of its
// setup (the report is the same at any --threads).
// What may throw, and what happens: anything thrown from any of these functions (the factory's
// and the optimizer's) ends the command with one line naming the optimizer (kind, name, file),
// the function and the message, exit 2 for a UsageError and 3 for anything else (a RunError, any
// other std::exception, a type that is no std::exception); no report is written.
// - create(): UsageError for a setup or options it refuses, by convention ("mpso: w_min must not
//   exceed w_max"), RunError otherwise; returning nullptr is a run-time error.
// - ask(), tell(), iteration(), total_iterations() should not throw; if they do, as above.
// What the engine checks (batch_check.hpp) before anything is simulated, each a RunError naming
// the optimizer, the iteration and the first bad row and column: a batch that is empty, has rows
// other than box.dim() wide, or holds a value that is not finite or outside the box; an
// iteration() that goes back, or does not change within kMaxAsksPerIteration (1000) asks; a run
// that finishes before its first tell. Lower costs are better; falls and failures cost more than
// kFallCostBase (objective.hpp), so an optimizer needs no special case for them.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "tuner/export.hpp"
#include "tuner/plugin_base.hpp"

namespace tuner {

struct Box {
  std::vector<double> lower;
  std::vector<double> upper;
  std::size_t dim() const { return lower.size(); }
};

// Candidates as rows of a row-major matrix.
class Batch {
 public:
  Batch() = default;
  Batch(std::size_t count, std::size_t dim) : dim_(dim), values_(count * dim) {}
  std::size_t size() const { return dim_ == 0 ? 0 : values_.size() / dim_; }
  std::size_t dim() const { return dim_; }
  void resize(std::size_t count, std::size_t dim) {
    dim_ = dim;
    values_.resize(count * dim);
  }
  std::span<double> row(std::size_t i) { return {values_.data() + i * dim_, dim_}; }
  std::span<const double> row(std::size_t i) const { return {values_.data() + i * dim_, dim_}; }

 private:
  std::size_t dim_ = 0;
  std::vector<double> values_;
};

struct OptimizerSetup {
  // The search box. Log-scale parameters (parameter.hpp) appear here as log10 of their value:
  // an optimizer never needs to know which dimensions they are.
  Box box;
  std::size_t population = 0;  // candidates per batch (particles, nests)
  std::size_t iterations = 0;  // T of the schedules: iteration t runs 1..T
  std::uint64_t seed = 0;
  std::vector<double> options;  // the factory's parameters(), in order
  // Warm start: candidates the optimizer must put, in this order, as the first rows of its first
  // batch (the controller's default gains, --initial, --initial-from), in the same coordinates as
  // the box. The engine has checked every row: it has the box's dimension and lies inside it,
  // and there are at most `population` rows (none with --no-warm-start and no --initial). The
  // rest of the first batch is the optimizer's own choice. swarm::initial_population
  // (swarm/bounds.hpp) does this for a population drawn uniformly. An optimizer whose first batch
  // is smaller than the population (a single point, a model-based start) must still evaluate every
  // row here before anything else, so that a run's best is never worse than its starting
  // candidates.
  Batch initial;
};

class TUNER_CORE_EXPORT Optimizer {
 public:
  virtual ~Optimizer();
  // The candidates to evaluate next, inside the box. Called only while !finished().
  virtual const Batch& ask() = 0;
  // The costs of the candidates of the last ask(), in their order (lower is better).
  virtual void tell(std::span<const double> costs) = 0;
  // Iterations completed: 0 once the initial population has been told, T at the end. Before the
  // first tell any value below total_iterations() will do (the engine closes an iteration when
  // the value changes after a tell); it must never decrease afterwards.
  virtual std::size_t iteration() const = 0;
  // iteration() >= total_iterations().
  bool finished() const;
  // T: normally setup.iterations (an optimizer whose generations grow, as CMA-ES's IPOP
  // restarts do, may lower it so the budget still holds).
  virtual std::size_t total_iterations() const = 0;
};

class TUNER_CORE_EXPORT OptimizerFactory : public PluginFactory {
 public:
  // parameters(): the optimizer's options, with default values; lower/upper is the range it
  // accepts.
  virtual std::size_t default_population() const = 0;
  virtual std::size_t default_iterations() const = 0;
  // Evaluations spent by the initial population and by each iteration, for a population.
  virtual std::size_t initial_evaluations(std::size_t population) const = 0;
  virtual std::size_t evaluations_per_iteration(std::size_t population) const = 0;
  virtual std::unique_ptr<Optimizer> create(const OptimizerSetup& setup) const = 0;
};

}  // namespace tuner
