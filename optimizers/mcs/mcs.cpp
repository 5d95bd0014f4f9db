#include "mcs.hpp"

#include "tuner/swarm/options.hpp"
#include "tuner/swarm/schedule.hpp"

namespace tuner::optimizers {

ParameterList McsOptions::Parameters() {
  const McsOptions d;
  return {
      {"st", d.st, 0.0, 1e6, "", "step size of Eq. 49 (not scaled by the box)"},
      {"pa", d.pa, 0.0, 1.0, "", "discovery rate: probability that a component moves"},
      {"w_max", d.w_max, 0.0, 1.0, "", "inertia weight at the start (Eq. 43)"},
      {"w_min", d.w_min, 0.0, 1.0, "", "inertia weight approached at the end (Eq. 43)"},
  };
}

McsOptions McsOptions::FromValues(std::span<const double> values) {
  return {.st = values[0], .pa = values[1], .w_max = values[2], .w_min = values[3]};
}

std::vector<double> McsOptions::Values() const { return {st, pa, w_max, w_min}; }

bool McsOptions::IsValid(std::string* error) const {
  if (!swarm::values_in_range(Parameters(), Values(), error)) return false;
  if (w_min > w_max) {
    if (error) *error = "w_min must not exceed w_max";
    return false;
  }
  return true;
}

Mcs::Mcs(const OptimizerSetup& setup, const McsOptions& options)
    : CuckooNests(setup, options.pa), options_(options) {}

void Mcs::propose_nest(std::size_t, std::size_t t, std::span<const double> nest,
                       std::span<const double>, swarm::Rng& rng, std::span<double> candidate) {
  const double total = static_cast<double>(total_iterations());
  const double w = swarm::exponential_inertia(options_.w_max, options_.w_min,
                                              swarm::progress(t, total_iterations()));
  for (std::size_t j = 0; j < nest.size(); ++j)
    candidate[j] = w * nest[j] + options_.st * rng.uniform01() / total;  // Eq. 49
}

std::unique_ptr<Optimizer> McsFactory::create(const OptimizerSetup& setup) const {
  swarm::check_setup(setup, "mcs");
  return std::make_unique<Mcs>(setup, swarm::build_options<McsOptions>(setup, "mcs"));
}

}  // namespace tuner::optimizers
