#pragma once
// What the engine reads from an FMU's modelDescription.xml (FMI 2.0, section 2.2).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fmi2.hpp"

namespace tuner::fmu {

// One ScalarVariable of type Real (the engine drives and reads only Reals).
struct RealVariable {
  std::string name;
  fmi2::ValueReference reference = 0;
  std::string causality = "local";  // parameter, calculatedParameter, input, output, local, ...
  std::string variability = "continuous";  // constant, fixed, tunable, discrete, continuous
  std::string initial;                     // exact, approx, calculated or "" (not given)
  std::optional<double> start;
  std::optional<double> min, max;
  std::string unit;
  std::string description;
  std::optional<std::size_t> derivative_of;  // index (0-based) into `variables` of its state
};

struct ModelDescription {
  std::string model_name;
  std::string guid;
  std::string version;  // the model's version attribute, "" if none
  std::string description;
  // The modelIdentifier of each interface the FMU implements, if it does.
  std::optional<std::string> model_exchange, co_simulation;
  std::size_t event_indicators = 0;
  std::vector<RealVariable> variables;  // the Real ScalarVariables, in file order
  // ModelStructure/Derivatives, in order: indices into `variables` of the derivatives; the
  // continuous states are what they are derivatives of, in that order (section 2.2.8).
  std::vector<std::size_t> derivatives;
  std::vector<std::size_t> outputs;  // ModelStructure/Outputs, indices into `variables`

  // The Real variable called `name`, or nullptr.
  const RealVariable* find(const std::string& name) const;
};

// Reads `xml` (the unpacked modelDescription.xml of `fmu`). Throws UsageError naming `fmu` if the
// file is missing, is not XML, is not FMI 2.0 (fmiVersion), or is inconsistent (an index out of
// range, a derivative of a variable that is not a Real).
ModelDescription read_model_description(const std::filesystem::path& xml,
                                        const std::filesystem::path& fmu);

}  // namespace tuner::fmu
