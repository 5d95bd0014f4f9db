// The pieces of the lane path one by one: the twsb kernels of every instruction set give the same
// bits; the lane step is the scalar step to rounding; the lane laws (ISMC, MISMC's Adalines, state
// feedback) give the scalar laws' bits for the same states and models.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <vector>
#include <xsimd/xsimd.hpp>

#include "adaline_lanes.hpp"
#include "ismc.hpp"
#include "lane_sincos.hpp"
#include "mismc.hpp"
#include "scalar_sincos.hpp"
#include "support/bits.hpp"
#include "tuner/error.hpp"
#include "tuner/sliding_mode_lanes.hpp"
#include "tuner/state_feedback_lanes.hpp"
#include "twsb.hpp"
#include "twsb_lanes.hpp"

namespace tuner {
namespace {

// Random states over the range episodes visit (and beyond: |theta| up to the fall angle and
// past pi/2, where sin and cos reduce their argument differently).
LaneState random_states(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> x(-3.0, 3.0), theta(-2.0, 2.0), rate(-8.0, 8.0);
  LaneState s(4);
  for (std::size_t l = 0; l < kLaneWidth; ++l) {
    s[0][l] = x(rng);
    s[1][l] = rate(rng);
    s[2][l] = theta(rng);
    s[3][l] = rate(rng);
  }
  return s;
}

LaneValues random_inputs(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> va(-30.0, 30.0);
  LaneValues u;
  for (double& v : u.v) v = va(rng);
  return u;
}

// first + l * increment in lane l: lanes that run at their own times see their own values.
LaneValues per_lane(double first, double increment) {
  LaneValues v;
  for (std::size_t l = 0; l < kLaneWidth; ++l) v[l] = first + increment * static_cast<double>(l);
  return v;
}

// Step k's reference, another in every lane.
LaneReference per_lane_reference(int k) {
  return {per_lane(1.0, -0.15), per_lane(0.1 * k, 0.03), per_lane(0.01, -0.002)};
}

bool same_bits(const LaneState& a, const LaneState& b) {
  return a.size() == b.size() &&
         std::memcmp(a.rows(), b.rows(), a.size() * sizeof(LaneValues)) == 0;
}

TEST(LaneKernels, ThePlantRunsTheWidestBuiltVariantTheCpuRuns) {
  const std::vector<twsb::TwsbLaneKernels> sets = twsb::runnable_twsb_lane_kernels();
  ASSERT_FALSE(sets.empty());
  EXPECT_STREQ(sets.front().isa, xsimd::default_arch::name());
  const twsb::TwsbPlant plant{twsb::TwsbParameters{}};
  const auto* lanes = dynamic_cast<const twsb::TwsbLanes*>(plant.lanes());
  ASSERT_NE(lanes, nullptr);
  EXPECT_STREQ(lanes->isa(), sets.back().isa);
#if defined(__x86_64__) && defined(__GNUC__)
  // On x86 the CMake check builds both wide variants with GCC, so the CPU alone decides.
  const auto cpu = xsimd::available_architectures();
  const char* widest = cpu.avx512f ? "avx512f" : cpu.avx2 ? "avx2" : "sse2";
  EXPECT_STREQ(lanes->isa(), widest);
#endif
}

// API 7's lane input limit is the scalar limit_input to the bit on every lane: inside, on and
// beyond the limit, at the infinities and NaN, with the limit set (24 V) and not (0).
TEST(LaneKernels, TheLaneInputLimitIsTheScalarOneOnEveryLane) {
  for (const double vmax : {24.0, 0.0}) {
    twsb::TwsbParameters p;
    p.Vmax = vmax;
    const twsb::TwsbPlant plant{p};
    const LaneValues commanded{-1e300, -24.000000000000004,
                               -24.0,  -3.5,
                               0.0,    23.999,
                               1e9,    std::numeric_limits<double>::infinity()};
    LaneValues u{};
    plant.lanes()->limit_input(commanded, u);
    for (std::size_t l = 0; l < kLaneWidth; ++l)
      EXPECT_EQ(test_support::bits_of(u[l]), test_support::bits_of(plant.limit_input(commanded[l])))
          << "Vmax " << vmax << ", lane " << l << ", commanded " << commanded[l];
    LaneValues nan_commanded = commanded;
    nan_commanded[3] = std::numeric_limits<double>::quiet_NaN();
    plant.lanes()->limit_input(nan_commanded, u);  // an idle lane's NaN command: no throw
    EXPECT_TRUE(std::isnan(u[3]));
    if (vmax > 0.0) {
      EXPECT_EQ(u[0], -24.0);
      EXPECT_EQ(u[6], 24.0);
    } else {
      EXPECT_EQ(u[6], 1e9);
    }
  }
}

TEST(LaneKernels, EveryInstructionSetGivesTheSameBits) {
  const std::vector<twsb::TwsbLaneKernels> sets = twsb::runnable_twsb_lane_kernels();
  if (sets.size() == 1)
    GTEST_SKIP() << "this build and CPU run only the " << sets[0].isa << " kernels";
  const twsb::TwsbCoefficients c{0.59, 0.47, 0.0368, 1.2, 11.8, 6.9, 0.5, 3.4, 0.4};
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    const LaneState s = random_states(rng);
    const LaneValues u = random_inputs(rng);
    std::vector<twsb::TwsbLanes> lanes;
    LaneState first(4);
    LaneAffineModel first_model{LaneState(4), LaneState(4)};
    for (std::size_t k = 0; k < sets.size(); ++k) {
      const twsb::TwsbLanes plant(c, 0.0, sets[k]);
      LaneState next;
      LaneAffineModel model;
      plant.step(s, u, per_lane(3.0, 0.5), 1e-3, next);
      plant.affine(s, per_lane(3.0, 0.5), model);
      if (k == 0) {
        first = next;
        first_model = model;
        continue;
      }
      ASSERT_TRUE(same_bits(next, first)) << sets[k].isa << " step differs from " << sets[0].isa;
      ASSERT_TRUE(same_bits(model.f, first_model.f)) << sets[k].isa << " f differs";
      ASSERT_TRUE(same_bits(model.b, first_model.b)) << sets[k].isa << " b differs";
    }
  }
}

// How many units in the last place a is from the C library's b (0 when both are the same NaN
// class or the same value, the distance measured in b's ulp otherwise).
double ulps_from(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0.0 : 1e300;
  if (a == b) return 0.0;
  const double ulp = std::nextafter(std::abs(b), INFINITY) - std::abs(b);
  return std::abs(a - b) / ulp;
}

TEST(LaneKernels, TheLaneSincosIsTheCLibrarysToAnUlpOrTwoAndTheScalarOnesBits) {
  using B = xsimd::batch<double, xsimd::default_arch>;
  std::vector<double> xs = {0.0, -0.0, 1e-300, -1e-8, 0.5, M_PI / 4, M_PI / 4 + 1e-16, M_PI / 2,
                            -M_PI, 3 * M_PI / 4, 10.0, 20 * M_PI, -20 * M_PI,
                            // Past 20 pi, xsimd's reduction (the wide path), and no number.
                            20 * M_PI + 1e-6, 1e3, -1e6, 1e22, INFINITY, -INFINITY, NAN};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> episode(-2.0, 2.0), wide(-20 * M_PI, 20 * M_PI);
  for (int i = 0; i < 100000; ++i) xs.push_back(i % 2 == 0 ? episode(rng) : wide(rng));
  // Each quadrant's edges, where the reduction and the swap of sin and cos change.
  for (int k = -40; k <= 40; ++k)
    for (double d : {-1e-9, 0.0, 1e-9}) xs.push_back(k * M_PI / 4 + d);
  while (xs.size() % B::size != 0) xs.push_back(1.0);
  double worst_sin = 0.0, worst_cos = 0.0;
  for (std::size_t i = 0; i < xs.size(); i += B::size) {
    const auto [s, c] = lanes::sincos(B::load_unaligned(xs.data() + i));
    alignas(64) double sv[B::size], cv[B::size];
    s.store_aligned(sv);
    c.store_aligned(cv);
    for (std::size_t l = 0; l < B::size; ++l) {
      const double x = xs[i + l];
      // Near a zero of sin or cos, the reduction's rounding (a few ulps of the reduced angle) is
      // many ulps of the tiny result: measure there against the angle's size instead.
      const double s_err = ulps_from(sv[l], std::sin(x)), c_err = ulps_from(cv[l], std::cos(x));
      const bool tiny_sin = std::abs(std::sin(x)) < 1e-6, tiny_cos = std::abs(std::cos(x)) < 1e-6;
      if (tiny_sin)
        EXPECT_NEAR(sv[l], std::sin(x), 4e-16 * std::max(1.0, std::abs(x))) << "x = " << x;
      else
        worst_sin = std::max(worst_sin, s_err);
      if (tiny_cos)
        EXPECT_NEAR(cv[l], std::cos(x), 4e-16 * std::max(1.0, std::abs(x))) << "x = " << x;
      else
        worst_cos = std::max(worst_cos, c_err);
      if (!std::isnan(std::sin(x)))  // the sign of sin(-0) and of a result near 0 too
        ASSERT_EQ(std::signbit(sv[l]), std::signbit(std::sin(x))) << "x = " << x;
      // The scalar plant's sin and cos are a lane's, bit for bit (a NaN for a NaN).
      const auto [scalar_s, scalar_c] = lanes::scalar_sincos(x);
      if (std::isnan(sv[l])) {
        ASSERT_TRUE(std::isnan(scalar_s) && std::isnan(scalar_c)) << "x = " << x;
      } else {
        ASSERT_EQ(test_support::bits_of(scalar_s), test_support::bits_of(sv[l])) << "x = " << x;
        ASSERT_EQ(test_support::bits_of(scalar_c), test_support::bits_of(cv[l])) << "x = " << x;
      }
    }
  }
  // Within pi/4 a batch skips the reduction, which must not change a bit: each small angle again
  // beside one past pi/4 (which sends its batch down the general path).
  if (B::size > 1)
    for (double x : xs) {
      if (!(std::abs(x) <= M_PI / 4)) continue;
      alignas(64) double small[B::size], mixed[B::size];
      for (std::size_t l = 0; l < B::size; ++l) small[l] = mixed[l] = x;
      mixed[B::size - 1] = 2.0;
      const auto [s_small, c_small] = lanes::sincos(B::load_aligned(small));
      const auto [s_mixed, c_mixed] = lanes::sincos(B::load_aligned(mixed));
      ASSERT_EQ(test_support::bits_of(s_small.get(0)), test_support::bits_of(s_mixed.get(0)))
          << "x = " << x;
      ASSERT_EQ(test_support::bits_of(c_small.get(0)), test_support::bits_of(c_mixed.get(0)))
          << "x = " << x;
    }
  // Nor may a lane past 20 pi (or a NaN: a lane whose robot diverged) change its neighbours'
  // bits: a candidate's result must not depend on the candidates beside it.
  if (B::size > 1)
    for (double x : xs) {
      if (!(std::abs(x) <= 20 * M_PI)) continue;
      for (double neighbour : {1e3, -1e22, std::nan("")}) {
        alignas(64) double alone[B::size], beside[B::size];
        for (std::size_t l = 0; l < B::size; ++l) alone[l] = beside[l] = x;
        beside[B::size - 1] = neighbour;
        const auto [s_alone, c_alone] = lanes::sincos(B::load_aligned(alone));
        const auto [s_beside, c_beside] = lanes::sincos(B::load_aligned(beside));
        ASSERT_EQ(test_support::bits_of(s_alone.get(0)), test_support::bits_of(s_beside.get(0)))
            << "x = " << x << " beside " << neighbour;
        ASSERT_EQ(test_support::bits_of(c_alone.get(0)), test_support::bits_of(c_beside.get(0)))
            << "x = " << x << " beside " << neighbour;
      }
    }
  RecordProperty("worst_sin_ulps", std::to_string(worst_sin));
  RecordProperty("worst_cos_ulps", std::to_string(worst_cos));
  std::printf("worst sin %.3f ulp, cos %.3f ulp\n", worst_sin, worst_cos);
  EXPECT_LE(worst_sin, 2.0);
  EXPECT_LE(worst_cos, 2.0);
}

TEST(LaneKernels, ALaneStepAndModelAreTheScalarPlantsBits) {
  // The scalar plant and the lanes share their equations and their sin and cos
  // (twsb_equations.hpp), so every lane of every instruction set gives the scalar bits, for states
  // whose tilt needs the reduction too (random_states: |theta| up to 2 rad).
  twsb::TwsbParameters p;
  p.F = 20.0;  // the force pulse's term too
  const twsb::TwsbPlant plant(p);
  ASSERT_NE(plant.lanes(), nullptr);
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 500; ++trial) {
    const LaneState s = random_states(rng);
    const LaneValues u = random_inputs(rng);
    LaneState next;
    LaneAffineModel model;
    // Each lane its own disturbance (lanes run at their own times).
    const LaneValues force = per_lane(20.0, -5.0);
    plant.lanes()->step(s, u, force, 1e-3, next);
    plant.lanes()->affine(s, force, model);
    for (std::size_t l = 0; l < kLaneWidth; ++l) {
      const State scalar = plant.step(s.lane(l), {u[l], force[l]}, 1e-3);
      const AffineModel scalar_model = plant.affine(s.lane(l), force[l]);
      for (std::size_t i = 0; i < 4; ++i) {
        ASSERT_EQ(test_support::bits_of(next[i][l]), test_support::bits_of(scalar[i]))
            << "step, lane " << l << ", state " << i;
        ASSERT_EQ(test_support::bits_of(model.f[i][l]), test_support::bits_of(scalar_model.f[i]))
            << "f, lane " << l << ", " << i;
        ASSERT_EQ(test_support::bits_of(model.b[i][l]), test_support::bits_of(scalar_model.b[i]))
            << "b, lane " << l << ", " << i;
      }
    }
  }
}

