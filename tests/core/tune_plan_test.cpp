// A tune run in its two public steps (issue 27): plan() resolves and builds once, run() searches
// the plan on any evaluator prepared with its description, telling an observer of progress,
// checkpoints and interrupts; the report is the one document of the plan and its outcome.
#include "tune_plan.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tune_search.hpp"
#include "tuner/error.hpp"
#include "tuner/evaluator.hpp"

namespace tuner::app {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

RequestValues given(const json& config) {
  RequestValues values(tune_options());
  values.load_config(config, "test config");
  return values;
}

json short_run() {
  return {{"optimizer", "mcs"}, {"controller", "ismc"}, {"max-evaluations", 150}, {"seed", 3},
          {"report", "none"},   {"threads", 1},         {"verify-horizon", 0},    {"quiet", true}};
}

// Records what a run tells it; raises its stop flag after `stop_after` batches (0: never).
class Recorder final : public TuneObserver {
 public:
  explicit Recorder(int stop_after = 0) : stop_after_(stop_after) {}
  void batch_evaluated() override {
    if (++batches == stop_after_) stop_.store(true);
  }
  void iteration_ended(const json& entry) override { iterations.push_back(entry); }
  void checkpoint_written(const fs::path& path, const TuningResult& state) override {
    checkpoints.push_back(path);
    checkpoint_evaluations.push_back(state.evaluations);
  }
  const std::atomic<bool>* stop() const override { return &stop_; }

  int batches = 0;
  std::vector<json> iterations;
  std::vector<fs::path> checkpoints;
  std::vector<std::size_t> checkpoint_evaluations;

