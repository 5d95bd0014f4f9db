#pragma once
// The equations of the cartpole plant (docs/plant.md), free of the engine's types so that the
// plugin, its tests and its probe share one copy.
//
// State s = [x, x_dot, theta, theta_dot]: cart position (m, positive toward +x), its velocity,
// pole angle from upright (rad, positive leaning toward +x) and its rate. Input Va (V): the
// voltage of a DC motor whose pulley of radius r pulls the cart's belt (Va > 0 drives toward
// +x); the armature inductance is neglected (the current follows the voltage). Disturbance: a
// horizontal force at the pole's tip (N, toward +x).
#include <cmath>
#include <cstddef>

namespace tuner::cartpole {

struct CartpoleConstants {
  double M = 0.5;    // cart mass (kg)
  double m = 0.2;    // pole mass (kg), a uniform rod
  double l = 0.3;    // pivot to the pole's centre of mass, half the pole's length (m)
  double g = 9.81;   // gravity (m/s^2)
  double K = 0.05;   // motor torque = back-EMF constant (N m/A = V s/rad)
  double R = 1.0;    // motor resistance (ohm)
  double r = 0.02;   // pulley radius (m)
  double Jm = 1e-5;  // motor and pulley inertia (kg m^2)
  double bc = 0.1;   // viscous friction of the cart (N s/m)
  double bp = 0.0;   // viscous friction of the pivot (N m s/rad)
};

// Constant factors of the equations, made once per plant.
struct CartpoleModel {
  static constexpr std::size_t kStates = 4;

  explicit CartpoleModel(const CartpoleConstants& c)
      : c(c),
        mt(c.M + c.m + c.Jm / (c.r * c.r)),
        jp(4.0 / 3.0 * c.m * c.l * c.l),
        ml(c.m * c.l),
        force_gain(c.K / (c.R * c.r)),
        back_emf_rate(c.K / c.r),
        mgl(c.m * c.g * c.l),
        mt_jp(mt * jp) {}

  CartpoleConstants c;
  double mt;             // translational inertia: cart, pole and motor reflected (kg)
  double jp;             // pole inertia about the pivot, 4/3 m l^2 (kg m^2)
  double ml;             // m l (kg m)
  double force_gain;     // belt force per volt of armature drive, K/(R r) (N/V)
  double back_emf_rate;  // back-EMF per cart speed, K/r (V s/m)
  double mgl;            // m g l (N m)
  double mt_jp;          // mt jp

  // Motor current (A) at voltage va and cart speed x_dot.
  double current(double va, double x_dot) const { return (va - back_emf_rate * x_dot) / c.R; }

  // [mt, m l cos; m l cos, jp] [x_dd; theta_dd] = [rhs_x; rhs_theta] (Lagrange):
  //   rhs_x     = Kf (Va - K x_dot / r) - bc x_dot + m l theta_dot^2 sin + F_tip
  //   rhs_theta = m g l sin - bp theta_dot + F_tip 2 l cos
  void rates(const double* s, double va, double tip_force, double* ds) const {
    const double x_dot = s[1], sin_t = std::sin(s[2]), cos_t = std::cos(s[2]), w = s[3];
    const double rhs_x =
        force_gain * (va - back_emf_rate * x_dot) - c.bc * x_dot + ml * w * w * sin_t + tip_force;
    const double rhs_t = mgl * sin_t - c.bp * w + tip_force * 2.0 * c.l * cos_t;
    const double coupling = ml * cos_t;
    // det >= mt jp - (m l)^2 > 0: no singular angle (mt > m, jp > m l^2).
    const double inv_det = 1.0 / (mt_jp - coupling * coupling);
    ds[0] = x_dot;
    ds[1] = (jp * rhs_x - coupling * rhs_t) * inv_det;
    ds[2] = w;
    ds[3] = (mt * rhs_t - coupling * rhs_x) * inv_det;
  }

  // d(ds)/dVa: the derivative is affine in the voltage, ds = rates(va = 0) + input_rates * va.
  void input_rates(const double* s, double* b) const {
    const double coupling = ml * std::cos(s[2]);
    const double inv_det = 1.0 / (mt_jp - coupling * coupling);
    b[0] = 0.0;
    b[1] = jp * force_gain * inv_det;
    b[2] = 0.0;
    b[3] = -coupling * force_gain * inv_det;
  }

  // Mechanical energy, the pole's potential measured from the pivot (J).
  double energy(const double* s) const {
    const double cos_t = std::cos(s[2]);
    return 0.5 * mt * s[1] * s[1] + ml * cos_t * s[1] * s[3] + 0.5 * jp * s[3] * s[3] + mgl * cos_t;
  }

  // Power lost to the motor's resistance and the frictions (W) at voltage va.
  double dissipation(const double* s, double va) const {
    const double i = current(va, s[1]);
    return c.R * i * i + c.bc * s[1] * s[1] + c.bp * s[3] * s[3];
  }
};

}  // namespace tuner::cartpole
