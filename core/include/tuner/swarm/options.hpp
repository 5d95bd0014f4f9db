#pragma once
// The Options pattern shared by the optimizers, and the checks of an OptimizerSetup.
//
// Each optimizer has a struct
//
//     struct XxxOptions {
//       ...fields with the paper's defaults...
//       static ParameterList Parameters();                      // names, defaults, ranges
//       static XxxOptions FromValues(std::span<const double>);  // in Parameters() order
//       std::vector<double> Values() const;                     // the inverse
//       bool IsValid(std::string* error) const;                 // one line naming the option
//     };
//
// and its factory's create() calls build_options<XxxOptions>(setup, "xxx").
#include <span>
#include <string>
#include <string_view>

#include "tuner/error.hpp"
#include "tuner/optimizer.hpp"
#include "tuner/parameter.hpp"

namespace tuner::swarm {

// True if each value lies in its spec's [lower, upper]; otherwise false and `error` set to
// "<name> = <value> is outside [<lower>, <upper>]".
bool values_in_range(const ParameterList& specs, std::span<const double> values,
                     std::string* error);

// True if `value` is one of the integers in [lower, upper] of spec `index`; otherwise false with
// "<name> = <value> must be an integer".
bool value_is_integer(const ParameterList& specs, std::span<const double> values, std::size_t index,
                      std::string* error);

// Throws UsageError naming `optimizer` unless population >= 2, iterations >= 1, the box is
// usable and the warm start (setup.initial) holds at most `population` rows of the box's
// dimension, each inside the box.
void check_setup(const OptimizerSetup& setup, std::string_view optimizer);

// The options of `setup` (its defaults when setup.options is empty), checked: throws UsageError
// "<optimizer>: <what is wrong>" naming the option.
template <class Options>
Options build_options(const OptimizerSetup& setup, std::string_view optimizer) {
  const ParameterList specs = Options::Parameters();
  const std::string where(optimizer);
  if (setup.options.empty()) return Options{};
  check_values(specs, setup.options, where);
  Options options = Options::FromValues(setup.options);
  std::string error;
  if (!options.IsValid(&error)) throw UsageError(where + ": " + error);
  return options;
}

}  // namespace tuner::swarm