TEST(LaneKernels, TheLaneSlidingModeLawGivesTheScalarLawsBits) {
  // Eight gain vectors (one with the x loop switched off), the same states and models for both,
  // over several steps so that the integral terms are compared too.
  const std::vector<double> d = default_values(ismc::ismc_parameters());
  std::vector<IntegralSlidingMode> scalar;
  IntegralSlidingModeLanes lanes(sliding_mode_options(d, 1e-3));
  for (std::size_t l = 0; l < kLaneWidth; ++l) {
    std::vector<double> g = d;
    for (double& v : g) v *= 1.0 + 0.1 * static_cast<double>(l);
    if (l == 3) g[2] = g[4] = g[5] = 0.0;  // k_x, l1_x, l2_x: the x loop off
    const IntegralSlidingModeOptions o = sliding_mode_options(g, 1e-3);
    scalar.emplace_back(o);
    lanes.set_lane(l, o);
  }
  std::mt19937_64 rng(3);
  LaneMask active;
  active.fill(true);
  for (int k = 0; k < 50; ++k) {
    const LaneState s = random_states(rng);
    LaneAffineModel model{random_states(rng), random_states(rng)};
    for (std::size_t l = 0; l < kLaneWidth; ++l) model.b[1][l] = model.b[3][l] = 1.0 + l;
    if (k == 25) {  // lane 2 starts another episode (a refill): a fresh controller's bits
      lanes.set_lane(2, scalar[2].options());
      scalar[2] = IntegralSlidingMode(scalar[2].options());
    }
    const LaneReference ref = per_lane_reference(k);
    lanes.update(s, ref, model, active);
    const LaneValues& va = lanes.ismc_voltage();
    for (std::size_t l = 0; l < kLaneWidth; ++l) {
      scalar[l].update(s.lane(l), ref.lane(l), {model.f.lane(l), model.b.lane(l)});
      ASSERT_EQ(va[l], scalar[l].ismc_voltage()) << "lane " << l << ", step " << k;
      // The terms a law built on ISMC's reads (mismc's Adaline), loop by enabled loop.
      for (std::size_t q = 0; q < kLoopCount; ++q) {
        ASSERT_EQ(lanes.enabled(q)[l] != 0.0, scalar[l].options().enabled[q]);
        if (!scalar[l].options().enabled[q]) continue;
        const SlidingLoopTerms& t = scalar[l].terms()[q];
        const IntegralSlidingModeLanes::LoopTerms& lt = lanes.terms()[q];
        ASSERT_EQ(lt.equivalent[l], t.equivalent) << "lane " << l << ", loop " << q;
        ASSERT_EQ(lt.switching[l], t.switching) << "lane " << l << ", loop " << q;
        ASSERT_EQ(lt.s[l], t.s) << "lane " << l << ", loop " << q;
        ASSERT_EQ(lt.input_gain[l], t.input_gain) << "lane " << l << ", loop " << q;
      }
    }
  }
}

