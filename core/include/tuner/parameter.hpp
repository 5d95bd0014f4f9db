#pragma once
// What a plugin says about each of its parameters.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tuner/export.hpp"

namespace tuner {

// How an optimizer searches a tuned parameter. A log parameter (its box must be positive) is
// searched as log10 of its value through one transform in core, so every optimizer, bundled or a
// user's, spends as much effort on [1, 10] as on [1000, 10000]; gains are still reported in
// natural units. For plant parameters and optimizer options the scale is informative only.
enum class ParameterScale { linear, log };

TUNER_CORE_EXPORT const char* to_string(ParameterScale scale);

struct ParameterSpec {
  std::string name;
  double default_value = 0.0;
  // For controllers: the default search box of the tuner (--bounds overrides it).
  // For plants and optimizer options: the range of values accepted (a value outside is refused).
  double lower = 0.0;
  double upper = 0.0;
  std::string unit;                               // "" for dimensionless
  std::string description;                        // one line
  ParameterScale scale = ParameterScale::linear;  // after description: {name, ..., description}
  // For controllers: the law does not depend on this gain (it cancels out, as ISMC's lambda
  // does from s = s0 + z), so a best value on its box edge is no sign of a box too small and the
  // tuner does not warn about it. Last, with a default: older initializers still compile.
  bool cancels_out = false;
};

using ParameterList = std::vector<ParameterSpec>;

// Index of the parameter called `name`, or nullopt.
TUNER_CORE_EXPORT std::optional<std::size_t> find_parameter(const ParameterList& params,
                                                            const std::string& name);

// "a, b, c": the names, for error messages that list what exists.
TUNER_CORE_EXPORT std::string parameter_names(const ParameterList& params);

// The default values, in declaration order.
TUNER_CORE_EXPORT std::vector<double> default_values(const ParameterList& params);

// Throws UsageError naming `where` if values.size() differs or a value is not finite.
TUNER_CORE_EXPORT void check_values(const ParameterList& params, std::span<const double> values,
                                    const std::string& where);

// Throws UsageError if a value lies outside [lower, upper] (used for plant parameters).
TUNER_CORE_EXPORT void check_in_range(const ParameterList& params, std::span<const double> values,
                                      const std::string& where);

}  // namespace tuner