 private:
  int stop_after_;
  std::atomic<bool> stop_{false};
};

TEST(TunePlan, PlansTheRunOnceWithItsIdentity) {
  const TunePlan p = plan(given(short_run()), {});
  ASSERT_NE(p.optimizer, nullptr);
  EXPECT_EQ(p.request.optimizer_name, "mcs");
  EXPECT_EQ(p.identity.config.at("seed"), 3);
  EXPECT_LE(p.search.planned_evaluations, 150u);
  EXPECT_GT(p.search.planned_evaluations, 100u);
  ASSERT_EQ(p.identity.scenarios.size(), 1u);
  EXPECT_EQ(p.identity.scenarios[0].at("name"), "step");
  EXPECT_EQ(p.identity.plugins.size(), 3u);  // plant, controller, optimizer
  EXPECT_FALSE(p.report_file.has_value());   // --report none
  // The checkpoint's view keeps the plugin folders, the report's drops them.
  EXPECT_TRUE(p.identity.checkpoint_view().at("config").contains("plugin-dir") ==
              p.identity.config.contains("plugin-dir"));
  EXPECT_FALSE(p.identity.report_view().at("config").contains("plugin-dir"));
}

TEST(TunePlan, PlannedToTheProblemHasEveryControllerParameterAndNoSearch) {
  json config = short_run();
  config["fix"] = {{"phi", 0.9}};
  const TunePlan p = plan(given(config), {}, PlanDepth::problem);
  EXPECT_EQ(p.optimizer, nullptr);
  EXPECT_EQ(p.search.planned_evaluations, 0u);
  EXPECT_EQ(p.problem.problem.controller_parameters.size(),
            p.problem.layout.free_indices().size() + 1);  // phi fixed, still a parameter
}

TEST(TunePlan, RunsOnAnyEvaluatorPreparedWithItsDescriptionToTheSameReport) {
  TunePlan a = plan(given(short_run()), {});
  const auto ours = make_evaluator(a, nullptr);
  Recorder seen;
  const TuneOutcome one = run(a, *ours, seen);

  TunePlan b = plan(given(short_run()), {});
  const auto other = make_tbb_evaluator(2);
  other->prepare(*b.registry, b.search.description);
  Recorder seen_b;
  const TuneOutcome two = run(b, *other, seen_b);

  EXPECT_EQ(one.report.at("status"), "completed");
  EXPECT_EQ(one.report.at("result"), two.report.at("result"));
  EXPECT_EQ(one.report.at("evaluations"), two.report.at("evaluations"));
  // The report is the plan's identity and the outcome: its config is the planned one, and what
  // a campaign compares of two reports is what the plan says.
  EXPECT_EQ(one.report.at("config"), a.identity.config);
  EXPECT_EQ(report_view(one.report), a.identity.report_view());
  // The observer saw every batch and every iteration the report's history holds.
  const json& history = one.report.at("history");
  ASSERT_EQ(seen.iterations.size(), history.size());
  for (std::size_t i = 0; i < history.size(); ++i)
    EXPECT_EQ(seen.iterations[i].at("best_cost"), history[i].at("best_cost")) << i;
  EXPECT_GE(seen.batches, static_cast<int>(history.size()));
  EXPECT_TRUE(seen.checkpoints.empty());  // none asked for
}

TEST(TunePlan, TheObserversStopInterruptsAndItsCheckpointResumesToTheUninterruptedResult) {
  const fs::path folder =
      fs::temp_directory_path() / ("tune-plan-test-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  const std::string checkpoint = (folder / "run.ckpt").string();
  json config = short_run();
  config["checkpoint"] = checkpoint;

  TunePlan whole = plan(given(short_run()), {});
  const auto e0 = make_evaluator(whole, nullptr);
  Recorder all;
  const TuneOutcome uninterrupted = run(whole, *e0, all);

  TunePlan first = plan(given(config), {});
  const auto e1 = make_evaluator(first, nullptr);
  Recorder stopping(3);
  const TuneOutcome stopped = run(first, *e1, stopping);
  EXPECT_EQ(stopped.report.at("status"), "interrupted");
  EXPECT_LT(stopped.report.at("evaluations").get<std::size_t>(),
            uninterrupted.report.at("evaluations").get<std::size_t>());
  ASSERT_FALSE(stopping.checkpoints.empty());
  EXPECT_EQ(stopping.checkpoints.back(), checkpoint);
  EXPECT_EQ(stopping.checkpoint_evaluations.size(), stopping.iterations.size());

  // One thread as before: what the lanes pay depends on the threads (which candidates shared a
  // runner), and the checkpoint does not keep them.
  RequestValues resume = given({{"report", "none"}, {"threads", 1}});
  resume.set_scalar("resume", {checkpoint, "--resume"});
  TunePlan resumed = plan(resume, {});
  ASSERT_TRUE(resumed.checkpoint.has_value());
  EXPECT_EQ(resumed.identity.checkpoint_view(), first.identity.checkpoint_view());
  const auto e2 = make_evaluator(resumed, nullptr);
  Recorder rest;
  const TuneOutcome finished = run(resumed, *e2, rest);
  EXPECT_EQ(finished.report.at("status"), "completed");
  EXPECT_EQ(finished.report.at("result").at("best"), uninterrupted.report.at("result").at("best"));
  EXPECT_EQ(finished.report.at("evaluations"), uninterrupted.report.at("evaluations"));
  // The checkpoint kept the lane forecast: the resumed run ordered its batches, and paid the lane
  // steps, as the uninterrupted one did.
  EXPECT_EQ(finished.report.at("timing").at("lane_steps"),
            uninterrupted.report.at("timing").at("lane_steps"));
  fs::remove_all(folder);
}

TEST(TunePlan, RefusesWithEveryProblemWhenAskedAndTheFirstOtherwise) {
  json config = short_run();
  config["seed"] = -1;
  config["population"] = 0;
  PlanHooks every;
  every.every_problem = true;
  try {
    (void)plan(given(config), every);
    FAIL() << "planned a bad request";
  } catch (const UsageError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find('\n'), std::string::npos) << text;
    EXPECT_NE(text.find("seed"), std::string::npos) << text;
    EXPECT_NE(text.find("population"), std::string::npos) << text;
  }
  try {
    (void)plan(given(config), {});
    FAIL() << "planned a bad request";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tuner::app
