#pragma once
// Plant uncertainty (--vary): sets of plant parameter values the search runs every scenario on,
// so that the gains it finds work for a plant that is not exactly the nominal model
// (docs/tuning.md, robust tuning against uncertain plants).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "problem_builder.hpp"
#include "request_values.hpp"
#include "tuner/parameter.hpp"

namespace tuner::app {

inline constexpr std::uint64_t kDefaultVarySamples = 8;

// One --vary NAME=LO:HI, with where it came from.
struct VaryRange {
  std::string name;
  double lower = 0.0, upper = 0.0;
  std::string where;
};

// --vary, --vary-samples, --vary-corners as given (ranges empty: the nominal plant only).
struct VaryOptions {
  std::vector<VaryRange> ranges;
  std::uint64_t samples = kDefaultVarySamples;
  bool corners = false;
  bool given() const { return !ranges.empty(); }
};

// Reads the three options; UsageError for a range that is not NAME=LO:HI with LO < HI, a name
// given twice, or a sample count below 1. The ranges come back sorted by name; the names are
// checked against the plant later (variation_sets).
VaryOptions vary_options(const RequestValues& request);

// The parameter sets: `samples` points of a Latin hypercube over the ranges, drawn from `seed`
// (the same seed, the same sets on any machine), then with `corners` every corner of the box.
// Each set is one Setting per range, in the order given. UsageError naming the range for a name
// the plant does not have or a bound outside the parameter's range.
std::vector<std::vector<Setting>> variation_sets(const VaryOptions& options, std::uint64_t seed,
                                                 const ParameterList& plant_parameters);

// The configuration keys of a report and a checkpoint: vary {"M": [0, 10]}, vary-samples,
// vary-corners (nothing when no range is given).
void add_vary_config(nlohmann::json& config, const VaryOptions& options);

// The report's `variations`: per set its index `set`, its `values` and the fields of
// set_results[k] (its `metrics` keyed by scenario as result.metrics, its `verification`).
nlohmann::json variations_json(const std::vector<std::vector<Setting>>& sets,
                               const std::vector<nlohmann::json>& set_results);

// The summary's line for `variations` (variations_json), without indent: "plant variations: 8
// sets of M: feasible on 8, verified on 7; worst ISE: step 0.91 (set 3)".
std::string variations_line(const nlohmann::json& variations);

}  // namespace tuner::app
