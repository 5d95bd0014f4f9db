#pragma once
// Test functions with known minima, and a driver that runs an optimizer on one of them.
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <numbers>
#include <span>
#include <vector>

#include "tuner/optimizer.hpp"

namespace tuner::optimizers::testing {

using Objective = std::function<double(std::span<const double>)>;

// Minimum 0 at the origin.
inline double sphere(std::span<const double> x) {
  double sum = 0.0;
  for (double xi : x) sum += xi * xi;
  return sum;
}

// Minimum 0 at c_i = 2 - 0.7 i: off the box centre and off the diagonal.
inline double shifted_sphere_centre(std::size_t i) { return 2.0 - 0.7 * static_cast<double>(i); }
inline double shifted_sphere(std::span<const double> x) {
  double sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    sum += (x[i] - shifted_sphere_centre(i)) * (x[i] - shifted_sphere_centre(i));
  return sum;
}

// Minimum 0 at (1, ..., 1), in a long curved valley.
inline double rosenbrock(std::span<const double> x) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i)
    sum += 100.0 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1.0 - x[i], 2);
  return sum;
}

// Minimum 0 at the origin, a local minimum near every integer point.
inline double rastrigin(std::span<const double> x) {
  double sum = 10.0 * static_cast<double>(x.size());
  for (double xi : x) sum += xi * xi - 10.0 * std::cos(2.0 * std::numbers::pi * xi);
  return sum;
}

inline Box cube(std::size_t dim, double low, double high) {
  return {std::vector<double>(dim, low), std::vector<double>(dim, high)};
}

struct RunResult {
  double best_cost = std::numeric_limits<double>::infinity();
  std::size_t evaluations = 0;
};

// Drives ask/tell to the end and tracks the best cost from the outside.
inline RunResult run_to_end(Optimizer& optimizer, const Objective& objective) {
  RunResult result;
  std::vector<double> costs;
  while (!optimizer.finished()) {
    const Batch& batch = optimizer.ask();
    costs.resize(batch.size());
    for (std::size_t i = 0; i < batch.size(); ++i) {
      costs[i] = objective(batch.row(i));
      result.best_cost = std::min(result.best_cost, costs[i]);
    }
    result.evaluations += batch.size();
    optimizer.tell(costs);
  }
  return result;
}

}  // namespace tuner::optimizers::testing
