#pragma once
// What `tuner plugins --json` lists: every plugin the registry found, with its parameters (and a
// plant's shape, an optimizer's defaults), and the files it skipped.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "tuner/plant.hpp"
#include "tuner/registry.hpp"

namespace tuner::app {

// A plugin's parameters; an optimizer's defaults in *extra, a plant's shape in *shape.
ParameterList plugin_parameters(const LoadedPlugin& plugin, std::string* extra,
                                std::optional<PlantShape>* shape);

// {"plugins": [...], "warnings": [...]}.
nlohmann::json plugins_listing(const PluginRegistry& registry);

}  // namespace tuner::app
