// The oneTBB evaluator: the same results at any thread count, failures isolated per episode.
#include "tuner/evaluator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "support/double_integrator.hpp"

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

EvaluationProblem problem() {
  EvaluationProblem p;
  p.controller = std::make_shared<PdFactory>();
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

TEST(TbbEvaluator, GivesBitIdenticalResultsAtOneTwoAndFourThreads) {
  const EvaluationProblem p = problem();
  const Batch batch = candidates(30);
  BatchResult reference;
  make_tbb_evaluator(1)->evaluate_batch(p, batch, reference);
  for (int threads : {2, 4}) {
    BatchResult r;
    auto evaluator = make_tbb_evaluator(threads);
    // At most the cores this process may use (what an evaluator of "all cores" has).
    EXPECT_EQ(evaluator->threads(), std::min(threads, make_tbb_evaluator(0)->threads()));
    evaluator->evaluate_batch(p, batch, r);
    ASSERT_EQ(r.costs.size(), 30u);
    for (std::size_t i = 0; i < r.costs.size(); ++i)
      EXPECT_EQ(r.costs[i], reference.costs[i]) << "candidate " << i << " at " << threads;
    for (std::size_t j = 0; j < r.episodes.size(); ++j)
      EXPECT_EQ(r.episodes[j].metrics.ise, reference.episodes[j].metrics.ise);
    EXPECT_EQ(r.steps, reference.steps);
  }
}

TEST(TbbEvaluator, EachSlotHoldsItsOwnCandidateAndScenario) {
  const EvaluationProblem p = problem();
  const Batch batch = candidates(8);
  BatchResult r;
  make_tbb_evaluator(2)->evaluate_batch(p, batch, r);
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
  make_tbb_evaluator(2)->evaluate_batch(p, candidates(6), r);
  EXPECT_EQ(r.episodes[6].status, EpisodeStatus::failed);
  EXPECT_NE(r.episodes[6].message.find("kp must not be negative"), std::string::npos);
  EXPECT_EQ(r.costs[3], kFailedCost);
  for (std::size_t i : {0u, 1u, 2u, 4u, 5u}) EXPECT_LT(r.costs[i], kFallCostBase);
}

}  // namespace
}  // namespace tuner
