#pragma once
// The metric table: every metric an episode reports, written once. The cost and constraint
// names (objective.hpp), the evaluator's finiteness check, the report's metrics objects and the
// table of docs/report.md (checked against it by tests/core/metric_table_test.cpp) all read it.
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "tuner/export.hpp"
#include "tuner/metrics.hpp"
#include "tuner/plant.hpp"

namespace tuner {

struct MetricInfo {
  // The metric's name; for a metric of the watched state, the prefix the state's name follows
  // ("ise_": ise_theta for twsb).
  std::string_view name;
  bool of_watched_state = false;
  // In the units of the plant's quantities: [e] the tracked output (so the tracking error),
  // [w] the watched state, [u] the input ("[e]^2 s"; twsb: m^2 s).
  std::string_view unit;
  std::string_view description;  // one line, for any plant, plain text
  // Where it is in EpisodeMetrics: a value every episode has, or (settling_time, overshoot) one
  // only a step reference has.
  double EpisodeMetrics::*value = nullptr;
  std::optional<double> EpisodeMetrics::*step_value = nullptr;
  // What a cost or a constraint counts when a step value is missing: a step that never settles
  // settles at +inf for ranking (callers cap it), no step has no overshoot.
  double when_missing = 0.0;

  bool step_only() const { return step_value != nullptr; }
  std::optional<double> read(const EpisodeMetrics& m) const {
    return step_value ? m.*step_value : std::optional<double>(m.*value);
  }
};

// In the order of the report's metrics objects.
TUNER_CORE_EXPORT std::span<const MetricInfo> metric_table();

// The state whose ise_<name> and max_abs_<name> metrics an episode reports: the terminal
// state, or the tracked one for a plant without terminal condition; and its name.
TUNER_CORE_EXPORT const Quantity& watched_state(const PlantShape& shape);
TUNER_CORE_EXPORT const std::string& watched_state_name(const PlantShape& shape);

// The metric called `name`: a fixed metric's, else the watched-state metric whose prefix it
// starts with (ise_<anything>: names are checked against the plant once, check_metric_name of
// objective.hpp); nullptr for an unknown name. Allocates nothing.
TUNER_CORE_EXPORT const MetricInfo* find_metric(std::string_view name);

// The metric's name for a plant whose watched state is named `watched`: "ise_theta", "iae".
TUNER_CORE_EXPORT std::string metric_name(const MetricInfo& metric, std::string_view watched);

// The metric's unit for a plant ("m^2 s" for ise on twsb); "" when dimensionless.
TUNER_CORE_EXPORT std::string metric_unit(const MetricInfo& metric, const PlantShape& shape);

// "m^2" for "m", "(m/s)^2" for "m/s", "" for "" (a dimensionless quantity).
TUNER_CORE_EXPORT std::string squared_unit(const std::string& unit);

// Throws UsageError "<where>: ..." if a watched-state metric's name for this plant is a fixed
// metric's name (a watched state named u gives max_abs_u, the input's peak).
TUNER_CORE_EXPORT void check_metric_names(const PlantShape& shape, const std::string& where);

}  // namespace tuner
