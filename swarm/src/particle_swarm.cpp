#include <algorithm>

#include "tuner/swarm/bounds.hpp"
#include "tuner/swarm/particle_swarm.hpp"

namespace tuner::swarm {

ParticleSwarm::ParticleSwarm(const OptimizerSetup& setup, const ParticleSwarmSettings& settings)
    : box_(setup.box),
      total_iterations_(setup.iterations),
      settings_(settings),
      rng_(setup.seed),
      positions_(setup.population, setup.box.dim()),
      velocities_(setup.population * setup.box.dim(), 0.0),
      personal_best_(setup.population, setup.box.dim()),
      personal_best_cost_(setup.population, 0.0) {
  const std::size_t dim = box_.dim();
  initial_population(box_, setup.initial, rng_, positions_);
  if (settings_.initial_velocity_fraction > 0.0) {
    for (std::size_t i = 0; i < positions_.size(); ++i)
      for (std::size_t j = 0; j < dim; ++j) {
        const double reach = settings_.initial_velocity_fraction * width(box_, j);
        velocities_[i * dim + j] = rng_.uniform(-reach, reach);
      }
  }
}

std::span<const double> ParticleSwarm::velocity(std::size_t particle) const {
  return {velocities_.data() + particle * box_.dim(), box_.dim()};
}

const Batch& ParticleSwarm::ask() {
  // A repeated ask() without a tell() asks for the same batch again.
  if (awaiting_costs_ || !initial_told_) {
    awaiting_costs_ = true;
    return positions_;
  }
  move_particles(velocity_rule(iteration_ + 1));
  awaiting_costs_ = true;
  return positions_;
}

void ParticleSwarm::move_particles(const VelocityRule& rule) {
  const std::size_t dim = box_.dim();
  const std::vector<double>& g = global_best_.position();
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    std::span<double> x = positions_.row(i);
    std::span<const double> p = personal_best_.row(i);
    std::span<double> v{velocities_.data() + i * dim, dim};
    for (std::size_t j = 0; j < dim; ++j) {
      const double r1 = rule.attraction ? *rule.attraction : rng_.uniform01();
      const double r2 = rule.attraction ? *rule.attraction : rng_.uniform01();
      double vj = rule.inertia * v[j] + rule.cognitive * r1 * (p[j] - x[j]) +
                  rule.social * r2 * (g[j] - x[j]);
      if (settings_.velocity_limit_fraction > 0.0) {
        const double limit = settings_.velocity_limit_fraction * width(box_, j);
        vj = std::clamp(vj, -limit, limit);
      }
      v[j] = vj;
      x[j] += vj;  // Eq. 41 with the new velocity, as the standard algorithm does
    }
    clamp_to_box(box_, x, v);
  }
}

void ParticleSwarm::tell(std::span<const double> costs) {
  if (!awaiting_costs_) return;  // a tell() without an ask() has nothing to score
  awaiting_costs_ = false;
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    const double cost =
        i < costs.size() ? comparable_cost(costs[i]) : std::numeric_limits<double>::infinity();
    if (!initial_told_ || cost < personal_best_cost_[i]) {
      std::ranges::copy(positions_.row(i), personal_best_.row(i).begin());
      personal_best_cost_[i] = cost;
    }
    global_best_.offer(positions_.row(i), cost);
  }
  if (initial_told_)
    ++iteration_;
  else
    initial_told_ = true;
}

}  // namespace tuner::swarm
