#pragma once
// MPSO, the paper's modified particle swarm (Karam & Mjeed 2018, Eqs. 40-45).
//
// Standard velocity and position updates with three schedules of sp = t / T instead of constants
// and random numbers: w(t) = (w_max - w_min) exp(-sp^2) + w_min, c1 = c2 = 2 - exp(-sp^2) and
// r1 = r2 = exp(-sp^2). r1 and r2 being the same number for every particle and component, the
// velocity update has no randomness left: after the random initial swarm the run is
// deterministic (see docs/optimizers.md).
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "tuner/optimizer.hpp"
#include "tuner/option_table.hpp"
#include "tuner/swarm/option_factory.hpp"
#include "tuner/swarm/particle_swarm.hpp"

namespace tuner::optimizers {

struct MpsoOptions {
  double w_max = 0.9;
  double w_min = 0.4;
  // Initial velocity components uniform in [-v_init, v_init] * box width (not in the paper).
  double v_init = 0.1;

  static const OptionTable<MpsoOptions>& table();  // names, ranges, texts
};

class Mpso : public swarm::ParticleSwarm {
 public:
  Mpso(const OptimizerSetup& setup, const MpsoOptions& options);
  swarm::VelocityRule velocity_rule(std::size_t t) const override;

 private:
  MpsoOptions options_;
};

class MpsoFactory : public swarm::OptionFactory<MpsoOptions, Mpso> {
 public:
  MpsoFactory() : OptionFactory({.name = "mpso", .population = 30, .iterations = 20}) {}
};

}  // namespace tuner::optimizers
