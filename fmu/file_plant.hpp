#pragma once
// Plants given as a file instead of a plugin name (--plant model.fmu, --plant model.json): the
// engine-side factories of fmu/, which the plugin registry asks for such a name.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "tuner/plant.hpp"

namespace tuner::fmu {

// Whether `name` is a plant file: it ends in .fmu (an FMI 2.0 FMU) or .json (a linear model).
bool is_plant_file(const std::string& name);

// The factory of the plant in that file; `card` is --plant-card (FMUs only). Throws UsageError
// naming the file for what is wrong with it.
std::shared_ptr<const PlantFactory> plant_file_factory(
    const std::string& name, const std::optional<std::filesystem::path>& card);

}  // namespace tuner::fmu
