// Physics of the cartpole equations (plugins/cartpole/cartpole_model.hpp, docs/plant.md): energy
// conservation, the power balance through the motor, equilibria, the closed-form upright and
// hanging modes, the directions of the responses and the integrator's order.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cartpole_model.hpp"
#include "plant_model_support.hpp"

namespace tuner::cartpole {
namespace {

using testing::Vec;
constexpr std::size_t kStates = CartpoleModel::kStates;
using S = Vec<kStates>;

using testing::rate_of;

// No motor coupling (K = 0) and no friction: nothing but gravity does work.
CartpoleConstants conservative() {
  CartpoleConstants c;
  c.K = 0.0;
  c.bc = 0.0;
  c.bp = 0.0;
  return c;
}

// Largest |E(t) - E(0)| / (m g l) over 20 s of free motion with step dt.
double energy_drift(double dt) {
  const CartpoleModel model(conservative());
  const auto rate = rate_of(model, 0.0);
  // From 0.3 rad the pole falls over and swings round through the bottom at ~9 rad/s.
  const auto energy = [&](const S& s) { return model.energy(s.data()); };
  return testing::max_energy_drift(rate, energy, S{0.0, 0.5, 0.3, 0.0}, dt, 20.0) / model.mgl;
}

TEST(CartpolePhysics, EnergyIsConservedWithoutMotorAndFriction) {
  const double fine = energy_drift(1e-3), coarse = energy_drift(2e-3);
  EXPECT_LT(fine, 1e-8);           // measured 1.2e-10; a model error shows at order 1
  EXPECT_GT(coarse / fine, 10.0);  // measured 15.8: the drift is RK4's, dt^4
}

// |change of mechanical energy - net energy delivered| / (m g l) after 2 s at voltage va from a
// tilt, with every loss on; the net energy delivered, Va i - R i^2 - bc x_dot^2 - bp theta_dot^2
// (the motor's mechanical power minus friction), is integrated alongside by the same RK4.
double power_balance_residual(double dt) {
  CartpoleConstants c;
  c.bp = 0.002;
  const CartpoleModel model(c);
  const double va = 3.0;
  using A = Vec<kStates + 1>;
  const auto rate = [&](const A& a) {
    A da{};
    model.rates(a.data(), va, 0.0, da.data());
    da[4] = va * model.current(va, a[1]) - model.dissipation(a.data(), va);
    return da;
  };
  A a{0.0, 0.0, 0.2, 0.0, 0.0};
  const double e0 = model.energy(a.data());
  for (long k = 0; k < std::lround(2.0 / dt); ++k) a = testing::rk4(rate, a, dt);
  EXPECT_GT(std::abs(model.energy(a.data()) - e0), 0.05 * model.mgl);  // measured 0.087 m g l
  return std::abs(model.energy(a.data()) - e0 - a[4]) / model.mgl;
}

TEST(CartpolePhysics, MotorPowerIsStoredOrDissipated) {
  const double fine = power_balance_residual(1e-3), coarse = power_balance_residual(2e-3);
  EXPECT_LT(fine, 1e-8);           // measured 3.9e-10
  EXPECT_GT(coarse / fine, 10.0);  // measured 16.0
}

TEST(CartpolePhysics, UprightAndHangingAreEquilibriaAnywhereOnTheTrack) {
  CartpoleConstants c;
  c.bp = 0.002;
  const CartpoleModel model(c);
  for (double x : {0.0, 2.5, -7.0})
    for (double theta : {0.0, std::numbers::pi, -std::numbers::pi}) {
      S ds;
      const S s{x, 0.0, theta, 0.0};
      model.rates(s.data(), 0.0, 0.0, ds.data());
      // sin(pi) is 1.2e-16, not 0: accelerations of that times g/l.
      for (double v : ds) EXPECT_NEAR(v, 0.0, 1e-13) << "x = " << x << ", theta = " << theta;
    }
}

TEST(CartpolePhysics, ConservativeModesAreTheClosedForm) {
  // K = bc = bp = 0: x is free (a double eigenvalue 0) and, eliminating x_dd from the two
  // linearized equations, theta_dd = +-w^2 theta with w^2 = mt m g l / (mt jp - (m l)^2): +-w
  // upright, +-i w hanging.
  const CartpoleConstants c = conservative();
  const CartpoleModel model(c);
  const double mt = c.M + c.m + c.Jm / (c.r * c.r), jp = 4.0 / 3.0 * c.m * c.l * c.l;
  const double w = std::sqrt(mt * c.m * c.g * c.l / (mt * jp - c.m * c.m * c.l * c.l));
  const auto up = testing::sorted_eigenvalues(testing::jacobian(rate_of(model, 0.0), S{}));
  EXPECT_NEAR(up[0].real(), -w, 1e-6 * w);
  EXPECT_NEAR(std::abs(up[1]), 0.0, 1e-4);  // a defective double root: sqrt(rounding)
  EXPECT_NEAR(std::abs(up[2]), 0.0, 1e-4);
  EXPECT_NEAR(up[3].real(), w, 1e-6 * w);
  const auto down = testing::sorted_eigenvalues(
      testing::jacobian(rate_of(model, 0.0), S{0.0, 0.0, std::numbers::pi, 0.0}));
  int oscillating = 0;
  for (const auto& lambda : down) {
    EXPECT_NEAR(lambda.real(), 0.0, 1e-4);
    if (std::abs(lambda.imag()) > 1.0) {
      EXPECT_NEAR(std::abs(lambda.imag()), w, 1e-6 * w);
      ++oscillating;
    }
  }
  EXPECT_EQ(oscillating, 2);
}

TEST(CartpolePhysics, DefaultUprightHasOneUnstableRealMode) {
  // With the motor's back-EMF damping and friction the unstable mode stays (slower than the
  // conservative w = 5.56 rad/s, as damping resists the cart's escape).
  const CartpoleModel model{CartpoleConstants{}};
  const auto eig = testing::sorted_eigenvalues(testing::jacobian(rate_of(model, 0.0), S{}));
  EXPECT_GT(eig[3].real(), 1.0);
  EXPECT_NEAR(eig[3].imag(), 0.0, 1e-9);
  EXPECT_LT(eig[2].real(), 1e-6);
}

TEST(CartpolePhysics, PositiveVoltagePushesTheCartForwardAndThePoleBack) {
  const CartpoleModel model{CartpoleConstants{}};
  S ds;
  model.rates(S{}.data(), 1.0, 0.0, ds.data());
  EXPECT_GT(ds[1], 0.0);
  EXPECT_LT(ds[3], 0.0);
  // A push at the tip tips the pole forward and, through the pivot, drags the cart back.
  model.rates(S{}.data(), 0.0, 1.0, ds.data());
  EXPECT_GT(ds[3], 0.0);
  EXPECT_LT(ds[1], 0.0);
}

TEST(CartpolePhysics, RungeKuttaIsFourthOrder) {
  const CartpoleModel model{CartpoleConstants{}};
  const auto rate = rate_of(model, 2.0);
  const auto step = [&](const S& s, double dt) { return testing::rk4(rate, s, dt); };
  const double ratio = testing::convergence_ratio(step, S{0.0, 0.0, 0.3, 0.0}, 0.01, 1.0);
  // measured 15.8
  EXPECT_GT(ratio, 14.0);
  EXPECT_LT(ratio, 18.0);
}

}  // namespace
}  // namespace tuner::cartpole
