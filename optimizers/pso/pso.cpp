#include "pso.hpp"

#include "tuner/swarm/options.hpp"
#include "tuner/swarm/schedule.hpp"

namespace tuner::optimizers {

ParameterList PsoOptions::Parameters() {
  const PsoOptions d;
  return {
      {"variant", d.variant, 0.0, 1.0, "", "0 = inertia weight (Shi-Eberhart), 1 = constriction"},
      {"w_max", d.w_max, 0.0, 1.0, "", "inertia weight at the start (variant 0)"},
      {"w_min", d.w_min, 0.0, 1.0, "", "inertia weight at the end (variant 0)"},
      {"c1", d.c1, 0.0, 4.0, "", "cognitive acceleration (variant 0)"},
      {"c2", d.c2, 0.0, 4.0, "", "social acceleration (variant 0)"},
      {"v_max", d.v_max, 0.0, 1.0, "", "velocity limit as a fraction of the box width (0 = none)"},
      {"v_init", d.v_init, 0.0, 1.0, "",
       "initial velocity: uniform in +-v_init times the box width (0 = at rest)"},
  };
}

PsoOptions PsoOptions::FromValues(std::span<const double> values) {
  return {.variant = values[0],
          .w_max = values[1],
          .w_min = values[2],
          .c1 = values[3],
          .c2 = values[4],
          .v_max = values[5],
          .v_init = values[6]};
}

std::vector<double> PsoOptions::Values() const {
  return {variant, w_max, w_min, c1, c2, v_max, v_init};
}

bool PsoOptions::IsValid(std::string* error) const {
  const ParameterList specs = Parameters();
  const std::vector<double> values = Values();
  if (!swarm::values_in_range(specs, values, error)) return false;
  if (!swarm::value_is_integer(specs, values, 0, error)) return false;
  if (w_min > w_max) {
    if (error) *error = "w_min must not exceed w_max";
    return false;
  }
  return true;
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

std::unique_ptr<Optimizer> PsoFactory::create(const OptimizerSetup& setup) const {
  swarm::check_setup(setup, "pso");
  return std::make_unique<Pso>(setup, swarm::build_options<PsoOptions>(setup, "pso"));
}

}  // namespace tuner::optimizers
