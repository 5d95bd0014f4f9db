#pragma once
// The box: checking it, sampling in it, and the one bound handling of every optimizer.
//
// Bound handling: a component that leaves the box is set to the bound it crossed (clamped), and
// the matching velocity component, for algorithms that have one, is set to zero so the particle
// does not keep pushing against the wall. Candidates are therefore always inside the box.
#include <span>
#include <string_view>

#include "tuner/optimizer.hpp"
#include "tuner/swarm/export.hpp"
#include "tuner/swarm/random.hpp"

namespace tuner::swarm {

// Throws UsageError naming `optimizer` unless the box has at least one dimension, lower and
// upper of the same size, finite bounds and lower <= upper everywhere.
TUNER_SWARM_EXPORT void check_box(const Box& box, std::string_view optimizer);

// upper - lower, per dimension.
TUNER_SWARM_EXPORT double width(const Box& box, std::size_t dimension);

// Every component uniform in [lower, upper).
TUNER_SWARM_EXPORT void sample_uniform(const Box& box, Rng& rng, std::span<double> position);

// The first population of a population-based optimizer: row i < initial.size() is initial's row
// i (the warm start of OptimizerSetup), every later row uniform in the box, drawn in row order.
// `population` keeps its size; initial must have at most as many rows, of the box's dimension.
TUNER_SWARM_EXPORT void initial_population(const Box& box, const Batch& initial, Rng& rng,
                                           Batch& population);

// Clamps `position` into the box. Returns true if any component was clamped.
TUNER_SWARM_EXPORT bool clamp_to_box(const Box& box, std::span<double> position);

// Clamps `position` into the box and zeroes each velocity component whose position hit a bound.
TUNER_SWARM_EXPORT void clamp_to_box(const Box& box, std::span<double> position,
                                     std::span<double> velocity);

}  // namespace tuner::swarm
