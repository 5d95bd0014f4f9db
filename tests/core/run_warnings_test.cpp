// The warnings after a run: a tuned gain at its box's edge, a response that nearly falls.
#include "run_warnings.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/position_tilt.hpp"
#include "tuner/sliding_mode.hpp"

namespace tuner {
namespace {

ParameterList params() {
  return {{"k", 0.0, -10.0, 10.0, "", "linear"},
          {"q", 1.0, 1e-2, 1e2, "", "log", ParameterScale::log}};
}

TEST(RunWarnings, AGainWithinHalfAPercentOfAnEdgeIsNamedWithABoundsThatWidensIt) {
  const app::GainLayout layout(params(), {}, {});
  // k: 0.5 % of the width 20 is 0.1; q: 0.5 % of 4 decades is 0.02 decades.
  const double inside[] = {9.89, std::log10(1.0)};
  EXPECT_TRUE(app::edge_warnings(layout, inside).empty());
  const double at_edges[] = {9.95, std::log10(1e-2) + 0.01};
  const auto w = app::edge_warnings(layout, at_edges);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NE(w[0].find("gain k = 9.95 is within 0.5 % of its upper bound 10"), std::string::npos)
      << w[0];
  EXPECT_NE(w[0].find("--bounds k=-10:30"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("of its lower bound 0.01"), std::string::npos) << w[1];
  EXPECT_NE(w[1].find("--bounds q=0.001:100"), std::string::npos) << w[1];  // one decade more
}

TEST(RunWarnings, AGainThatCancelsOutIsNotWarnedAbout) {
  ParameterList p = params();
  p[0].cancels_out = true;  // as ISMC's lambda: s does not depend on it
  const app::GainLayout layout(p, {}, {});
  const double at_edges[] = {9.95, std::log10(1e-2) + 0.01};
  const auto w = app::edge_warnings(layout, at_edges);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("gain q = "), std::string::npos) << w[0];
}

TEST(RunWarnings, TheBundledSlidingModeLawsDeclareExactlyTheirLambdasAsCancellingOut) {
  // s = s0 + z with s0 = lambda e + e_dot and z(0) = -s0(0), z_dot = -lambda e_dot + l1 e + l2
  // e_dot: s = e_dot - e_dot(0) + integral(l1 e + l2 e_dot), free of lambda.
  for (const ParameterSpec& spec : sliding_mode_parameters())
    EXPECT_EQ(spec.cancels_out, spec.name.starts_with("lambda_")) << spec.name;
}

TEST(RunWarnings, AWidenHintKeepsABoxOnOneSideOfZero) {
  // weight_limit [1, 1e4] at its lower edge: a decade towards 0, not 1 - 9999 = -9998.
  EXPECT_EQ(app::widened_box(1.0, 1e4, true, false, false), std::make_pair(0.1, 1e4));
  EXPECT_EQ(app::widened_box(-1e4, -1.0, false, true, false), std::make_pair(-1e4, -0.1));
  // A box that already spans 0, or is far from it, widens by its width.
  EXPECT_EQ(app::widened_box(-10.0, 10.0, true, true, false), std::make_pair(-30.0, 30.0));
  EXPECT_EQ(app::widened_box(100.0, 110.0, true, false, false), std::make_pair(90.0, 110.0));
  // A log-scale box widens by a decade each side.
  EXPECT_EQ(app::widened_box(1e-3, 1e2, true, true, true), std::make_pair(1e-4, 1e3));
}

TEST(RunWarnings, AScenarioWithinTenPercentOfTheFallAngle) {
  Scenario s;
  s.name = "step";
  s.terminal_limit = 0.5;
  const Scenario scenarios[] = {s, s, s};
  EpisodeResult near, far, fell;
  near.metrics.max_abs_watched = 0.46;
  far.metrics.max_abs_watched = 0.44;
  fell.status = EpisodeStatus::fell;
  fell.metrics.max_abs_watched = 0.5;
  const EpisodeResult episodes[] = {near, far, fell};
  const auto w = app::near_fall_warnings(scenarios, episodes, testing::position_tilt_shape());
  ASSERT_EQ(w.size(), 1u);  // a fall has its own warning
  EXPECT_NE(w[0].find("scenario step: max |theta| 0.46 rad is within 10 % of its terminal limit "
                      "theta_fall = 0.5 rad"),
            std::string::npos)
      << w[0];
}

}  // namespace
}  // namespace tuner
