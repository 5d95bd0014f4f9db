#pragma once
// The options of the optimizers, and the checks of an OptimizerSetup.
//
// Each optimizer has a struct of double members with the paper's defaults and one table that
// names them (tuner/option_table.hpp):
//
//     struct XxxOptions {
//       double a = 0.5;
//       static const OptionTable<XxxOptions>& table();  // names, ranges, units, texts, rules
//     };
//
// its factory's parameters() returns XxxOptions::table().parameters(), and its create() calls
// build_options<XxxOptions>(setup, "xxx").
#include <span>
#include <string>
#include <string_view>

#include "tuner/error.hpp"
#include "tuner/optimizer.hpp"
#include "tuner/option_table.hpp"
#include "tuner/swarm/export.hpp"

namespace tuner::swarm {

// Throws UsageError naming `optimizer` unless population >= 2, iterations >= 1, the box is
// usable and the warm start (setup.initial) holds at most `population` rows of the box's
// dimension, each inside the box.
TUNER_SWARM_EXPORT void check_setup(const OptimizerSetup& setup, std::string_view optimizer);

// The options of `setup` (its defaults when setup.options is empty), checked: throws UsageError
// "<optimizer>: <what is wrong>" naming the option.
template <class Options>
Options build_options(const OptimizerSetup& setup, std::string_view optimizer) {
  if (setup.options.empty()) return Options{};
  return Options::table().from_checked_values(setup.options, std::string(optimizer));
}

}  // namespace tuner::swarm
