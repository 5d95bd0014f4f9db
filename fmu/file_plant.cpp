#include "file_plant.hpp"

#include "fmu_plant.hpp"
#include "linear_plant.hpp"
#include "tuner/error.hpp"

namespace tuner::fmu {

bool is_plant_file(const std::string& name) {
  return name.ends_with(".fmu") || name.ends_with(".json");
}

std::shared_ptr<const PlantFactory> plant_file_factory(
    const std::string& name, const std::optional<std::filesystem::path>& card) {
  if (name.ends_with(".fmu")) return fmu_plant_factory(name, card);
  if (card)
    throw UsageError("--plant-card '" + card->string() + "': a card completes an FMU, and '" +
                     name + "' is a linear model (its file holds the whole shape)");
  return linear_plant_factory(name);
}

}  // namespace tuner::fmu
