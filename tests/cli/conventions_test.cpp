// Command-line conventions, through the built tuner binary: --version, negative values without
// '=', the cost grammar (exponents, spaces), --threads beyond the cores, and what --help shows.
// (Messages for bad values are rows of the bad-input table in docs/errors.md.)
#include <gtest/gtest.h>

#include <cctype>
#include <sstream>

#include "run_tuner.hpp"
#include "tuner/version.hpp"

namespace tuner {
namespace {

using nlohmann::json;
using testing::TunerFolder;

const std::string kShortRun =
    "--controller state-feedback --optimizer mcs --iterations 2 --duration 2 --seed 4 --quiet";

TEST(Conventions, VersionOfEveryCommandIsTheReportsToolVersion) {
  const TunerFolder dir;
  const std::string expected =
      std::string("tuner ") + kToolVersion + " (engine API " + std::to_string(kApiVersion) + ")\n";
  for (const char* command :
       {"--version", "tune --version", "simulate --version", "plugins --version"}) {
    const auto r = dir.run(command);
    EXPECT_EQ(r.status, 0) << command << ": " << r.err;
    EXPECT_EQ(r.out, expected) << command;
  }
  ASSERT_EQ(dir.run(kShortRun + " --report r.json").status, 0);
  EXPECT_EQ(dir.json("r.json")["tool_version"], kToolVersion);
}

TEST(Conventions, NegativeValuesNeedNoEqualsSign) {
  const TunerFolder dir;
  ASSERT_EQ(
      dir.run("simulate --controller state-feedback --gains=-1,-2,-90,-10 --summary a.json").status,
      0);
  const auto r =
      dir.run("simulate --controller state-feedback --gains -1,-2,-90,-10 --summary b.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(dir.json("a.json")["episode"], dir.json("b.json")["episode"]);
  EXPECT_EQ(dir.json("b.json")["gains"]["k_x"], -1);
  // A bound with a negative lower end, and --bounds as an option name, are untouched.
  const auto b = dir.run(kShortRun + " --bounds k_x=-100:0 --report r.json");
  EXPECT_EQ(b.status, 0) << b.err;
}

TEST(Conventions, TheCostTakesExponentsAndSpaces) {
  const TunerFolder dir;
  double reference = 0.0;
  for (const char* cost :
       {"ise+100*iae", "ise+1e+2*iae", "'ise + 1e2 * iae'", "' ise+100.0*iae '"}) {
    const auto r = dir.run(kShortRun + " --cost " + cost + " --report r.json");
    ASSERT_EQ(r.status, 0) << cost << ": " << r.err;
    const double best = dir.json("r.json")["result"]["best"]["cost"];
    if (reference == 0.0) reference = best;
    EXPECT_EQ(best, reference) << cost;  // the same weights: the same run, to the last bit
  }
  ASSERT_EQ(dir.run(kShortRun + " --cost ise --report r.json").status, 0);
  EXPECT_LT(dir.json("r.json")["result"]["best"]["cost"].get<double>(), reference);
}

TEST(Conventions, MoreThreadsThanCoresIsOneWarningAndTheReportSaysWhatWasUsed) {
  const TunerFolder dir;
  const auto r = dir.run(kShortRun + " --threads 1024 --report r.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const int used = dir.json("r.json")["threads"];
  EXPECT_GE(used, 1);
  EXPECT_LT(used, 1024);
  EXPECT_EQ(r.err, "tuner: warning: --threads 1024 is more than the " + std::to_string(used) +
                       " cores this run may use; it uses " + std::to_string(used) + "\n");
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Conventions, HelpShowsTypesDefaultsAndThePluginsFound) {
  const TunerFolder dir;
  const auto r = dir.run("--help");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* part :
       {"--seed INT=1", "--report FILE=tuner-report.json", "--cost EXPR=ise", "--bounds NAME=LO:HI",
        "--optimizer NAME=mcs", "optimizer plugin (found: cmaes, cs, de, mcs, mpso, pso, random)",
        "--population INT=25", "--iterations INT=20", "the default is mcs's"})
    EXPECT_TRUE(has(r.out, part)) << part << " not in:\n" << r.out;
  // The chosen optimizer's own defaults (mpso: 30 particles).
  const auto mpso = dir.run("--optimizer mpso --help");
  EXPECT_TRUE(has(mpso.out, "--population INT=30")) << mpso.out;
  // A plugin in a --plugin-dir folder is listed with the bundled ones.
  const auto more =
      dir.run("simulate --plugin-dir " TUNER_TEST_BINARY_DIR "/../core/folder_a --help");
  ASSERT_EQ(more.status, 0) << more.err;
  EXPECT_TRUE(has(more.out, "--controller NAME=lqr")) << more.out;
  EXPECT_TRUE(has(more.out, "echo")) << more.out;
  EXPECT_TRUE(has(more.out, "--duration SECONDS")) << more.out;
}

TEST(Conventions, HelpLinesFitInAHundredColumns) {
  const TunerFolder dir;
  for (const char* command : {"--help", "simulate --help", "campaign --help", "plugins --help"}) {
    const auto r = dir.run(command);
    ASSERT_EQ(r.status, 0) << command << ": " << r.err;
    std::istringstream lines(r.out);
    std::size_t count = 0;
    for (std::string line; std::getline(lines, line); ++count)
      EXPECT_LE(line.size(), 100u) << command << ": " << line;
    EXPECT_GT(count, 3u) << command;
  }
  // A wrapped description goes on under itself, and no word is lost.
  const auto r = dir.run("--help");
  std::string words;  // the help with every run of spaces and newlines as one space
  for (const char c : r.out)
    if (!(std::isspace(static_cast<unsigned char>(c)) && !words.empty() && words.back() == ' '))
      words += std::isspace(static_cast<unsigned char>(c)) ? ' ' : c;
  EXPECT_TRUE(has(words,
                  "a plant parameter (M=10), a scenario parameter (duration=5, theta0=0.1, "
                  "amplitude=2) or the controller's model (model.M=10) (repeatable)"))
      << r.out;
  EXPECT_TRUE(has(r.out, "\n                              theta0=0.1, amplitude=2)")) << r.out;
}

TEST(Conventions, QuietPrintsNothingButWarningsAndReportNoneWritesNoReport) {
  const TunerFolder dir;
  const auto r = dir.run(kShortRun + " --report none");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");             // --quiet: no summary
  EXPECT_EQ(dir.file_count(), 0u);  // --report none: no report (nor a file named none)
  // Warnings still come, on stderr: a gain held at its box edge by a tiny box.
  const auto w = dir.run(kShortRun + " --bounds k_x=-1.001:-1 --report none");
  ASSERT_EQ(w.status, 0) << w.err;
  EXPECT_EQ(w.out, "");
  EXPECT_TRUE(has(w.err, "tuner: warning: gain k_x = ")) << w.err;
  // ./none is a file of that name.
  ASSERT_EQ(dir.run(kShortRun + " --report ./none").status, 0);
  EXPECT_EQ(dir.json("none")["command"], "tune");
  // Without --quiet the summary is printed, without a report line under --report none.
  const auto loud = dir.run(
      "--controller state-feedback --optimizer mcs --iterations 2 --duration 2 --report none");
  ASSERT_EQ(loud.status, 0) << loud.err;
  EXPECT_TRUE(has(loud.out, "best cost")) << loud.out;
  EXPECT_FALSE(has(loud.out, "report:")) << loud.out;
}

TEST(Conventions, TheDefaultRunDoesNotWarnAboutTheLambdaThatCancelsOut) {
  // The default run ends with lambda_theta on its box edge, on lanes and on the scalar path alike
  // (the two give the same bits).
  const TunerFolder dir;
  for (const std::string lanes : {"on", "off"}) {
    const auto r = dir.run("--lanes " + lanes + " --report r.json");
    ASSERT_EQ(r.status, 0) << r.err;
    const json report = dir.json("r.json");
    EXPECT_EQ(report["result"]["best"]["cost"].get<double>(), 0.807899094842271) << lanes;
    // lambda_theta ends on its box edge (-20), which for a gain that cancels out means nothing.
    EXPECT_EQ(report["result"]["best"]["gains"]["lambda_theta"].get<double>(), -20.0) << lanes;
    EXPECT_FALSE(has(r.out, "warning: gain lambda")) << r.out;
    for (const auto& w : report["warnings"]) EXPECT_FALSE(has(w.get<std::string>(), "lambda")) << w;
  }
}

TEST(Conventions, AnUnknownMetricIsListedAgainstThePlantsRealMetrics) {
  const TunerFolder dir;
  const auto r = dir.run("--controller ismc --constraint 'u<=24'");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err, "unknown metric 'u' (known for this plant: ise, iae, ")) << r.err;
  EXPECT_TRUE(has(r.err, "ise_theta")) << r.err;
  EXPECT_TRUE(has(r.err, "max_abs_theta")) << r.err;
  EXPECT_FALSE(has(r.err, "ise_,")) << r.err;
  EXPECT_FALSE(has(r.err, "max_abs_,")) << r.err;
}

}  // namespace
}  // namespace tuner
