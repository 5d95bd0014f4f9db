// The oneTBB evaluator: the same results at any thread count, failures isolated per episode.
#include "tuner/evaluator.hpp"

#include <gtest/gtest.h>
#include <sched.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "support/double_integrator.hpp"
#include "support/scoped_env.hpp"

namespace tuner {
namespace {

// Va = -g0 (x - x_d) - g1 x_dot on a double integrator; g0 < 0 throws (a plugin fault).
class PdFactory final : public ControllerFactory {
 public:
  ParameterList parameters() const override {
    return {{"kp", 1, 0, 10, "", ""}, {"kd", 1, 0, 10, "", ""}};
  }
  std::unique_ptr<Controller> create(std::span<const double> g,
                                     const ControllerSetup&) const override {
    if (g[0] < 0) throw std::invalid_argument("kp must not be negative");
    struct Pd final : Controller {
      double kp, kd;
      double update(double, const State& s, const Reference& r) override {
        return -kp * (s[kX] - r.value) - kd * s[kXDot];
      }
    };
    auto c = std::make_unique<Pd>();
    c->kp = g[0];
    c->kd = g[1];
    return c;
  }
};

// PdFactory's controllers, each created only once `wanted` threads have come to create one (or 30 s
// after the factory was made): the threads a batch really ran on are counted, and a batch that
// fewer threads than wanted evaluate is seen (it waits out the 30 s once, then goes on).
class ThreadCountingFactory final : public ControllerFactory {
 public:
  explicit ThreadCountingFactory(std::size_t wanted)
      : wanted_(wanted), deadline_(std::chrono::steady_clock::now() + std::chrono::seconds(30)) {}
  ParameterList parameters() const override { return pd_.parameters(); }
  std::unique_ptr<Controller> create(std::span<const double> g,
                                     const ControllerSetup& setup) const override {
    {
      std::unique_lock lock(mutex_);
      threads_.insert(std::this_thread::get_id());
      came_.notify_all();
      came_.wait_until(lock, deadline_, [&] { return threads_.size() >= wanted_; });
    }
    return pd_.create(g, setup);
  }
  std::size_t threads_seen() const {
    const std::lock_guard lock(mutex_);
    return threads_.size();
  }

