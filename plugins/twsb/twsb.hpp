#pragma once
// The two-wheeled self-balancing robot of Karam & Mjeed 2018, corrected (docs/plant.md).
//
// State s = [x, x_dot, theta, theta_dot]; theta from upright, positive leaning toward +x.
// The two equations of motion are a 2x2 linear system in (x_dd, theta_dd), solved exactly
// at every evaluation (the paper's Eqs. 5-6 each contain the other's acceleration).
#include <span>
#include <vector>

#include "../shared/pulse.hpp"
#include "tuner/option_table.hpp"
#include "tuner/parameter.hpp"
#include "tuner/plant.hpp"
#include "twsb_lanes.hpp"

namespace tuner::twsb {

// The plant's parameters, in the order of table().
struct TwsbParameters {
  double Mp = 6.0;       // body mass (kg)
  double Mw = 0.3;       // mass of each wheel (kg)
  double Ke = 0.0458;    // back-EMF constant (V s/rad)
  double Km = 0.0458;    // torque constant (N m/A)
  double l = 0.2;        // axle to the body's centre of mass (m); the body is a rod of 2l
  double R = 2.49;       // motor resistance (ohm)
  double r = 0.077;      // wheel radius (m)
  double g = 9.81;       // gravity (m/s^2)
  double Iw = 0.0017;    // inertia of each wheel (kg m^2)
  double M = 0.0;        // payload (kg)
  double y = 0.0;        // payload position factor: the payload sits at Q = y*l
  double F = 0.0;        // disturbance force on the body, toward +x (N)
  double Z = 0.4;        // height of the force above the axle (m)
  double F_start = 0.0;  // s
  double F_duration = kConstantForce;  // s
  double Vmax = 0.0;                   // |Va| limit (V); 0: no limit
  double theta_fall = 0.5;             // |theta| >= this is a fall (rad): the terminal limit

  // F_duration meaning "from F_start on, for ever".
  static constexpr double kConstantForce = plants::Pulse::kForever;

  // Name, member, accepted range, unit and description of every parameter, in order; the
  // default is the member's initializer above.
  static const OptionTable<TwsbParameters>& table();
};

// table().parameters(): what the plugin lists and the engine checks --set against.
ParameterList twsb_parameters();

// The robot's shape: s = [x, x_dot, theta, theta_dot], input Va limited by Vmax, tracks x, falls
// at |theta| >= theta_fall, a position-and-tilt plant, upright at rest as operating point, and
// the `disturbance` scenario (payload and a force pulse, Karam & Mjeed 2018).
const PlantShape& twsb_shape();

// The equations are twsb_equations.hpp's, shared with the lanes: the scalar path gives every
// lane's bits.
class TwsbPlant final : public Plant {
 public:
  // Throws UsageError naming the offending value if a parameter is out of range.
  explicit TwsbPlant(const TwsbParameters& params);

  const PlantShape& shape() const override { return twsb_shape(); }
  State derivative(const State& s, const PlantInput& in) const override;
  // The classic RK4 step, Plant::step's arithmetic bit for bit (rk4_step over derivative()), with
  // everything inlined.
  State step(const State& s, const PlantInput& in, double dt) const override;
  // Analytic: one evaluation of the equations, b from the voltage's column of the right-hand
  // side (docs/plant.md). f is bit for bit the default's; b agrees with it to rounding.
  AffineModel affine(const State& s, double force) const override;
  // F while F_start <= t < F_start + F_duration, 0 otherwise (see kTimeTolerance).
  double disturbance(double t) const override;
  // Va clamped to [-Vmax, Vmax] (Vmax = 0: not limited).
  double limit_input(double commanded) const override;
  // step() and affine() over kLaneWidth lanes (twsb_lanes.hpp).
  const PlantLanes* lanes() const override { return &lanes_; }

  // Derived quantities (the paper's Eqs. 8-9, corrected: docs/plant.md).
  double mass() const { return m_; }   // m = Mp + M (kg)
  double lg() const { return lg_; }    // height of the body+payload centre of mass (m)
  double ig() const { return ig_; }    // inertia of body+payload about that centre (kg m^2)
  double a11() const { return a11_; }  // translational inertia, wheels included (kg)
  double a22() const { return a22_; }  // inertia of body+payload about the axle (kg m^2)
  const TwsbParameters& parameters() const { return p_; }

  // Times closer than this (s) count as equal at the pulse edges, so that t_k = k*dt lands on
  // the intended side of F_start and F_start + F_duration despite rounding in k*dt.
  static constexpr double kTimeTolerance = plants::Pulse::kTimeTolerance;

 private:
  TwsbParameters p_;
  double m_ = 0.0, lg_ = 0.0, ig_ = 0.0, a11_ = 0.0, a22_ = 0.0;
  TwsbCoefficients c_;
  TwsbLanes lanes_;
};

class TwsbFactory : public PlantFactory {
 public:
  ParameterList parameters() const override;
  PlantShape shape() const override { return twsb_shape(); }
  std::unique_ptr<Plant> create(std::span<const double> values) const override;
};

}  // namespace tuner::twsb
