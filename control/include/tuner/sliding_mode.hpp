#pragma once
// The integral sliding-mode law of Karam & Mjeed 2018 (section III), with the signs corrected as
// docs/controllers.md says and why. Shared by the ismc and mismc controllers.
//
// For each loop q in {x, theta} (theta_d = theta_d_dot = theta_d_ddot = 0):
//
//     e_q = q_d - q,   s0_q = lambda_q e_q + e_q_dot,   s_q = s0_q + z_q,   z_q(0) = -s0_q(0)
//     z_q_dot = -lambda_q e_q_dot + l1_q e_q + l2_q e_q_dot
//     equivalent_q = (q_d_ddot - f_q + l1_q e_q + l2_q e_q_dot) / b_q
//     switching_q  = (k_q / b_q) sat(s_q / phi)
//
// with ds/dt = f + b Va the controller's model (Plant::affine), read at the velocity and tilt-rate
// indices of the plant's PositionTiltIndices. ISMC applies
// Va = sum over q of (equivalent_q + switching_q); MISMC replaces switching_q by an Adaline.
#include <array>
#include <cstddef>
#include <span>
#include <string>

#include "tuner/control_export.hpp"
#include "tuner/controller.hpp"
#include "tuner/parameter.hpp"
#include "tuner/plant.hpp"
#include "tuner/state.hpp"

namespace tuner {

inline constexpr std::size_t kLoopX = 0;
inline constexpr std::size_t kLoopTheta = 1;
inline constexpr std::size_t kLoopCount = 2;

struct SlidingLoopGains {
  double lambda = 1.0;  // 1/s: slope of s0 (cancels out of s, see docs/controllers.md)
  double k = 0.0;       // m/s^2 or rad/s^2: switching gain
  double l1 = 0.0;      // 1/s^2: on the surface e_ddot = -l1 e - l2 e_dot (Eq. 26)
  double l2 = 0.0;      // 1/s
};

struct TUNER_CONTROL_EXPORT IntegralSlidingModeOptions {
  std::array<SlidingLoopGains, kLoopCount> loops{};
  double phi = 0.05;  // boundary layer of sat(s/phi), > 0
  double dt = 1e-3;   // s: the control period, > 0
  // Which loops contribute to Va. Both for the robot; the x loop alone serves plants without a
  // tilt (b_theta = 0), such as the single-axis test double of the Eq. 26 test.
  std::array<bool, kLoopCount> enabled{true, true};
  // |b_q| below this (or not finite) makes update() throw: the law would divide by ~0.
  double min_input_gain = 1e-9;
  // Where x, x_dot, theta, theta_dot sit in the plant's state (PlantShape::position_tilt).
  PositionTiltIndices indices{};

  // False, with the reason in *error (if given), for a value the law cannot run with.
  bool is_valid(std::string* error = nullptr) const;
};

// Everything the law computed for one loop at one control step.
struct SlidingLoopTerms {
  double error = 0.0;       // e_q
  double error_rate = 0.0;  // e_q_dot
  double s0 = 0.0;          // lambda e + e_dot
  double z = 0.0;           // the integral term
  double s = 0.0;           // the sliding variable s0 + z
  double drift = 0.0;       // f_q of the model
  double input_gain = 0.0;  // b_q of the model
  double equivalent = 0.0;  // V: (q_d_ddot - f_q + l1 e + l2 e_dot) / b_q
  double switching = 0.0;   // V: (k / b_q) sat(s / phi)
};

using SlidingTerms = std::array<SlidingLoopTerms, kLoopCount>;

// sat(v) = clamp(v, -1, 1).
TUNER_CONTROL_EXPORT double saturate(double v);

// The tracking errors of one loop: {e_q, e_q_dot, q_d_ddot}.
struct LoopError {
  double error = 0.0;
  double error_rate = 0.0;
  double desired_acceleration = 0.0;
};
TUNER_CONTROL_EXPORT LoopError loop_error(std::size_t loop, const State& s, const Reference& ref,
                                          const PositionTiltIndices& indices = {});

// The continuous-time law for one loop given its integral term z: every field of the terms.
// Does not check b (the caller does).
TUNER_CONTROL_EXPORT SlidingLoopTerms sliding_loop_terms(const SlidingLoopGains& gains, double phi,
                                                         const LoopError& e, double z, double drift,
                                                         double input_gain);

// z_q_dot = -lambda e_dot + l1 e + l2 e_dot.
TUNER_CONTROL_EXPORT double integral_term_rate(const SlidingLoopGains& gains, const LoopError& e);

// The discrete-time law: holds z_q between control steps.
//
// Integration of z over a control period: the e_dot terms of z_dot are integrated exactly (their
// integral from t_{k-1} to t_k is the change of e between the two samples), the l1 e term by
// forward Euler (e held from t_{k-1}, as the voltage is). So z_k = z_{k-1} + (l2 - lambda)
// (e_k - e_{k-1}) + dt l1 e_{k-1}, and lambda cancels out of s exactly, as in continuous time.
class TUNER_CONTROL_EXPORT IntegralSlidingMode {
 public:
  // Throws UsageError if the options are not valid.
  explicit IntegralSlidingMode(const IntegralSlidingModeOptions& options);

