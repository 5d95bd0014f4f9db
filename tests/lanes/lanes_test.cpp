// Lanes against the scalar path (docs/design.md, Lanes): for every bundled plant/controller pair
// with lanes, a full and a partial lane group in which some candidates fall, one fails at
// creation and the others run to the end; a controller without lanes beside the lane plant; a
// group whose lane controller throws; the same batch at 1 and 2 threads.
#include "tuner/lanes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "ismc.hpp"
#include "lqr.hpp"
#include "mismc.hpp"
#include "state_feedback.hpp"
#include "support/bits.hpp"
#include "support/linear_plant.hpp"
#include "support/scoped_env.hpp"
#include "tuner/evaluator.hpp"
#include "tuner/metric_table.hpp"
#include "twsb.hpp"

namespace tuner {
namespace {

// A lane's metrics are the scalar episode's bits: the bundled lane plant computes the scalar
// plant's operations in its order, its sin and cos included (twsb_equations.hpp), the lane laws
// give the scalar laws' bits, and the lane runner sums each metric as the scalar accumulator does.
// Any difference (an ulp of a sin, a step missed, a sample counted twice) fails.
void expect_same_metric(double lane, double scalar, const std::string& what) {
  EXPECT_EQ(test_support::bits_of(lane), test_support::bits_of(scalar))
      << what << ": lanes " << lane << ", scalar " << scalar;
}

void expect_same_episode(const EpisodeResult& lane, const EpisodeResult& scalar,
                         const std::string& what) {
  EXPECT_EQ(lane.status, scalar.status) << what << ": " << lane.message << " | " << scalar.message;
  EXPECT_EQ(lane.steps, scalar.steps) << what;
  EXPECT_EQ(lane.end_time, scalar.end_time) << what;
  EXPECT_EQ(lane.message, scalar.message) << what;
  EXPECT_EQ(lane.ended_by, scalar.ended_by) << what;
  const EpisodeMetrics& a = lane.metrics;
  const EpisodeMetrics& b = scalar.metrics;
  expect_same_metric(a.ise, b.ise, what + " ise");
  expect_same_metric(a.iae, b.iae, what + " iae");
  expect_same_metric(a.itae, b.itae, what + " itae");
  expect_same_metric(a.ise_watched, b.ise_watched, what + " ise_watched");
  expect_same_metric(a.max_abs_watched, b.max_abs_watched, what + " max_abs_watched");
  expect_same_metric(a.control_effort, b.control_effort, what + " control_effort");
  expect_same_metric(a.max_abs_u, b.max_abs_u, what + " max_abs_u");
  expect_same_metric(a.max_abs_u_commanded, b.max_abs_u_commanded, what + " max_abs_u_commanded");
  expect_same_metric(a.total_variation_u, b.total_variation_u, what + " total_variation_u");
  expect_same_metric(a.final_abs_error, b.final_abs_error, what + " final_abs_error");
  expect_same_metric(a.tail_abs_error, b.tail_abs_error, what + " tail_abs_error");
  EXPECT_EQ(a.settled, b.settled) << what << " settled";
  EXPECT_EQ(a.settling_time.has_value(), b.settling_time.has_value()) << what;
  if (a.settling_time && b.settling_time) EXPECT_EQ(*a.settling_time, *b.settling_time) << what;
  EXPECT_EQ(a.overshoot.has_value(), b.overshoot.has_value()) << what;
  if (a.overshoot && b.overshoot) expect_same_metric(*a.overshoot, *b.overshoot, what + " os");
}

// The nominal robot with a 0.1 s push at 0.5 s and a voltage limit (0: none).
std::shared_ptr<const Plant> twsb_plant(double force, double vmax) {
  twsb::TwsbParameters p;
  p.F = force;
  p.F_start = 0.5;
  p.F_duration = 0.1;
  p.Vmax = vmax;
  return std::make_shared<twsb::TwsbPlant>(p);
}

Scenario step_scenario(double amplitude) {
  Scenario s;
  s.name = "step";
  s.duration = 2.0;
  s.reference.amplitude = amplitude;
  s.initial = State(4);
  s.terminal_limit = 0.5;
  return s;
}

// The 1 m step and a pushed 0.3 m step (10 N), both with the voltage limit `vmax` (0: none),
// the nominal robot as the model.
EvaluationProblem twsb_problem(std::shared_ptr<const ControllerFactory> controller,
                               double vmax = 24.0) {
  EvaluationProblem p;
  p.controller = std::move(controller);
  p.model = twsb_plant(0.0, 0.0);
  p.cases = {{step_scenario(1.0), twsb_plant(0.0, vmax)},
             {step_scenario(0.3), twsb_plant(10.0, vmax)}};
  p.cases[1].scenario.name = "pushed";
  p.lanes = true;
  return p;
}

// n candidates (11: a full group and a partial one), each the defaults changed by vary(i, g).
template <class Vary>
Batch candidates(const ParameterList& params, std::size_t n, Vary vary) {
  const std::vector<double> d = default_values(params);
  Batch b(n, d.size());
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> g = d;
    vary(i, g);
    for (std::size_t j = 0; j < g.size(); ++j) b.row(i)[j] = g[j];
  }
  return b;
}

// Every scenario of the batch on lanes (11 candidates through 8 lanes: the ones that fall or are
// refused make room for the next while the others run on, at their own times) and every episode
// on the scalar path: the same results; and the batch has episodes of each outcome (completed,
// fell, failed), so that each kind of lane ending was compared.
void expect_lanes_match_scalar_in_every_outcome(const EvaluationProblem& problem,
                                                const Batch& batch) {
  ASSERT_TRUE(lanes_available(problem)) << "the problem offers no lanes";
  const std::size_t cases = problem.cases.size();
  std::vector<EpisodeResult> lanes(batch.size() * cases);
  for (std::size_t j = 0; j < cases; ++j)
    EXPECT_TRUE(evaluate_lane_group(problem, batch, 0, batch.size(), j, lanes))
        << problem.cases[j].scenario.name << " did not run on lanes";
  std::size_t completed = 0, fell = 0, failed = 0;
  for (std::size_t i = 0; i < batch.size(); ++i)
    for (std::size_t j = 0; j < cases; ++j) {
      const EpisodeResult scalar = evaluate_episode(problem, batch.row(i), problem.cases[j]);
      expect_same_episode(lanes[i * cases + j], scalar,
                          "candidate " + std::to_string(i) + ", " + problem.cases[j].scenario.name);
      completed += scalar.status == EpisodeStatus::completed;
      fell += scalar.status == EpisodeStatus::fell;
      failed += scalar.status == EpisodeStatus::failed;
    }
  EXPECT_GT(completed, 0u);
  EXPECT_GT(fell, 0u);
  EXPECT_GT(failed, 0u);
}

TEST(Lanes, IsmcOnTwsbGivesTheScalarPathsBits) {
  const auto factory = std::make_shared<ismc::IsmcFactory>();
  // Every third candidate's theta loop pushes the wrong way (falls); candidate 5 has phi <= 0
  // (refused at creation); the rest are the defaults, slightly varied.
  const Batch batch = candidates(factory->parameters(), 11, [](std::size_t i, auto& g) {
    for (double& v : g) v *= 1.0 + 0.01 * static_cast<double>(i % 4);
    if (i % 3 == 1) g[6] = -400.0;  // l1_theta
    if (i == 5) g[8] = 0.0;         // phi
  });
  expect_lanes_match_scalar_in_every_outcome(twsb_problem(factory, 0.0), batch);
}

TEST(Lanes, MismcOnTwsbGivesTheScalarPathsBits) {
  const auto factory = std::make_shared<mismc::MismcFactory>();
  // As for ismc, with learning rates from 1e-5 to 1 (the fast ones move the weights to their
  // limit within the episode) and candidate 4's weight limit below its initial weight (refused).
  const Batch batch = candidates(factory->parameters(), 11, [](std::size_t i, auto& g) {
    for (std::size_t j = 0; j < kSlidingModeParameterCount; ++j)
      g[j] *= 1.0 + 0.01 * static_cast<double>(i % 4);
    g[9] = std::pow(10.0, -5.0 + 0.5 * static_cast<double>(i % 11));  // gamma
    if (i % 3 == 1) g[6] = -400.0;                                    // l1_theta
    if (i == 4) g[10] = 0.5;                                          // weight_limit < 1
  });
  expect_lanes_match_scalar_in_every_outcome(twsb_problem(factory, 0.0), batch);
}

TEST(Lanes, StateFeedbackOnTwsbGivesTheScalarPathsBits) {
  const auto factory = std::make_shared<state_feedback::StateFeedbackFactory>();
  // A positive tilt gain cannot hold the robot up (falls); candidate 7 has a gain that is NaN.
  const Batch batch = candidates(factory->parameters(), 11, [](std::size_t i, auto& g) {
    for (double& v : g) v *= 1.0 + 0.05 * static_cast<double>(i % 5);
    if (i % 4 == 2) g[2] = 100.0;     // k_theta
    if (i == 7) g[0] = std::nan("");  // refused: not a finite number
  });
  expect_lanes_match_scalar_in_every_outcome(twsb_problem(factory), batch);
}

TEST(Lanes, TerminalWindowsEndTheSameStepOnLanesAndScalar) {
  // A window on x that the 1 m step passes (x >= 0.8 m: condition 1, after |theta|) and one on
  // the tilt's negative side (theta <= -0.12 rad: condition 2), which the stiffer candidates'
  // first lean back reaches: each lane must end on the scalar path's step and condition.
  const auto factory = std::make_shared<state_feedback::StateFeedbackFactory>();
  EvaluationProblem problem = twsb_problem(factory);
  for (ScenarioCase& c : problem.cases)
    c.scenario.terminal_bounds = {{0, -1e300, 0.8, 1}, {2, -0.12, 1e300, 2}};
  const Batch batch = candidates(factory->parameters(), 11, [](std::size_t i, auto& g) {
    for (double& v : g) v *= 1.0 + 0.15 * static_cast<double>(i % 5);
    if (i % 4 == 2) g[2] = 100.0;     // k_theta: falls
    if (i == 7) g[0] = std::nan("");  // refused: not a finite number
  });
  std::size_t by_window = 0;
  const std::size_t cases = problem.cases.size();
  std::vector<EpisodeResult> lanes(batch.size() * cases);
  for (std::size_t j = 0; j < cases; ++j)
    ASSERT_TRUE(evaluate_lane_group(problem, batch, 0, batch.size(), j, lanes));
  for (std::size_t i = 0; i < batch.size(); ++i)
    for (std::size_t j = 0; j < cases; ++j) {
      const EpisodeResult scalar = evaluate_episode(problem, batch.row(i), problem.cases[j]);
      expect_same_episode(lanes[i * cases + j], scalar, "candidate " + std::to_string(i));
      by_window += scalar.status == EpisodeStatus::fell && scalar.ended_by > 0;
    }
  EXPECT_GT(by_window, 0u);  // the windows were met, not only the fall angle
}

TEST(Lanes, LqrOnTwsbGivesTheScalarPathsBits) {
  const auto factory = std::make_shared<lqr::LqrFactory>();
  // A cheap voltage (small r) and a heavy position weight saturate the 24 V limit and fall on
  // the 1 m step; candidate 4 has a weight of 0 (refused).
  const Batch batch = candidates(factory->parameters(), 11, [](std::size_t i, auto& g) {
    g[0] *= std::pow(3.0, static_cast<double>(i % 5));  // q_x
    if (i % 5 == 4) g[4] = 1e-3;                        // r
    if (i == 4) g[1] = 0.0;                             // q_x_dot
  });
  expect_lanes_match_scalar_in_every_outcome(twsb_problem(factory), batch);
}

// A user's controller with no lanes: the API 3 way of writing one, nothing about lanes.
class PlainStateFeedbackFactory final : public ControllerFactory {
 public:
  ParameterList parameters() const override {
    return state_feedback::StateFeedbackFactory().parameters();
  }
  std::unique_ptr<Controller> create(std::span<const double> g,
                                     const ControllerSetup&) const override {
    struct Plain final : Controller {
      State k;
      double update(double, const State& s, const Reference& r) override {
        return -(k[0] * (s[0] - r.value) + k[1] * s[1] + k[2] * s[2] + k[3] * s[3]);
      }
    };
    auto c = std::make_unique<Plain>();
    c->k = State{g[0], g[1], g[2], g[3]};
    return c;
  }
};

TEST(Lanes, AControllerWithoutLanesRunsOnTheScalarPathBesideALanePlant) {
  const EvaluationProblem problem = twsb_problem(std::make_shared<PlainStateFeedbackFactory>());
  EXPECT_FALSE(lanes_available(problem));
  const Batch batch = candidates(problem.controller->parameters(), 3, [](std::size_t, auto&) {});
  std::vector<EpisodeResult> out(batch.size() * problem.cases.size());
  EXPECT_FALSE(evaluate_lane_group(problem, batch, 0, batch.size(), 0, out));
  const EpisodeResult scalar = evaluate_episode(problem, batch.row(2), problem.cases[0]);
  EXPECT_EQ(out[2 * problem.cases.size()].status, EpisodeStatus::completed);
  EXPECT_EQ(out[2 * problem.cases.size()].metrics.ise, scalar.metrics.ise);
}

TEST(Lanes, ALaneControllerRunsOnTheScalarPathBesideAPlantWithoutLanes) {
  EvaluationProblem p;
  p.controller = std::make_shared<state_feedback::StateFeedbackFactory>();
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, 0, 0;
  Eigen::VectorXd B(2);
  B << 0, 1;
  p.model = std::make_shared<testing::LinearPlant>(A, B);
  Scenario s = step_scenario(1.0);
  s.initial = State(2);
  s.terminal_limit = std::numeric_limits<double>::infinity();  // the plant has no terminal state
  p.cases = {{s, p.model}};
  p.lanes = true;
  EXPECT_FALSE(lanes_available(p));
  const ParameterList params = p.controller->parameters_for_model(*p.model);
  const Batch batch = candidates(params, 2, [](std::size_t, auto&) {});
  std::vector<EpisodeResult> out(2);
  EXPECT_FALSE(evaluate_lane_group(p, batch, 0, 2, 0, out));
  EXPECT_EQ(out[1].status, EpisodeStatus::completed);
  EXPECT_EQ(out[1].metrics.ise, evaluate_episode(p, batch.row(1), p.cases[0]).metrics.ise);
}

// A linear plant whose lanes are its scalar step lane by lane: on it a lane episode is the scalar
// episode bit for bit (state feedback's lane law gives the scalar law's bits), so that every
// metric the lane runner accumulates for all lanes at once can be compared exactly.
class ExactLanePlant final : public Plant, private PlantLanes {
 public:
  explicit ExactLanePlant(testing::LinearPlant inner) : inner_(std::move(inner)) {}
  const PlantShape& shape() const override { return inner_.shape(); }
  State derivative(const State& s, const PlantInput& in) const override {
    return inner_.derivative(s, in);
  }
  double disturbance(double t) const override { return inner_.disturbance(t); }
  double limit_input(double u) const override { return inner_.limit_input(u); }
  State step(const State& s, const PlantInput& in, double dt) const override {
    return inner_.step(s, in, dt);
  }
  const PlantLanes* lanes() const override { return this; }

