#pragma once
// Scenario files: a JSON object per file, documented in docs/scenarios.md.
#include <filesystem>
#include <string>

#include "tuner/scenario.hpp"

namespace tuner::app {

// Reads and validates a scenario file; throws UsageError naming the file and the field.
Scenario load_scenario_file(const std::filesystem::path& path);

// Parses scenario JSON text; `where` names its source in errors.
Scenario parse_scenario(const std::string& text, const std::string& where,
                        const std::string& default_name);

// A built-in name, or a path ending in .json.
Scenario resolve_scenario(const std::string& name_or_file);

}  // namespace tuner::app
