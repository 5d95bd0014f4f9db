#include <cmath>

#include "tuner/swarm/best.hpp"

namespace tuner::swarm {

double comparable_cost(double cost) {
  return std::isnan(cost) ? std::numeric_limits<double>::infinity() : cost;
}

bool BestSoFar::offer(std::span<const double> position, double cost) {
  cost = comparable_cost(cost);
  if (!position_.empty() && !(cost < cost_)) return false;
  position_.assign(position.begin(), position.end());
  cost_ = cost;
  return true;
}

}  // namespace tuner::swarm
