// Faults inside a plugin, through a real `tuner` run: an exception or a non-finite voltage from
// the controller fails that candidate with the message and the worst cost; the run goes on to
// its full budget; the report counts the failed episodes.
#include <gtest/gtest.h>

#include <string>

#include "cli/run_tuner.hpp"
#include "tuner/objective.hpp"

namespace tuner {
namespace {

using testing::TunerFolder;

// A short run of the `faulty` test controller (tests/faults/faulty_controller.cpp) with its mode
// searched in `bounds`. Vmax = 12 V: an infinite voltage must fail, not be clamped to 12 V.
std::string tune_faulty(const std::string& bounds) {
  return std::string("--plugin-dir ") + FAULTY_PLUGIN_FOLDER +
         " --controller faulty --optimizer pso --population 8 --iterations 3 --seed 5"
         " --duration 1 --set Vmax=12 --threads 2 --quiet --report r.json --bounds mode=" +
         bounds;
}

TEST(PluginFault, EveryKindOfFaultFailsItsCandidateWithTheWorstCostAndTheRunGoesOn) {
  const TunerFolder dir;
  const auto clean = dir.run(tune_faulty("0:0.9"));
  ASSERT_EQ(clean.status, 0) << clean.err;
  const auto clean_report = dir.json("r.json");
  EXPECT_EQ(clean_report["failed_episodes"], 0);
  const std::size_t evaluations = clean_report["evaluations"];
  ASSERT_GT(evaluations, 8u);

  struct Fault {
    const char* bounds;
    const char* message;
  };
  for (const Fault& f : {Fault{"1:1.9", "throws"}, Fault{"2:2.4", "non-finite voltage (nan)"},
                         Fault{"2.6:3", "non-finite voltage (inf)"}}) {
    SCOPED_TRACE(f.bounds);
    const auto r = dir.run(tune_faulty(f.bounds));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto report = dir.json("r.json");
    EXPECT_EQ(report["status"], "completed");
    EXPECT_EQ(report["stop_reason"], "iterations");
    EXPECT_EQ(report["evaluations"], evaluations);  // the faults cost no part of the budget
    EXPECT_EQ(report["failed_episodes"], evaluations);
    EXPECT_EQ(report["result"]["best"]["cost"].get<double>(), kFailedCost);
    ASSERT_EQ(report["failures"].size(), 10u);  // the first ten messages
    for (const auto& message : report["failures"]) {
      EXPECT_NE(message.get<std::string>().find(f.message), std::string::npos) << message;
      EXPECT_NE(message.get<std::string>().find("t = 0.5"), std::string::npos) << message;
    }
  }
}

TEST(PluginFault, AFaultyRegionLosesToAWorkingOneAndIsCounted) {
  const TunerFolder dir;
  const auto r = dir.run(tune_faulty("0:3"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto report = dir.json("r.json");
  const std::size_t failed = report["failed_episodes"];
  EXPECT_GT(failed, 0u);
  EXPECT_LT(failed, report["evaluations"].get<std::size_t>());
  EXPECT_LT(report["result"]["best"]["gains"]["mode"].get<double>(), 1.0);
  EXPECT_LT(report["result"]["best"]["cost"].get<double>(), kFallCostBase);
  EXPECT_FALSE(report["failures"].empty());
}

TEST(PluginFault, SimulateOfAFaultyGainExitsThreeWithTheMessageOnOneLine) {
  const TunerFolder dir;
  const auto r = dir.run(std::string("simulate --plugin-dir ") + FAULTY_PLUGIN_FOLDER +
                         " --controller faulty --gains=1.5 --duration 1");
  EXPECT_EQ(r.status, 3);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("faulty: mode 1.5 throws"), std::string::npos) << r.err;
  // The files hold the episode up to the fault and say that it failed.
  EXPECT_EQ(dir.json("tuner-summary.json")["episode"]["status"], "failed");
}

}  // namespace
}  // namespace tuner