 private:
  void step(const LaneState& s, const LaneValues& u, const LaneValues& disturbance, double dt,
            LaneState& next) const override {
    next.resize(s.size());
    for (std::size_t l = 0; l < kLaneWidth; ++l)
      next.set_lane(l, inner_.step(s.lane(l), {u[l], disturbance[l]}, dt));
  }
  void affine(const LaneState& s, const LaneValues& disturbance,
              LaneAffineModel& out) const override {
    out.f.resize(s.size());
    out.b.resize(s.size());
    for (std::size_t l = 0; l < kLaneWidth; ++l) {
      const AffineModel m = inner_.affine(s.lane(l), disturbance[l]);
      out.f.set_lane(l, m.f);
      out.b.set_lane(l, m.b);
    }
  }
  void limit_input(const LaneValues& commanded, LaneValues& u) const override {
    for (std::size_t l = 0; l < kLaneWidth; ++l) u[l] = inner_.limit_input(commanded[l]);
  }
  testing::LinearPlant inner_;
};

void expect_identical_metrics(const EpisodeMetrics& a, const EpisodeMetrics& b,
                              const std::string& what) {
  for (const MetricInfo& metric : metric_table())
    if (!metric.step_only())
      EXPECT_EQ(a.*metric.value, b.*metric.value) << what << ": " << metric.name;
  EXPECT_EQ(a.settling_time, b.settling_time) << what;
  EXPECT_EQ(a.overshoot, b.overshoot) << what;
}

TEST(Lanes, TheLaneRunnersMetricsAreTheScalarEpisodesBitForBit) {
  // A double integrator under state feedback, the 1 m step over 2 s with its tail: candidates
  // that settle, that do not yet, that overshoot past the 1.5 m limit (fall) and that diverge.
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, 0, 0;
  Eigen::VectorXd B(2);
  B << 0, 1;
  const auto plant = std::make_shared<ExactLanePlant>(testing::LinearPlant(A, B));
  EvaluationProblem p;
  p.controller = std::make_shared<state_feedback::StateFeedbackFactory>();
  p.model = plant;
  Scenario s = step_scenario(1.0);
  s.initial = State(2);
  s.terminal_limit = 1.5;
  p.cases = {{s, plant}};
  p.lanes = true;
  ASSERT_TRUE(lanes_available(p));
  const ParameterList params = p.controller->parameters_for_model(*p.model);
  // Around the default (LQR) gains: stiffer in turn, every third with a twentieth of the
  // damping (overshoots), candidate 7 with the position gain's sign turned (diverges).
  const Batch batch = candidates(params, 11, [](std::size_t i, auto& g) {
    g[0] *= 1.0 + 0.5 * static_cast<double>(i);
    if (i % 3 == 0) g[1] *= 0.05;
    if (i == 7) g[0] = -g[0];
  });
  // All 11 through the 8 lanes: the three beyond them start in lanes freed by falls, their
  // metrics accumulated from a reset while the other lanes go on.
  std::vector<EpisodeResult> lanes(batch.size());
  ASSERT_TRUE(evaluate_lane_group(p, batch, 0, batch.size(), 0, lanes));
  std::size_t completed = 0, fell = 0, settled = 0;
  for (std::size_t i = 0; i < batch.size(); ++i) {
    const EpisodeResult scalar = evaluate_episode(p, batch.row(i), p.cases[0]);
    const std::string what = "candidate " + std::to_string(i);
    EXPECT_EQ(lanes[i].status, scalar.status) << what;
    EXPECT_EQ(lanes[i].steps, scalar.steps) << what;
    expect_identical_metrics(lanes[i].metrics, scalar.metrics, what);
    completed += scalar.status == EpisodeStatus::completed;
    fell += scalar.status == EpisodeStatus::fell;
    settled += scalar.metrics.settling_time.has_value();
  }
  EXPECT_GT(completed, 0u);
  EXPECT_GT(fell, 0u);
  EXPECT_GT(settled, 0u);
  EXPECT_LT(settled, completed + fell);
}

// state-feedback whose lanes throw after 0.5 s: the group is run again on the scalar path.
class ThrowingLanesFactory final : public ControllerFactory {
 public:
  ParameterList parameters() const override { return inner_.parameters(); }
  std::unique_ptr<Controller> create(std::span<const double> g,
                                     const ControllerSetup& setup) const override {
    return inner_.create(g, setup);
  }
  std::unique_ptr<ControllerLanes> create_lanes(const ControllerSetup& setup) const override {
    struct Throwing final : ControllerLanes {
      std::unique_ptr<ControllerLanes> inner;
      void set_gains(std::size_t l, std::span<const double> g) override { inner->set_gains(l, g); }
      void update(const LaneValues& t, const LaneState& s, const LaneReference& r,
                  const LaneMask& a, LaneValues& u) override {
        for (std::size_t l = 0; l < kLaneWidth; ++l)
          if (a[l] && t[l] > 0.5) throw std::runtime_error("lanes give up");
        inner->update(t, s, r, a, u);
      }
    };
    auto lanes = std::make_unique<Throwing>();
    lanes->inner = inner_.create_lanes(setup);
    return lanes;
  }

