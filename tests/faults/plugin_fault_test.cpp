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

// A short run of the three rogue plugins under TUNER_TEST_FAULT=fault.
testing::TunerRun run_rogue(const TunerFolder& dir, const std::string& fault,
                            const std::string& extra) {
  ::setenv("TUNER_TEST_FAULT", fault.c_str(), 1);
  const auto r = dir.run(std::string("--plugin-dir ") + FAULTY_PLUGIN_FOLDER +
                         " --plant rogue --controller rogue --optimizer rogue --population 8"
                         " --iterations 2 --duration 0.5 --report r.json " +
                         extra);
  ::unsetenv("TUNER_TEST_FAULT");
  return r;
}

// A shape that names a parameter the plant lacks is refused in the listing too, not shown as
// "(limit Umax)".
TEST(PluginFault, PluginsShowsAShapeWhoseLimitParameterDoesNotExistAsAnError) {
  const TunerFolder dir;
  ::setenv("TUNER_TEST_FAULT", "plant.shape.limit", 1);
  const auto r = dir.run(std::string("plugins --plugin-dir ") + FAULTY_PLUGIN_FOLDER);
  ::unsetenv("TUNER_TEST_FAULT");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.find("(limit Umax)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("its input limit parameter 'Umax' is not a parameter of the plant"),
            std::string::npos)
      << r.out;
}

// The lane check costs nothing in accuracy: working rogue lane kernels give the scalar path's
// cost to the last digit, so the sentinel that catches a half-written group never leaks into a
// result.
TEST(PluginFault, WorkingLaneKernelsGiveTheScalarCostUnderTheUnwrittenLaneCheck) {
  const TunerFolder dir;
  const auto on = run_rogue(dir, "plant.lanes.ok", "--lanes on");
  ASSERT_EQ(on.status, 0) << on.err;
  const auto lanes = dir.json("r.json");
  ASSERT_TRUE(lanes["lanes"]["used"].get<bool>());
  const auto off = run_rogue(dir, "plant.lanes.ok", "--lanes off");
  ASSERT_EQ(off.status, 0) << off.err;
  const auto scalar = dir.json("r.json");
  ASSERT_FALSE(scalar["lanes"]["used"].get<bool>());
  EXPECT_EQ(lanes["result"]["best"]["cost"].get<double>(),
            scalar["result"]["best"]["cost"].get<double>());
  EXPECT_EQ(lanes["failed_episodes"], 0);
  EXPECT_EQ((on.out + on.err).find("on the scalar path is"), std::string::npos) << on.out;
}

// A lane controller whose lanes drift from its scalar law (state set_gains does not reset): the
// run completes, and a warning says that the best candidate's cost on the scalar path is not the
// search's, naming both, in the report too.
TEST(PluginFault, ALaneControllerThatDisagreesWithItsScalarLawIsAWarning) {
  const TunerFolder dir;
  const auto r = run_rogue(dir, "controller.lanes.leak", "--lanes on");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string said = r.out + r.err;  // the summary's warning lines, or stderr's when quiet
  ASSERT_NE(said.find("warning: the best candidate's cost on the scalar path is "),
            std::string::npos)
      << said;
  EXPECT_NE(said.find("ControllerLanes::set_gains must restart its lane"), std::string::npos);
  const auto report = dir.json("r.json");
  EXPECT_TRUE(report["lanes"]["used"].get<bool>());
  bool in_report = false;
  for (const auto& w : report["warnings"])
    in_report =
        in_report || w.get<std::string>().find("on the scalar path is") != std::string::npos;
  EXPECT_TRUE(in_report) << report["warnings"];
}

// An optimizer that leaves the start rows out of its first batch: one warning line, and the
// report's warm_start says the defaults were handed over but not evaluated.
TEST(PluginFault, AFirstBatchWithoutTheWarmStartRowIsAWarningAndTheReportSaysSo) {
  const TunerFolder dir;
  const auto kept = run_rogue(dir, "none", "");
  ASSERT_EQ(kept.status, 0) << kept.err;
  EXPECT_EQ(kept.err.find("warning"), std::string::npos) << kept.err;
  const auto kept_report = dir.json("r.json");
  EXPECT_TRUE(kept_report["warm_start"]["defaults"].get<bool>());
  EXPECT_EQ(kept_report["warm_start"]["in_first_batch"], 1);
  EXPECT_TRUE(kept_report["warm_start"]["left_out"].empty());

  const auto dropped = run_rogue(dir, "optimizer.warm_start.dropped", "");
  ASSERT_EQ(dropped.status, 0) << dropped.err;
  EXPECT_EQ(std::count(dropped.err.begin(), dropped.err.end(), '\n'), 1) << dropped.err;
  EXPECT_EQ(dropped.err.rfind("tuner: warning: optimizer 'rogue' left 1 of the 1 start rows out "
                              "of its first batch",
                              0),
            0u)
      << dropped.err;
  const auto report = dir.json("r.json");
  EXPECT_FALSE(report["warm_start"]["defaults"].get<bool>());
  EXPECT_EQ(report["warm_start"]["rows"], 1);
  EXPECT_EQ(report["warm_start"]["in_first_batch"], 0);
  ASSERT_EQ(report["warm_start"]["left_out"].size(), 1u);
  EXPECT_EQ(report["warm_start"]["left_out"][0], "the controller's defaults");
  bool warned = false;
  for (const auto& w : report["warnings"])
    warned = warned || w.get<std::string>().find("start rows") != std::string::npos;
  EXPECT_TRUE(warned) << report["warnings"];
}

// --initial rows are start rows too: one left out is named by its option.
TEST(PluginFault, ALeftOutInitialRowIsNamedByItsOption) {
  const TunerFolder dir;
  const auto r = run_rogue(dir, "optimizer.warm_start.dropped", "--no-warm-start --initial=-1,-2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("left 1 of the 1 start rows"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--initial -1,-2"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace tuner
