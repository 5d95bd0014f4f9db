#pragma once
// The equations of the double-cartpole plant (docs/plant.md): a double inverted pendulum on a
// force-driven cart in the form of Bogdanov, "Optimal control of a double inverted pendulum on a
// cart", OGI-CSE-04-006, 2004 (Eqs. 1-3), with viscous friction in the cart and both joints and
// a push at the tip. Free of the engine's types so that the plugin, its tests and its probe share
// one copy.
//
// State s = [x, x_dot, theta1, theta1_dot, theta2, theta2_dot]: cart position (m, positive
// toward +x) and velocity, the lower and upper links' angles from upright (rad, both absolute,
// positive leaning toward +x) and their rates. Input Fc (N): horizontal force on the cart.
// Disturbance: a horizontal force at the upper link's tip (N, toward +x).
#include <cmath>
#include <cstddef>

namespace tuner::double_cartpole {

struct DoubleCartpoleConstants {
  double m0 = 1.5;   // cart mass (kg)
  double m1 = 0.5;   // lower link mass (kg), a uniform rod
  double m2 = 0.75;  // upper link mass (kg), a uniform rod
  double L1 = 0.5;   // lower link length (m)
  double L2 = 0.75;  // upper link length (m)
  double g = 9.81;   // gravity (m/s^2)
  double b0 = 0.0;   // viscous friction of the cart (N s/m)
  double b1 = 0.0;   // viscous friction of the cart-link joint (N m s/rad)
  double b2 = 0.0;   // viscous friction of the link-link joint, on the relative rate (N m s/rad)
};

// Bogdanov's constants d1..d6, f1, f2 (centres of mass at mid-link, I = m L^2 / 12).
struct DoubleCartpoleModel {
  static constexpr std::size_t kStates = 6;

  explicit DoubleCartpoleModel(const DoubleCartpoleConstants& c)
      : c(c),
        d1(c.m0 + c.m1 + c.m2),
        d2((0.5 * c.m1 + c.m2) * c.L1),
        d3(0.5 * c.m2 * c.L2),
        d4((c.m1 / 3.0 + c.m2) * c.L1 * c.L1),
        d5(0.5 * c.m2 * c.L1 * c.L2),
        d6(c.m2 * c.L2 * c.L2 / 3.0),
        f1(d2 * c.g),
        f2(d3 * c.g) {}

  DoubleCartpoleConstants c;
  double d1, d2, d3, d4, d5, d6, f1, f2;

  // D^-1 = adjugate / det for the symmetric positive definite D (one division).
  struct InverseInertia {
    double a11, a12, a13, a22, a23, a33, inv_det;
  };
  InverseInertia inverse_inertia(double c1, double c2, double c12) const {
    const double b = d2 * c1, c = d3 * c2, e = d5 * c12;
    InverseInertia D;
    D.a11 = d4 * d6 - e * e;
    D.a12 = c * e - b * d6;
    D.a13 = b * e - c * d4;
    D.a22 = d1 * d6 - c * c;
    D.a23 = b * c - d1 * e;
    D.a33 = d1 * d4 - b * b;
    D.inv_det = 1.0 / (d1 * D.a11 + b * D.a12 + c * D.a13);
    return D;
  }

  // D(q) q_dd = H Fc - C(q, q_dot) q_dot - G(q) + Q_friction + Q_tip, with cos12 = cos(th1-th2),
  //   D = [d1, d2 cos1, d3 cos2; d2 cos1, d4, d5 cos12; d3 cos2, d5 cos12, d6]
  //   C q_dot = [-d2 sin1 w1^2 - d3 sin2 w2^2; d5 sin12 w2^2; -d5 sin12 w1^2]
  //   G = [0; -f1 sin1; -f2 sin2],  H = [1; 0; 0]
  //   Q_friction = [-b0 x_dot; -b1 w1 + b2 (w2 - w1); -b2 (w2 - w1)]
  //   Q_tip = F_tip [1; L1 cos1; L2 cos2]
  void rates(const double* s, double force, double tip_force, double* ds) const {
    const double v = s[1], w1 = s[3], w2 = s[5];
    const double s1 = std::sin(s[2]), c1 = std::cos(s[2]);
    const double s2 = std::sin(s[4]), c2 = std::cos(s[4]);
    const double s12 = std::sin(s[2] - s[4]), c12 = std::cos(s[2] - s[4]);
    const double relative = w2 - w1;
    const double r0 = force + d2 * s1 * w1 * w1 + d3 * s2 * w2 * w2 - c.b0 * v + tip_force;
    const double r1 =
        -d5 * s12 * w2 * w2 + f1 * s1 - c.b1 * w1 + c.b2 * relative + tip_force * c.L1 * c1;
    const double r2 = d5 * s12 * w1 * w1 + f2 * s2 - c.b2 * relative + tip_force * c.L2 * c2;
    const InverseInertia D = inverse_inertia(c1, c2, c12);
    ds[0] = v;
    ds[1] = (D.a11 * r0 + D.a12 * r1 + D.a13 * r2) * D.inv_det;
    ds[2] = w1;
    ds[3] = (D.a12 * r0 + D.a22 * r1 + D.a23 * r2) * D.inv_det;
    ds[4] = w2;
    ds[5] = (D.a13 * r0 + D.a23 * r1 + D.a33 * r2) * D.inv_det;
  }

  // d(ds)/dFc: the derivative is affine in the force, ds = rates(force = 0) + input_rates * Fc;
  // the first column of D^-1.
  void input_rates(const double* s, double* b) const {
    const InverseInertia D = inverse_inertia(std::cos(s[2]), std::cos(s[4]), std::cos(s[2] - s[4]));
    b[0] = 0.0;
    b[1] = D.a11 * D.inv_det;
    b[2] = 0.0;
    b[3] = D.a12 * D.inv_det;
    b[4] = 0.0;
    b[5] = D.a13 * D.inv_det;
  }

  // Mechanical energy 1/2 q_dot^T D q_dot + f1 cos1 + f2 cos2 (J), potential from the cart's
  // height.
  double energy(const double* s) const {
    const double v = s[1], w1 = s[3], w2 = s[5];
    const double c1 = std::cos(s[2]), c2 = std::cos(s[4]), c12 = std::cos(s[2] - s[4]);
    const double kinetic = 0.5 * (d1 * v * v + d4 * w1 * w1 + d6 * w2 * w2) + d2 * c1 * v * w1 +
                           d3 * c2 * v * w2 + d5 * c12 * w1 * w2;
    return kinetic + f1 * c1 + f2 * c2;
  }

  // Power lost to friction (W).
  double dissipation(const double* s) const {
    const double relative = s[5] - s[3];
    return c.b0 * s[1] * s[1] + c.b1 * s[3] * s[3] + c.b2 * relative * relative;
  }
};

}  // namespace tuner::double_cartpole