TEST(LaneKernels, TheLaneSlidingModeLawRefusesAnInputGainTheScalarLawRefuses) {
  // One lane's b (the x loop's, rate row 1) at a time: below the least gain, zero, infinite,
  // not a number; thrown where that lane is active with its x loop on, as the scalar law refuses it
  // (tuner::RunError; IntegralSlidingMode::update's test), and not where the lane is idle, its x
  // loop off, or b just large enough.
  const std::vector<double> d = default_values(ismc::ismc_parameters());
  const IntegralSlidingModeOptions on = sliding_mode_options(d, 1e-3);
  std::vector<double> off_gains = d;
  off_gains[2] = off_gains[4] = off_gains[5] = 0.0;  // k_x, l1_x, l2_x: the x loop off
  const IntegralSlidingModeOptions off = sliding_mode_options(off_gains, 1e-3);
  const double least = on.min_input_gain;
  std::mt19937_64 rng(9);
  const LaneState s = random_states(rng);
  const LaneReference ref = per_lane_reference(0);
  for (std::size_t lane : {std::size_t{0}, std::size_t{5}, std::size_t{7}})
    for (double bad : std::initializer_list<double>{0.5 * least, -0.5 * least, 0.0, -0.0, INFINITY,
                                                    -INFINITY, NAN}) {
      LaneAffineModel model{random_states(rng), random_states(rng)};
      for (std::size_t l = 0; l < kLaneWidth; ++l) model.b[1][l] = model.b[3][l] = 1.0 + l;
      model.b[1][lane] = bad;
      LaneMask active;
      active.fill(true);
      IntegralSlidingModeLanes lanes(on);
      EXPECT_THROW(lanes.update(s, ref, model, active), RunError) << "b = " << bad;
      active[lane] = false;
      IntegralSlidingModeLanes idle(on);
      EXPECT_NO_THROW(idle.update(s, ref, model, active)) << "b = " << bad << " in an idle lane";
      active[lane] = true;
      IntegralSlidingModeLanes x_loop_off(on);
      x_loop_off.set_lane(lane, off);
      EXPECT_NO_THROW(x_loop_off.update(s, ref, model, active)) << "b = " << bad;
      model.b[1][lane] = std::copysign(least, bad);  // the least gain itself passes
      IntegralSlidingModeLanes just(on);
      if (!std::isnan(bad)) EXPECT_NO_THROW(just.update(s, ref, model, active)) << "b = " << bad;
    }
}

