#include "twsb.hpp"

#include <algorithm>
#include <cmath>

#include "tuner/error.hpp"
#include "tuner/format.hpp"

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
  torque_gain_ = 2.0 * p_.Km / p_.R;
  // Constant factors of the equations, made once so that a derivative has one division.
  back_emf_rate_ = p_.Ke / p_.r;
  wheel_force_gain_ = torque_gain_ / p_.r;
  m_lg_ = m_ * lg_;
  gravity_torque_ = m_ * p_.g * lg_;
  a11_a22_ = a11_ * a22_;
  lanes_ = TwsbLanes({back_emf_rate_, wheel_force_gain_, torque_gain_, m_lg_, gravity_torque_, a11_,
                      a22_, a11_a22_, p_.Z},
                     p_.Vmax, best_twsb_lane_kernels());

  // The mass matrix's determinant is >= m*Ig > 0 (a11 >= m) for accepted values; this only guards
  // against values so extreme that it underflows or overflows.
  const double det_upright = a11_ * a22_ - m_ * lg_ * m_ * lg_;
  if (!(det_upright > 0.0) || !std::isfinite(det_upright))
    throw UsageError("twsb: the parameters give a singular mass matrix (det = " +
                     format_number(det_upright) + "); check Mp = " + format_number(p_.Mp) +
                     ", l = " + format_number(p_.l) + ", M = " + format_number(p_.M));
}

inline TwsbPlant::MassMatrix TwsbPlant::mass_matrix(double cos_t) const {
  const double coupling = m_lg_ * cos_t;
  // det >= a11*a22 - (m Lg)^2 > 0 for every theta.
  return {coupling, 1.0 / (a11_a22_ - coupling * coupling)};
}

inline TwsbPlant::Accelerations TwsbPlant::solve(const MassMatrix& mm, double rhs_x,
                                                 double rhs_theta) const {
  // [a11 coupling; coupling a22] [x_dd; theta_dd] = [rhs_x; rhs_theta], by Cramer's rule.
  return {(rhs_x * a22_ - mm.coupling * rhs_theta) * mm.inverse_det,
          (a11_ * rhs_theta - mm.coupling * rhs_x) * mm.inverse_det};
}

inline TwsbPlant::Accelerations TwsbPlant::accelerations(const Vector& s, const PlantInput& in,
                                                         double sin_t, double cos_t,
                                                         const MassMatrix& mm) const {
  const double theta_dot = s[kThetaDot];
  // The motors' voltage minus their back-EMF (V); the torque of both on the wheels is
  // torque_gain times it, and its reaction acts on the body.
  const double drive = in.u - back_emf_rate_ * s[kXDot];
  // Lagrange, theta from upright: gravity enters with +sin, the paper's Eq. 6 has the hanging
  // pendulum's sign.
  // The disturbance is the horizontal force on the body (N), Z above the axle.
  const double force = in.disturbance;
  const double rhs_x = wheel_force_gain_ * drive + m_lg_ * theta_dot * theta_dot * sin_t + force;
  const double rhs_theta = -(torque_gain_ * drive) + gravity_torque_ * sin_t + force * p_.Z * cos_t;
  return solve(mm, rhs_x, rhs_theta);
}

inline TwsbPlant::Vector TwsbPlant::rates(const Vector& s, const PlantInput& in) const {
  const double sin_t = std::sin(s[kTheta]);
  const double cos_t = std::cos(s[kTheta]);
  const Accelerations a = accelerations(s, in, sin_t, cos_t, mass_matrix(cos_t));
  return {s[kXDot], a.x_dd, s[kThetaDot], a.theta_dd};
}

State TwsbPlant::derivative(const State& s, const PlantInput& in) const {
  const Vector d = rates({s[0], s[1], s[2], s[3]}, in);
  return {d[0], d[1], d[2], d[3]};
}

State TwsbPlant::step(const State& s, const PlantInput& in, double dt) const {
  const Vector next = rk4_step([this](const Vector& x, const PlantInput& u) { return rates(x, u); },
                               Vector{s[0], s[1], s[2], s[3]}, in, dt);
  return {next[0], next[1], next[2], next[3]};
}

AffineModel TwsbPlant::affine(const State& s, double force) const {
  // The voltage enters only through tau, linearly: f is the solution at Va = 0 (the same
  // expressions as derivative(), so the same bits as the default's f) and b the solution for the
  // voltage's own column of the right-hand side, d(rhs)/dVa = [torque_gain/r; -torque_gain]
  // (exact, where the default's difference of the solutions at Va = 1 and 0 rounds).
  const Vector v{s[0], s[1], s[2], s[3]};
  const double sin_t = std::sin(v[kTheta]);
  const double cos_t = std::cos(v[kTheta]);
  const MassMatrix mm = mass_matrix(cos_t);
  const Accelerations f = accelerations(v, {0.0, force}, sin_t, cos_t, mm);
  const Accelerations b = solve(mm, wheel_force_gain_, -torque_gain_);
  return {{v[kXDot], f.x_dd, v[kThetaDot], f.theta_dd}, {0.0, b.x_dd, 0.0, b.theta_dd}};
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
