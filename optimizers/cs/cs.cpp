#include "cs.hpp"

#include "tuner/swarm/options.hpp"

namespace tuner::optimizers {

const OptionTable<CsOptions>& CsOptions::table() {
  static const OptionTable<CsOptions> t{
      {swarm::discovery_rate_option(&CsOptions::pa),
       {"alpha", &CsOptions::alpha, 0.0, 1e3, "",
        "Levy step scale, times the distance to the best nest"},
       {"beta", &CsOptions::beta, swarm::kMantegnaBetaMin, swarm::kMantegnaBetaMax, "",
        "Levy index of Mantegna's algorithm"}}};
  return t;
}

Cs::Cs(const OptimizerSetup& setup, const CsOptions& options)
    : CuckooNests(setup, options.pa), options_(options), levy_(options.beta) {}

void Cs::propose_nest(std::size_t, std::size_t, std::span<const double> nest,
                      std::span<const double> best, swarm::Rng& rng, std::span<double> candidate) {
  for (std::size_t j = 0; j < nest.size(); ++j) {
    const double step = levy_(rng);
    candidate[j] = nest[j] + options_.alpha * step * (nest[j] - best[j]) * rng.normal();
  }
}

}  // namespace tuner::optimizers
