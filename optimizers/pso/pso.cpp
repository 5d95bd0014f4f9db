#include "pso.hpp"

#include "tuner/swarm/options.hpp"
#include "tuner/swarm/schedule.hpp"

namespace tuner::optimizers {

const OptionTable<PsoOptions>& PsoOptions::table() {
  static const OptionTable<PsoOptions> t{
      {{"variant", &PsoOptions::variant, 0.0, 1.0, "",
        "0 = inertia weight (Shi-Eberhart), 1 = constriction", OptionKind::integer},
       {"w_max", &PsoOptions::w_max, 0.0, 1.0, "", "inertia weight at the start (variant 0)"},
       {"w_min", &PsoOptions::w_min, 0.0, 1.0, "", "inertia weight at the end (variant 0)"},
       {"c1", &PsoOptions::c1, 0.0, 4.0, "", "cognitive acceleration (variant 0)"},
       {"c2", &PsoOptions::c2, 0.0, 4.0, "", "social acceleration (variant 0)"},
       {"v_max", &PsoOptions::v_max, 0.0, 1.0, "",
        "velocity limit as a fraction of the box width (0 = none)"},
       swarm::initial_velocity_option(&PsoOptions::v_init)},
      {{&PsoOptions::w_min, &PsoOptions::w_max}}};
  return t;
}

Pso::Pso(const OptimizerSetup& setup, const PsoOptions& options)
    : ParticleSwarm(setup, {.initial_velocity_fraction = options.v_init,
                            .velocity_limit_fraction = options.v_max}),
      options_(options) {}

swarm::VelocityRule Pso::velocity_rule(std::size_t t) const {
  if (options_.constriction())
    return {.inertia = kConstrictionInertia,
            .cognitive = kConstrictionAcceleration,
            .social = kConstrictionAcceleration,
            .attraction = std::nullopt};
  // Linear from w_max at the first move to w_min at the last one.
  const double sp = total_iterations() > 1 ? swarm::progress(t - 1, total_iterations() - 1) : 0.0;
  return {.inertia = swarm::linear_inertia(options_.w_max, options_.w_min, sp),
          .cognitive = options_.c1,
          .social = options_.c2,
          .attraction = std::nullopt};
}

}  // namespace tuner::optimizers