 private:
  PdFactory pd_;
  std::size_t wanted_;
  std::chrono::steady_clock::time_point deadline_;
  mutable std::mutex mutex_;
  mutable std::condition_variable came_;
  mutable std::set<std::thread::id> threads_;
};

EvaluationProblem problem(
    std::shared_ptr<const ControllerFactory> controller = std::make_shared<PdFactory>()) {
  EvaluationProblem p;
  p.controller = std::move(controller);
  p.model = std::make_shared<testing::DoubleIntegrator>();
  Scenario step;
  step.name = "step";
  step.duration = 2.0;
  Scenario sine = step;
  sine.name = "sine";
  sine.reference.kind = ReferenceProfile::Kind::sine;
  sine.reference.amplitude = 0.5;
  sine.reference.omega = 2.0;
  p.cases = {{step, p.model}, {sine, p.model}};
  return p;
}

Batch candidates(std::size_t n) {
  Batch b(n, 2);
  for (std::size_t i = 0; i < n; ++i) {
    b.row(i)[0] = 0.5 + 0.37 * static_cast<double>(i);
    b.row(i)[1] = 0.2 + 0.11 * static_cast<double>(i % 7);
  }
  b.row(3)[0] = -1.0;  // this candidate's controller throws
  return b;
}

// One batch on a fresh evaluator of `threads` prepared with `p`.
void evaluate(int threads, const EvaluationProblem& p, const Batch& batch, BatchResult& result) {
  const auto evaluator = make_tbb_evaluator(threads);
  evaluator->prepare_local(p);
  evaluator->evaluate_batch(batch, result);
}

// The cores this process may run on, as the kernel says (not as oneTBB does).
int cores_of_this_process() {
  cpu_set_t set;
  CPU_ZERO(&set);
  return ::sched_getaffinity(0, sizeof set, &set) == 0 ? CPU_COUNT(&set) : 1;
}

TEST(TbbEvaluator, UsesAtMostTheCoresOfThisProcessUnlessOversubscriptionIsAllowed) {
  const int cores = cores_of_this_process();
  EXPECT_EQ(make_tbb_evaluator(0)->threads(), cores);
  EXPECT_EQ(make_tbb_evaluator(cores + 3)->threads(), cores);
  const testing::ScopedEnv oversubscribe("TUNER_TEST_OVERSUBSCRIBE", "1");
  EXPECT_EQ(make_tbb_evaluator(cores + 3)->threads(), cores + 3);
  EXPECT_EQ(make_tbb_evaluator(0)->threads(), cores);
}

// With oversubscription allowed (the test hook), so that 2 and 4 threads are 2 and 4 on any
// machine: each batch runs on exactly the threads the evaluator says, with the same bits.
TEST(TbbEvaluator, GivesBitIdenticalResultsAtOneTwoAndFourThreads) {
  const testing::ScopedEnv oversubscribe("TUNER_TEST_OVERSUBSCRIBE", "1");
  const Batch batch = candidates(30);
  BatchResult reference;
  evaluate(1, problem(), batch, reference);
  for (int threads : {1, 2, 4}) {
    BatchResult r;
    const auto counting = std::make_shared<ThreadCountingFactory>(threads);
    auto evaluator = make_tbb_evaluator(threads);
    EXPECT_EQ(evaluator->threads(), threads);
    evaluator->prepare_local(problem(counting));
    evaluator->evaluate_batch(batch, r);
    EXPECT_EQ(counting->threads_seen(), static_cast<std::size_t>(threads)) << "threads ran";
    ASSERT_EQ(r.costs.size(), 30u);
    for (std::size_t i = 0; i < r.costs.size(); ++i)
      EXPECT_EQ(r.costs[i], reference.costs[i]) << "candidate " << i << " at " << threads;
    for (std::size_t j = 0; j < r.episodes.size(); ++j)
      EXPECT_EQ(r.episodes[j].metrics.ise, reference.episodes[j].metrics.ise);
    EXPECT_EQ(r.steps, reference.steps);
  }
}

// The best candidate's re-simulation, verification and margins run as jobs on the evaluator's
// threads: every job runs even when some throw, the first thrower by index is the one rethrown,
// a 1-thread evaluator runs them all on one thread, and a 2-thread one runs two at once.
TEST(TbbEvaluator, RunsJobsOnItsThreadsAndRethrowsTheFirstFailureAfterAll) {
  const testing::ScopedEnv oversubscribe("TUNER_TEST_OVERSUBSCRIBE", "1");
  for (int threads : {1, 2}) {
    auto evaluator = make_tbb_evaluator(threads);
    std::mutex m;
    std::condition_variable met;
    int arrived = 0;
    int met_in_time = 0;  // of jobs 0 and 1, those whose partner came while they waited
    std::set<std::thread::id> seen;
    std::vector<int> ran(6, 0);
    std::vector<std::function<void()>> jobs;
    for (int j = 0; j < 6; ++j)
      jobs.emplace_back([&, j] {
        std::unique_lock lock(m);
        seen.insert(std::this_thread::get_id());
        ran[static_cast<std::size_t>(j)] = 1;
        if (threads == 2 && j < 2) {  // jobs 0 and 1 wait for each other (bounded)
          ++arrived;
          met.notify_all();
          if (met.wait_for(lock, std::chrono::seconds(5), [&] { return arrived == 2; }))
            ++met_in_time;
        }
        if (j == 3 || j == 5) throw std::runtime_error("job " + std::to_string(j));
      });
    try {
      evaluator->run_jobs(jobs);
      ADD_FAILURE() << "no exception at " << threads << " threads";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "job 3");
    }
    EXPECT_EQ(ran, std::vector<int>(6, 1)) << threads << " threads";
    if (threads == 1) EXPECT_EQ(seen.size(), 1u);
    if (threads == 2) EXPECT_EQ(met_in_time, 2) << "jobs 0 and 1 did not run at the same time";
  }
}

TEST(TbbEvaluator, EachSlotHoldsItsOwnCandidateAndScenario) {
  const EvaluationProblem p = problem();
  const Batch batch = candidates(8);
  BatchResult r;
  evaluate(2, p, batch, r);
  ASSERT_EQ(r.episodes.size(), 16u);
  for (std::size_t i = 0; i < 8; ++i)
    for (std::size_t j = 0; j < 2; ++j) {
      const EpisodeResult serial = evaluate_episode(p, batch.row(i), p.cases[j]);
      EXPECT_EQ(r.episodes[i * 2 + j].metrics.ise, serial.metrics.ise);
    }
  // The mean of two scenario costs, combined serially.
  EXPECT_DOUBLE_EQ(r.costs[0], 0.5 * (r.episodes[0].metrics.ise + r.episodes[1].metrics.ise));
}

TEST(TbbEvaluator, AThrowingControllerFailsOnlyItsCandidate) {
  const EvaluationProblem p = problem();
  BatchResult r;
  evaluate(2, p, candidates(6), r);
  EXPECT_EQ(r.episodes[6].status, EpisodeStatus::failed);
  EXPECT_NE(r.episodes[6].message.find("kp must not be negative"), std::string::npos);
  EXPECT_EQ(r.costs[3], kFailedCost);
  for (std::size_t i : {0u, 1u, 2u, 4u, 5u}) EXPECT_LT(r.costs[i], kFallCostBase);
}

// A slice is what every backend evaluates: its episodes are the batch's, at the slice's offset.
TEST(EvaluateSlice, WritesTheEpisodesOfItsCandidatesAsTheWholeBatchDoes) {
  const EvaluationProblem p = problem();
  const Batch batch = candidates(9);
  BatchResult whole;
  evaluate(2, p, batch, whole);
  std::vector<EpisodeResult> slice(4 * 2);
  evaluate_slice(p, batch, 3, 7, slice);
  for (std::size_t k = 0; k < slice.size(); ++k) {
    EXPECT_EQ(slice[k].status, whole.episodes[6 + k].status) << k;
    EXPECT_EQ(slice[k].metrics.ise, whole.episodes[6 + k].metrics.ise) << k;
    EXPECT_EQ(slice[k].steps, whole.episodes[6 + k].steps) << k;
  }
  EXPECT_EQ(slice[0].status, EpisodeStatus::failed);  // candidate 3 throws
  EXPECT_EQ(lane_group_size(), kLaneWidth);  // slices of a lane problem begin at multiples of 8
}

// PdFactory's controllers, recording the kp of each one created, in the order they are.
class CreationRecordingFactory final : public ControllerFactory {
 public:
  ParameterList parameters() const override { return pd_.parameters(); }
  std::unique_ptr<Controller> create(std::span<const double> g,
                                     const ControllerSetup& setup) const override {
    {
      const std::lock_guard lock(mutex_);
      created_.push_back(g[0]);
    }
    return pd_.create(g, setup);
  }
  std::vector<double> created() const {
    const std::lock_guard lock(mutex_);
    return created_;
  }

