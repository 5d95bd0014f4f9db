// The one transform between natural units and search coordinates: a log-scale dimension is
// sampled uniformly in log space (each decade as often), candidates map back inside the box.
#include "tuner/search_space.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gain_layout.hpp"
#include "tuner/error.hpp"
#include "tuner/swarm/bounds.hpp"

namespace tuner {
namespace {

ParameterList weights() {
  return {{"q", 1.0, 1e-3, 1e3, "", "a log-scale weight", ParameterScale::log},
          {"k", 0.0, -2.0, 2.0, "", "a linear gain"}};
}

TEST(SearchSpace, ALogDimensionIsSampledUniformlyInLogSpace) {
  const app::GainLayout layout(weights(), {}, {});
  EXPECT_DOUBLE_EQ(layout.box().lower[0], -3.0);
  EXPECT_DOUBLE_EQ(layout.box().upper[0], 3.0);
  EXPECT_EQ(layout.box().lower[1], -2.0);  // a linear one is its own coordinate
  swarm::Rng rng(11);
  std::vector<double> x(2);
  int per_decade[6] = {};
  int linear_halves[2] = {};
  const int n = 60000;
  for (int i = 0; i < n; ++i) {
    swarm::sample_uniform(layout.box(), rng, x);
    const std::vector<double> natural = layout.expand(x);  // what the controller gets
    ASSERT_GE(natural[0], 1e-3);
    ASSERT_LE(natural[0], 1e3);
    ++per_decade[std::min(5, static_cast<int>(std::floor(std::log10(natural[0]) + 3.0)))];
    ++linear_halves[natural[1] < 0.0 ? 0 : 1];
  }
  // Each of the six decades gets a sixth (a uniform draw in [1e-3, 1e3] would put 90 % in the
  // top decade); 4 sigma of a binomial is about 0.6 %.
  for (int d = 0; d < 6; ++d) EXPECT_NEAR(per_decade[d] / double(n), 1.0 / 6.0, 0.01) << d;
  EXPECT_NEAR(linear_halves[0] / double(n), 0.5, 0.01);
}

TEST(SearchSpace, RoundTripsAndPinsTheEnds) {
  const app::GainLayout layout(weights(), {}, {});
  const SearchSpace& space = layout.space();
  EXPECT_DOUBLE_EQ(space.to_natural(0, space.to_search(0, 42.0)), 42.0);
  EXPECT_EQ(space.to_natural(0, layout.box().upper[0]), 1e3);
  EXPECT_EQ(space.to_natural(0, layout.box().lower[0]), 1e-3);
  EXPECT_EQ(space.to_natural(1, -1.5), -1.5);
}

TEST(SearchSpace, APinnedStartingRowComesBackExactly) {
  // log10 and 10^x do not round-trip: many values miss themselves by an ulp or more. A starting
  // candidate is pinned, so the episode gets exactly the gains it was given.
  app::GainLayout layout(weights(), {}, {});
  std::size_t misses = 0;
  for (double v = 1.0001e-3; v < 1e3; v *= 1.0137)
    if (layout.space().to_natural(0, layout.space().to_search(0, v)) != v) ++misses;
  EXPECT_GT(misses, 100u);  // why pin() exists
  const std::vector<double> start{987.654321, -1.25};
  const std::vector<double> search = layout.pin(start);
  EXPECT_EQ(search[0], std::log10(start[0]));
  const std::vector<double> full = layout.expand(search);
  EXPECT_EQ(full[0], start[0]);
  EXPECT_EQ(full[1], start[1]);
  // Any other candidate still goes through the transform.
  const std::vector<double> other{search[0] + 1e-9, -1.25};
  EXPECT_EQ(layout.expand(other)[0], std::pow(10.0, other[0]));
}

TEST(SearchSpace, ALogParameterNeedsAPositiveBox) {
  // --bounds that reach zero: a usage error naming the option.
  EXPECT_THROW(app::GainLayout(weights(), {{"q", 0.0, 10.0, "--bounds q=0:10"}}, {}), UsageError);
  EXPECT_NO_THROW(app::GainLayout(weights(), {{"q", 1e-6, 10.0, "--bounds q=1e-6:10"}}, {}));
  // A plugin that declares one itself: a run-time error naming the plugin and the parameter.
  ParameterList broken = weights();
  broken[0].lower = 0.0;
  try {
    app::check_declared_scales(broken, "controller 'bad'");
    FAIL() << "accepted a log parameter with lower bound 0";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("controller 'bad': parameter q"), std::string::npos);
  }
  // --scale turns a plugin's log scale off (the paper's uniform search), or on where the box
  // allows it.
  const ParameterList linear =
      app::with_scales(weights(), {{"q", ParameterScale::linear, "--scale q=linear"}}, {});
  EXPECT_EQ(app::GainLayout(linear, {}, {}).box().lower[0], 1e-3);
  EXPECT_THROW(app::with_scales(weights(), {{"k", ParameterScale::log, "--scale k=log"}}, {}),
               UsageError);
  const std::vector<app::BoundSetting> positive{{"k", 0.5, 2.0, "--bounds k=0.5:2"}};
  const ParameterList k_log =
      app::with_scales(weights(), {{"k", ParameterScale::log, "--scale k=log"}}, positive);
  EXPECT_DOUBLE_EQ(app::GainLayout(k_log, positive, {}).box().upper[1], std::log10(2.0));
}

}  // namespace
}  // namespace tuner
