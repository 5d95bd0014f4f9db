#pragma once
// A linear state-space model from a JSON file as a plant (docs/fmu.md, Linear models):
// ds/dt = A s + B u (continuous), or s[k+1] = A s[k] + B u[k] with a `dt` key (discrete), the
// form a system-identification tool gives. Its linearization is exact: A and B.
#include <filesystem>
#include <memory>

#include "tuner/plant.hpp"

namespace tuner::fmu {

// Throws UsageError naming the file and the key for a matrix of the wrong size or with a
// non-finite entry, a model with no input, an output that is not a state.
std::shared_ptr<const PlantFactory> linear_plant_factory(const std::filesystem::path& file);

}  // namespace tuner::fmu