 private:
  PdFactory pd_;
  mutable std::mutex mutex_;
  mutable std::vector<double> created_;
};

// On one thread the tasks run in their start order: the episodes forecast longest go first.
TEST(EvaluateSlice, StartsTheEpisodesForecastLongestFirst) {
  const auto factory = std::make_shared<CreationRecordingFactory>();
  EvaluationProblem p = problem(factory);
  p.cases.resize(1);
  const Batch batch = candidates(4);
  std::vector<EpisodeResult> out(4);
  const std::vector<std::size_t> forecast{10, 30, 20, 40};
  tbb::task_arena(1).execute([&] { evaluate_slice(p, batch, 0, 4, out, forecast); });
  EXPECT_EQ(factory->created(), (std::vector<double>{batch.row(3)[0], batch.row(1)[0],
                                                     batch.row(2)[0], batch.row(0)[0]}));
}

// The forecast decides when a result is ready, never what it is: the same episodes at 1 and 2
// threads with any forecast, and as the evaluator gives them batch after batch.
TEST(EvaluateSlice, GivesTheSameEpisodesWhateverTheForecast) {
  const EvaluationProblem p = problem();
  const Batch batch = candidates(9);
  BatchResult whole;
  evaluate(1, p, batch, whole);
  const std::vector<std::size_t> reversed{1,  2,  3,  4,  5,  6,  7,  8,  9,
                                          10, 11, 12, 13, 14, 15, 16, 17, 18};
  for (int threads : {1, 2}) {
    std::vector<EpisodeResult> out(18);
    tbb::task_arena(threads).execute([&] { evaluate_slice(p, batch, 0, 9, out, reversed); });
    for (std::size_t k = 0; k < out.size(); ++k) {
      EXPECT_EQ(out[k].status, whole.episodes[k].status) << k;
      EXPECT_EQ(out[k].steps, whole.episodes[k].steps) << k;
      EXPECT_EQ(out[k].metrics.ise, whole.episodes[k].metrics.ise) << k;
    }
  }
  const auto evaluator = make_tbb_evaluator(2);
  evaluator->prepare_local(p);
  BatchResult again;
  for (int round = 0; round < 3; ++round) {  // the 2nd and 3rd batches run with a forecast
    evaluator->evaluate_batch(batch, again);
    for (std::size_t k = 0; k < again.episodes.size(); ++k)
      EXPECT_EQ(again.episodes[k].metrics.ise, whole.episodes[k].metrics.ise) << round << k;
    EXPECT_EQ(again.costs, whole.costs) << round;
  }
}

TEST(EvaluateSlice, RefusesAnOutputOfAnotherSizeOrASliceOutsideTheBatch) {
  const EvaluationProblem p = problem();
  const Batch batch = candidates(5);
  std::vector<EpisodeResult> out(3);
  EXPECT_THROW(evaluate_slice(p, batch, 0, 2, out), std::invalid_argument);
  out.resize(4);
  EXPECT_THROW(evaluate_slice(p, batch, 4, 6, out), std::invalid_argument);
  EXPECT_NO_THROW(evaluate_slice(p, batch, 3, 5, out));
}

TEST(TbbEvaluator, AnUnpreparedEvaluatorRefusesABatchAndHasNoProblem) {
  const auto evaluator = make_tbb_evaluator(1);
  EXPECT_FALSE(evaluator->prepared());
  BatchResult r;
  EXPECT_THROW(evaluator->evaluate_batch(candidates(4), r), std::logic_error);
  EXPECT_THROW(evaluator->problem(), std::logic_error);
  evaluator->prepare_local(problem());
  EXPECT_TRUE(evaluator->prepared());
  EXPECT_EQ(evaluator->problem().cases.size(), 2u);
}

}  // namespace
}  // namespace tuner
