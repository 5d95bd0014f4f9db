#include <cmath>

#include "tuner/swarm/best.hpp"

namespace tuner::swarm {

double comparable_cost(double cost) {
  return std::isnan(cost) ? std::numeric_limits<double>::infinity() : cost;
}

std::size_t index_of_lowest(std::span<const double> costs) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < costs.size(); ++i)
    if (comparable_cost(costs[i]) < comparable_cost(costs[best])) best = i;
  return best;
}

bool BestSoFar::offer(std::span<const double> position, double cost) {
  cost = comparable_cost(cost);
  if (!position_.empty() && !(cost < cost_)) return false;
  position_.assign(position.begin(), position.end());
  cost_ = cost;
  return true;
}

}  // namespace tuner::swarm
