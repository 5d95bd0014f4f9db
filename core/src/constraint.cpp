#include "tuner/constraint.hpp"

#include <algorithm>
#include <cmath>

#include "tuner/error.hpp"
#include "tuner/format.hpp"
#include "tuner/objective.hpp"

namespace tuner {

namespace {

bool step_only(const std::string& metric) {
  const MetricInfo* info = find_metric(metric);
  return info != nullptr && info->step_only();
}

bool has_step(const Scenario& scenario) {
  const std::optional<double> size = step_size(scenario.reference);
  return size && *size != 0.0;
}

}  // namespace

Constraint parse_constraint(const std::string& text, const std::string& where,
                            const std::string& watched) {
  Constraint c;
  c.text = text;
  const std::size_t op = text.find_first_of("<>");
  if (op == std::string::npos || op + 1 >= text.size() || text[op + 1] != '=')
    throw UsageError(where + ": '" + text +
                     "' is not a constraint (METRIC<=VALUE, METRIC>=VALUE or "
                     "SCENARIO:METRIC<=VALUE)");
  c.sense = text[op] == '<' ? ConstraintSense::at_most : ConstraintSense::at_least;
  std::string left = text.substr(0, op);
  const std::size_t colon = left.find(':');
  if (colon != std::string::npos) {
    c.scenario = left.substr(0, colon);
    left = left.substr(colon + 1);
    if (c.scenario.empty())
      throw UsageError(where + ": '" + text + "' names an empty scenario before ':'");
  }
  c.metric = left;
  try {
    check_metric_name(c.metric, watched);
  } catch (const UsageError& e) {
    throw UsageError(where + ": " + e.what());
  }
  c.bound = parse_number(text.substr(op + 2), where + " (bound of " + c.metric + ")");
  return c;
}

bool constraint_applies(const Constraint& constraint, const Scenario& scenario) {
  if (!constraint.scenario.empty() && constraint.scenario != scenario.name) return false;
  return !step_only(constraint.metric) || has_step(scenario);
}

void check_constraint_targets(const Constraint& constraint, std::span<const Scenario> scenarios,
                              const std::string& where) {
  bool named = constraint.scenario.empty();
  bool applies = false;
  std::string names;
  for (const Scenario& s : scenarios) {
    names += (names.empty() ? "" : ", ") + s.name;
    named = named || s.name == constraint.scenario;
    applies = applies || constraint_applies(constraint, s);
  }
  if (!named)
    throw UsageError(where + ": '" + constraint.text + "' names scenario '" + constraint.scenario +
                     "', which this run does not have (it has: " + names + ")");
  if (!applies)
    throw UsageError(where + ": '" + constraint.text + "': " + constraint.metric +
                     " exists only for a step reference, and " +
                     (constraint.scenario.empty()
                          ? "no scenario of this run has one"
                          : "scenario '" + constraint.scenario + "' has none"));
}

ConstraintCheck check_constraint(const Constraint& constraint, const EpisodeResult& episode,
                                 const Scenario& scenario) {
  ConstraintCheck check;
  check.value = metric_value(episode.metrics, constraint.metric);
  check.counted = check.value;
  if (constraint.metric == "settling_time" && !episode.metrics.settling_time) {
    const double size = std::abs(step_size(scenario.reference).value_or(1.0));
    check.counted =
        scenario.duration * (1.0 + episode.metrics.final_abs_error / (size > 0.0 ? size : 1.0));
  }
  const double excess = constraint.sense == ConstraintSense::at_most
                            ? check.counted - constraint.bound
                            : constraint.bound - check.counted;
  const double scale = constraint.bound != 0.0 ? std::abs(constraint.bound) : 1.0;
  check.holds = !(excess > 0.0);
  // A NaN metric (none survives evaluate_episode, but a plugin is untrusted) breaks it fully.
  check.violation = check.holds ? 0.0 : (std::isnan(excess) ? HUGE_VAL : excess / scale);
  return check;
}

double total_violation(std::span<const Constraint> constraints, const EpisodeResult& episode,
                       const Scenario& scenario) {
  if (episode.status != EpisodeStatus::completed) return 0.0;
  double total = 0.0;
  for (const Constraint& c : constraints)
    if (constraint_applies(c, scenario)) total += check_constraint(c, episode, scenario).violation;
  return total;
}

double constrained_cost(const CandidateStanding& standing) {
  if (standing.failed) return kFailedCost;
  if (standing.fell) return kConstrainedFallBase + standing.objective_cost;
  if (standing.violation > 0.0)
    return std::min(kInfeasibleCostBase + standing.violation,
                    std::nextafter(kConstrainedFallBase, 0.0));
  // Feasible: below kFallCostBase already (the objective caps a stay-up cost there).
  return std::min(standing.objective_cost, std::nextafter(kInfeasibleCostBase, 0.0));
}

}  // namespace tuner
