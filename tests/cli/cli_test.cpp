// The tuner command end to end: reproducibility, budgets, config files, the simulation CSV.
#include <gtest/gtest.h>
#include <sched.h>

#include <algorithm>
#include <sstream>

#include "run_tuner.hpp"
#include "support/scoped_env.hpp"

namespace tuner {
namespace {

using nlohmann::json;
using testing::TunerFolder;

using testing::reproducible;

class EachOptimizer : public ::testing::TestWithParam<const char*> {};

// With oversubscription allowed (the test hook TUNER_TEST_OVERSUBSCRIBE), so that 2 and 4 threads
// are 2 and 4 on any machine; the evaluator's tests check that a batch runs on that many.
TEST_P(EachOptimizer, SameSeedGivesTheSameReportAtOneTwoAndFourThreads) {
  const testing::ScopedEnv oversubscribe("TUNER_TEST_OVERSUBSCRIBE", "1");
  const TunerFolder dir;
  const std::string base = std::string("--controller state-feedback --optimizer ") + GetParam() +
                           " --iterations 4 --duration 3 --quiet";
  std::string reference;
  for (const char* threads : {"1", "2", "4", "2"}) {
    const auto r = dir.run(base + " --seed 7 --threads " + threads + " --report r.json");
    ASSERT_EQ(r.status, 0) << r.err;
    const json report = dir.json("r.json");
    // The report records the threads used: all those asked for, with no warning.
    EXPECT_EQ(report["threads"], std::stoi(threads));
    EXPECT_EQ(report["evaluator"]["threads_per_rank"], json::array({std::stoi(threads)}));
    // --quiet prints warnings on stderr: the run's own (a tilt near its limit) may be there, a
    // thread warning may not.
    EXPECT_EQ(r.err.find("--threads"), std::string::npos) << r.err;
    const std::string text = reproducible(report).dump();
    if (reference.empty())
      reference = text;
    else
      EXPECT_EQ(text, reference) << GetParam() << " at " << threads << " threads";
  }
  // And another seed gives another search.
  ASSERT_EQ(dir.run(base + " --seed 8 --report s.json").status, 0);
  EXPECT_NE(reproducible(dir.json("s.json"))["history"].dump(),
            json::parse(reference)["history"].dump());
}

TEST_P(EachOptimizer, HistoryBestNeverRisesAndEvaluationsAreCounted) {
  const TunerFolder dir;
  const auto r = dir.run(std::string("--controller state-feedback --optimizer ") + GetParam() +
                         " --seed 3 --iterations 5 --duration 2 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const json report = dir.json("tuner-report.json");
  const auto& history = report["history"];
  ASSERT_EQ(history.size(), 6u);  // iteration 0 (the initial population) and 1..5
  const std::size_t pop = report["config"]["population"];
  const bool cuckoo = std::string(GetParam()).find("cs") != std::string::npos;
  const std::size_t per_iteration = cuckoo ? 2 * pop : pop;  // two evaluations per nest
  for (std::size_t i = 0; i < history.size(); ++i) {
    EXPECT_EQ(history[i]["iteration"], i);
    EXPECT_EQ(history[i]["evaluations"], pop + i * per_iteration);
    if (i > 0) EXPECT_LE(history[i]["best_cost"], history[i - 1]["best_cost"]);
  }
  EXPECT_EQ(report["evaluations"], pop + 5 * per_iteration);
  EXPECT_EQ(report["result"]["best"]["cost"], history.back()["best_cost"]);
  EXPECT_EQ(report["status"], "completed");
}

INSTANTIATE_TEST_SUITE_P(Tuner, EachOptimizer,
                         ::testing::Values("mpso", "mcs", "pso", "cs", "cmaes", "de", "random"));

// Without the hook, more threads than this process's cores run on its cores, and a warning says so.
TEST(Threads, MoreThanTheCoresRunOnTheCoresWithAWarning) {
  cpu_set_t set;
  CPU_ZERO(&set);
  ASSERT_EQ(::sched_getaffinity(0, sizeof set, &set), 0);
  const int cores = CPU_COUNT(&set), asked = cores + 2;
  const TunerFolder dir;
  const auto r = dir.run(
      "--controller state-feedback --optimizer pso --iterations 1 --duration 1 "
      "--quiet --report r.json --threads " +
      std::to_string(asked));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(dir.json("r.json")["threads"], cores);
  // The thread warning is the first line on stderr (--quiet prints the run's own warnings, such
  // as a tilt near its limit, after it).
  const std::string warning = "tuner: warning: --threads " + std::to_string(asked) +
                              " is more than the " + std::to_string(cores) +
                              " cores this run may use; it uses " + std::to_string(cores) + "\n";
  EXPECT_EQ(r.err.substr(0, warning.size()), warning) << r.err;
  EXPECT_EQ(r.err.find("--threads", warning.size()), std::string::npos) << r.err;
}

TEST(Tuner, CmaesRestartsSpendExactlyTheBudgetAndGiveTheSameReportAtOneAndTwoThreads) {
  // A loose tolfun makes CMA-ES restart within the budget (IPOP: lambda 8, then 16) in this box,
  // from a uniform start (the box and start are given, so the default box can change); the restart
  // draws its new mean from the seed, so the report is still the same at any thread count.
  const TunerFolder dir;
  const std::string base =
      "--controller state-feedback --optimizer cmaes --population 8 --max-evaluations 600 "
      "--duration 3 --seed 4 --opt tolfun=1e-2 --quiet --no-warm-start "
      "--bounds k_x=-150:50 k_x_dot=-200:50 k_theta=-1000:300 k_theta_dot=-150:50";
  ASSERT_EQ(dir.run(base + " --threads 1 --report one.json").status, 0);
  ASSERT_EQ(dir.run(base + " --threads 2 --report two.json").status, 0);
  const json one = dir.json("one.json");
  EXPECT_EQ(reproducible(one).dump(), reproducible(dir.json("two.json")).dump());
  EXPECT_EQ(one["evaluations"], 600);
  EXPECT_EQ(one["stop_reason"], "iterations");
  const auto& history = one["history"];
  std::size_t previous = 0, largest = 0;
  for (const auto& h : history) {
    largest = std::max<std::size_t>(largest, h["evaluations"].get<std::size_t>() - previous);
    previous = h["evaluations"];
  }
  EXPECT_EQ(largest, 16u);  // one restart at least, with a doubled population
  // Fewer generations than the 74 that 600 evaluations allow at lambda 8.
  EXPECT_EQ(one["config"]["iterations"], 74);
  EXPECT_LT(history.back()["iteration"].get<std::size_t>(), 74u);
}

TEST(Tune, MaxEvaluationsAloneSetsTheIterations) {
  const TunerFolder dir;
  // cs with 25 nests: 25 + 50 per iteration, so 300 evaluations allow T = 5 (275 spent).
  ASSERT_EQ(dir.run("--controller state-feedback --optimizer cs --max-evaluations 300 "
                    "--duration 1 --quiet")
                .status,
            0);
  const json report = dir.json("tuner-report.json");
  EXPECT_EQ(report["config"]["iterations"], 5);
  EXPECT_EQ(report["evaluations"], 275);
}

TEST(Tune, TheCommandLineWinsOverTheConfigFileAndTheReportsConfigReruns) {
  const TunerFolder dir;
  dir.write("c.json", R"({"controller": "state-feedback", "optimizer": "pso",
                          "iterations": 3, "seed": 11, "set": {"duration": 1.5},
                          "bounds": {"k_x": [-80, -1]}})");
  ASSERT_EQ(dir.run("--config c.json --iterations 2 --quiet --report a.json").status, 0);
  const json a = dir.json("a.json");
  EXPECT_EQ(a["config"]["iterations"], 2);
  EXPECT_EQ(a["config"]["seed"], 11);
  EXPECT_EQ(a["config"]["bounds"]["k_x"], json::array({-80.0, -1.0}));
  EXPECT_EQ(a["scenarios"][0]["duration"], 1.5);
  const double k_x = a["result"]["best"]["gains"]["k_x"];
  EXPECT_GE(k_x, -80.0);
  EXPECT_LE(k_x, -1.0);
  dir.write("again.json", a["config"].dump());
  ASSERT_EQ(dir.run("--config again.json --quiet --report b.json").status, 0);
  EXPECT_EQ(reproducible(dir.json("b.json")).dump(), reproducible(a).dump());
}

TEST(Tune, FixedParametersStayOutOfTheSearch) {
  const TunerFolder dir;
  ASSERT_EQ(dir.run("--controller state-feedback --optimizer mpso --iterations 2 --duration 1 "
                    "--fix k_x_dot=-33.5 --quiet")
                .status,
            0);
  const json report = dir.json("tuner-report.json");
  EXPECT_EQ(report["result"]["best"]["gains"]["k_x_dot"], -33.5);
  EXPECT_FALSE(report["config"]["bounds"].contains("k_x_dot"));
  EXPECT_EQ(report["config"]["fix"]["k_x_dot"], -33.5);
}

TEST(Tune, ReportCarriesEveryScenariosMetricsAndTrajectory) {
  const TunerFolder dir;
  ASSERT_EQ(dir.run("--controller state-feedback --optimizer pso --iterations 2 "
                    "--scenario step --scenario sine --aggregate max --quiet")
                .status,
            0);
  const json report = dir.json("tuner-report.json");
  for (const char* name : {"step", "sine"}) {
    const json& m = report["result"]["metrics"][name];
    for (const char* key : {"ise", "iae", "max_abs_theta", "fell", "settling_time"})
      EXPECT_TRUE(m.contains(key)) << name << " " << key;
    const json& t = report["result"]["trajectory"][name];
    EXPECT_LE(t["t"].size(), 2001u);
    if (!m["fell"].get<bool>()) EXPECT_DOUBLE_EQ(t["t"].back().get<double>(), 10.0);
  }
  EXPECT_TRUE(report["result"]["metrics"]["sine"]["settling_time"].is_null());
  for (const char* key : {"wall_s", "cpu_s", "episodes", "steps", "episodes_per_s", "steps_per_s"})
    EXPECT_TRUE(report["timing"].contains(key)) << key;
  EXPECT_EQ(report["timing"]["episodes"], 2 * report["evaluations"].get<int>());
  // The parts around and within the search (docs/benchmarks.md): batches are part of the search.
  const json& timing = report["timing"];
  EXPECT_GT(timing["setup_s"].get<double>(), 0.0);
  EXPECT_GT(timing["best_s"].get<double>(), 0.0);
  EXPECT_GT(timing["evaluation_s"].get<double>(), 0.0);
  EXPECT_LE(timing["evaluation_s"].get<double>(), timing["wall_s"].get<double>());
}

TEST(Simulate, TheCsvHasOneRowPerStepFromZeroToTheDuration) {
  const TunerFolder dir;
  const auto r = dir.run(
      "simulate --controller state-feedback --gains=-32,-40,-258,-32 "
      "--duration 2 --dt 0.01 --trajectory t.csv --summary s.json");
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream csv(dir.read("t.csv"));
  std::string header, line, first, last;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t,x,x_dot,theta,theta_dot,u,x_ref,e_x", 0), 0u);
  std::size_t rows = 0;
  while (std::getline(csv, line)) {
    if (rows == 0) first = line;
    last = line;
    ++rows;
  }
  EXPECT_EQ(rows, 201u);
  EXPECT_EQ(first.rfind("0,0,0,0,0,", 0), 0u);
  EXPECT_EQ(last.rfind("2,", 0), 0u);
  const json summary = dir.json("s.json");
  EXPECT_EQ(summary["episode"]["status"], "completed");
  EXPECT_EQ(summary["gains"]["k_theta"], -258);
  EXPECT_GT(summary["episode"]["ise"].get<double>(), 0.0);
}

TEST(Simulate, NegativeGainsWorkInTheEqualsFormAndTheDefaultsRunWithoutGains) {
  const TunerFolder dir;
  EXPECT_EQ(dir.run("simulate --controller state-feedback --gains=-1,-2,-90,-10").status, 0);
  const auto r = dir.run("simulate");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("completed"), std::string::npos) << r.out;
}

TEST(Plugins, ListsEveryBundledPluginWithItsParameters) {
  const TunerFolder dir;
  const auto r = dir.run("plugins");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"twsb", "state-feedback", "lqr", "mpso", "mcs", "pso", "cs", "cmaes",
                           "de", "random", "k_theta"})
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
  const auto j = dir.run("plugins --json");
  ASSERT_EQ(j.status, 0);
  EXPECT_GE(json::parse(j.out)["plugins"].size(), 7u);
}

