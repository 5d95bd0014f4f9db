// Faults inside a plugin, through a real `tuner` run: an exception or a non-finite input from
// the controller fails that candidate with the message and the worst cost; the run goes on to
// its full budget; the report counts the failed episodes. A run whose every episode failed exits
// 3. (Faults outside episodes, of every plugin kind and entry point, are rows of the error table,
// docs/errors.md, with the rogue plugins of this folder.)
#include <gtest/gtest.h>

#include <cstdlib>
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
  for (const Fault& f : {Fault{"1:1.9", "throws"}, Fault{"2:2.4", "non-finite input (nan)"},
                         Fault{"2.6:3", "non-finite input (inf)"}}) {
    SCOPED_TRACE(f.bounds);
    // Every episode failed: no result, so exit 3 with the first failure; the report is written.
    const auto r = dir.run(tune_faulty(f.bounds));
    ASSERT_EQ(r.status, 3) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("tuner: every episode failed; the first: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(f.message), std::string::npos) << r.err;
    const auto report = dir.json("r.json");
    EXPECT_EQ(report["status"], "failed");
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

// `tuner plugins` lists every plugin whatever one of them throws, and says so under it.
TEST(PluginFault, PluginsListsTheOthersWhenOneThrowsSomethingThatIsNoStdException) {
  const TunerFolder dir;
  ::setenv("TUNER_TEST_FAULT", "optimizer.parameters.foreign", 1);
  const auto r = dir.run(std::string("plugins --plugin-dir ") + FAULTY_PLUGIN_FOLDER);
  ::unsetenv("TUNER_TEST_FAULT");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("error: optimizer 'rogue' ("), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("parameters(): an exception that is not a std::exception"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("mpso"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace tuner
