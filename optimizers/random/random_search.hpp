#pragma once
// Uniform random search: the baseline every comparison needs.
//
// The first batch is the warm start (OptimizerSetup::initial) followed by uniform draws
// (swarm::initial_population); every later batch is `population` candidates, each component
// uniform in [lower, upper), independent of every cost told. Iteration t is batch t (t = 1..T).
// It has no options.
#include <cstddef>
#include <memory>
#include <span>

#include "tuner/optimizer.hpp"
#include "tuner/option_table.hpp"
#include "tuner/swarm/option_factory.hpp"
#include "tuner/swarm/random.hpp"

namespace tuner::optimizers {

// None: the table is empty, so any option given is refused by count.
struct RandomSearchOptions {
  static const OptionTable<RandomSearchOptions>& table();
};

class RandomSearch : public Optimizer {
 public:
  // setup must have passed swarm::check_setup().
  RandomSearch(const OptimizerSetup& setup, const RandomSearchOptions& options);

  const Batch& ask() override;
  void tell(std::span<const double> costs) override;
  std::size_t iteration() const override { return iteration_; }
  std::size_t total_iterations() const override { return total_iterations_; }

 private:
  Box box_;
  Batch initial_;
  std::size_t total_iterations_;
  swarm::Rng rng_;
  Batch batch_;
  std::size_t iteration_ = 0;
  bool first_told_ = false;
  bool awaiting_costs_ = false;  // ask() was called and tell() has not yet been
};

class RandomSearchFactory : public swarm::OptionFactory<RandomSearchOptions, RandomSearch> {
 public:
  RandomSearchFactory() : OptionFactory({.name = "random", .population = 25, .iterations = 40}) {}
};

}  // namespace tuner::optimizers