  // One control step: the state and reference at t_k and the model's affine form at that state.
  // The first call sets z = -s0 (s = 0: no reaching phase). Throws RunError if an enabled loop's
  // |b_q| < min_input_gain or b_q is not finite (the engine then marks the episode failed).
  const SlidingTerms& update(const State& s, const Reference& ref, const AffineModel& model);
  // update(), returning ismc_voltage() in a register: ismc's step, where reading the voltage back
  // from the object after the call would put a store and a load on the episode's critical path.
  double update_ismc_voltage(const State& s, const Reference& ref, const AffineModel& model);

  // The terms of the last update (zeros before the first).
  const SlidingTerms& terms() const { return terms_; }
  const IntegralSlidingModeOptions& options() const { return options_; }

  // ISMC's voltage from the last update: the sum over enabled loops of equivalent + switching
  // (summed by update(), in loop order, so that ismc reads it without a second pass).
  double ismc_voltage() const { return ismc_voltage_; }

 private:
  // update()'s work, for both entry points; returns the voltage it stores in ismc_voltage_.
  double step_terms(const State& s, const Reference& ref, const AffineModel& model);

  IntegralSlidingModeOptions options_;
  SlidingTerms terms_{};
  std::array<double, kLoopCount> z_{};
  std::array<double, kLoopCount> previous_error_{};
  // The constant factors of z's update, (l2 - lambda) and dt*l1, made once (the same products
  // the update would form each step, so the same bits).
  std::array<double, kLoopCount> z_rate_gain_{};
  std::array<double, kLoopCount> z_euler_gain_{};
  double ismc_voltage_ = 0.0;
  bool started_ = false;
};

// Where the law reads the plant's state: the setup's shape's position_tilt. Throws UsageError
// naming `controller` if the plant declares none (it is no position-and-tilt plant).
TUNER_CONTROL_EXPORT PositionTiltIndices position_tilt_indices(const ControllerSetup& setup,
                                                               const std::string& controller);

// The nine tunable values shared by ismc and mismc, in this order: lambda_x, lambda_theta, k_x,
// k_theta, l1_x, l2_x, l1_theta, l2_theta, phi. Defaults and signed search boxes in the .cpp.
TUNER_CONTROL_EXPORT ParameterList sliding_mode_parameters();
inline constexpr std::size_t kSlidingModeParameterCount = 9;

// Options from the first kSlidingModeParameterCount values (in sliding_mode_parameters() order).
// A loop whose k, l1 and l2 are all exactly 0 is switched off (IntegralSlidingModeOptions::
// enabled): with them, --fix k_x=0 --fix l1_x=0 --fix l2_x=0 makes a pure balance controller.
// Throws UsageError if there are too few values or the options are not valid (both loops off).
// `indices` says where the law reads the plant's state (PlantShape::position_tilt).
TUNER_CONTROL_EXPORT IntegralSlidingModeOptions sliding_mode_options(
    std::span<const double> values, double dt, const PositionTiltIndices& indices = {});

// What ismc and mismc need of a plant (ControllerFactory::check_plant): a position-and-tilt
// structure (PlantShape::position_tilt). Throws UsageError, one line naming `who` and the
// plant's states, for any other plant.
TUNER_CONTROL_EXPORT void require_position_tilt(const PlantShape& shape, const std::string& who);

}  // namespace tuner
