#include "mpso.hpp"

#include "tuner/swarm/options.hpp"
#include "tuner/swarm/schedule.hpp"

namespace tuner::optimizers {

const OptionTable<MpsoOptions>& MpsoOptions::table() {
  static const OptionTable<MpsoOptions> t{{swarm::inertia_start_option(&MpsoOptions::w_max),
                                           swarm::inertia_end_option(&MpsoOptions::w_min),
                                           swarm::initial_velocity_option(&MpsoOptions::v_init)},
                                          {{&MpsoOptions::w_min, &MpsoOptions::w_max}}};
  return t;
}

Mpso::Mpso(const OptimizerSetup& setup, const MpsoOptions& options)
    : ParticleSwarm(setup,
                    {.initial_velocity_fraction = options.v_init, .velocity_limit_fraction = 0.0}),
      options_(options) {}

swarm::VelocityRule Mpso::velocity_rule(std::size_t t) const {
  const double sp = swarm::progress(t, total_iterations());                           // Eq. 42
  const double c = swarm::mpso_acceleration(sp);                                      // Eq. 44
  return {.inertia = swarm::exponential_inertia(options_.w_max, options_.w_min, sp),  // Eq. 43
          .cognitive = c,
          .social = c,
          .attraction = swarm::mpso_attraction(sp)};  // Eq. 45
}

}  // namespace tuner::optimizers
