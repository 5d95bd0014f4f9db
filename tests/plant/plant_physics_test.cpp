// Physical properties of the twsb model: conservation, the upright instability, the directions of
// the responses, the payload geometry, and the integrator's order.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "tuner/linear_model.hpp"
#include "twsb_test_support.hpp"

namespace tuner::twsb {
namespace {

using testing::make_twsb;

// Mechanical energy of the robot (kinetic energy of the Lagrangian plus potential energy).
double energy(const TwsbPlant& p, const State& s) {
  const double c = std::cos(s[kTheta]);
  const double m_lg = p.mass() * p.lg();
  return 0.5 * p.a11() * s[kXDot] * s[kXDot] + m_lg * c * s[kXDot] * s[kThetaDot] +
         0.5 * p.a22() * s[kThetaDot] * s[kThetaDot] + m_lg * p.parameters().g * c;
}

// Largest |E(t) - E(0)| over `seconds` of free motion with step dt.
double energy_drift(const TwsbPlant& p, State s, double dt, double seconds) {
  const double e0 = energy(p, s);
  double drift = 0.0;
  const int steps = static_cast<int>(std::lround(seconds / dt));
  for (int k = 0; k < steps; ++k) {
    s = p.step(s, {0.0, 0.0}, dt);
    drift = std::max(drift, std::abs(energy(p, s) - e0));
  }
  return drift;
}

TEST(TwsbPhysics, EnergyIsConservedWithoutMotorTorque) {
  // Km = 0 removes the only non-conservative force (the motor with its back-EMF damping). From a
  // 0.3 rad tilt the body falls over and swings round through the bottom at ~20 rad/s over 3 s:
  // a demanding test of every term of the mass matrix and of the gravity sign.
  const TwsbPlant p = make_twsb({{"Km", 0.0}});
  const State start{0.0, 0.2, 0.3, 0.0};
  const double scale = p.mass() * p.parameters().g * p.lg();  // 11.8 J, the energy's size
  const double drift_1ms = energy_drift(p, start, 1e-3, 3.0);
  const double drift_2ms = energy_drift(p, start, 2e-3, 3.0);
  // RK4 at 1 ms: about 1e-8 of the scale is measured; 1e-6 leaves a factor 100 while any model
  // error (a wrong sign, a missing term) would show at order 1.
  EXPECT_LT(drift_1ms / scale, 1e-6);
  // The drift is the integrator's: it falls like dt^4 (measured ratio ~16), not a model residue.
  EXPECT_GT(drift_2ms / drift_1ms, 10.0);
}

TEST(TwsbPhysics, UprightHasOneUnstableRealMode) {
  const TwsbPlant p = make_twsb();
  const LinearModel lin = linearize(p, State{0, 0, 0, 0}, 0.0);
  const Eigen::Vector4cd eig = Eigen::EigenSolver<Eigen::Matrix4d>(lin.A).eigenvalues();
  int unstable = 0;
  for (const auto& lambda : eig) {
    if (lambda.real() <= 0.0) continue;
    ++unstable;
    EXPECT_NEAR(lambda.imag(), 0.0, 1e-9);
    EXPECT_GT(lambda.real(), 9.8);  // measured 9.8869 rad/s
    EXPECT_LT(lambda.real(), 10.0);
  }
  EXPECT_EQ(unstable, 1);
}

TEST(TwsbPhysics, WithoutBackEmfUprightModesAreTheInvertedPendulumPair) {
  // With Ke = 0 nothing depends on x or x_dot, and the tilt obeys theta_dd = w^2 theta with
  // w^2 = a11 m g Lg / (a11 a22 - (m Lg)^2) (eliminate x_dd from the two linearized equations).
  const TwsbPlant p = make_twsb({{"Ke", 0.0}});
  const double m_lg = p.mass() * p.lg();
  const double w = std::sqrt(p.a11() * m_lg * p.parameters().g / (p.a11() * p.a22() - m_lg * m_lg));
  const LinearModel lin = linearize(p, State{0, 0, 0, 0}, 0.0);
  const Eigen::Vector4cd eig = Eigen::EigenSolver<Eigen::Matrix4d>(lin.A).eigenvalues();
  double largest = -1e9, smallest = 1e9;
  for (const auto& lambda : eig) {
    largest = std::max(largest, lambda.real());
    smallest = std::min(smallest, lambda.real());
  }
  EXPECT_NEAR(largest, w, 1e-6 * w);  // w = 9.9352 rad/s for the nominal robot
  EXPECT_NEAR(smallest, -w, 1e-6 * w);
}

TEST(TwsbPhysics, PositiveVoltageDrivesForwardAndTiltsBack) {
  const TwsbPlant p = make_twsb();
  const State d = p.derivative(State{0, 0, 0, 0}, {1.0, 0.0});
  EXPECT_GT(d[kXDot], 0.0);      // the wheels push the axle toward +x
  EXPECT_LT(d[kThetaDot], 0.0);  // the motor's reaction and the axle's inertia tilt the body back
}

TEST(TwsbPhysics, GravityTipsALeaningBodyFurther) {
  const TwsbPlant p = make_twsb();
  EXPECT_GT(p.derivative(State{0, 0, 0.1, 0}, {0.0, 0.0})[kThetaDot], 0.0);
  EXPECT_LT(p.derivative(State{0, 0, -0.1, 0}, {0.0, 0.0})[kThetaDot], 0.0);
}

TEST(TwsbPhysics, ForceResponseDependsOnWhereItActsAsForARigidBody) {
  // A push toward +x at the default height Z = 2l = 0.4 m, above the centre of percussion
  // a22 / (m Lg) = 0.267 m: the body tilts forward and the free axle recoils backward. At the
  // centre of percussion the axle does not move; at the axle itself it moves forward while the
  // body lags behind.
  const State rest{0, 0, 0, 0};
  const double force = 10.0;
  {
    const TwsbPlant p = make_twsb();
    const State d = p.derivative(rest, {0.0, force});
    EXPECT_GT(d[kThetaDot], 0.0);
    EXPECT_LT(d[kXDot], 0.0);
  }
  {
    const TwsbPlant nominal = make_twsb();
    const double percussion = nominal.a22() / (nominal.mass() * nominal.lg());
    EXPECT_NEAR(percussion, 0.32 / 1.2, 1e-12);
    const TwsbPlant p = make_twsb({{"Z", percussion}});
    const State d = p.derivative(rest, {0.0, force});
    EXPECT_NEAR(d[kXDot], 0.0, 1e-12);
    EXPECT_GT(d[kThetaDot], 0.0);
  }
  {
    const TwsbPlant p = make_twsb({{"Z", 0.0}});
    const State d = p.derivative(rest, {0.0, force});
    EXPECT_GT(d[kXDot], 0.0);
    EXPECT_LT(d[kThetaDot], 0.0);
  }
}

TEST(TwsbPhysics, AffineDecompositionReproducesTheDerivative) {
  const TwsbPlant p = make_twsb({{"M", 3.0}, {"y", 1.5}});
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const State s{unit(rng), 2.0 * unit(rng), 1.5 * unit(rng), 5.0 * unit(rng)};
    const double voltage = 24.0 * unit(rng);
    const double force = 30.0 * unit(rng);
    const AffineModel model = p.affine(s, force);
    const State d = p.derivative(s, {voltage, force});
    EXPECT_NEAR(model.f[kXDot] + model.b[kXDot] * voltage, d[kXDot], 1e-10 * (1.0 + std::abs(d[kXDot])));
    EXPECT_NEAR(model.f[kThetaDot] + model.b[kThetaDot] * voltage, d[kThetaDot],
                1e-10 * (1.0 + std::abs(d[kThetaDot])));
    EXPECT_EQ(d[kX], s[kXDot]);
    EXPECT_EQ(d[kTheta], s[kThetaDot]);
  }
}

State integrate(const TwsbPlant& p, State s, double voltage, double dt, int steps) {
  for (int k = 0; k < steps; ++k) s = p.step(s, {voltage, 0.0}, dt);
  return s;
}

double distance(const State& a, const State& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum);
}

