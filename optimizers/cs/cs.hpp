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
#include "tuner/option_table.hpp"
#include "tuner/swarm/cuckoo_nests.hpp"
#include "tuner/swarm/levy.hpp"
#include "tuner/swarm/option_factory.hpp"

namespace tuner::optimizers {

struct CsOptions {
  double pa = 0.25;
  double alpha = 0.01;
  double beta = 1.5;

  static const OptionTable<CsOptions>& table();  // names, ranges, texts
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

class CsFactory : public swarm::OptionFactory<CsOptions, Cs> {
 public:
  CsFactory()
      : OptionFactory(
            {.name = "cs", .population = 25, .iterations = 20, .evaluations_per_member = 2}) {}
};

}  // namespace tuner::optimizers
