#pragma once
// Standard cuckoo search (Yang & Deb 2009), the baseline MCS is compared with.
//
// New nests by Levy flights (Mantegna's algorithm, index beta):
//     nest_j + alpha * u / |v|^(1/beta) * (nest_j - best_j) * N(0, 1),
// so the step scales with the nest's distance to the best one (the best nest does not fly);
// then greedy replacement and the discovery step (swarm/cuckoo_nests.hpp).
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "tuner/optimizer.hpp"
#include "tuner/swarm/cuckoo_nests.hpp"
#include "tuner/swarm/levy.hpp"

namespace tuner::optimizers {

struct CsOptions {
  double pa = 0.25;
  double alpha = 0.01;
  double beta = 1.5;

  static ParameterList Parameters();
  static CsOptions FromValues(std::span<const double> values);
  std::vector<double> Values() const;
  bool IsValid(std::string* error) const;
};

class Cs : public swarm::CuckooNests {
 public:
  Cs(const OptimizerSetup& setup, const CsOptions& options);

 protected:
  void propose_nest(std::size_t i, std::size_t t, std::span<const double> nest,
                    std::span<const double> best, swarm::Rng& rng,
                    std::span<double> candidate) override;

 private:
  CsOptions options_;
  swarm::MantegnaSampler levy_;
};

class CsFactory : public OptimizerFactory {
 public:
  ParameterList parameters() const override { return CsOptions::Parameters(); }
  std::size_t default_population() const override { return 25; }
  std::size_t default_iterations() const override { return 20; }
  std::size_t initial_evaluations(std::size_t population) const override { return population; }
  std::size_t evaluations_per_iteration(std::size_t population) const override {
    return 2 * population;
  }
  std::unique_ptr<Optimizer> create(const OptimizerSetup& setup) const override;
};

}  // namespace tuner::optimizers
