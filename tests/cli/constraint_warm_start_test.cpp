// Constraints, warm start and run warnings end to end through the built tuner binary.
#include <gtest/gtest.h>

#include <sstream>

#include "run_tuner.hpp"

namespace tuner {
namespace {

using nlohmann::json;
using testing::reproducible;
using testing::TunerFolder;

TEST(Constraints, TheReportHoldsEachConstraintsValuePerScenarioAndFeasibility) {
  const TunerFolder dir;
  const auto r = dir.run(
      "--controller state-feedback --optimizer pso --iterations 2 --scenario step --scenario sine "
      "--constraint 'max_abs_u<=30' --constraint 'step:settling_time<=4' "
      "--constraint 'max_abs_theta>=0' --threads 1");  // its summary is read
  ASSERT_EQ(r.status, 0) << r.err;
  const json report = dir.json("tuner-report.json");
  EXPECT_EQ(report["config"]["constraint"],
            json({"max_abs_u<=30", "step:settling_time<=4", "max_abs_theta>=0"}));
  bool all_hold = true, any_fell = false;
  for (const char* name : {"step", "sine"}) {
    SCOPED_TRACE(name);
    const json& m = report["result"]["metrics"][name];
    const json& cs = m["constraints"];
    // settling_time is the step's only: the sine scenario has two constraints, the step three.
    ASSERT_EQ(cs.size(), std::string(name) == "step" ? 3u : 2u);
    for (const json& c : cs) {
      const std::string metric = c["metric"];
      ASSERT_TRUE(m.contains(metric));
      if (m[metric].is_null()) {
        EXPECT_TRUE(c["value"].is_null());  // a step that never settles
        EXPECT_FALSE(c["holds"].get<bool>());
      } else {
        EXPECT_EQ(c["value"], m[metric]);
        const double v = c["value"], bound = c["bound"];
        const bool holds = c["constraint"].get<std::string>().find(">=") != std::string::npos
                               ? v >= bound
                               : v <= bound;
        EXPECT_EQ(c["holds"].get<bool>(), holds && !m["fell"].get<bool>());
        if (holds) EXPECT_EQ(c["violation"], 0.0);
      }
      all_hold = all_hold && c["holds"].get<bool>();
    }
    any_fell = any_fell || m["fell"].get<bool>();
  }
  EXPECT_EQ(report["result"]["feasible"].get<bool>(), all_hold && !any_fell);
  // Ranked serially after the parallel episodes: the same report at another thread count.
  const auto two = dir.run(
      "--controller state-feedback --optimizer pso --iterations 2 --scenario step --scenario sine "
      "--constraint 'max_abs_u<=30' --constraint 'step:settling_time<=4' "
      "--constraint 'max_abs_theta>=0' --quiet --threads 2 --report two.json");
  ASSERT_EQ(two.status, 0) << two.err;
  EXPECT_EQ(reproducible(dir.json("two.json")).dump(), reproducible(report).dump());
  EXPECT_NE(r.out.find(all_hold ? "feasible: every constraint holds" : "infeasible:"),
            std::string::npos)
      << r.out;
}

TEST(Constraints, AnImpossibleConstraintEndsInfeasibleAndTheSummarySaysWhichAndByHowMuch) {
  const TunerFolder dir;
  const auto r = dir.run("--controller lqr --iterations 1 --constraint 'max_abs_theta<=1e-6'");
  ASSERT_EQ(r.status, 0) << r.err;
  const json report = dir.json("tuner-report.json");
  EXPECT_FALSE(report["result"]["feasible"].get<bool>());
  EXPECT_GE(report["result"]["best"]["cost"].get<double>(), 1e9);
  EXPECT_LT(report["result"]["best"]["cost"].get<double>(), 2e9);
  EXPECT_NE(r.out.find("infeasible: nothing found meets every constraint"), std::string::npos);
  EXPECT_NE(r.out.find("breaks max_abs_theta<=1e-6 by "), std::string::npos) << r.out;
}

TEST(WarmStart, TheDefaultsAreInTheFirstBatchSoTheRunIsNoWorseThanThem) {
  const TunerFolder dir;
  ASSERT_EQ(dir.run("simulate --controller mismc").status, 0);
  const double defaults_ise = dir.json("tuner-summary.json")["episode"]["ise"];
  // A tiny uniform first swarm: on its own it does not find the defaults' cost.
  const auto cold =
      dir.run("--iterations 1 --population 4 --no-warm-start --report cold.json --quiet");
  ASSERT_EQ(cold.status, 0) << cold.err;
  EXPECT_GT(dir.json("cold.json")["history"][0]["best_cost"].get<double>(), defaults_ise);
  ASSERT_EQ(dir.run("--iterations 1 --population 4 --report warm.json --quiet").status, 0);
  const json warm = dir.json("warm.json");
  EXPECT_LE(warm["history"][0]["best_cost"].get<double>(), defaults_ise);
  EXPECT_LE(warm["result"]["best"]["cost"].get<double>(), defaults_ise);
  EXPECT_EQ(warm["warm_start"]["rows"], 1);
}

TEST(WarmStart, EveryOptimizerPluginsFirstBatchBeginsWithTheDefaultGains) {
  const TunerFolder dir;
  ASSERT_EQ(dir.run("simulate --controller ismc").status, 0);
  const double defaults_ise = dir.json("tuner-summary.json")["episode"]["ise"];
  const auto listing = dir.run("plugins --json");
  ASSERT_EQ(listing.status, 0);
  std::vector<std::string> optimizers;
  const json doc = json::parse(listing.out);
  for (const json& p : doc["plugins"])
    if (p["kind"] == "optimizer") optimizers.push_back(p["name"]);
  ASSERT_GE(optimizers.size(), 4u);  // mpso, mcs, pso, cs and whatever else the build has
  for (const std::string& name : optimizers) {
    SCOPED_TRACE(name);
    const auto r = dir.run("--controller ismc --optimizer " + name +
                           " --iterations 1 --checkpoint ck.json --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
    // The journal's first batch: its first cost is the defaults' episode, bit for bit.
    std::istringstream journal(dir.read("ck.json"));
    std::string header, batch;
    std::getline(journal, header);
    std::getline(journal, batch);
    EXPECT_EQ(json::parse(batch)["costs"][0].get<double>(), defaults_ise);
    EXPECT_LE(dir.json("tuner-report.json")["result"]["best"]["cost"].get<double>(), defaults_ise);
  }
}

TEST(WarmStart, InitialRowsAndAReportsBestGainsStartTheRunAndResumeWithoutTheReport) {
  const TunerFolder dir;
  const std::string ismc = "--controller ismc --optimizer mcs --duration 4 --seed 3 --quiet ";
  ASSERT_EQ(dir.run(ismc + "--iterations 3 --report first.json").status, 0);
  const json first = dir.json("first.json");
  const double first_best = first["result"]["best"]["cost"];
  // Its best gains start another run (no defaults): the first batch already holds that cost.
  const std::string base = ismc +
                           "--iterations 6 --no-warm-start --initial-from first.json "
                           "--initial phi=0.5,k_x=2 ";
  ASSERT_EQ(dir.run(base + "--report full.json").status, 0);
  const json full = dir.json("full.json");
  EXPECT_LE(full["history"][0]["best_cost"].get<double>(), first_best);
  ASSERT_EQ(full["config"]["initial"].size(), 2u);  // resolved to values
  EXPECT_FALSE(full["config"].contains("initial-from"));
  EXPECT_TRUE(full["config"]["no-warm-start"].get<bool>());
  // Interrupted by its time limit and resumed without the first report: the same run.
  const auto part = dir.run(base + "--time-limit 1e-6 --checkpoint ck.json --report part.json");
  ASSERT_EQ(part.status, 0) << part.err;
  std::filesystem::remove(dir / "first.json");
  const auto resumed = dir.run("--resume ck.json --report resumed.json");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(reproducible(dir.json("resumed.json")).dump(), reproducible(full).dump());
  // Other starting rows are another run: the checkpoint is refused.
  const auto other = dir.run("--resume ck.json --initial phi=0.6 --report other.json");
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("config.initial"), std::string::npos) << other.err;
}

TEST(Plugins, LogScaleParametersSayTheirScale) {
  const TunerFolder dir;
  const auto r = dir.run("plugins --json");
  ASSERT_EQ(r.status, 0);
  const json doc = json::parse(r.out);
  std::map<std::string, std::string> scale;
  for (const json& p : doc["plugins"])
    if (p.contains("parameters"))
      for (const json& q : p["parameters"])
        scale[p["name"].get<std::string>() + "." + q["name"].get<std::string>()] = q["scale"];
  for (const char* log : {"lqr.q_x", "lqr.r", "ismc.phi", "mismc.phi", "mismc.gamma"})
    EXPECT_EQ(scale[log], "log") << log;
  for (const char* linear : {"ismc.k_x", "mismc.weight_limit", "state-feedback.k_x"})
    EXPECT_EQ(scale[linear], "linear") << linear;
}

}  // namespace
}  // namespace tuner