TEST(TwsbPhysics, RungeKuttaIsFourthOrder) {
  // 0.4 s of a falling, driven robot; the reference at dt = 1e-4 is (1e-4/5e-3)^4 ~ 1e-7 times
  // more accurate than the coarsest run, so it does not bias the ratios.
  const TwsbPlant p = make_twsb();
  const State start{0.0, 0.0, 0.2, 0.0};
  const State reference = integrate(p, start, 2.0, 1e-4, 4000);
  const double e20 = distance(integrate(p, start, 2.0, 0.02, 20), reference);
  const double e10 = distance(integrate(p, start, 2.0, 0.01, 40), reference);
  const double e5 = distance(integrate(p, start, 2.0, 0.005, 80), reference);
  EXPECT_NEAR(e20 / e10, 16.0, 2.0);
  EXPECT_NEAR(e10 / e5, 16.0, 2.0);
}

TEST(TwsbGeometry, PayloadMovesTheCentreOfMassAndTheInertia) {
  // Mp = 6, l = 0.2, M = 10, m = 16, Q = y*l. The rod alone: Mp (2l)^2 / 12 = 0.08 kg m^2.
  //  y = 0: Q = 0.0: Lg = (1.2 + 0) / 16 = 0.075;
  //         Ig = 0.08 + 6 (0.075 - 0.2)^2 + 10 (0 - 0.075)^2 = 0.08 + 0.09375 + 0.05625 = 0.23
  //  y = 1: Q = 0.2: Lg = (1.2 + 2) / 16 = 0.2;  Ig = 0.08 + 0 + 0 = 0.08
  //  y = 2: Q = 0.4: Lg = (1.2 + 4) / 16 = 0.325;
  //         Ig = 0.08 + 6 (0.125)^2 + 10 (0.075)^2 = 0.08 + 0.09375 + 0.05625 = 0.23
  // Inertia about the axle, by the parallel-axis theorem on rod and payload separately:
  //  a22 = Mp (2l)^2 / 3 + M Q^2 = 0.32 + 10 Q^2 -> 0.32, 0.72, 1.92.
  // a11 = 2 Mw + 2 Iw / r^2 + m = 0.6 + 0.0034 / 0.005929 + 16.
  struct Case {
    double y, lg, ig, a22;
  };
  const Case cases[] = {{0.0, 0.075, 0.23, 0.32}, {1.0, 0.2, 0.08, 0.72}, {2.0, 0.325, 0.23, 1.92}};
  for (const Case& c : cases) {
    SCOPED_TRACE("y = " + std::to_string(c.y));
    const TwsbPlant p = make_twsb({{"M", 10.0}, {"y", c.y}});
    EXPECT_DOUBLE_EQ(p.mass(), 16.0);
    EXPECT_NEAR(p.lg(), c.lg, 1e-14);
    EXPECT_NEAR(p.ig(), c.ig, 1e-14);
    EXPECT_NEAR(p.a22(), c.a22, 1e-14);
    EXPECT_NEAR(p.a11(), 0.6 + 0.0034 / 0.005929 + 16.0, 1e-12);
  }
}

TEST(TwsbGeometry, WithoutPayloadTheBodyIsTheRod) {
  // Lg = l = 0.2, Ig = Mp (2l)^2 / 12 = 0.08, a22 = Mp (2l)^2 / 3 = 0.32, whatever y says.
  for (double y : {0.0, 2.0}) {
    const TwsbPlant p = make_twsb({{"y", y}});
    EXPECT_NEAR(p.lg(), 0.2, 1e-15);
    EXPECT_NEAR(p.ig(), 0.08, 1e-15);
    EXPECT_NEAR(p.a22(), 0.32, 1e-15);
  }
}

}  // namespace
}  // namespace tuner::twsb
