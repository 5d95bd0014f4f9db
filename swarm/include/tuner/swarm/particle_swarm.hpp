#pragma once
// The particle swarm loop shared by PSO and MPSO; they differ only in their velocity rule.
//
// Round 0 asks for the initial positions (uniform in the box); each later round t = 1..T moves
// every particle with the rule of iteration t and asks for the new positions:
//
//     v <- w v + c1 r1 (p - x) + c2 r2 (g - x),   |v_j| <= v_max_j (if set),   x <- x + v
//
// then bound handling (bounds.hpp). p is the particle's best, g the swarm's best as of the last
// tell (synchronous update: the whole batch moves with the same g). Personal and global bests
// change only on a strictly lower cost.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "tuner/optimizer.hpp"
#include "tuner/swarm/best.hpp"
#include "tuner/swarm/export.hpp"
#include "tuner/swarm/random.hpp"

namespace tuner::swarm {

struct VelocityRule {
  double inertia = 0.0;    // w
  double cognitive = 0.0;  // c1
  double social = 0.0;     // c2
  // r1 = r2 = this value when set (MPSO, Eq. 45); otherwise r1 and r2 are drawn uniform in [0, 1)
  // for every particle and component, r1 first.
  std::optional<double> attraction;
};

struct ParticleSwarmSettings {
  // Initial velocity components uniform in [-f, f] * box width; 0 starts at rest.
  double initial_velocity_fraction = 0.0;
  // |v_j| <= f * box width; 0 means no limit.
  double velocity_limit_fraction = 0.0;
};

class TUNER_SWARM_EXPORT ParticleSwarm : public Optimizer {
 public:
  // setup must have passed check_setup().
  ParticleSwarm(const OptimizerSetup& setup, const ParticleSwarmSettings& settings);

  const Batch& ask() override;
  void tell(std::span<const double> costs) override;
  std::size_t iteration() const override { return iteration_; }
  std::size_t total_iterations() const override { return total_iterations_; }

  std::span<const double> velocity(std::size_t particle) const;

  // The rule of iteration t (1..T).
  virtual VelocityRule velocity_rule(std::size_t t) const = 0;

 private:
  void move_particles(const VelocityRule& rule);

  Box box_;
  std::size_t total_iterations_;
  ParticleSwarmSettings settings_;
  Rng rng_;
  Batch positions_;
  std::vector<double> velocities_;  // particle-major, like positions_
  Batch personal_best_;
  std::vector<double> personal_best_cost_;
  BestSoFar global_best_;
  std::size_t iteration_ = 0;
  bool initial_told_ = false;
  bool awaiting_costs_ = false;  // ask() was called and tell() has not yet been
};

}  // namespace tuner::swarm
