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
#include "tuner/swarm/random.hpp"

namespace tuner::optimizers {

class RandomSearch : public Optimizer {
 public:
  // setup must have passed swarm::check_setup().
  explicit RandomSearch(const OptimizerSetup& setup);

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

class RandomSearchFactory : public OptimizerFactory {
 public:
  ParameterList parameters() const override { return {}; }
  std::size_t default_population() const override { return 25; }
  std::size_t default_iterations() const override { return 40; }
  std::size_t initial_evaluations(std::size_t population) const override { return population; }
  std::size_t evaluations_per_iteration(std::size_t population) const override {
    return population;
  }
  std::unique_ptr<Optimizer> create(const OptimizerSetup& setup) const override;
};

}  // namespace tuner::optimizers
