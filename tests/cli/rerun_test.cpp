// From a report back to a run (issue 17, point 2, tune side), and gains refused at start
// (point 1): end to end through the built tuner binary.
#include <gtest/gtest.h>

#include <algorithm>

#include "run_tuner.hpp"

namespace tuner {
namespace {

using nlohmann::json;
using testing::reproducible;
using testing::TunerFolder;

const std::string kQuickRun =
    "--controller state-feedback --optimizer mpso --population 6 --iterations 3 --duration 1 "
    "--scenario step --scenario disturbance --aggregate max --bounds k_x=-50:0 --seed 3 --quiet";

TEST(RerunFromReport, TheReportsConfigurationGivesTheSameRunAtAnotherThreadCount) {
  const TunerFolder dir;
  const auto first = dir.run(kQuickRun + " --threads 2 --report first.json");
  ASSERT_EQ(first.status, 0) << first.err;
  const auto again = dir.run("--config first.json --threads 1 --report again.json --quiet");
  ASSERT_EQ(again.status, 0) << again.err;
  const json a = dir.json("first.json"), b = dir.json("again.json");
  EXPECT_EQ(reproducible(b).dump(), reproducible(a).dump());
  EXPECT_EQ(b["config"]["scenario"], (json{"step", "disturbance"}));
  EXPECT_EQ(b["config"]["aggregate"], "max");
}

TEST(RerunFromReport, TheCommandLineWinsOverTheReport) {
  const TunerFolder dir;
  ASSERT_EQ(dir.run(kQuickRun + " --report first.json").status, 0);
  const auto other = dir.run("--config first.json --seed 4 --report other.json --quiet");
  ASSERT_EQ(other.status, 0) << other.err;
  const json a = dir.json("first.json"), b = dir.json("other.json");
  EXPECT_EQ(b["config"]["seed"], 4);
  EXPECT_EQ(b["config"]["iterations"], a["config"]["iterations"]);
  EXPECT_NE(b["history"].dump(), a["history"].dump());
}

TEST(RerunFromReport, ARunFromItsBudgetAloneIsRerunToTheSameEvaluations) {
  const TunerFolder dir;
  const std::string run =
      "--controller state-feedback --optimizer pso --population 5 --max-evaluations 23 "
      "--duration 0.5 --seed 8 --quiet";
  ASSERT_EQ(dir.run(run + " --report first.json").status, 0);
  const auto again = dir.run("--config first.json --report again.json --quiet");
  ASSERT_EQ(again.status, 0) << again.err;
  const json a = dir.json("first.json"), b = dir.json("again.json");
  EXPECT_EQ(reproducible(b).dump(), reproducible(a).dump());
  EXPECT_EQ(b["evaluations"], 20);
}

TEST(Preflight, FixedGainsTheControllerRefusesAreRefusedAtStartWithItsMessage) {
  const TunerFolder dir;
  const auto r = dir.run("--fix phi=0 --iterations 2 --population 4 --duration 0.5 --quiet");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("tuner: the defaults of controller 'mismc' with --fix phi=0: the gains "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("fail their episode in scenario 'step': "), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(dir.file_count(), 0u);  // no report
}

}  // namespace
}  // namespace tuner
