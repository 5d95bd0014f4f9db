// What tune() checks in what an optimizer hands it (batch_check.hpp), and what it refuses.
#include "tuner/batch_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "support/double_integrator.hpp"
#include "tuner/error.hpp"
#include "tuner/tuning.hpp"

namespace tuner {
namespace {

BatchSpec space() { return {"test-opt", {{0.0, -1.0}, {1.0, 1.0}}, {"kp", "kd"}}; }

Batch good(std::size_t n) {
  Batch b(n, 2);
  for (std::size_t i = 0; i < n; ++i) {
    b.row(i)[0] = 0.5;
    b.row(i)[1] = 0.0;
  }
  return b;
}

// The RunError's message; fails the test if none is thrown.
std::string run_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const RunError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no RunError";
  return "";
}

TEST(BatchCheck, AGoodBatchAndTheBoxEdgesPass) {
  Batch b = good(3);
  b.row(0)[0] = 0.0;  // on the bounds is inside
  b.row(2)[1] = 1.0;
  EXPECT_NO_THROW(check_batch(b, space(), 4));
}

TEST(BatchCheck, EachDefectNamesTheOptimizerIterationRowColumnAndBound) {
  struct Case {
    const char* what;
    std::function<void(Batch&)> spoil;
    const char* message;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Case cases[] = {
      {"empty", [](Batch& b) { b.resize(0, 2); },
       "optimizer 'test-opt' asked for an empty batch at iteration 4"},
      {"wide", [](Batch& b) { b.resize(3, 3); },
       "optimizer 'test-opt' at iteration 4 gave rows of 3 values for a box of 2 (row 0, column "
       "2)"},
      {"narrow", [](Batch& b) { b.resize(3, 1); }, "gave rows of 1 values for a box of 2"},
      {"nan", [&](Batch& b) { b.row(2)[1] = nan; }, "row 2, column 1 (kd) is nan, not a finite"},
      {"-inf", [](Batch& b) { b.row(1)[0] = -HUGE_VAL; }, "row 1, column 0 (kp) is -inf"},
      {"low", [](Batch& b) { b.row(1)[1] = -1.5; },
       "at iteration 4: row 1, column 1 (kd) = -1.5 is below the lower bound -1"},
      {"high", [](Batch& b) { b.row(0)[0] = std::nextafter(1.0, 2.0); },
       "row 0, column 0 (kp) = 1.0000000000000002 is above the upper bound 1"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    Batch b = good(3);
    c.spoil(b);
    const std::string m = run_error([&] { check_batch(b, space(), 4); });
    EXPECT_NE(m.find(c.message), std::string::npos) << m;
  }
}

TEST(BatchCheck, TheFirstBadCellIsNamedAndColumnsWithoutNamesByNumber) {
  Batch b = good(4);
  b.row(3)[0] = 7.0;
  b.row(1)[1] = 5.0;
  BatchSpec unnamed = space();
  unnamed.names.clear();
  const std::string m = run_error([&] { check_batch(b, unnamed, 0); });
  EXPECT_NE(m.find("row 1, column 1 = 5 is above the upper bound 1"), std::string::npos) << m;
}

TEST(BatchCheck, ProgressAndOrder) {
  EXPECT_NO_THROW(check_progress(space(), kMaxAsksPerIteration - 1, 3));
  const std::string m = run_error([&] { check_progress(space(), kMaxAsksPerIteration, 3); });
  EXPECT_NE(m.find("asked for 1000 batches without completing an iteration (iteration() stayed "
                   "at 3"),
            std::string::npos)
      << m;
  EXPECT_NO_THROW(check_iteration_order(space(), kNoIteration, 0));
  EXPECT_NO_THROW(check_iteration_order(space(), 2, 3));
  EXPECT_NE(run_error([&] { check_iteration_order(space(), 5, 3); }).find("went back from 5 to 3"),
            std::string::npos);
}

// A scripted optimizer for tune(): `batch_size` candidates per ask, the iteration advancing
// every `asks_per_iteration` tells (0: never), spoiling the batch of ask number `spoil_at`.
class Scripted final : public Optimizer {
 public:
  std::size_t batch_size = 3, asks_per_iteration = 1, total = 5, spoil_at = 0, asks = 0, told = 0;
  const Batch& ask() override {
    ++asks;
    batch_ = good(batch_size);
    if (asks == spoil_at) batch_.row(0)[0] = 2.0;
    return batch_;
  }
  void tell(std::span<const double>) override { ++told; }
  std::size_t iteration() const override {
    if (told == 0 || asks_per_iteration == 0) return 0;
    return (told - 1) / asks_per_iteration;
  }
  std::size_t total_iterations() const override { return total; }

 private:
  Batch batch_;
};

class Tune : public ::testing::Test {
 protected:
  Tune() : evaluator_(make_tbb_evaluator(2)) {
    struct Zero final : ControllerFactory {
      ParameterList parameters() const override { return {}; }
      std::unique_ptr<Controller> create(std::span<const double>,
                                         const ControllerSetup&) const override {
        auto f = [](double) { return 0.0; };
        return std::make_unique<testing::OpenLoop<decltype(f)>>(f);
      }
    };
    problem_.controller = std::make_shared<Zero>();
    problem_.model = std::make_shared<testing::DoubleIntegrator>();
    Scenario s;
    s.name = "step";
    s.duration = 0.01;
    problem_.cases = {{s, problem_.model}};
  }
  // The problem as the test has made it so far.
  TuningResult run(Scripted& o, const TuningBudget& budget = {}) {
    evaluator_->prepare_local(problem_);
    return tune(o, space(), *evaluator_, budget);
  }
  std::unique_ptr<Evaluator> evaluator_;
  EvaluationProblem problem_;
};

TEST_F(Tune, ABadBatchStopsTheRunBeforeItIsEvaluated) {
  Scripted o;
  o.spoil_at = 3;
  const std::string m = run_error([&] { run(o); });
  EXPECT_NE(m.find("optimizer 'test-opt' at iteration 2: row 0, column 0 (kp) = 2"),
            std::string::npos)
      << m;
  EXPECT_EQ(o.told, 2u);  // the bad batch was never told, so never evaluated
}

TEST_F(Tune, AnOptimizerThatNeverAdvancesIsStoppedAfterTheBoundedNumberOfAsks) {
  Scripted o;
  o.asks_per_iteration = 0;
  const std::string m = run_error([&] { run(o); });
  EXPECT_NE(m.find("asked for 1000 batches without completing an iteration"), std::string::npos)
      << m;
  EXPECT_EQ(o.asks, kMaxAsksPerIteration + 1);  // the initial population, then 1000 more
}

TEST_F(Tune, TwoAsksPerIterationAreFine) {
  Scripted o;
  o.asks_per_iteration = 2;
  const TuningResult r = run(o);
  EXPECT_EQ(r.stop_reason, "iterations");
  EXPECT_EQ(r.history.size(), 6u);  // iterations 0 to 5
}

TEST_F(Tune, RefusesAProblemWithoutScenarioAndAnOptimizerFinishedBeforeItsFirstTell) {
  Scripted o;
  problem_.cases.clear();
  EXPECT_THROW(run(o), UsageError);
  EXPECT_EQ(o.asks, 0u);
  problem_.cases.push_back({Scenario{}, problem_.model});
  o.total = 0;
  const std::string m = run_error([&] { run(o); });
  EXPECT_NE(m.find("finished before evaluating any candidate"), std::string::npos) << m;
}

TEST_F(Tune, TheBudgetIsNeverExceededAndWholeBatchesStopShortOfIt) {
  Scripted o;
  o.total = 100;
  TuningBudget budget;
  budget.max_evaluations = 10;  // batches of 3: 9 fit, a fourth would make 12
  const TuningResult r = run(o, budget);
  EXPECT_EQ(r.evaluations, 9u);
  EXPECT_EQ(r.stop_reason, "evaluations");
  budget.max_evaluations = 2;  // not even the first batch
  Scripted small;
  EXPECT_THROW(run(small, budget), UsageError);
}

TEST_F(Tune, ARunInWhichEveryEpisodeFailedIsFailed) {
  struct Throwing final : ControllerFactory {
    ParameterList parameters() const override { return {}; }
    std::unique_ptr<Controller> create(std::span<const double>,
                                       const ControllerSetup&) const override {
      throw std::runtime_error("no");
    }
  };
  problem_.controller = std::make_shared<Throwing>();
  Scripted o;
  const TuningResult r = run(o);
  EXPECT_EQ(r.status, TuningStatus::failed);
  EXPECT_EQ(r.failed_episodes, r.episodes);
  ASSERT_FALSE(r.failures.empty());
  EXPECT_EQ(r.failures.front(), "creating the controller: no");
}

}  // namespace
}  // namespace tuner
