#include "margin_constraints.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include "margins_report.hpp"
#include "report.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner::app {

namespace {

constexpr std::array<std::string_view, 6> kMarginMetrics{
    "spectral_abscissa",    "gain_margin_db",   "gain_margin_upper_db",
    "gain_margin_lower_db", "phase_margin_deg", "disk_margin"};
constexpr double kViolationCap = 1e6;

class MarginConstrainedEvaluator final : public Evaluator {
 public:
  MarginConstrainedEvaluator(std::unique_ptr<Evaluator> inner, std::vector<Constraint> constraints)
      : inner_(std::move(inner)), constraints_(std::move(constraints)) {}

  void prepare(const PluginRegistry& registry, const ProblemDescription& description) override {
    inner_->prepare(registry, description);
    set_problem(inner_->problem());
  }
  void prepare_local(EvaluationProblem problem) override {
    inner_->prepare_local(std::move(problem));
    set_problem(inner_->problem());
  }
  void evaluate_batch(const Batch& candidates, BatchResult& result) override {
    inner_->evaluate_batch(candidates, result);
    // Each candidate's margins on the backend's threads: a frequency scan per candidate is
    // as long as a short episode.
    violation_.assign(candidates.size(), 0.0);
    std::vector<std::function<void()>> jobs;
    for (std::size_t i = 0; i < candidates.size(); ++i)
      jobs.emplace_back([this, &candidates, i] {
        const ResultStability s = result_stability(problem(), candidates.row(i));
        for (const Constraint& c : constraints_)
          violation_[i] += check_margin_constraint(c, s.margins).violation;
      });
    inner_->run_jobs(jobs);
    combine_costs(problem(), result, violation_);
  }
  void run_jobs(std::span<const std::function<void()>> jobs) override { inner_->run_jobs(jobs); }
  LaneForecast lane_forecast() const override { return inner_->lane_forecast(); }
  void set_lane_forecast(LaneForecast forecast) override {
    inner_->set_lane_forecast(std::move(forecast));
  }
  std::string backend() const override { return inner_->backend(); }
  int threads() const override { return inner_->threads(); }

 private:
  std::unique_ptr<Evaluator> inner_;
  std::vector<Constraint> constraints_;
  std::vector<double> violation_;
};

}  // namespace

bool is_margin_metric(std::string_view metric) {
  return std::find(kMarginMetrics.begin(), kMarginMetrics.end(), metric) != kMarginMetrics.end();
}

std::optional<Constraint> parse_margin_constraint(const std::string& text,
                                                  const std::string& where) {
  const std::size_t op = text.find_first_of("<>");
  if (op == std::string::npos || op + 1 >= text.size() || text[op + 1] != '=') return std::nullopt;
  const std::string left = text.substr(0, op);
  const std::size_t colon = left.find(':');
  const std::string metric = colon == std::string::npos ? left : left.substr(colon + 1);
  if (!is_margin_metric(metric)) return std::nullopt;
  if (colon != std::string::npos)
    throw UsageError(where + ": '" + text + "': " + metric +
                     " is the same in every scenario (the linearized loop); drop '" +
                     left.substr(0, colon + 1) + "'");
  Constraint c;
  c.text = text;
  c.metric = metric;
  c.sense = text[op] == '<' ? ConstraintSense::at_most : ConstraintSense::at_least;
  c.bound = parse_number(text.substr(op + 2), where + " (bound of " + metric + ")");
  return c;
}

double margin_value(const std::optional<StabilityMargins>& margins, const std::string& metric) {
  const StabilityMargins m = margins.value_or(StabilityMargins{HUGE_VAL, 0.0, 0.0, 0.0, 0.0});
  if (metric == "spectral_abscissa") return m.spectral_abscissa;
  if (metric == "gain_margin_db") return std::min(m.gain_margin_upper_db, -m.gain_margin_lower_db);
  if (metric == "gain_margin_upper_db") return m.gain_margin_upper_db;
  if (metric == "gain_margin_lower_db") return m.gain_margin_lower_db;
  if (metric == "phase_margin_deg") return m.phase_margin_deg;
  return m.disk_margin;
}

ConstraintCheck check_margin_constraint(const Constraint& constraint,
                                        const std::optional<StabilityMargins>& margins) {
  ConstraintCheck check;
  check.value = margin_value(margins, constraint.metric);
  check.counted = std::clamp(check.value, -kViolationCap, kViolationCap);
  const double scale = constraint.bound == 0.0 ? 1.0 : std::abs(constraint.bound);
  const double over = constraint.sense == ConstraintSense::at_most ? check.value - constraint.bound
                                                                   : constraint.bound - check.value;
  check.holds = over <= 0.0;
  check.violation = check.holds ? 0.0 : std::min(over / scale, kViolationCap);
  return check;
}

std::string margin_constraint_line(const Constraint& constraint, const ConstraintCheck& check) {
  const std::string line = "stability: " + constraint.metric + " " + short_number(check.value);
  if (check.holds) return line + " holds " + constraint.text;
  return line + " breaks " + constraint.text + " by " +
         short_number(std::abs(check.counted - constraint.bound));
}

void require_linearization(const EvaluationProblem& problem, std::span<const double> gains,
                           const std::string& controller, const std::string& where) {
  const ResultStability s = result_stability(problem, gains);
  if (!s.offered)
    throw UsageError(where + ": the controller '" + controller +
                     "' offers no linearization, so it has no stability margins to constrain");
}

std::unique_ptr<Evaluator> constrain_margins(std::unique_ptr<Evaluator> inner,
                                             std::vector<Constraint> constraints) {
  if (constraints.empty()) return inner;
  return std::make_unique<MarginConstrainedEvaluator>(std::move(inner), std::move(constraints));
}

}  // namespace tuner::app
