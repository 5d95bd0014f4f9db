#pragma once
// Constraints on a candidate's stability margins (`--constraint 'phase_margin_deg>=45'`,
// docs/controllers.md, "Stability margins"). They belong to the candidate, not to an episode: no
// scenario prefix, one linearization per candidate. An evaluator decorator adds their violation
// to the episodes' when the costs are combined, so the search ranks them as any constraint
// (feasibility first, constraint.hpp).
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tuner/constraint.hpp"
#include "tuner/evaluator.hpp"
#include "tuner/stability_margins.hpp"

namespace tuner::app {

// spectral_abscissa, gain_margin_db (the smaller of the two directions: the gain may change by
// this many dB either way), gain_margin_upper_db, gain_margin_lower_db, phase_margin_deg,
// disk_margin.
bool is_margin_metric(std::string_view metric);

// The constraint if `text` constrains a margin, else nullopt (an episode metric's constraint).
// UsageError for a scenario prefix (the margins are the same in every scenario) or a bad bound.
std::optional<Constraint> parse_margin_constraint(const std::string& text,
                                                  const std::string& where);

// The metric's value for these margins; nullopt margins (the linearization failed for the
// candidate's gains) count as an unstable loop's.
double margin_value(const std::optional<StabilityMargins>& margins, const std::string& metric);

// The normalized violation of one constraint ((value - bound) / |bound|, by 1 for a bound of
// 0, as for an episode's), capped at 1e6 so that an infinite margin stays a finite cost.
ConstraintCheck check_margin_constraint(const Constraint& constraint,
                                        const std::optional<StabilityMargins>& margins);

// The summary's line: "phase_margin_deg 62.74 holds phase_margin_deg>=45" or "... breaks ... by".
std::string margin_constraint_line(const Constraint& constraint, const ConstraintCheck& check);

// Refuses (UsageError naming the constraint's source) a margin constraint for a controller that
// offers no linearization for its default gains.
void require_linearization(const EvaluationProblem& problem, std::span<const double> gains,
                           const std::string& controller, const std::string& where);

// `inner`, whose costs also count the margin constraints.
std::unique_ptr<Evaluator> constrain_margins(std::unique_ptr<Evaluator> inner,
                                             std::vector<Constraint> constraints);

}  // namespace tuner::app
