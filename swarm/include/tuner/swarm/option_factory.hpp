#pragma once
// The factory of an optimizer whose options are a table struct (tuner/option_table.hpp) and that
// is made from (setup, options): every bundled optimizer's factory is one of these, with its
// defaults and its evaluations per iteration as data.
//
//     class XxxFactory : public swarm::OptionFactory<XxxOptions, Xxx> {
//      public:
//       XxxFactory() : OptionFactory({.name = "xxx", .population = 30, .iterations = 20}) {}
//     };
#include <cstddef>
#include <memory>

#include "tuner/optimizer.hpp"
#include "tuner/swarm/options.hpp"

namespace tuner::swarm {

struct OptimizerDefaults {
  const char* name;                        // the plugin's name, which its messages start with
  std::size_t population;                  // the default population
  std::size_t iterations;                  // the default T
  std::size_t evaluations_per_member = 1;  // per iteration and population member (cuckoo: 2)
};

template <class Options, class Algorithm>
class OptionFactory : public OptimizerFactory {
 public:
  explicit OptionFactory(const OptimizerDefaults& defaults) : defaults_(defaults) {}

  ParameterList parameters() const override { return Options::table().parameters(); }
  std::size_t default_population() const override { return defaults_.population; }
  std::size_t default_iterations() const override { return defaults_.iterations; }
  std::size_t initial_evaluations(std::size_t population) const override { return population; }
  std::size_t evaluations_per_iteration(std::size_t population) const override {
    return defaults_.evaluations_per_member * population;
  }
  // check_setup, then the options built and checked from their table.
  std::unique_ptr<Optimizer> create(const OptimizerSetup& setup) const override {
    check_setup(setup, defaults_.name);
    return std::make_unique<Algorithm>(setup, build_options<Options>(setup, defaults_.name));
  }

 private:
  OptimizerDefaults defaults_;
};

}  // namespace tuner::swarm
