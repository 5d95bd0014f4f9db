#include "mpso.hpp"

#include "tuner/swarm/options.hpp"
#include "tuner/swarm/schedule.hpp"

namespace tuner::optimizers {

ParameterList MpsoOptions::Parameters() {
  const MpsoOptions d;
  return {
      {"w_max", d.w_max, 0.0, 1.0, "", "inertia weight at the start (Eq. 43)"},
      {"w_min", d.w_min, 0.0, 1.0, "", "inertia weight approached at the end (Eq. 43)"},
      {"v_init", d.v_init, 0.0, 1.0, "",
       "initial velocity: uniform in +-v_init times the box width (0 = at rest)"},
  };
}

MpsoOptions MpsoOptions::FromValues(std::span<const double> values) {
  return {.w_max = values[0], .w_min = values[1], .v_init = values[2]};
}

std::vector<double> MpsoOptions::Values() const { return {w_max, w_min, v_init}; }

bool MpsoOptions::IsValid(std::string* error) const {
  if (!swarm::values_in_range(Parameters(), Values(), error)) return false;
  if (w_min > w_max) {
    if (error) *error = "w_min must not exceed w_max";
    return false;
  }
  return true;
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

std::unique_ptr<Optimizer> MpsoFactory::create(const OptimizerSetup& setup) const {
  swarm::check_setup(setup, "mpso");
  return std::make_unique<Mpso>(setup, swarm::build_options<MpsoOptions>(setup, "mpso"));
}

}  // namespace tuner::optimizers
