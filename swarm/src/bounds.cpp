#include <algorithm>
#include <cmath>
#include <string>

#include "tuner/error.hpp"
#include "tuner/format.hpp"
#include "tuner/swarm/bounds.hpp"

namespace tuner::swarm {

void check_box(const Box& box, std::string_view optimizer) {
  const std::string where(optimizer);
  if (box.lower.size() != box.upper.size())
    throw UsageError(where + ": the box has " + std::to_string(box.lower.size()) + " lower and " +
                     std::to_string(box.upper.size()) + " upper bounds");
  if (box.dim() == 0) throw UsageError(where + ": the box has no dimension to search");
  for (std::size_t j = 0; j < box.dim(); ++j) {
    if (!std::isfinite(box.lower[j]) || !std::isfinite(box.upper[j]) || box.lower[j] > box.upper[j])
      throw UsageError(where + ": bounds [" + format_number(box.lower[j]) + ", " +
                       format_number(box.upper[j]) + "] of dimension " + std::to_string(j) +
                       " are not a finite interval");
  }
}

double width(const Box& box, std::size_t dimension) {
  return box.upper[dimension] - box.lower[dimension];
}

void sample_uniform(const Box& box, Rng& rng, std::span<double> position) {
  for (std::size_t j = 0; j < position.size(); ++j)
    position[j] = rng.uniform(box.lower[j], box.upper[j]);
}

void initial_population(const Box& box, const Batch& initial, Rng& rng, Batch& population) {
  if (initial.size() > population.size() || (initial.size() > 0 && initial.dim() != box.dim()))
    throw RunError("the warm start holds " + std::to_string(initial.size()) + " candidates of " +
                   std::to_string(initial.dim()) + " values for a population of " +
                   std::to_string(population.size()) + " in " + std::to_string(box.dim()) +
                   " dimensions");
  for (std::size_t i = 0; i < population.size(); ++i) {
    if (i < initial.size())
      std::copy_n(initial.row(i).begin(), box.dim(), population.row(i).begin());
    else
      sample_uniform(box, rng, population.row(i));
  }
}

bool clamp_to_box(const Box& box, std::span<double> position) {
  bool clamped = false;
  for (std::size_t j = 0; j < position.size(); ++j) {
    const double inside = std::clamp(position[j], box.lower[j], box.upper[j]);
    if (inside != position[j]) clamped = true;
    position[j] = inside;
  }
  return clamped;
}

void clamp_to_box(const Box& box, std::span<double> position, std::span<double> velocity) {
  for (std::size_t j = 0; j < position.size(); ++j) {
    const double inside = std::clamp(position[j], box.lower[j], box.upper[j]);
    if (inside != position[j]) {
      position[j] = inside;
      velocity[j] = 0.0;
    }
  }
}

}  // namespace tuner::swarm
