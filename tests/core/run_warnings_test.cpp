// The warnings after a run: a tuned gain at its box's edge, a response that nearly falls.
#include "run_warnings.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/position_tilt.hpp"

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
  EXPECT_NE(w[0].find("scenario step: max |theta| 0.46 rad is within 10 % of its terminal limit theta_fall = 0.5 rad"),
            std::string::npos)
      << w[0];
}

}  // namespace
}  // namespace tuner