// A model plant whose affine form is whatever the test sets next: so that the scalar MISMC
// controller and the lane law read the same f and b, bit for bit.
class ScriptedModel final : public Plant {
 public:
  const PlantShape& shape() const override { return twsb::twsb_shape(); }
  State derivative(const State& s, const PlantInput&) const override { return State(s.size()); }
  double disturbance(double) const override { return 0.0; }
  double limit_input(double u) const override { return u; }
  AffineModel affine(const State&, double) const override { return next; }
  AffineModel next;
};

// Equal, or both NaN (a NaN's sign and payload are not the law's business).
bool same_value(double a, double b) { return std::isnan(a) ? std::isnan(b) : a == b; }

TEST(LaneKernels, TheLaneMismcLawGivesTheScalarControllersBits) {
  // Eight candidates: learning rates over six decades (the fastest drive the weights into their
  // limit, which is small for some), one with the x loop off; lane 6 meets a NaN state once
  // (its weights must then stay as they were, as Adaline::learn leaves them).
  const std::vector<double> d = default_values(mismc::mismc_parameters());
  ScriptedModel model;
  std::vector<mismc::MismcController> scalar;
  IntegralSlidingModeLanes law(sliding_mode_options(d, 1e-3));
  mismc::AdalineLanes adalines;
  for (std::size_t l = 0; l < kLaneWidth; ++l) {
    std::vector<double> g = d;
    for (std::size_t j = 0; j < kSlidingModeParameterCount; ++j) g[j] *= 1.0 + 0.1 * l;
    if (l == 3) g[2] = g[4] = g[5] = 0.0;                  // k_x, l1_x, l2_x: the x loop off
    g[9] = std::pow(10.0, -5.0 + static_cast<double>(l));  // gamma: 1e-5 to 100
    g[10] = l % 2 == 0 ? 1.5 : 1e3;                        // weight_limit
    const IntegralSlidingModeOptions o = sliding_mode_options(g, 1e-3);
    mismc::AdalineOptions a;
    a.learning_rate = g[9];
    a.weight_limit = g[10];
    scalar.emplace_back(o, a, model);
    law.set_lane(l, o);
    adalines.set_lane(l, a);
  }
  std::mt19937_64 rng(7);
  LaneMask active;
  active.fill(true);
  std::size_t clamped = 0;
  for (int k = 0; k < 50; ++k) {
    LaneState s = random_states(rng);
    if (k == 20) s[0][6] = std::nan("");
    LaneAffineModel lane_model{random_states(rng), random_states(rng)};
    for (std::size_t l = 0; l < kLaneWidth; ++l)
      lane_model.b[1][l] = lane_model.b[3][l] = (l % 2 == 0 ? 1.0 : -1.0) * (0.5 + l);
    const LaneReference ref = per_lane_reference(k);
    law.update(s, ref, lane_model, active);
    LaneValues va;
    adalines.voltage(law, va);
    for (std::size_t l = 0; l < kLaneWidth; ++l) {
      model.next = {lane_model.f.lane(l), lane_model.b.lane(l)};
      const double expected = scalar[l].update(0.0, s.lane(l), ref.lane(l));
      ASSERT_TRUE(same_value(va[l], expected))
          << "lane " << l << ", step " << k << ": " << va[l] << " against " << expected;
      for (std::size_t q = 0; q < kLoopCount; ++q)
        for (std::size_t i = 0; i < 2; ++i) {
          const double w = adalines.weights(q, i)[l];
          ASSERT_TRUE(same_value(w, scalar[l].weights(q)[i]))
              << "lane " << l << ", step " << k << ", W" << i << " of loop " << q;
          clamped += std::abs(w) == (l % 2 == 0 ? 1.5 : 1e3);
        }
    }
  }
  EXPECT_GT(clamped, 0u) << "no weight reached its limit: the clamp was not compared";
}

