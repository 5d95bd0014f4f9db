#pragma once
// What a plant card (docs/fmu.md) says about a plant's shape beyond its model, shared by the FMU
// card and the linear-model file, and the ONE place it becomes a PlantShape.
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tuner/parameter.hpp"
#include "tuner/plant.hpp"

namespace tuner::fmu {

// A lower and/or upper bound on a state: leaving [lower, upper] ends an episode with `verb`.
struct TerminalWindow {
  std::string state;
  std::optional<double> lower, upper;
  std::string verb = "ended";
};

struct ShapeCard {
  std::optional<double> input_limit;  // |u| <= input_limit; none: not limited
  std::vector<TerminalWindow> terminal_windows;
  std::vector<std::pair<std::string, double>> operating_state;  // state name -> value (else 0)
  double operating_input = 0.0;
  std::optional<double> step;          // the model's step size (s), the run's default --dt
  std::optional<double> default_step;  // the generic step's size, in the tracked state's unit
};

// The JSON file at `path`, read up to 1 MiB; throws UsageError naming it if it cannot be read or
// is not JSON.
nlohmann::json read_json_file(const std::filesystem::path& path, const std::string& what);

// A finite number at j[key], or UsageError naming `where` and the key.
double finite_number(const nlohmann::json& j, const std::string& key, const std::string& where);

// The shared keys of a card or linear-model file (input_limit, terminal_windows,
// operating_point, step); throws UsageError naming `where` and the key for a bad value.
ShapeCard read_shape_card(const nlohmann::json& j, const std::string& where);

// Throws UsageError naming `where` and the key for a key of j not in `known`: a misspelt key
// would otherwise be silently ignored.
void refuse_unknown_keys(const nlohmann::json& j, const std::vector<std::string>& known,
                         const std::string& where);

// A PlantShape and the plant parameters it needs, from the model's states, input and tracked
// state and the card: the input limit and the windows' bounds become plant parameters
// (input_limit; terminal_limit for a first window symmetric about 0, the watched terminal
// condition; <state>_min and <state>_max for the others), the operating point and default step
// the shape's. Throws UsageError naming `where` for a window or operating state naming no state,
// or two windows bounding one state from one side.
struct MappedShape {
  PlantShape shape;
  ParameterList parameters;  // input_limit (0: none) and the windows' bounds, as the card sets them
};
MappedShape map_card_to_shape(std::vector<Quantity> states, Quantity input, std::size_t tracked,
                              const ShapeCard& card, const std::string& where);

}  // namespace tuner::fmu
