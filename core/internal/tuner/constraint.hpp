#pragma once
// Constraints on an episode's metrics ("max_abs_u<=24", "step:settling_time<=3") and the
// feasibility-first ranking they bring (Deb 2000) folded into the one cost an optimizer sees.
//
// Without constraints a candidate's cost is the objective's (objective.hpp). With constraints,
// the cost falls in one of four bands, each worse than the one below:
//   feasible     [0, 1e9)          the objective's cost: every scenario completed, every constraint
//                                  holds
//   infeasible   [1e9, 2e9)        kInfeasibleCostBase + the total normalized violation (capped
//                                  below 2e9): every scenario completed, some constraint broken;
//                                  the objective's cost plays no part (Deb's second rule)
//   fall         [2e9, 4e9 + 1]    kConstrainedFallBase + the objective's cost, which already
//                                  ranks an earlier end worse: some scenario met its terminal
//                                  condition
//   failure      1e10              kFailedCost: some episode failed
// So an optimizer that only compares costs, bundled or a user's, ranks feasibility first.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "tuner/episode.hpp"
#include "tuner/export.hpp"
#include "tuner/scenario.hpp"

namespace tuner {

inline constexpr double kInfeasibleCostBase = 1e9;
inline constexpr double kConstrainedFallBase = 2e9;

enum class ConstraintSense { at_most, at_least };  // <= and >=

struct Constraint {
  std::string scenario;  // empty: every scenario the metric applies to
  std::string metric;    // a name of cost_metric_names()
  ConstraintSense sense = ConstraintSense::at_most;
  double bound = 0.0;
  std::string text;  // as written, for messages and the report
};

// Parses "METRIC<=VALUE", "METRIC>=VALUE" or "SCENARIO:METRIC<=VALUE"; `where` names the source
// for errors, `watched` the plant's watched state (watched_state_name) (throws UsageError).
TUNER_CORE_EXPORT Constraint parse_constraint(const std::string& text, const std::string& where,
                                              const std::string& watched);

// settling_time and overshoot exist only for a step reference that moves; a constraint on them
// for every scenario skips the others.
TUNER_CORE_EXPORT bool constraint_applies(const Constraint& constraint, const Scenario& scenario);

// Throws UsageError when a constraint names a scenario the run does not have, or a metric that
// scenario does not have, or applies to no scenario at all; `where` names the source.
TUNER_CORE_EXPORT void check_constraint_targets(const Constraint& constraint,
                                                std::span<const Scenario> scenarios,
                                                const std::string& where);

struct ConstraintCheck {
  double value = 0.0;      // the metric (+inf for a step that never settles)
  double counted = 0.0;    // the value the violation uses: finite (see violation())
  double violation = 0.0;  // >= 0; 0 when it holds
  bool holds = true;
};

// The constraint on one episode that stayed up. The violation is normalized by |bound| (by 1 for
// a bound of 0): (value - bound) / |bound| for <=. A step that never settles within the episode
// counts its settling time as duration * (1 + final_abs_error / |step size|): later than any
// settling, and lower for a response that ends nearer its target, so the search still has a
// slope to follow among responses that never settle.
TUNER_CORE_EXPORT ConstraintCheck check_constraint(const Constraint& constraint,
                                                   const EpisodeResult& episode,
                                                   const Scenario& scenario);

// The total normalized violation of one episode over the constraints that apply to its
// scenario (0 for an episode that did not stay up: its band says enough). Allocates nothing.
TUNER_CORE_EXPORT double total_violation(std::span<const Constraint> constraints,
                                         const EpisodeResult& episode, const Scenario& scenario);

// How a candidate fared in all its scenarios.
struct CandidateStanding {
  bool failed = false;          // some episode failed
  bool fell = false;            // some episode fell
  double violation = 0.0;       // summed over scenarios and constraints
  double objective_cost = 0.0;  // the objective's combined cost
};

// The cost of a candidate under constraints: the bands above.
TUNER_CORE_EXPORT double constrained_cost(const CandidateStanding& standing);

}  // namespace tuner
