#include "twsb.hpp"

#include <algorithm>
#include <cmath>

#include "tuner/error.hpp"
#include "tuner/format.hpp"
#include "twsb_equations.hpp"

namespace tuner::twsb {

namespace {
// Strictly positive physical quantities get this lower bound: zero would divide by zero.
constexpr double kTiny = 1e-9;
constexpr double kHuge = TwsbParameters::kConstantForce;
// The largest fall angle: just below pi/2, where the robot lies flat.
constexpr double kBelowQuarterTurn = 1.5707963267948;
// Where the robot's quantities sit in its state.
constexpr std::size_t kX = 0, kXDot = 1, kTheta = 2, kThetaDot = 3;
}  // namespace

const OptionTable<TwsbParameters>& TwsbParameters::table() {
  using P = TwsbParameters;
  static const OptionTable<P> t{{
      {"Mp", &P::Mp, kTiny, 1e4, "kg", "body mass"},
      {"Mw", &P::Mw, kTiny, 1e4, "kg", "mass of each wheel"},
      {"Ke", &P::Ke, 0.0, 1e3, "V s/rad", "motor back-EMF constant"},
      {"Km", &P::Km, 0.0, 1e3, "N m/A", "motor torque constant (0: no motor torque)"},
      {"l", &P::l, kTiny, 1e3, "m", "axle to the body's centre of mass (body: a rod of length 2l)"},
      {"R", &P::R, kTiny, 1e6, "ohm", "motor resistance"},
      {"r", &P::r, kTiny, 1e3, "m", "wheel radius"},
      {"g", &P::g, 0.0, 1e3, "m/s^2", "gravitational acceleration"},
      {"Iw", &P::Iw, kTiny, 1e4, "kg m^2", "inertia of each wheel about its axle"},
      {"M", &P::M, 0.0, 1e4, "kg", "payload mass"},
      {"y", &P::y, 0.0, 2.0, "", "payload position factor: the payload sits y*l above the axle"},
      {"F", &P::F, -1e6, 1e6, "N", "horizontal disturbance force on the body, positive toward +x"},
      {"Z", &P::Z, -1e3, 1e3, "m", "height above the axle where the force acts"},
      {"F_start", &P::F_start, 0.0, kHuge, "s", "time the force starts"},
      {"F_duration", &P::F_duration, 0.0, kHuge, "s",
       "how long the force lasts (1e300: constant from F_start)"},
      {"Vmax", &P::Vmax, 0.0, 1e6, "V", "motor voltage limit |Va| <= Vmax (0: no limit)"},
      {"theta_fall", &P::theta_fall, kTiny, kBelowQuarterTurn, "rad",
       "fall angle: |theta| >= theta_fall ends an episode as a fall"},
  }};
  return t;
}

ParameterList twsb_parameters() { return TwsbParameters::table().parameters(); }

const PlantShape& twsb_shape() {
  static const PlantShape shape = [] {
    PlantShape s;
    s.states = {{"x", "m", "wheel position"},
                {"x_dot", "m/s", "wheel velocity"},
                {"theta", "rad", "tilt from upright, positive leaning toward +x"},
                {"theta_dot", "rad/s", "tilt rate"}};
    s.input = {"Va", "V", "motor voltage"};
    s.input_limit_parameter = "Vmax";
    s.tracked_state = kX;
    s.terminal = TerminalCondition{kTheta, "theta_fall", "fell"};
    s.position_tilt = PositionTiltIndices{kX, kXDot, kTheta, kThetaDot};
    s.operating_point = State(4);  // upright at rest, Va = 0
    // The paper gives the force's size and height but not its duration: a 0.1 s pulse at 2 s,
    // on a 10 kg payload at 2 l, during the unit step.
    PlantScenario disturbance;
    disturbance.name = "disturbance";
    disturbance.description =
        "the unit step with a 10 kg payload at y = 2 and a 30 N, 0.1 s push at 2 s";
    disturbance.plant_overrides = {{"M", 10.0}, {"y", 2.0},       {"F", 30.0},
                                   {"Z", 0.4},  {"F_start", 2.0}, {"F_duration", 0.1}};
    s.scenarios = {disturbance};
    return s;
  }();
  return shape;
}

TwsbPlant::TwsbPlant(const TwsbParameters& params) : p_(params) {
  TwsbParameters::table().validate(p_, "twsb");

  // Eqs. (7)-(9), with Eq. (9)'s missing factor l restored: Lg = (Mp*l + M*Q) / m.
  const double q = p_.y * p_.l;
  m_ = p_.Mp + p_.M;
  lg_ = (p_.Mp * p_.l + p_.M * q) / m_;
  ig_ = p_.Mp * (2.0 * p_.l) * (2.0 * p_.l) / 12.0 + p_.Mp * (lg_ - p_.l) * (lg_ - p_.l) +
        p_.M * (q - lg_) * (q - lg_);
  a11_ = 2.0 * p_.Mw + 2.0 * p_.Iw / (p_.r * p_.r) + m_;
  a22_ = ig_ + m_ * lg_ * lg_;
  // Constant factors of the equations, made once so that a derivative has one division.
  c_.torque_gain = 2.0 * p_.Km / p_.R;
  c_.back_emf_rate = p_.Ke / p_.r;
  c_.wheel_force_gain = c_.torque_gain / p_.r;
  c_.m_lg = m_ * lg_;
  c_.gravity_torque = m_ * p_.g * lg_;
  c_.a11 = a11_;
  c_.a22 = a22_;
  c_.a11_a22 = a11_ * a22_;
  c_.Z = p_.Z;
  lanes_ = TwsbLanes(c_, p_.Vmax, best_twsb_lane_kernels());

  // The mass matrix's determinant is >= m*Ig > 0 (a11 >= m) for accepted values; this only guards
  // against values so extreme that it underflows or overflows.
  const double det_upright = a11_ * a22_ - m_ * lg_ * m_ * lg_;
  if (!(det_upright > 0.0) || !std::isfinite(det_upright))
    throw UsageError("twsb: the parameters give a singular mass matrix (det = " +
                     format_number(det_upright) + "); check Mp = " + format_number(p_.Mp) +
                     ", l = " + format_number(p_.l) + ", M = " + format_number(p_.M));
}

namespace {
using Equations = TwsbEquations<double>;

Equations::Vector vector_of(const State& s) { return {s[kX], s[kXDot], s[kTheta], s[kThetaDot]}; }
State state_of(const Equations::Vector& v) { return {v.x, v.x_dot, v.theta, v.theta_dot}; }
}  // namespace

State TwsbPlant::derivative(const State& s, const PlantInput& in) const {
  return state_of(Equations::rates(c_, vector_of(s), in.u, in.disturbance));
}

State TwsbPlant::step(const State& s, const PlantInput& in, double dt) const {
  return state_of(Equations::rk4(c_, vector_of(s), in.u, in.disturbance, dt));
}

AffineModel TwsbPlant::affine(const State& s, double force) const {
  const Equations::Affine model = Equations::affine(c_, vector_of(s), force);
  return {state_of(model.f), state_of(model.b)};
}

double TwsbPlant::disturbance(double t) const {
  return plants::Pulse{p_.F, p_.F_start, p_.F_duration}.at(t);
}

double TwsbPlant::limit_input(double commanded) const { return limit_voltage(commanded, p_.Vmax); }

ParameterList TwsbFactory::parameters() const { return twsb_parameters(); }

std::unique_ptr<Plant> TwsbFactory::create(std::span<const double> values) const {
  check_values(twsb_parameters(), values, "twsb");  // the constructor checks the ranges
  return std::make_unique<TwsbPlant>(TwsbParameters::table().from_values(values));
}

}  // namespace tuner::twsb
