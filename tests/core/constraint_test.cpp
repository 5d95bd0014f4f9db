// Feasibility first (Deb 2000) through the one cost an optimizer sees: a feasible candidate beats
// an infeasible one, infeasible ones rank by total normalized violation, any fall ranks below any
// violation and any failure below any fall. Checked on hand-made episodes through the same
// reduction every evaluator backend uses (combine_costs).
#include "tuner/constraint.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tuner/error.hpp"
#include "tuner/evaluator.hpp"
#include "support/position_tilt.hpp"

namespace tuner {
namespace {

// A copy of `s` under another name (a third scenario for the per-scenario tests).
Scenario renamed(Scenario s, const std::string& name) {
  s.name = name;
  return s;
}


EpisodeResult upright(double ise, double tilt, std::optional<double> settling = 2.0,
                      double final_error = 0.0) {
  EpisodeResult r;
  r.end_time = 10.0;
  r.metrics.ise = ise;
  r.metrics.max_abs_watched = tilt;
  r.metrics.settling_time = settling;
  r.metrics.final_abs_error = final_error;
  return r;
}
EpisodeResult fell_at(double t) {
  EpisodeResult r;
  r.status = EpisodeStatus::fell;
  r.end_time = t;
  return r;
}
EpisodeResult failed() {
  EpisodeResult r;
  r.status = EpisodeStatus::failed;
  return r;
}

// The costs of candidates, each a row of episodes over `scenarios`, under the constraints.
std::vector<double> costs(const std::vector<std::string>& constraints,
                          const std::vector<Scenario>& scenarios,
                          const std::vector<std::vector<EpisodeResult>>& candidates,
                          Aggregate aggregate = Aggregate::mean) {
  EvaluationProblem problem;
  for (const Scenario& s : scenarios) problem.cases.push_back({s, nullptr});
  for (const std::string& c : constraints)
    problem.objective.constraints.push_back(parse_constraint(c, "--constraint", "theta"));
  problem.objective.aggregate = aggregate;
  BatchResult result;
  for (const auto& row : candidates)
    result.episodes.insert(result.episodes.end(), row.begin(), row.end());
  combine_costs(problem, result);
  return result.costs;
}

const Scenario& step() {
  static const Scenario s = named_scenario("step", testing::position_tilt_shape());
  return s;
}

TEST(Constraints, AFeasibleCandidateBeatsAnInfeasibleOneWhateverTheirObjective) {
  const auto c =
      costs({"max_abs_theta<=0.3"}, {step()}, {{upright(50.0, 0.29)}, {upright(0.01, 0.3000001)}});
  EXPECT_DOUBLE_EQ(c[0], 50.0);  // a feasible cost is the objective's, unchanged
  EXPECT_LT(c[0], c[1]);
  EXPECT_GE(c[1], kInfeasibleCostBase);
}

TEST(Constraints, InfeasibleCandidatesRankByTotalNormalizedViolation) {
  // Violations: 0.1 / 0.3 = 0.33 (tilt) against (1 - 0.5) / 0.5 = 1 (final error), and both.
  const auto c = costs({"max_abs_theta<=0.3", "final_abs_error<=0.5"}, {step()},
                       {{upright(0.1, 0.4, 2.0, 0.0)},
                        {upright(0.1, 0.3, 2.0, 1.0)},
                        {upright(0.1, 0.4, 2.0, 1.0)}});
  EXPECT_NEAR(c[0] - kInfeasibleCostBase, 0.1 / 0.3, 1e-6);
  EXPECT_NEAR(c[1] - kInfeasibleCostBase, 1.0, 1e-6);
  EXPECT_LT(c[0], c[1]);
  EXPECT_LT(c[1], c[2]);
  // The objective plays no part among infeasible candidates (Deb's second rule).
  const auto d =
      costs({"max_abs_theta<=0.3"}, {step()}, {{upright(0.1, 0.4)}, {upright(9.0, 0.4)}});
  EXPECT_EQ(d[0], d[1]);
}

TEST(Constraints, ViolationsAddOverScenariosAndAtLeastBoundsCount) {
  Scenario sine = named_scenario("sine", testing::position_tilt_shape());
  const auto c = costs({"max_abs_theta<=0.2", "sine:ise>=1"}, {step(), sine},
                       {{upright(0.1, 0.3), upright(0.5, 0.1)}});
  // step tilt (0.3 - 0.2) / 0.2 = 0.5; sine tilt holds; sine ise (1 - 0.5) / 1 = 0.5.
  EXPECT_NEAR(c[0] - kInfeasibleCostBase, 1.0, 1e-6);
}

TEST(Constraints, AnyFallRanksBelowAnyViolationAndAnyFailureBelowAnyFall) {
  const std::vector<Scenario> three{step(), named_scenario("sine", testing::position_tilt_shape()),
                                    renamed(named_scenario("step", testing::position_tilt_shape()), "disturbance")};
  const auto u = [](double tilt) { return upright(0.1, tilt); };
  const auto c = costs({"max_abs_theta<=0.1"}, three,
                       {{u(0.05), u(0.05), u(0.05)},            // feasible
                        {u(0.49), u(0.49), u(0.49)},            // infeasible, large violation
                        {u(1e12), u(0.05), u(0.05)},            // absurd violation
                        {fell_at(9.99), u(0.05), u(0.05)},      // one late fall among three (mean)
                        {fell_at(0.1), fell_at(0.1), u(0.05)},  // two early falls
                        {failed(), u(0.05), u(0.05)},           // one failure
                        {failed(), fell_at(0.1), fell_at(0.1)}});
  for (std::size_t i = 0; i + 1 < 6; ++i) EXPECT_LT(c[i], c[i + 1]) << i;
  EXPECT_LT(c[2], kConstrainedFallBase);
  EXPECT_GE(c[3], kConstrainedFallBase);
  EXPECT_EQ(c[5], kFailedCost);
  EXPECT_EQ(c[6], kFailedCost);
}

TEST(Constraints, WithoutConstraintsTheCostIsTheObjectivesAsBefore) {
  const std::vector<Scenario> two{step(), named_scenario("sine", testing::position_tilt_shape())};
  const auto c = costs({}, two, {{upright(0.5, 0.4), fell_at(5.0)}});
  Objective o;
  const double expected =
      (o.episode_cost(upright(0.5, 0.4), 10.0) + o.episode_cost(fell_at(5.0), 10.0)) / 2.0;
  EXPECT_EQ(c[0], expected);
}

TEST(Constraints, AStepThatNeverSettlesCountsLaterThanAnySettlingAndNearerIsBetter) {
  const auto c = costs({"settling_time<=3"}, {step()},
                       {{upright(0.1, 0.1, 10.0)},
                        {upright(0.1, 0.1, std::nullopt, 0.05)},
                        {upright(0.1, 0.1, std::nullopt, 0.5)}});
  EXPECT_NEAR(c[0] - kInfeasibleCostBase, 7.0 / 3.0, 1e-6);
  EXPECT_LT(c[0], c[1]);
  EXPECT_LT(c[1], c[2]);
  const ConstraintCheck k = check_constraint(parse_constraint("settling_time<=3", "x", "theta"),
                                             upright(0, 0, std::nullopt, 0.05), step());
  EXPECT_TRUE(std::isinf(k.value));
  EXPECT_DOUBLE_EQ(k.counted, 10.0 * 1.05);  // duration x (1 + final error / step size)
  EXPECT_FALSE(k.holds);
}

TEST(Constraints, StepMetricsApplyOnlyToScenariosWithAStep) {
  const Constraint settle = parse_constraint("settling_time<=3", "x", "theta");
  EXPECT_TRUE(constraint_applies(settle, step()));
  EXPECT_FALSE(constraint_applies(settle, named_scenario("sine", testing::position_tilt_shape())));
  const Constraint named = parse_constraint("sine:max_abs_u<=24", "x", "theta");
  EXPECT_FALSE(constraint_applies(named, step()));
  EXPECT_TRUE(constraint_applies(named, named_scenario("sine", testing::position_tilt_shape())));
  const std::vector<Scenario> only_sine{named_scenario("sine", testing::position_tilt_shape())};
  EXPECT_THROW(check_constraint_targets(settle, only_sine, "--constraint"), UsageError);
  const std::vector<Scenario> only_step{step()};
  EXPECT_THROW(check_constraint_targets(named, only_step, "--constraint"), UsageError);
  EXPECT_NO_THROW(check_constraint_targets(settle, only_step, "--constraint"));
}

TEST(Constraints, TheGrammar) {
  const Constraint a = parse_constraint("max_abs_u>=-2.5", "w", "theta");
  EXPECT_EQ(a.metric, "max_abs_u");
  EXPECT_EQ(a.sense, ConstraintSense::at_least);
  EXPECT_EQ(a.bound, -2.5);
  EXPECT_TRUE(a.scenario.empty());
  const Constraint b = parse_constraint("step:settling_time<=3", "w", "theta");
  EXPECT_EQ(b.scenario, "step");
  EXPECT_EQ(b.sense, ConstraintSense::at_most);
  for (const char* bad : {"max_abs_u<3", "max_abs_u=3", "max_abs_u<=", "tilt<=1", ":ise<=1",
                          "ise<=nan", "ise=>1", ""})
    EXPECT_THROW(parse_constraint(bad, "--constraint", "theta"), UsageError) << bad;
}

}  // namespace
}  // namespace tuner
