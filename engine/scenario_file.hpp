#pragma once
// Scenario files: a JSON object per file, documented in docs/scenarios.md.
#include <filesystem>
#include <string>

#include "tuner/scenario.hpp"

namespace tuner::app {

// Reads and validates a scenario file for a plant of this shape (its initial state has the
// plant's size; states it leaves out start at the operating point); throws UsageError naming the
// file and the field (and, for the initial state, the plant when `plant` is given).
Scenario load_scenario_file(const std::filesystem::path& path, const PlantShape& shape,
                            const std::string& plant = "");

// Parses scenario JSON text; `where` names its source in errors, `plant` (when given) the plant
// whose state names the initial state must use.
Scenario parse_scenario(const std::string& text, const std::string& where,
                        const std::string& default_name, const PlantShape& shape,
                        const std::string& plant = "");

// "a, b, c": the plant's state names.
std::string state_names(const PlantShape& shape);

// A generic or plant-offered scenario name, or a path ending in .json.
Scenario resolve_scenario(const std::string& name_or_file, const PlantShape& shape,
                          const std::string& plant = "");

}  // namespace tuner::app