TEST(LaneKernels, TheLaneStateFeedbackLawGivesTheScalarLawsBits) {
  const PlantShape& shape = twsb::twsb_shape();
  const twsb::TwsbPlant model{twsb::TwsbParameters{}};
  const LinearModel lin = operating_point_linearization(model);
  StateFeedbackLanes lanes([&](std::span<const double> g) {
    return make_state_feedback_law(shape, lin, State{g[0], g[1], g[2], g[3]});
  });
  std::vector<StateFeedbackLaw> scalar;
  for (std::size_t l = 0; l < kLaneWidth; ++l) {
    const std::vector<double> g{-32.0 - l, -40.0 + 0.5 * l, -258.0 * (1 + 0.01 * l), -32.0};
    lanes.set_gains(l, g);
    scalar.push_back(make_state_feedback_law(shape, lin, State{g[0], g[1], g[2], g[3]}));
  }
  std::mt19937_64 rng(5);
  LaneMask active;
  active.fill(true);
  for (int k = 0; k < 50; ++k) {
    const LaneState s = random_states(rng);
    const LaneReference ref = per_lane_reference(k);
    LaneValues u;
    lanes.update(LaneValues{}, s, ref, active, u);
    for (std::size_t l = 0; l < kLaneWidth; ++l)
      ASSERT_EQ(u[l], scalar[l].input(s.lane(l), ref.lane(l)));
  }
}

}  // namespace
}  // namespace tuner
