// Reports read back whatever their size (issue 27): --config, --initial-from and simulate
// --from-report read a report through one reader with one limit, end to end through the built
// tuner binary.
#include <gtest/gtest.h>

#include <algorithm>

#include "run_tuner.hpp"

namespace tuner {
namespace {

using nlohmann::json;
using testing::TunerFolder;

// The limit every reader of a report applies (engine/report_file.hpp).
constexpr std::uintmax_t kReportLimit = std::uintmax_t{1} << 30;

// Three scenarios of 10 s each, judged by the worst one: a report of some 1.5 MB, above the
// 1 MiB of a config file.
const std::string kRobustRun =
    "--scenario step --scenario disturbance --scenario sine --aggregate max --max-evaluations 150 "
    "--seed 5 --quiet";

void expect_same_best(const TunerFolder& dir, const std::string& first, const std::string& again) {
  const json a = dir.json(first), b = dir.json(again);
  // The dumps print every double to its last digit.
  EXPECT_EQ(b["result"]["best"]["cost"].dump(), a["result"]["best"]["cost"].dump());
  EXPECT_EQ(b["result"]["best"]["gains"].dump(), a["result"]["best"]["gains"].dump());
  EXPECT_EQ(b["config"].dump(), a["config"].dump());
}

TEST(ReportReader, ARobustThreeScenarioReportIsRerunByConfigToTheSameBest) {
  const TunerFolder dir;
  const auto first = dir.run(kRobustRun + " --report robust.json");
  ASSERT_EQ(first.status, 0) << first.err;
  ASSERT_GT(std::filesystem::file_size(dir / "robust.json"), std::uintmax_t{1} << 20);
  const auto again = dir.run("--config robust.json --report again.json --quiet");
  ASSERT_EQ(again.status, 0) << again.err;
  expect_same_best(dir, "robust.json", "again.json");
  EXPECT_EQ(dir.json("again.json")["config"]["scenario"].size(), 3u);
}

TEST(ReportReader, ASamplesAllReportIsRerunByConfigToTheSameBest) {
  const TunerFolder dir;
  const auto first = dir.run(kRobustRun + " --samples all --report all.json");
  ASSERT_EQ(first.status, 0) << first.err;
  // Every step of three 10 s episodes at 1 ms.
  ASSERT_EQ(dir.json("all.json")["result"]["trajectory"]["sine"]["t"].size(), 10001u);
  const auto again = dir.run("--config all.json --report again.json --quiet");
  ASSERT_EQ(again.status, 0) << again.err;
  expect_same_best(dir, "all.json", "again.json");
  EXPECT_EQ(dir.json("again.json")["config"]["samples"], "all");
}

TEST(ReportReader, InitialFromAndFromReportReadALargeReport) {
  const TunerFolder dir;
  ASSERT_EQ(dir.run(kRobustRun + " --samples all --report all.json").status, 0);
  ASSERT_GT(std::filesystem::file_size(dir / "all.json"), std::uintmax_t{64} << 10);
  const json report = dir.json("all.json");
  const auto warm =
      dir.run("--initial-from all.json --max-evaluations 75 --report warm.json --quiet");
  ASSERT_EQ(warm.status, 0) << warm.err;
  EXPECT_EQ(dir.json("warm.json")["config"]["initial"].size(), 1u);
  const auto sim = dir.run("simulate --from-report all.json --scenario sine");
  ASSERT_EQ(sim.status, 0) << sim.err;
  EXPECT_EQ(dir.json("tuner-summary.json")["gains"].dump(),
            report["result"]["best"]["gains"].dump());
}

TEST(ReportReader, AFileAboveTheOneLimitIsRefusedByEveryReaderInOneLine) {
  const TunerFolder dir;
  dir.write("big.json", "{}");
  std::filesystem::resize_file(dir / "big.json", kReportLimit + 1);  // sparse: nothing read
  const std::string limit = "larger than the limit of " + std::to_string(kReportLimit) + " bytes";
  for (const std::string& args :
       {std::string("--initial-from big.json --quiet"),
        std::string("simulate --from-report big.json"), std::string("--config big.json --quiet")}) {
    const auto r = dir.run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find("'big.json' is " + limit), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
}

}  // namespace
}  // namespace tuner
