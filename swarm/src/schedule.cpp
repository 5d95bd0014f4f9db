#include <cmath>

#include "tuner/swarm/schedule.hpp"

namespace tuner::swarm {

double progress(std::size_t t, std::size_t total) {
  return static_cast<double>(t) / static_cast<double>(total);
}

double exp_decay(double sp) { return std::exp(-sp * sp); }

double exponential_inertia(double w_max, double w_min, double sp) {
  return (w_max - w_min) * exp_decay(sp) + w_min;
}

double linear_inertia(double w_max, double w_min, double sp) {
  return w_max - (w_max - w_min) * sp;
}

double mpso_acceleration(double sp) { return 2.0 - exp_decay(sp); }

double mpso_attraction(double sp) { return exp_decay(sp); }

}  // namespace tuner::swarm
