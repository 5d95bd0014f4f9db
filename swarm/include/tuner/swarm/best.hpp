#pragma once
// Tracking the best candidate seen, and taming the costs an optimizer is told.
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "tuner/swarm/export.hpp"

namespace tuner::swarm {

// The cost an optimizer works with: a non-finite cost (never expected, but a NaN would poison
// every comparison) ranks worst.
TUNER_SWARM_EXPORT double comparable_cost(double cost);

class TUNER_SWARM_EXPORT BestSoFar {
 public:
  // Records (position, cost) if the cost is strictly lower than the best so far; returns whether
  // it did.
  bool offer(std::span<const double> position, double cost);
  bool empty() const { return position_.empty(); }
  double cost() const { return cost_; }
  const std::vector<double>& position() const { return position_; }

 private:
  std::vector<double> position_;
  double cost_ = std::numeric_limits<double>::infinity();
};

}  // namespace tuner::swarm