// The rogue plant and controller (tests/faults), working: quick, and the plant's tilt is
// theta'' = a * theta, so --set a=5 with a tilt at the start falls at a known time.
const std::string kRogue = std::string("--plugin-dir ") + ROGUE_PLUGIN_FOLDER +
                           " --plant rogue --controller rogue";  // the summary is read: not --quiet

TEST(Tune, TheBudgetIsNeverExceededAndTheSummaryAndReportSayBothNumbers) {
  const TunerFolder dir;
  // Batches of 8: 24 fit in 30, a fourth would make 32.
  const auto r = dir.run(kRogue +
                         " --optimizer pso --population 8 --iterations 10 --max-evaluations 30"
                         " --duration 0.2");
  ASSERT_EQ(r.status, 0) << r.err;
  const json report = dir.json("tuner-report.json");
  EXPECT_EQ(report["evaluations"], 24);
  EXPECT_EQ(report["max_evaluations"], 30);
  EXPECT_EQ(report["stop_reason"], "evaluations");
  EXPECT_NE(r.out.find("completed (stop_reason: evaluations)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("24 evaluations of a budget of 30 (the next batch would have exceeded it)"),
            std::string::npos)
      << r.out;
}

TEST(Tune, TheSummaryLineSaysTheStopReasonTheReportHas) {
  const TunerFolder dir;
  for (const char* extra : {"--iterations 2", "--iterations 50 --target-cost 1e9"}) {
    SCOPED_TRACE(extra);
    const auto r = dir.run(kRogue + " --optimizer mpso --population 4 --duration 0.2 " + extra);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string reason = dir.json("tuner-report.json")["stop_reason"];
    EXPECT_NE(r.out.find("(stop_reason: " + reason + ")"), std::string::npos) << r.out;
  }
}

TEST(Tune, BestGainsThatFallExitZeroWithOneLineNamingTheScenarioAndTheFallTime) {
  const TunerFolder dir;
  const auto r = dir.run(kRogue +
                         " --optimizer pso --population 4 --iterations 1 --duration 3"
                         " --set a=5 --theta0 0.1");
  ASSERT_EQ(r.status, 0) << r.err;
  const json step = dir.json("tuner-report.json")["result"]["metrics"]["step"];
  ASSERT_EQ(step["status"], "fell");
  std::ostringstream fall_time;
  fall_time << step["end_time"].get<double>();
  EXPECT_EQ(r.err, "tuner: warning: with the best gains the plant fell in scenario 'step' at t = " +
                       fall_time.str() + " s\n");
}

TEST(Tune, AZeroWeightOnAnInfiniteMetricDoesNotFailTheCost) {
  const TunerFolder dir;
  // 0.3 s is too short for the 1 m step to settle: settling_time is infinite in every episode.
  const auto r = dir.run(kRogue +
                         " --optimizer pso --population 4 --iterations 1 --duration 0.3"
                         " --cost ise+0*settling_time");
  ASSERT_EQ(r.status, 0) << r.err;
  const json report = dir.json("tuner-report.json");
  EXPECT_EQ(report["failed_episodes"], 0);
  EXPECT_LT(report["result"]["best"]["cost"].get<double>(), 1.0);
}

TEST(Simulate, DurationAndTimeStepAreCheckedTogetherWhateverTheirOrder) {
  const TunerFolder dir;
  for (const char* args : {"--duration 0.0005 --dt 0.0001", "--dt 0.0001 --duration 0.0005",
                           "--set duration=0.0005 --set dt=0.0001"}) {
    const auto r = dir.run(std::string("simulate ") + args);
    EXPECT_EQ(r.status, 0) << args << ": " << r.err;
  }
  const auto r = dir.run("simulate --duration 0.001 --dt 0.005");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--duration, --dt: duration = 0.001 is shorter than one step dt"),
            std::string::npos)
      << r.err;
}