 private:
  state_feedback::StateFeedbackFactory inner_;
};

TEST(Lanes, AGroupWhoseLanesThrowIsEvaluatedOnTheScalarPath) {
  const EvaluationProblem problem = twsb_problem(std::make_shared<ThrowingLanesFactory>());
  ASSERT_TRUE(lanes_available(problem));
  const Batch batch = candidates(problem.controller->parameters(), 3, [](std::size_t, auto&) {});
  std::vector<EpisodeResult> out(batch.size() * problem.cases.size());
  EXPECT_FALSE(evaluate_lane_group(problem, batch, 0, batch.size(), 0, out));
  for (std::size_t i = 0; i < batch.size(); ++i) {
    const EpisodeResult scalar = evaluate_episode(problem, batch.row(i), problem.cases[0]);
    EXPECT_EQ(out[i * problem.cases.size()].status, EpisodeStatus::completed);
    EXPECT_EQ(out[i * problem.cases.size()].metrics.ise, scalar.metrics.ise);
  }
}

// With oversubscription allowed (the test hook), so that two threads are two on any machine.
TEST(Lanes, TheSameBatchGivesTheSameResultsAtOneAndTwoThreads) {
  const testing::ScopedEnv oversubscribe("TUNER_TEST_OVERSUBSCRIBE", "1");
  const EvaluationProblem problem = twsb_problem(std::make_shared<ismc::IsmcFactory>(), 0.0);
  const Batch batch = candidates(problem.controller->parameters(), 19, [](std::size_t i, auto& g) {
    for (double& v : g) v *= 1.0 + 0.003 * static_cast<double>(i);
    if (i % 5 == 3) g[6] = -400.0;  // some fall
  });
  BatchResult one, two;
  const std::unique_ptr<Evaluator> on_one = make_tbb_evaluator(1), on_two = make_tbb_evaluator(2);
  ASSERT_EQ(on_two->threads(), 2);
  on_one->prepare_local(problem);
  on_two->prepare_local(problem);
  on_one->evaluate_batch(batch, one);
  on_two->evaluate_batch(batch, two);
  ASSERT_EQ(one.costs.size(), batch.size());
  EXPECT_EQ(one.costs, two.costs);  // bit for bit
  EXPECT_EQ(one.steps, two.steps);
  for (std::size_t k = 0; k < one.episodes.size(); ++k) {
    EXPECT_EQ(one.episodes[k].metrics.ise, two.episodes[k].metrics.ise);
    EXPECT_EQ(one.episodes[k].steps, two.episodes[k].steps);
  }
}

TEST(Lanes, ACandidatesResultDoesNotDependOnTheCandidatesBesideIt) {
  // 19 candidates, a third of them falling at different times, on the pushed step (a
  // disturbance at 0.5 s of each episode's own time): the whole batch through the lanes (refills
  // while other lanes run), a slice of it beginning anywhere, each candidate alone, and the batch
  // on 1 and 3 threads all give each candidate the same bits. What lets the backends split a
  // batch anywhere and stay reproducible at any thread or rank count.
  const EvaluationProblem problem = twsb_problem(std::make_shared<mismc::MismcFactory>(), 0.0);
  const Batch batch = candidates(problem.controller->parameters(), 19, [](std::size_t i, auto& g) {
    for (std::size_t j = 0; j < kSlidingModeParameterCount; ++j)
      g[j] *= 1.0 + 0.003 * static_cast<double>(i);
    if (i % 3 == 1) g[6] = -40.0 * static_cast<double>(i);  // l1_theta: falls, sooner for larger i
  });
  const std::size_t cases = problem.cases.size();
  std::vector<EpisodeResult> whole(batch.size() * cases), tail((batch.size() - 3) * cases);
  evaluate_slice(problem, batch, 0, batch.size(), whole);
  evaluate_slice(problem, batch, 3, batch.size(), tail);
  const auto same = [](const EpisodeResult& a, const EpisodeResult& b, const std::string& what) {
    EXPECT_EQ(a.status, b.status) << what;
    EXPECT_EQ(a.steps, b.steps) << what;
    expect_identical_metrics(a.metrics, b.metrics, what);
  };
  std::size_t fell = 0;
  for (std::size_t i = 0; i < batch.size(); ++i)
    for (std::size_t j = 0; j < cases; ++j) {
      const std::string what = "candidate " + std::to_string(i) + ", scenario " + std::to_string(j);
      std::vector<EpisodeResult> alone(cases);
      ASSERT_TRUE(evaluate_lane_group(problem, batch, i, i + 1, j, alone));
      same(whole[i * cases + j], alone[j], what + ", alone");
      if (i >= 3) same(whole[i * cases + j], tail[(i - 3) * cases + j], what + ", in the slice");
      fell += whole[i * cases + j].status == EpisodeStatus::fell;
    }
  EXPECT_GE(fell, 2 * 6u);  // lanes were refilled mid-episode
  for (int threads : {1, 3}) {
    const testing::ScopedEnv oversubscribe("TUNER_TEST_OVERSUBSCRIBE", "1");
    const std::unique_ptr<Evaluator> evaluator = make_tbb_evaluator(threads);
    evaluator->prepare_local(problem);
    BatchResult r;
    evaluator->evaluate_batch(batch, r);
    ASSERT_EQ(r.episodes.size(), whole.size());
    for (std::size_t k = 0; k < whole.size(); ++k)
      same(r.episodes[k], whole[k],
           std::to_string(threads) + " threads, episode " + std::to_string(k));
    EXPECT_GE(r.lane_steps, r.steps);
  }
}

TEST(Lanes, RefilledLanesRunEachCandidateAtItsOwnTime) {
  // A sine reference, a step that starts at 0.4 s and the push at 0.5 s, each at the episode's
  // own time: 21 candidates through 8 lanes, some falling early, so that most start in a lane
  // freed mid-run while others go on at other times. Each must give the scalar episode of its
  // candidate (which knows nothing of lanes).
  for (const std::shared_ptr<const ControllerFactory>& factory :
       std::vector<std::shared_ptr<const ControllerFactory>>{
           std::make_shared<ismc::IsmcFactory>(), std::make_shared<mismc::MismcFactory>()}) {
    EvaluationProblem problem = twsb_problem(factory, 0.0);
    Scenario sine = step_scenario(0.0);
    sine.name = "sine";
    sine.reference.kind = ReferenceProfile::Kind::sine;
    sine.reference.amplitude = 0.3;
    sine.reference.omega = 3.0;
    sine.reference.phase = 0.4;
    problem.cases[0] = {sine, twsb_plant(0.0, 0.0)};
    problem.cases[1].scenario.reference.start = 0.4;
    const Batch batch = candidates(factory->parameters(), 21, [](std::size_t i, auto& g) {
      for (std::size_t j = 0; j < kSlidingModeParameterCount; ++j)
        g[j] *= 1.0 + 0.004 * static_cast<double>(i % 7);
      if (i % 4 == 1) g[6] = -30.0 * static_cast<double>(i);  // l1_theta: falls, at its own time
    });
    const std::size_t cases = problem.cases.size();
    std::vector<EpisodeResult> lanes(batch.size() * cases);
    for (std::size_t j = 0; j < cases; ++j)
      ASSERT_TRUE(evaluate_lane_group(problem, batch, 0, batch.size(), j, lanes));
    std::size_t completed_later = 0, fell_first = 0;
    for (std::size_t i = 0; i < batch.size(); ++i)
      for (std::size_t j = 0; j < cases; ++j) {
        const EpisodeResult scalar = evaluate_episode(problem, batch.row(i), problem.cases[j]);
        expect_same_episode(
            lanes[i * cases + j], scalar,
            "candidate " + std::to_string(i) + ", " + problem.cases[j].scenario.name);
        completed_later += i >= kLaneWidth && scalar.status == EpisodeStatus::completed;
        fell_first += i < kLaneWidth && scalar.status == EpisodeStatus::fell;
      }
    EXPECT_GT(fell_first, 0u);       // refills began while the other lanes ran
    EXPECT_GT(completed_later, 0u);  // and a refilled lane ran a whole episode
  }
}

TEST(Lanes, LaneStepsCountEveryStepOfTheLanesTillTheQueueRunsDry) {
  // 11 candidates near the defaults that stay up on both 2-s scenarios, on one thread: the 8
  // lanes run the first 8 to the end, then the last 3 with 5 lanes idle, so the lanes pay 16
  // episodes per scenario for 11 done. Then candidate 1 falls after f steps: candidate 8 takes
  // its lane at once and ends at f + n; the other two start when the first 8 end, at their last
  // sample, which takes no step: with candidate 8 still running, that sample costs the lanes one
  // idle step, so 8 * (2n + 1). Without lanes both counts are equal.
  EvaluationProblem problem = twsb_problem(std::make_shared<ismc::IsmcFactory>(), 0.0);
  const ParameterList params = problem.controller->parameters();
  const auto near_defaults = [](std::size_t i, auto& g) {
    for (double& v : g) v *= 1.0 + 0.002 * static_cast<double>(i);
  };
  const std::size_t n = problem.cases[0].scenario.steps();
  ASSERT_EQ(problem.cases[1].scenario.steps(), n);
  const std::unique_ptr<Evaluator> evaluator = make_tbb_evaluator(1);
  BatchResult up, one_falls, scalar;
  evaluator->prepare_local(problem);
  evaluator->evaluate_batch(candidates(params, 11, near_defaults), up);
  EXPECT_EQ(up.steps, 2 * 11 * n);
  EXPECT_EQ(up.lane_steps, 2 * 16 * n);
  evaluator->evaluate_batch(candidates(params, 11,
                                       [&](std::size_t i, auto& g) {
                                         near_defaults(i, g);
                                         if (i == 1) g[6] = -400.0;  // l1_theta
                                       }),
                            one_falls);
  ASSERT_EQ(one_falls.episodes[2].status, EpisodeStatus::fell);
  EXPECT_LT(one_falls.steps, up.steps);
  EXPECT_EQ(one_falls.lane_steps, up.lane_steps + 2 * 8);
  problem.lanes = false;
  evaluator->prepare_local(problem);
  evaluator->evaluate_batch(candidates(params, 11, near_defaults), scalar);
  EXPECT_EQ(scalar.lane_steps, scalar.steps);
}

}  // namespace
}  // namespace tuner

