#pragma once
// MCS, the paper's modified cuckoo search (Karam & Mjeed 2018, Eqs. 46-49).
//
// The Levy flight of standard cuckoo search is replaced by Eq. 49,
//     new nest_i = w(t) nest_i + st * U(0, 1) / T      (U per component),
// with w(t) = (w_max - w_min) exp(-sp^2) + w_min as in MPSO; then greedy replacement and the
// discovery step of standard CS (swarm/cuckoo_nests.hpp). Eq. 49 shrinks a nest toward the
// origin by the factor w and adds a tiny positive step; it does not depend on the box's scale
// (see docs/optimizers.md).
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "tuner/optimizer.hpp"
#include "tuner/option_table.hpp"
#include "tuner/swarm/cuckoo_nests.hpp"
#include "tuner/swarm/option_factory.hpp"

namespace tuner::optimizers {

struct McsOptions {
  double st = 0.01;
  double pa = 0.25;
  double w_max = 0.9;
  double w_min = 0.4;

  static const OptionTable<McsOptions>& table();  // names, ranges, texts
};

class Mcs : public swarm::CuckooNests {
 public:
  Mcs(const OptimizerSetup& setup, const McsOptions& options);

 protected:
  void propose_nest(std::size_t i, std::size_t t, std::span<const double> nest,
                    std::span<const double> best, swarm::Rng& rng,
                    std::span<double> candidate) override;

 private:
  McsOptions options_;
};

class McsFactory : public swarm::OptionFactory<McsOptions, Mcs> {
 public:
  McsFactory()
      : OptionFactory(
            {.name = "mcs", .population = 25, .iterations = 20, .evaluations_per_member = 2}) {}
};

}  // namespace tuner::optimizers
