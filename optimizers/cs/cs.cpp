#include "cs.hpp"

#include "tuner/swarm/options.hpp"

namespace tuner::optimizers {

ParameterList CsOptions::Parameters() {
  const CsOptions d;
  return {
      {"pa", d.pa, 0.0, 1.0, "", "discovery rate: probability that a component moves"},
      {"alpha", d.alpha, 0.0, 1e3, "", "Levy step scale, times the distance to the best nest"},
      {"beta", d.beta, swarm::kMantegnaBetaMin, swarm::kMantegnaBetaMax, "",
       "Levy index of Mantegna's algorithm"},
  };
}

CsOptions CsOptions::FromValues(std::span<const double> values) {
  return {.pa = values[0], .alpha = values[1], .beta = values[2]};
}

std::vector<double> CsOptions::Values() const { return {pa, alpha, beta}; }

bool CsOptions::IsValid(std::string* error) const {
  return swarm::values_in_range(Parameters(), Values(), error);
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

std::unique_ptr<Optimizer> CsFactory::create(const OptimizerSetup& setup) const {
  swarm::check_setup(setup, "cs");
  return std::make_unique<Cs>(setup, swarm::build_options<CsOptions>(setup, "cs"));
}

}  // namespace tuner::optimizers