namespace tuner {
namespace {

TEST(Lanes, TheNextBatchStartsTheLongestFirstAndKeepsEveryResult) {
  // 16 candidates near the defaults, every odd one with its theta loop pushing the wrong way (it
  // falls early), on one thread. In slot order the lanes take 0-7; each of the four that fall is
  // replaced at once, and the last that stay up start only after falls, so the lanes run past
  // one episode's length. The same batch again, ordered by the first one's steps, runs the eight
  // that stay up first and then the eight that fall, together: 8 lanes for one episode plus the
  // longest fall, the least any order can pay. Every candidate's episodes the same, in the
  // candidates' order.
  const EvaluationProblem problem = twsb_problem(std::make_shared<ismc::IsmcFactory>(), 0.0);
  const Batch batch = candidates(problem.controller->parameters(), 16, [](std::size_t i, auto& g) {
    for (double& v : g) v *= 1.0 + 0.002 * static_cast<double>(i);
    if (i % 2 == 1) g[6] = -400.0;  // l1_theta
  });
  const std::unique_ptr<Evaluator> evaluator = make_tbb_evaluator(1);
  evaluator->prepare_local(problem);
  BatchResult slot_order, grouped;
  evaluator->evaluate_batch(batch, slot_order);
  evaluator->evaluate_batch(batch, grouped);
  const std::size_t cases = problem.cases.size();
  for (std::size_t i = 0; i < batch.size(); ++i) {
    ASSERT_EQ(slot_order.episodes[i * cases].status,
              i % 2 == 1 ? EpisodeStatus::fell : EpisodeStatus::completed)
        << i;
    for (std::size_t j = 0; j < cases; ++j) {
      const EpisodeResult& a = slot_order.episodes[i * cases + j];
      const EpisodeResult& b = grouped.episodes[i * cases + j];
      EXPECT_EQ(a.status, b.status) << i << "," << j;
      EXPECT_EQ(a.steps, b.steps) << i << "," << j;
      EXPECT_EQ(a.metrics.ise, b.metrics.ise) << i << "," << j;
    }
  }
  EXPECT_EQ(grouped.costs, slot_order.costs);
  EXPECT_EQ(grouped.steps, slot_order.steps);
  const std::size_t full = problem.cases[0].scenario.steps() + problem.cases[1].scenario.steps();
  std::size_t longest_falls = 0;  // the longest fall, per scenario
  for (std::size_t j = 0; j < cases; ++j) {
    std::size_t longest = 0;
    for (std::size_t i = 1; i < batch.size(); i += 2)
      longest = std::max(longest, slot_order.episodes[i * cases + j].steps);
    longest_falls += longest;
  }
  EXPECT_EQ(grouped.lane_steps, 8 * (full + longest_falls));
  EXPECT_GT(slot_order.lane_steps, 8 * full);
  EXPECT_LT(grouped.lane_steps, slot_order.lane_steps);
  EXPECT_LT(slot_order.lane_steps, 2 * 8 * full);  // what groups without refill paid
}

TEST(Lanes, ACandidateIsForecastByItsNearestNeighbourWhateverTheBatchSize) {
  // 16 candidates, every odd one falling early, then a batch of another size: those 16 in reverse
  // order, each moved a little, and 8 more near the ones that stay up. Forecast by its nearest
  // neighbour in the first batch, each candidate of the second is put with its like: two groups
  // that stay up and one that falls early. In slot order the first two groups would mix them.
  // A fresh evaluator given the first evaluator's forecast (a resumed run) forms the same groups.
  const EvaluationProblem problem = twsb_problem(std::make_shared<ismc::IsmcFactory>(), 0.0);
  const auto falls = [](std::size_t i) { return i % 2 == 1; };
  const Batch first = candidates(problem.controller->parameters(), 16, [&](std::size_t i, auto& g) {
    for (double& v : g) v *= 1.0 + 0.002 * static_cast<double>(i);
    if (falls(i)) g[6] = -400.0;  // l1_theta
  });
  Batch second(24, first.dim());
  for (std::size_t k = 0; k < 24; ++k) {
    const std::size_t i = k < 16 ? 15 - k : 2 * (k - 16);  // then the ones that stay up again
    for (std::size_t d = 0; d < first.dim(); ++d)
      second.row(k)[d] = first.row(i)[d] * (1.0 + (k < 16 ? 1e-4 : 3e-4));
  }
  const std::unique_ptr<Evaluator> evaluator = make_tbb_evaluator(1);
  evaluator->prepare_local(problem);
  BatchResult a, b;
  evaluator->evaluate_batch(first, a);
  const LaneForecast after_first = evaluator->lane_forecast();
  ASSERT_EQ(after_first.steps.size(), 16 * problem.cases.size());
  evaluator->evaluate_batch(second, b);

  const std::size_t cases = problem.cases.size();
  const std::size_t full = problem.cases[0].scenario.steps() + problem.cases[1].scenario.steps();
  std::size_t fallen_group = 0;  // 8 lanes to the longest of the ones that fall, per scenario
  for (std::size_t j = 0; j < cases; ++j) {
    std::size_t longest = 0;
    for (std::size_t k = 0; k < 24; ++k) {
      const EpisodeResult& e = b.episodes[k * cases + j];
      const bool fell_early = k < 16 && falls(15 - k);
      EXPECT_EQ(e.steps == problem.cases[j].scenario.steps(), !fell_early) << k << "," << j;
      if (fell_early) longest = std::max(longest, e.steps);
    }
    fallen_group += 8 * longest;
  }
  // The 16 that stay up first, 8 at a time, then the 8 that fall together.
  EXPECT_EQ(b.lane_steps, 2 * 8 * full + fallen_group);
  EXPECT_LT(b.lane_steps, 3 * 8 * full);

  const std::unique_ptr<Evaluator> resumed = make_tbb_evaluator(1);
  resumed->prepare_local(problem);
  resumed->set_lane_forecast(after_first);
  BatchResult again;
  resumed->evaluate_batch(second, again);
  EXPECT_EQ(again.lane_steps, b.lane_steps);
  EXPECT_EQ(again.costs, b.costs);
}

}  // namespace
}  // namespace tuner
