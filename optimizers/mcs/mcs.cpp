#include "mcs.hpp"

#include "tuner/swarm/options.hpp"
#include "tuner/swarm/schedule.hpp"

namespace tuner::optimizers {

const OptionTable<McsOptions>& McsOptions::table() {
  static const OptionTable<McsOptions> t{
      {{"st", &McsOptions::st, 0.0, 1e6, "", "step size of Eq. 49 (not scaled by the box)"},
       swarm::discovery_rate_option(&McsOptions::pa),
       swarm::inertia_start_option(&McsOptions::w_max),
       swarm::inertia_end_option(&McsOptions::w_min)},
      {{&McsOptions::w_min, &McsOptions::w_max}}};
  return t;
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

}  // namespace tuner::optimizers