// The model plants' lanes (plugins/shared/model_plant.hpp) compute each lane with the scalar
// plant's operations: on lanes and off, the same search to the bit (maglev rests at its operating
// point, not at zero, which is also what its idle lanes hold). double-cartpole offers none.
TEST(Tune, TheModelPlantsLanesGiveTheScalarPathsReport) {
  const TunerFolder dir;
  for (const char* pair :
       {"--plant cartpole --controller ismc", "--plant dc-motor --controller lqr",
        "--plant maglev --controller state-feedback"}) {
    const std::string base =
        std::string(pair) + " --optimizer mpso --population 11 --iterations 2 --duration 2 --quiet";
    ASSERT_EQ(dir.run(base + " --report on.json").status, 0) << pair;
    ASSERT_EQ(dir.run(base + " --lanes off --report off.json").status, 0) << pair;
    json on = reproducible(dir.json("on.json")), off = reproducible(dir.json("off.json"));
    EXPECT_EQ(dir.json("on.json")["lanes"]["used"], true) << pair;
    EXPECT_EQ(dir.json("off.json")["lanes"]["used"], false) << pair;
    on["config"].erase("lanes");
    off["config"].erase("lanes");
    EXPECT_EQ(on.dump(), off.dump()) << pair;
  }
  ASSERT_EQ(dir.run("--plant double-cartpole --controller lqr --optimizer pso --population 4 "
                    "--iterations 1 --duration 1 --quiet --report double.json")
                .status,
            0);
  EXPECT_EQ(dir.json("double.json")["lanes"]["used"], false);
}

