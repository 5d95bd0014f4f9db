#include "random_search.hpp"

#include "tuner/swarm/bounds.hpp"
#include "tuner/swarm/options.hpp"

namespace tuner::optimizers {

const OptionTable<RandomSearchOptions>& RandomSearchOptions::table() {
  static const OptionTable<RandomSearchOptions> t{{}};
  return t;
}

RandomSearch::RandomSearch(const OptimizerSetup& setup, const RandomSearchOptions&)
    : box_(setup.box),
      initial_(setup.initial),
      total_iterations_(setup.iterations),
      rng_(setup.seed),
      batch_(setup.population, setup.box.dim()) {}

const Batch& RandomSearch::ask() {
  if (awaiting_costs_) return batch_;
  awaiting_costs_ = true;
  if (!first_told_) {
    swarm::initial_population(box_, initial_, rng_, batch_);
  } else {
    for (std::size_t i = 0; i < batch_.size(); ++i)
      swarm::sample_uniform(box_, rng_, batch_.row(i));
  }
  return batch_;
}

void RandomSearch::tell(std::span<const double>) {
  // The costs steer nothing: the engine keeps the best.
  awaiting_costs_ = false;
  if (first_told_) ++iteration_;
  first_told_ = true;
}

}  // namespace tuner::optimizers
