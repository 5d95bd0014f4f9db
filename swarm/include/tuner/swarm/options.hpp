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

// Rows that several optimizers' tables share, each meaning written once.

// pa of the cuckoo searches (swarm/cuckoo_nests.hpp).
template <class Options>
OptionField<Options> discovery_rate_option(double Options::*pa) {
  return {"pa", pa, 0.0, 1.0, "", "discovery rate: probability that a component moves"};
}

// w_max and w_min of the paper's exponential inertia weight (Eq. 43, swarm/schedule.hpp); the
// table also orders them, OptionOrder{w_min, w_max}.
template <class Options>
OptionField<Options> inertia_start_option(double Options::*w_max) {
  return {"w_max", w_max, 0.0, 1.0, "", "inertia weight at the start (Eq. 43)"};
}
template <class Options>
OptionField<Options> inertia_end_option(double Options::*w_min) {
  return {"w_min", w_min, 0.0, 1.0, "", "inertia weight approached at the end (Eq. 43)"};
}

// v_init of the particle swarms (swarm/particle_swarm.hpp).
template <class Options>
OptionField<Options> initial_velocity_option(double Options::*v_init) {
  return {"v_init", v_init,
          0.0,      1.0,
          "",       "initial velocity: uniform in +-v_init times the box width (0 = at rest)"};
}

}  // namespace tuner::swarm
