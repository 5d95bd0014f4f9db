// Physics of the dc-motor equations (plugins/dc_motor/dc_motor_model.hpp, docs/plant.md): the
// power balance, rest as an equilibrium, the closed-form linear modes and the integrator's order.
#include <gtest/gtest.h>

#include <cmath>

#include "dc_motor_model.hpp"
#include "plant_model_support.hpp"

namespace tuner::dc_motor {
namespace {

using testing::Vec;
constexpr std::size_t kStates = DcMotorModel::kStates;
using S = Vec<kStates>;

auto rate_of(const MotorConstants& c, double va, double load = 0.0) {
  return testing::rate_of(DcMotorModel{c}, va, load);
}

// Largest |E(t) - E(0)| over 20 s of a lossless motor (R = b = 0, Va = 0) with step dt.
double lossless_drift(double dt) {
  MotorConstants c;
  c.R = 0.0;
  c.b = 0.0;
  const auto energy = [&](const S& s) { return DcMotorModel{c}.energy(s.data()); };
  const S start{0.0, 50.0, 3.0};
  return testing::max_energy_drift(rate_of(c, 0.0), energy, start, dt, 20.0) / energy(start);
}

TEST(DcMotorPhysics, LosslessMotorConservesItsStoredEnergy) {
  // The rotor and the inductance exchange energy through K (an LC-like oscillation at
  // K/sqrt(J L) = 63 rad/s, 200 periods in 20 s) and nothing is lost.
  const double fine = lossless_drift(2e-4), coarse = lossless_drift(4e-4);
  // Measured 5.7e-9 of the energy at 0.2 ms; a wrong sign in either coupling term grows or
  // kills the oscillation at order 1.
  EXPECT_LT(fine, 1e-7);
  // What drifts is RK4's own damping of an oscillator (dt^4 or faster), not a model residue.
  EXPECT_GT(coarse / fine, 10.0);
}

// |stored energy change - net energy delivered| / stored after a 0.2 s spin-up at 12 V against a
// load, with step dt. The net energy delivered, Va i - R i^2 - b w^2 - T_load w, is integrated
// alongside the state by the same RK4.
double power_balance_residual(double dt) {
  const MotorConstants c;
  const double va = 12.0, load = 0.05;
  using A = Vec<kStates + 1>;  // the state and the net energy delivered
  const auto rate = [&](const A& a) {
    A da{};
    DcMotorModel{c}.rates(a.data(), va, load, da.data());
    da[3] = va * a[2] - DcMotorModel{c}.dissipation(a.data()) - load * a[1];
    return da;
  };
  A a{0.0, 0.0, 0.0, 0.0};
  for (long k = 0; k < std::lround(0.2 / dt); ++k) a = testing::rk4(rate, a, dt);
  const double stored = DcMotorModel{c}.energy(a.data());  // 2.2 J
  EXPECT_GT(stored, 1.0);
  return std::abs(stored - a[3]) / stored;
}

TEST(DcMotorPhysics, SourcePowerIsStoredOrDissipated) {
  // Va i = d/dt (J w^2/2 + L i^2/2) + R i^2 + b w^2 + T_load w.
  const double fine = power_balance_residual(1e-4), coarse = power_balance_residual(2e-4);
  EXPECT_LT(fine, 1e-7);  // measured 2.3e-9; a missing or wrong term leaves order 1e-2 or more
  EXPECT_GT(coarse / fine, 10.0);
}

TEST(DcMotorPhysics, RestIsAnEquilibriumAtAnyAngle) {
  const MotorConstants c;
  for (double theta : {0.0, 1.0, -40.0}) {
    S ds;
    const S s{theta, 0.0, 0.0};
    DcMotorModel{c}.rates(s.data(), 0.0, 0.0, ds.data());
    for (double v : ds) EXPECT_EQ(v, 0.0);
  }
}

TEST(DcMotorPhysics, SteadySpeedUnderConstantVoltage) {
  // d omega = d i = 0 gives omega = K Va / (R b + K^2) and i = b omega / K.
  const MotorConstants c;
  const double va = 10.0;
  const double omega = c.K * va / (c.R * c.b + c.K * c.K);
  S ds;
  const S s{0.0, omega, c.b * omega / c.K};
  DcMotorModel{c}.rates(s.data(), va, 0.0, ds.data());
  EXPECT_NEAR(ds[1], 0.0, 1e-9);
  EXPECT_NEAR(ds[2], 0.0, 1e-9);
}

TEST(DcMotorPhysics, LinearModesAreTheClosedForm) {
  // A = [0 1 0; 0 -b/J K/J; 0 -K/L -R/L]: 0 and the roots of
  // s^2 + (b/J + R/L) s + (b R + K^2)/(J L).
  const MotorConstants c;
  const auto eig = testing::sorted_eigenvalues(testing::jacobian(rate_of(c, 0.0), S{0.3, 0, 0}));
  const double p = c.b / c.J + c.R / c.L, q = (c.b * c.R + c.K * c.K) / (c.J * c.L);
  const double disc = p * p - 4.0 * q;
  ASSERT_GT(disc, 0.0);  // the defaults are overdamped: two real modes (-389.7, -10.5 rad/s)
  const double fast = (-p - std::sqrt(disc)) / 2.0, slow = (-p + std::sqrt(disc)) / 2.0;
  EXPECT_NEAR(eig[0].real(), fast, 1e-6 * std::abs(fast));
  EXPECT_NEAR(eig[1].real(), slow, 1e-6 * std::abs(slow));
  EXPECT_NEAR(eig[2].real(), 0.0, 1e-6);
  for (const auto& lambda : eig) EXPECT_NEAR(lambda.imag(), 0.0, 1e-9);
}

TEST(DcMotorPhysics, RungeKuttaIsFourthOrder) {
  // A voltage step from rest: the electrical transient (R/L = 400/s) is the hard part; at
  // dt = 1 ms its lambda*dt = 0.4, in the asymptotic range.
  const MotorConstants c;
  const auto rate = rate_of(c, 12.0, 0.02);
  const auto step = [&](const S& s, double dt) { return testing::rk4(rate, s, dt); };
  const double ratio = testing::convergence_ratio(step, S{0.0, 0.0, 0.0}, 1e-3, 0.05);
  EXPECT_GT(ratio, 14.0);
  EXPECT_LT(ratio, 18.0);
}

}  // namespace
}  // namespace tuner::dc_motor