TEST(Tune, LanesAreUsedByDefaultGiveTheSameReportAtOneAndTwoThreadsAndTurnOff) {
  const TunerFolder dir;
  const std::string base =
      "--controller ismc --optimizer mpso --population 11 --iterations 2 --duration 2 --quiet";
  ASSERT_EQ(dir.run(base + " --threads 1 --report one.json").status, 0);
  ASSERT_EQ(dir.run(base + " --threads 2 --report two.json").status, 0);
  const json one = dir.json("one.json");
  EXPECT_EQ(one["lanes"]["used"], true);
  EXPECT_EQ(one["lanes"]["width"], 8);
  EXPECT_EQ(reproducible(one).dump(), reproducible(dir.json("two.json")).dump());
  ASSERT_EQ(dir.run(base + " --lanes off --report off.json").status, 0);
  const json off = dir.json("off.json");
  EXPECT_EQ(off["lanes"]["used"], false);
  EXPECT_EQ(off["config"]["lanes"], "off");
  // The same search to rounding: the same number of evaluations and steps.
  EXPECT_EQ(off["evaluations"], one["evaluations"]);
  EXPECT_NEAR(off["result"]["best"]["cost"].get<double>(),
              one["result"]["best"]["cost"].get<double>(),
              1e-9 * one["result"]["best"]["cost"].get<double>());
  // What the lanes paid for the steps done (docs/report.md): 11 candidates fill 16 lanes, so at
  // most 11/16 of the lane-steps are a candidate's; without lanes every step is one.
  const double efficiency = one["timing"]["lane_efficiency"].get<double>();
  EXPECT_GT(efficiency, 0.0);
  EXPECT_LE(efficiency, 11.0 / 16.0);
  EXPECT_NEAR(one["timing"]["steps"].get<double>(),
              efficiency * one["timing"]["lane_steps"].get<double>(),
              1e-9 * one["timing"]["steps"].get<double>());
  EXPECT_EQ(off["timing"]["lane_efficiency"], 1.0);
  // lqi offers no lanes: the run is scalar, and says so.
  ASSERT_EQ(dir.run("--controller lqi --optimizer pso --population 4 --iterations 1 "
                    "--duration 1 --quiet --report lqi.json")
                .status,
            0);
  EXPECT_EQ(dir.json("lqi.json")["lanes"]["used"], false);
}

}  // namespace
}  // namespace tuner
