#pragma once
// An FMI 2.0 FMU as a plant (docs/fmu.md): Model Exchange, integrated by the engine's RK4 at the
// run's step, or Co-Simulation, one fmi2DoStep per control step. One FMU instance per episode
// (Plant::start_episode), so episodes never share one and threads never share one.
#include <filesystem>
#include <memory>
#include <optional>

#include "tuner/plant.hpp"

namespace tuner::fmu {

// The factory of the plant in `fmu`, its shape completed by the card at `card` (nullopt: the
// file `fmu` + ".json" if it exists; without one the single real input and the first output,
// said in one line on stderr). Throws UsageError naming the file for a bad FMU or card.
std::shared_ptr<const PlantFactory> fmu_plant_factory(
    const std::filesystem::path& fmu, const std::optional<std::filesystem::path>& card);

}  // namespace tuner::fmu
