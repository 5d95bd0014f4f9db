#pragma once
// Standard particle swarm optimization, the baseline MPSO is compared with.
//
// variant 0: Shi & Eberhart's inertia weight, falling linearly from w_max to w_min over the run,
//            acceleration c1, c2 (2 and 2 by default).
// variant 1: Clerc & Kennedy's constriction, w = 0.7298, c1 = c2 = 1.49618 (w_max, w_min, c1, c2
//            are then not used).
// r1 and r2 are drawn uniform in [0, 1) per particle and component; velocities are limited to
// v_max times the box width (0 = no limit).
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "tuner/optimizer.hpp"
#include "tuner/option_table.hpp"
#include "tuner/swarm/option_factory.hpp"
#include "tuner/swarm/particle_swarm.hpp"

namespace tuner::optimizers {

inline constexpr double kConstrictionInertia = 0.7298;
inline constexpr double kConstrictionAcceleration = 1.49618;

struct PsoOptions {
  double variant = 0;  // 0 = inertia weight, 1 = constriction
  double w_max = 0.9;
  double w_min = 0.4;
  double c1 = 2.0;
  double c2 = 2.0;
  double v_max = 0.2;
  double v_init = 0.1;

  static const OptionTable<PsoOptions>& table();  // names, ranges, texts
  bool constriction() const { return variant == 1; }
};

class Pso : public swarm::ParticleSwarm {
 public:
  Pso(const OptimizerSetup& setup, const PsoOptions& options);
  swarm::VelocityRule velocity_rule(std::size_t t) const override;

 private:
  PsoOptions options_;
};

class PsoFactory : public swarm::OptionFactory<PsoOptions, Pso> {
 public:
  PsoFactory() : OptionFactory({.name = "pso", .population = 30, .iterations = 20}) {}
};

}  // namespace tuner::optimizers
