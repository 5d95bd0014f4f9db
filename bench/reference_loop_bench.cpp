// The yardstick for the engine's episode: the twsb + ISMC episode of BM_Episode/ismc (10 s step,
// dt = 1 ms, nominal robot, ISMC's default gains) written as a plain scalar loop, with no engine
// type, no virtual call and no plugin: the same equations in the same order (RK4, the analytic
// affine model, the law with z integrated as in tuner/sliding_mode.hpp, the trapezoidal ISE), in
// one function the compiler sees whole at -O3. It refuses to report unless its ISE equals the
// engine's for the same gains (to kIseTolerance), so that the two time the same episode;
// bench/summarize.py divides the engine's ns per step by this one's. Its sin and cos are the C
// library's (the yardstick of issues 15 and 28); BM_ReferenceLoop/ismc_lane_sincos is the same loop
// with the engine's own (twsb's, the lane polynomials of plugins/shared/lane_sincos.hpp), the
// stricter yardstick: what a plain loop makes of the engine's arithmetic.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "allocation_counter.hpp"
#include "bench_support.hpp"
#include "scalar_sincos.hpp"
#include "tuner/evaluator.hpp"
#include "tuner/format.hpp"
#include "tuner/parameter.hpp"

namespace tuner::bench {
namespace {

// Relative difference allowed between the loop's ISE and the engine's. The two do the same
// arithmetic in the same order, so they agree to the last bit today; a tolerance, not equality,
// keeps the check meaningful should either side reassociate a sum.
constexpr double kIseTolerance = 1e-12;

// The nominal robot's parameters (twsb's defaults) and the constant factors of its equations.
struct Robot {
  double Mp = 6.0, Mw = 0.3, Ke = 0.0458, Km = 0.0458, l = 0.2, R = 2.49, r = 0.077, g = 9.81,
         Iw = 0.0017, Z = 0.4;
  double m = 0.0, lg = 0.0, a11 = 0.0, a22 = 0.0, torque_gain = 0.0;
  double back_emf_rate = 0.0, wheel_force_gain = 0.0, m_lg = 0.0, gravity_torque = 0.0,
         a11_a22 = 0.0;
  Robot() {
    m = Mp;  // no payload
    lg = Mp * l / m;
    const double ig = Mp * (2.0 * l) * (2.0 * l) / 12.0 + Mp * (lg - l) * (lg - l);
    a11 = 2.0 * Mw + 2.0 * Iw / (r * r) + m;
    a22 = ig + m * lg * lg;
    torque_gain = 2.0 * Km / R;
    back_emf_rate = Ke / r;
    wheel_force_gain = torque_gain / r;
    m_lg = m * lg;
    gravity_torque = m * g * lg;
    a11_a22 = a11 * a22;
  }
};

// ISMC's nine gains, in the controller's parameter order.
struct Gains {
  double lambda[2], k[2], l1[2], l2[2], phi;
};

struct LoopResult {
  double ise = 0.0;
  std::size_t steps = 0;
  bool fell = false;
};

// x_dd, theta_dd of the robot at (x_dot, theta, theta_dot) for voltage va (no force).
inline void accelerations(const Robot& p, double x_dot, double sin_t, double cos_t,
                          double theta_dot, double va, double& x_dd, double& theta_dd) {
  const double drive = va - p.back_emf_rate * x_dot;
  const double coupling = p.m_lg * cos_t;
  const double rhs_x = p.wheel_force_gain * drive + p.m_lg * theta_dot * theta_dot * sin_t + 0.0;
  const double rhs_theta = -(p.torque_gain * drive) + p.gravity_torque * sin_t + 0.0 * p.Z * cos_t;
  const double inverse_det = 1.0 / (p.a11_a22 - coupling * coupling);
  x_dd = (rhs_x * p.a22 - coupling * rhs_theta) * inverse_det;
  theta_dd = (p.a11 * rhs_theta - coupling * rhs_x) * inverse_det;
}

// sin and cos of the model's tilt in a function of its own, which the compiler may not merge
// with the plant's sin and cos of the same tilt (as the engine cannot: its model and its plant are
// two objects behind two calls).
[[gnu::noinline]] void separate_sin_cos(double theta, double& sin_t, double& cos_t) {
  sin_t = std::sin(theta);
  cos_t = std::cos(theta);
}

// Whose sin and cos the loop calls: the C library's, or the lane polynomials twsb uses.
enum class Sincos { c_library, lanes };

template <Sincos kSincos>
std::pair<double, double> sin_cos(double theta) {
  if constexpr (kSincos == Sincos::lanes)
    return lanes::scalar_sincos(theta);
  else
    return {std::sin(theta), std::cos(theta)};
}

// kSeparateModel: false is the plain loop, where GCC computes sin and cos of theta_k once for the
// model and the first RK4 stage (4 sincos calls per step); true keeps them apart (5, as the
// engine), to show what that one call costs.
// Flattened: with the inlined polynomials GCC would otherwise call the RK4 stages' lambda out of
// line (with the C library's sin and cos it inlines it either way).
template <bool kSeparateModel, Sincos kSincos = Sincos::c_library>
[[gnu::flatten]] LoopResult reference_episode(const Robot& p, const Gains& g, double duration,
                                              double dt, double x_target, double theta_fall) {
  const std::size_t n = static_cast<std::size_t>(std::llround(duration / dt));
  double s[4] = {0.0, 0.0, 0.0, 0.0};
  double z[2] = {0.0, 0.0}, e_prev[2] = {0.0, 0.0};
  double ise = 0.0, t_prev = 0.0, e2_prev = 0.0;
  LoopResult out;
  for (std::size_t k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt;
    // ISMC on the analytic affine model f + b Va of the nominal robot (force 0).
    double sin_t, cos_t;
    if constexpr (kSeparateModel) {
      separate_sin_cos(s[2], sin_t, cos_t);
    } else {
      std::tie(sin_t, cos_t) = sin_cos<kSincos>(s[2]);
    }
    double f[2], b[2];
    accelerations(p, s[1], sin_t, cos_t, s[3], 0.0, f[0], f[1]);
    {
      const double coupling = p.m_lg * cos_t;
      const double inverse_det = 1.0 / (p.a11_a22 - coupling * coupling);
      const double rx = p.wheel_force_gain, rt = -p.torque_gain;
      b[0] = (rx * p.a22 - coupling * rt) * inverse_det;
      b[1] = (p.a11 * rt - coupling * rx) * inverse_det;
    }
    const double e[2] = {x_target - s[0], 0.0 - s[2]};
    const double e_dot[2] = {0.0 - s[1], 0.0 - s[3]};
    double va = 0.0;
    for (int q = 0; q < 2; ++q) {
      if (k == 0)
        z[q] = -(g.lambda[q] * e[q] + e_dot[q]);
      else
        z[q] += (g.l2[q] - g.lambda[q]) * (e[q] - e_prev[q]) + dt * g.l1[q] * e_prev[q];
      e_prev[q] = e[q];
      const double sigma = g.lambda[q] * e[q] + e_dot[q] + z[q];
      const double equivalent = (0.0 - f[q] + g.l1[q] * e[q] + g.l2[q] * e_dot[q]) / b[q];
      const double switching = g.k[q] / b[q] * std::clamp(sigma / g.phi, -1.0, 1.0);
      va += equivalent + switching;
    }
    // The trapezoidal ISE over the samples.
    const double e2 = e[0] * e[0];
    if (k > 0) ise += 0.5 * (t - t_prev) * (e2_prev + e2);
    t_prev = t;
    e2_prev = e2;
    if (k == n) break;
    // One RK4 step with va held.
    double k1[4], k2[4], k3[4], k4[4], y[4];
    const auto rates = [&](const double* x, double* d) {
      d[0] = x[1];
      d[2] = x[3];
      const auto [sin_x, cos_x] = sin_cos<kSincos>(x[2]);
      accelerations(p, x[1], sin_x, cos_x, x[3], va, d[1], d[3]);
    };
    rates(s, k1);
    for (int i = 0; i < 4; ++i) y[i] = s[i] + 0.5 * dt * k1[i];
    rates(y, k2);
    for (int i = 0; i < 4; ++i) y[i] = s[i] + 0.5 * dt * k2[i];
    rates(y, k3);
    for (int i = 0; i < 4; ++i) y[i] = s[i] + dt * k3[i];
    rates(y, k4);
    for (int i = 0; i < 4; ++i)
      s[i] = s[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    if (!std::isfinite(s[0]) || !std::isfinite(s[1]) || !std::isfinite(s[2]) ||
        !std::isfinite(s[3]) || std::abs(s[2]) >= theta_fall) {
      out.fell = true;
      out.steps = k + 1;
      return out;
    }
  }
  out.ise = ise;
  out.steps = n;
  return out;
}

template <bool kSeparateModel, Sincos kSincos = Sincos::c_library>
void BM_ReferenceLoop(benchmark::State& state) {
  if (skip_unless_built(state, "ismc")) return;
  const StepProblem step = make_step_problem("ismc");
  const ScenarioCase& c = step.problem.evaluation.cases.front();
  // The engine gets its candidates in search coordinates (phi as log10); the loop, natural units.
  const std::vector<double>& v = step.default_gains;
  const std::vector<double> g = default_values(step.problem.controller_parameters);
  const Gains gains{{g[0], g[1]}, {g[2], g[3]}, {g[4], g[6]}, {g[5], g[7]}, g[8]};
  const Robot robot;
  const double duration = c.scenario.duration, dt = c.scenario.dt;
  const double target = c.scenario.reference.amplitude, fall = c.scenario.terminal_limit;

  const double engine_ise = evaluate_episode(step.problem.evaluation, v, c).metrics.ise;
  const LoopResult check =
      reference_episode<kSeparateModel, kSincos>(robot, gains, duration, dt, target, fall);
  const double difference = std::abs(check.ise - engine_ise) / std::abs(engine_ise);
  if (check.fell || !(difference <= kIseTolerance)) {
    state.SkipWithError(("the loop's ISE " + format_number(check.ise) + " is not the engine's " +
                         format_number(engine_ise) + " (relative difference " +
                         format_number(difference) + ")")
                            .c_str());
    return;
  }
  std::size_t steps = 0;
  const std::size_t allocations_before = allocation_count();
  for (auto _ : state) {
    const LoopResult r =
        reference_episode<kSeparateModel, kSincos>(robot, gains, duration, dt, target, fall);
    benchmark::DoNotOptimize(r.ise);
    steps += r.steps;
  }
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["steps_per_episode"] = static_cast<double>(check.steps);
  state.counters["ise"] = check.ise;
  state.counters["ise_relative_difference"] = difference;
  state.counters["allocations"] = static_cast<double>(allocation_count() - allocations_before);
}

const bool registered = [] {
  benchmark::RegisterBenchmark("BM_ReferenceLoop/ismc", BM_ReferenceLoop<false>)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_ReferenceLoop/ismc_separate_model", BM_ReferenceLoop<true>)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_ReferenceLoop/ismc_lane_sincos",
                               BM_ReferenceLoop<false, Sincos::lanes>)
      ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
}  // namespace tuner::bench
