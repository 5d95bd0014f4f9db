// Physics of the double-cartpole equations (plugins/double_cartpole/double_cartpole_model.hpp,
// docs/plant.md): energy conservation, the power balance, the four equilibria, the closed-form
// conservative modes upright and hanging, and the integrator's order.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "double_cartpole_model.hpp"
#include "plant_model_support.hpp"

namespace tuner::double_cartpole {
namespace {

using testing::Vec;
constexpr std::size_t kStates = DoubleCartpoleModel::kStates;
using S = Vec<kStates>;
constexpr double kPi = std::numbers::pi;

using testing::rate_of;

// The defaults with friction on the cart and both joints.
DoubleCartpoleConstants with_friction() {
  DoubleCartpoleConstants c;
  c.b0 = 0.2;
  c.b1 = 0.01;
  c.b2 = 0.02;
  return c;
}

// Largest |E(t) - E(0)| / E_scale over 20 s of frictionless free motion with step dt, from a
// chaotic start (both links fall and tumble).
double energy_drift(double dt) {
  const DoubleCartpoleModel model{DoubleCartpoleConstants{}};
  const auto rate = rate_of(model, 0.0);
  const auto energy = [&](const S& s) { return model.energy(s.data()); };
  const double scale = model.f1 + model.f2;  // the potential energy upright, 13.5 J
  return testing::max_energy_drift(rate, energy, S{0.0, 0.3, 0.4, 0.0, -0.3, 1.0}, dt, 20.0) /
         scale;
}

TEST(DoubleCartpolePhysics, EnergyIsConservedWithoutFriction) {
  const double fine = energy_drift(5e-4), coarse = energy_drift(1e-3);
  EXPECT_LT(fine, 1e-7);           // measured 1.1e-8; a model error shows at order 1
  EXPECT_GT(coarse / fine, 10.0);  // measured 15.1: the drift is RK4's, dt^4
}

// |change of mechanical energy - net work| / E_scale after 2 s of a force on the cart and a
// push at the tip with every friction on; the net work, Fc x_dot + F_tip v_tip - losses, is
// integrated alongside the state by the same RK4.
double power_balance_residual(double dt) {
  const DoubleCartpoleConstants c = with_friction();
  const DoubleCartpoleModel model(c);
  const double force = 5.0, tip = 1.0;
  using A = Vec<kStates + 1>;
  const auto rate = [&](const A& a) {
    A da{};
    model.rates(a.data(), force, tip, da.data());
    // The tip's horizontal speed: d/dt (x + L1 sin(theta1) + L2 sin(theta2)).
    const double tip_speed = a[1] + c.L1 * std::cos(a[2]) * a[3] + c.L2 * std::cos(a[4]) * a[5];
    da[6] = force * a[1] + tip * tip_speed - model.dissipation(a.data());
    return da;
  };
  A a{0.0, 0.0, 0.1, 0.0, -0.1, 0.0, 0.0};
  const double e0 = model.energy(a.data());
  for (long k = 0; k < std::lround(2.0 / dt); ++k) a = testing::rk4(rate, a, dt);
  const double scale = model.f1 + model.f2;
  EXPECT_GT(std::abs(model.energy(a.data()) - e0), 0.5 * scale);  // measured 2.1
  return std::abs(model.energy(a.data()) - e0 - a[6]) / scale;
}

TEST(DoubleCartpolePhysics, WorkIsStoredOrDissipated) {
  const double fine = power_balance_residual(2.5e-4), coarse = power_balance_residual(5e-4);
  EXPECT_LT(fine, 1e-8);           // measured 1.9e-10 of a change of 2.1 E_scale
  EXPECT_GT(coarse / fine, 10.0);  // measured 15.6
}

TEST(DoubleCartpolePhysics, EachLinkUpOrDownIsAnEquilibrium) {
  const DoubleCartpoleConstants c = with_friction();
  const DoubleCartpoleModel model(c);
  for (double x : {0.0, -3.0})
    for (double t1 : {0.0, kPi})
      for (double t2 : {0.0, kPi, -kPi}) {
        S ds;
        const S s{x, 0.0, t1, 0.0, t2, 0.0};
        model.rates(s.data(), 0.0, 0.0, ds.data());
        // sin(pi) is 1.2e-16, not 0: accelerations of that times g/L.
        for (double v : ds) EXPECT_NEAR(v, 0.0, 1e-13) << t1 << ", " << t2;
      }
}

// The nonzero roots mu = lambda^2 of det(G' - mu D0) = 0 for the frictionless linearization
// D0 q_dd = G' q at a configuration with cos(theta1) = c1, cos(theta2) = c2 (+-1), where
// G' = diag(0, F1 c1, F2 c2): the cubic's root mu = 0 is the free cart, the rest is
//   det(D0) mu^2 - (D1 (F1 D6 + F2 D4) - D2^2 F2 - D3^2 F1) mu + D1 F1 F2 = 0
// (expanding the determinant along its first row), with D0's entries from the link geometry.
std::array<double, 2> conservative_mu(const DoubleCartpoleConstants& c, double c1, double c2) {
  const double l1 = c.L1 / 2, l2 = c.L2 / 2;  // centres of mass at mid-link
  const double i1 = c.m1 * c.L1 * c.L1 / 12, i2 = c.m2 * c.L2 * c.L2 / 12;
  const double D1 = c.m0 + c.m1 + c.m2, D2 = (c.m1 * l1 + c.m2 * c.L1) * c1, D3 = c.m2 * l2 * c2,
               D4 = c.m1 * l1 * l1 + c.m2 * c.L1 * c.L1 + i1, D5 = c.m2 * c.L1 * l2 * c1 * c2,
               D6 = c.m2 * l2 * l2 + i2;
  const double F1 = (c.m1 * l1 + c.m2 * c.L1) * c.g * c1, F2 = c.m2 * l2 * c.g * c2;
  const double det = D1 * (D4 * D6 - D5 * D5) - D2 * (D2 * D6 - D3 * D5) + D3 * (D2 * D5 - D3 * D4);
  const double b = D1 * (F1 * D6 + F2 * D4) - D2 * D2 * F2 - D3 * D3 * F1;
  const double disc = b * b - 4.0 * det * D1 * F1 * F2;
  return {(b - std::sqrt(disc)) / (2.0 * det), (b + std::sqrt(disc)) / (2.0 * det)};
}

TEST(DoubleCartpolePhysics, ConservativeModesAreTheClosedForm) {
  const DoubleCartpoleConstants c;
  const DoubleCartpoleModel model(c);
  // Upright: two real unstable modes (4.10 and 10.39 rad/s with Bogdanov's values) (+-sqrt(mu), mu
  // > 0), and the free cart's double 0.
  const auto mu_up = conservative_mu(c, 1.0, 1.0);
  const auto up = testing::sorted_eigenvalues(testing::jacobian(rate_of(model, 0.0), S{}));
  ASSERT_GT(mu_up[0], 0.0);
  EXPECT_NEAR(up[5].real(), std::sqrt(mu_up[1]), 1e-6 * std::sqrt(mu_up[1]));
  EXPECT_NEAR(up[4].real(), std::sqrt(mu_up[0]), 1e-6 * std::sqrt(mu_up[0]));
  EXPECT_NEAR(up[1].real(), -std::sqrt(mu_up[0]), 1e-6 * std::sqrt(mu_up[0]));
  EXPECT_NEAR(up[0].real(), -std::sqrt(mu_up[1]), 1e-6 * std::sqrt(mu_up[1]));
  EXPECT_NEAR(std::abs(up[2]), 0.0, 1e-4);
  EXPECT_NEAR(std::abs(up[3]), 0.0, 1e-4);
  // Hanging (the signs of c1, c2 flip G' and D0's couplings): mu < 0, two oscillations.
  const auto mu_down = conservative_mu(c, -1.0, -1.0);
  ASSERT_LT(mu_down[1], 0.0);
  const auto down = testing::sorted_eigenvalues(
      testing::jacobian(rate_of(model, 0.0), S{0.0, 0.0, kPi, 0.0, kPi, 0.0}));
  std::vector<double> frequencies;
  for (const auto& lambda : down) {
    EXPECT_NEAR(lambda.real(), 0.0, 1e-4);
    if (lambda.imag() > 1.0) frequencies.push_back(lambda.imag());
  }
  ASSERT_EQ(frequencies.size(), 2u);
  std::sort(frequencies.begin(), frequencies.end());
  EXPECT_NEAR(frequencies[0], std::sqrt(-mu_down[1]), 1e-6 * frequencies[0]);
  EXPECT_NEAR(frequencies[1], std::sqrt(-mu_down[0]), 1e-6 * frequencies[1]);
}

TEST(DoubleCartpolePhysics, RungeKuttaIsFourthOrder) {
  const DoubleCartpoleConstants c = with_friction();
  const DoubleCartpoleModel model(c);
  const auto rate = rate_of(model, 3.0, 0.2);
  const auto step = [&](const S& s, double dt) { return testing::rk4(rate, s, dt); };
  // 0.5 s from a tilt, before the links tumble: over 1 s the states grow by e^10 and the dt^5
  // term still shows at these steps (ratio ~21 at dt = 2.5 ms).
  const double ratio =
      testing::convergence_ratio(step, S{0.0, 0.0, 0.2, 0.0, -0.1, 0.0}, 0.01, 0.5);
  EXPECT_GT(ratio, 14.0);  // measured 15.8
  EXPECT_LT(ratio, 18.0);
}

}  // namespace
}  // namespace tuner::double_cartpole
