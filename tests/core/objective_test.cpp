// Falls rank worse than every episode that stays up, earlier falls worse than later ones.
#include "tuner/objective.hpp"

#include <gtest/gtest.h>

#include "tuner/error.hpp"

namespace tuner {
namespace {

EpisodeResult completed(double ise) {
  EpisodeResult r;
  r.metrics.ise = ise;
  r.metrics.control_effort = 100.0;
  r.end_time = 10.0;
  return r;
}
EpisodeResult fell_at(double t) {
  EpisodeResult r;
  r.status = EpisodeStatus::fell;
  r.end_time = t;
  r.metrics.ise = 0.001;  // a fall with a tiny error so far still ranks below any stay-up
  return r;
}

TEST(Objective, EveryFallRanksWorseThanEveryEpisodeThatStaysUp) {
  const Objective ise;
  const double worst_upright = ise.episode_cost(completed(1e30), 10.0);
  const double late_fall = ise.episode_cost(fell_at(9.999), 10.0);
  const double early_fall = ise.episode_cost(fell_at(0.001), 10.0);
  EXPECT_LT(ise.episode_cost(completed(0.5), 10.0), worst_upright);
  EXPECT_LT(worst_upright, late_fall);
  EXPECT_LT(late_fall, early_fall);
  EpisodeResult failed;
  failed.status = EpisodeStatus::failed;
  EXPECT_LT(early_fall, ise.episode_cost(failed, 10.0));
  EXPECT_DOUBLE_EQ(ise.episode_cost(completed(0.5), 10.0), 0.5);
}

TEST(Objective, AFallAtTheVeryEndStillRanksBelowTheWorstUprightEpisode) {
  const Objective ise;
  EXPECT_LT(ise.episode_cost(completed(1e300), 10.0), ise.episode_cost(fell_at(10.0), 10.0));
}

TEST(Objective, WeightedSumAndAggregates) {
  Objective o;
  o.weights = parse_cost("ise+0.01*control_effort", "--cost", "theta");
  EXPECT_DOUBLE_EQ(o.episode_cost(completed(0.5), 10.0), 0.5 + 1.0);
  const double costs[] = {1.0, 4.0, 2.5};
  EXPECT_DOUBLE_EQ(o.combine(costs), 2.5);
  o.aggregate = Aggregate::max;
  EXPECT_DOUBLE_EQ(o.combine(costs), 4.0);
}

// CVaR: the mean of the worst ceil(fraction * n) costs, whatever their order.
TEST(Objective, CvarAveragesTheWorstShareOfTheCosts) {
  Objective o;
  parse_aggregate_into("cvar:0.5", "--aggregate", o);
  EXPECT_EQ(o.aggregate, Aggregate::cvar);
  EXPECT_EQ(aggregate_text(o), "cvar:0.5");
  const double costs[] = {1.0, 4.0, 2.5, 0.5};
  EXPECT_DOUBLE_EQ(o.combine(costs), (4.0 + 2.5) / 2.0);
  o.cvar_fraction = 0.3;  // ceil(1.2) = 2 of the 4
  EXPECT_DOUBLE_EQ(o.combine(costs), (4.0 + 2.5) / 2.0);
  o.cvar_fraction = 0.25;  // one cost: the max
  EXPECT_DOUBLE_EQ(o.combine(costs), 4.0);
  o.cvar_fraction = 1.0;  // all of them: the mean
  EXPECT_DOUBLE_EQ(o.combine(costs), 2.0);
  for (const char* bad : {"cvar:0", "cvar:1.5", "cvar:-0.1", "cvar:x", "cvar:"})
    EXPECT_THROW(parse_aggregate_into(bad, "--aggregate", o), UsageError) << bad;
}

TEST(Objective, BadCostTextsAreRefusedWithTheirSource) {
  EXPECT_THROW(parse_cost("isee", "--cost", "theta"), UsageError);
  EXPECT_THROW(parse_cost("x*ise", "--cost", "theta"), UsageError);
  EXPECT_THROW(parse_cost("-1*ise", "--cost", "theta"), UsageError);
  try {
    parse_cost("ise+itea", "config file a.json: cost", "theta");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("config file a.json: cost"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("itea"), std::string::npos);
  }
  EXPECT_THROW(parse_aggregate("median", "--aggregate"), UsageError);
}

}  // namespace
}  // namespace tuner
