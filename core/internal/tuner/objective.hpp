#pragma once
// From episode results to one cost per candidate (docs/scenarios.md, the cost).
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tuner/constraint.hpp"
#include "tuner/episode.hpp"
#include "tuner/export.hpp"
#include "tuner/metric_table.hpp"

namespace tuner {

// Every fall ranks worse than every episode that stays up, and an earlier fall worse than a later
// one: a stay-up cost is capped below kFallCostBase, a fall costs kFallCostBase * (2 - t/T) + 1.
// A failed episode (an exception, a non-finite input) costs kFailedCost, worse than any fall.
inline constexpr double kFallCostBase = 1e9;
inline constexpr double kFailedCost = 1e10;

// cvar: the mean of the worst cvar_fraction of the costs (a conditional value at risk), between
// the mean (fraction 1) and the max (a fraction of one cost); with --vary the costs are every
// scenario on every plant set, so it weighs the bad plants without betting on the single worst.
enum class Aggregate { mean, max, cvar };

struct TUNER_CORE_EXPORT Objective {
  // Weighted sum of metrics; the default is the paper's cost, ISE alone.
  std::vector<std::pair<std::string, double>> weights{{"ise", 1.0}};
  Aggregate aggregate = Aggregate::mean;
  // Feasibility first when there are any: the cost bands of constraint.hpp.
  std::vector<Constraint> constraints;
  // With Aggregate::cvar: the share of the costs, the worst ceil(fraction * n), averaged.
  double cvar_fraction = 1.0;

  // The cost of one episode of a scenario of the given duration.
  double episode_cost(const EpisodeResult& result, double duration) const;
  // Several scenarios' costs into one.
  double combine(std::span<const double> scenario_costs) const;
};

// The metric names a weighted cost or a constraint may use, for a plant whose watched state is
// named `watched` (watched_state_name): the metric table's, in its order.
TUNER_CORE_EXPORT std::vector<std::string> cost_metric_names(const std::string& watched);

// Throws UsageError if `name` is none of cost_metric_names(watched), listing them. An empty
// `watched` (the plant not known yet) accepts ise_<any> and max_abs_<any>.
TUNER_CORE_EXPORT void check_metric_name(const std::string& name, const std::string& watched);

// The value of a named metric (ise_<w> and max_abs_<w> read the watched state's, whatever w:
// names are checked against the plant once, by check_metric_name); a missing one (a settling
// time that never came) is its MetricInfo::when_missing. Allocates nothing for a known
// name; throws UsageError for an unknown one.
TUNER_CORE_EXPORT double metric_value(const EpisodeMetrics& metrics, std::string_view name);

// Parses "ise", "iae", "itae" or a weighted sum "ise+0.1*control_effort"; `where` names the
// source for errors, `watched` the plant's watched state (watched_state_name).
TUNER_CORE_EXPORT std::vector<std::pair<std::string, double>> parse_cost(
    const std::string& text, const std::string& where, const std::string& watched);

TUNER_CORE_EXPORT Aggregate parse_aggregate(const std::string& text, const std::string& where);
// "mean", "max" or "cvar:FRACTION" (0 < FRACTION <= 1) into `objective`'s aggregate and fraction;
// UsageError naming `where` and the value.
TUNER_CORE_EXPORT void parse_aggregate_into(const std::string& text, const std::string& where,
                                            Objective& objective);
// The text parse_aggregate_into reads back: "mean", "max", "cvar:0.25".
TUNER_CORE_EXPORT std::string aggregate_text(const Objective& objective);

}  // namespace tuner
