// Physics of the maglev equations (plugins/maglev/maglev_model.hpp, docs/plant.md): the
// operating point is an equilibrium, the linearized modes are the closed form (+-44.3 and
// -20 rad/s), the two energy balances hold along a trajectory, and the integrator's order.
#include <gtest/gtest.h>

#include <cmath>

#include "maglev_model.hpp"
#include "plant_model_support.hpp"

namespace tuner::maglev {
namespace {

using testing::Vec;
constexpr std::size_t kStates = MaglevModel::kStates;
using S = Vec<kStates>;

auto rate_of(const MaglevConstants& c, double v, double force = 0.0) {
  return testing::rate_of(MaglevModel{c}, v, force);
}

TEST(MaglevPhysics, OperatingPointIsAnEquilibrium) {
  // z0 = 10 mm, i0 = z0 sqrt(m g / k) = 1 A, V0 = R i0 = 10 V: the numbers.
  const MaglevConstants c;
  const MaglevModel model{c};
  EXPECT_NEAR(model.holding_current(0.01), 1.0, 1e-12);
  S ds;
  const S s{0.01, 0.0, 1.0};
  model.rates(s.data(), 10.0, 0.0, ds.data());
  for (double v : ds) EXPECT_NEAR(v, 0.0, 1e-12);
  // Any gap has its holding current: i proportional to z.
  const S low{0.006, 0.0, model.holding_current(0.006)};
  model.rates(low.data(), c.R * low[2], 0.0, ds.data());
  for (double v : ds) EXPECT_NEAR(v, 0.0, 1e-12);
  // 10 % more current lifts the ball: the gap's acceleration is negative (toward the magnet).
  const S more{0.01, 0.0, 1.1};
  model.rates(more.data(), 11.0, 0.0, ds.data());
  EXPECT_NEAR(ds[1], 9.81 * (1.0 - 1.21), 1e-12);
}

TEST(MaglevPhysics, LinearModesAreTheClosedForm) {
  // A = [0 1 0; 2 g / z0 0 -2 g / i0; 0 0 -R/L]: +-sqrt(2 g / z0) = +-44.29 and -R/L = -20 rad/s.
  const MaglevConstants c;
  const auto eig =
      testing::sorted_eigenvalues(testing::jacobian(rate_of(c, 10.0), S{0.01, 0.0, 1.0}));
  const double unstable = std::sqrt(2.0 * c.g / 0.01);
  EXPECT_NEAR(unstable, 44.29, 0.005);
  EXPECT_NEAR(eig[0].real(), -unstable, 1e-5 * unstable);
  EXPECT_NEAR(eig[1].real(), -c.R / c.L, 1e-5 * 20.0);
  EXPECT_NEAR(eig[2].real(), unstable, 1e-5 * unstable);
  for (const auto& lambda : eig) EXPECT_NEAR(lambda.imag(), 0.0, 1e-9);
}

// |change of each stored energy - the work done on it| / the energy scale, after 0.1 s of a
// 10.5 V coil (the ball rises about 1.5 mm) against a 5 mN push, integrated with the state by the
// same RK4.
double energy_balance_residual(double dt) {
  const MaglevConstants c;
  const MaglevModel model{c};
  const double v = 10.5, push = 0.005;
  using A = Vec<kStates + 2>;  // the state, the work on the ball, the net work on the coil
  const auto rate = [&](const A& a) {
    A da{};
    model.rates(a.data(), v, push, da.data());
    const double z = a[0], z_dot = a[1], i = a[2];
    da[3] = (push - c.k * i * i / (z * z)) * z_dot;  // magnet and push on the ball
    da[4] = v * i - c.R * i * i;                     // source minus resistance
    return da;
  };
  A a{0.01, 0.0, 1.0, 0.0, 0.0};
  const double ball0 = model.mechanical_energy(a.data()), coil0 = model.coil_energy(a.data());
  for (long k = 0; k < std::lround(0.1 / dt); ++k) a = testing::rk4(rate, a, dt);
  const double ball = model.mechanical_energy(a.data()) - ball0;
  const double coil = model.coil_energy(a.data()) - coil0;
  EXPECT_GT(std::abs(ball), 1e-5);  // something happened: the ball moved
  EXPECT_GT(std::abs(coil), 1e-3);
  return std::max(std::abs(ball - a[3]) / std::abs(ball), std::abs(coil - a[4]) / std::abs(coil));
}

TEST(MaglevPhysics, EnergyChangesByTheWorkDone) {
  // d/dt (m z_dot^2/2 - m g z) = (F - k i^2/z^2) z_dot and d/dt (L i^2/2) = V i - R i^2.
  const double fine = energy_balance_residual(1e-4), coarse = energy_balance_residual(2e-4);
  EXPECT_LT(fine, 1e-8);  // a wrong sign or factor in the force leaves order 1
  EXPECT_GT(coarse / fine, 10.0);
}

TEST(MaglevPhysics, RungeKuttaIsFourthOrder) {
  const MaglevConstants c;
  const auto rate = rate_of(c, 10.5);
  const auto step = [&](const S& s, double dt) { return testing::rk4(rate, s, dt); };
  const double ratio = testing::convergence_ratio(step, S{0.01, 0.0, 1.0}, 1e-3, 0.05);
  EXPECT_GT(ratio, 14.0);
  EXPECT_LT(ratio, 18.0);
}

}  // namespace
}  // namespace tuner::maglev
