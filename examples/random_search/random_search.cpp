// An out-of-tree optimizer: local random search with a shrinking step.
//
// The initial population is the warm start (OptimizerSetup::initial: the engine's starting
// candidates, which must come first), then uniform in the box. Every iteration then draws `population`
// candidates around the best point so far, best + sigma * width * N(0, 1) per component (clamped
// into the box), and multiplies sigma by `shrink` after an iteration that found nothing better.
// One ask/tell round per iteration; all random draws come from the seed, on the engine's thread,
// so a run depends on its setup only.
#include <cmath>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "tuner/error.hpp"
#include "tuner/optimizer.hpp"
#include "tuner/parameter.hpp"
#include "tuner/plugin.hpp"
#include "tuner/swarm/bounds.hpp"
#include "tuner/swarm/random.hpp"

namespace {

class RandomSearch final : public tuner::Optimizer {
 public:
  RandomSearch(const tuner::OptimizerSetup& setup, double sigma, double shrink)
      : setup_(setup),
        sigma_(sigma),
        shrink_(shrink),
        rng_(setup.seed),
        batch_(setup.population, setup.box.dim()) {}

  const tuner::Batch& ask() override {
    if (!told_once_) {
      tuner::swarm::initial_population(setup_.box, setup_.initial, rng_, batch_);
      return batch_;
    }
    for (std::size_t i = 0; i < batch_.size(); ++i) {
      std::span<double> c = batch_.row(i);
      for (std::size_t d = 0; d < c.size(); ++d)
        c[d] = best_[d] + sigma_ * tuner::swarm::width(setup_.box, d) * rng_.normal();
      tuner::swarm::clamp_to_box(setup_.box, c);
    }
    return batch_;
  }

  void tell(std::span<const double> costs) override {
    bool improved = false;
    for (std::size_t i = 0; i < costs.size(); ++i)
      if (costs[i] < best_cost_) {
        best_cost_ = costs[i];
        best_.assign(batch_.row(i).begin(), batch_.row(i).end());
        improved = true;
      }
    if (told_once_) {
      ++iteration_;
      if (!improved) sigma_ *= shrink_;
    }
    told_once_ = true;
  }

  std::size_t iteration() const override { return iteration_; }
  std::size_t total_iterations() const override { return setup_.iterations; }

 private:
  tuner::OptimizerSetup setup_;
  double sigma_, shrink_;
  tuner::swarm::Rng rng_;
  tuner::Batch batch_;
  std::vector<double> best_;
  double best_cost_ = std::numeric_limits<double>::infinity();
  bool told_once_ = false;  // the initial population has been evaluated
  std::size_t iteration_ = 0;
};

class RandomSearchFactory final : public tuner::OptimizerFactory {
 public:
  // For an optimizer, [lower, upper] is the range of values an option accepts.
  tuner::ParameterList parameters() const override {
    return {{"sigma", 0.1, 1e-6, 1.0, "", "initial step, as a fraction of the box width"},
            {"shrink", 0.7, 0.0, 1.0, "", "factor on the step after an iteration with no gain"}};
  }
  std::size_t default_population() const override { return 20; }
  std::size_t default_iterations() const override { return 20; }
  std::size_t initial_evaluations(std::size_t population) const override { return population; }
  std::size_t evaluations_per_iteration(std::size_t population) const override {
    return population;
  }

  std::unique_ptr<tuner::Optimizer> create(const tuner::OptimizerSetup& setup) const override {
    tuner::swarm::check_box(setup.box, "random-search");
    if (setup.population == 0) throw tuner::UsageError("random-search: population must be >= 1");
    tuner::check_values(parameters(), setup.options, "random-search options");
    tuner::check_in_range(parameters(), setup.options, "random-search options");
    return std::make_unique<RandomSearch>(setup, setup.options[0], setup.options[1]);
  }
};

}  // namespace

TUNER_PLUGIN(tuner::PluginKind::optimizer, "random-search", "1.0.0",
             "local random search: Gaussian steps around the best point, shrinking on failure",
             RandomSearchFactory)
