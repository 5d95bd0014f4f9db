#include "tuner/scenario.hpp"

#include <cmath>
#include <numbers>

#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner {

Reference ReferenceProfile::at(double t) const {
  switch (kind) {
    case Kind::step:
      return {t >= start ? amplitude : offset, 0.0, 0.0};
    case Kind::sine: {
      const double a = omega * t + phase;
      return {amplitude * std::sin(a) + offset, amplitude * omega * std::cos(a),
              -amplitude * omega * omega * std::sin(a)};
    }
  }
  return {};
}

std::optional<double> step_size(const ReferenceProfile& reference) {
  if (reference.kind != ReferenceProfile::Kind::step) return std::nullopt;
  const double before = reference.start > 0.0 ? reference.offset : 0.0;
  return reference.amplitude - before;
}

std::size_t Scenario::steps() const { return static_cast<std::size_t>(std::llround(duration / dt)); }

const std::vector<Scenario>& builtin_scenarios() {
  static const std::vector<Scenario> scenarios = [] {
    Scenario step;
    step.name = "step";
    step.reference = {ReferenceProfile::Kind::step, 1.0};

    Scenario sine;
    sine.name = "sine";
    sine.reference.kind = ReferenceProfile::Kind::sine;
    sine.reference.amplitude = 0.5;
    sine.reference.omega = std::numbers::pi / 2.0;

    // The paper gives the force's size and height but not its duration: a 0.1 s pulse at 2 s.
    Scenario disturbance = step;
    disturbance.name = "disturbance";
    disturbance.plant_overrides = {{"M", 10.0}, {"y", 2.0},       {"F", 30.0},
                                   {"Z", 0.4},  {"F_start", 2.0}, {"F_duration", 0.1}};
    return std::vector<Scenario>{step, sine, disturbance};
  }();
  return scenarios;
}

Scenario builtin_scenario(const std::string& name) {
  std::string names;
  for (const auto& s : builtin_scenarios()) {
    if (s.name == name) return s;
    names += (names.empty() ? "" : ", ") + s.name;
  }
  throw UsageError("unknown scenario '" + name + "' (built in: " + names +
                   "; or give a scenario file ending in .json)");
}

void validate(const Scenario& s, const std::string& where) {
  auto fail = [&](const std::string& field, double v, const std::string& why) {
    throw UsageError(where + ": " + field + " = " + format_number(v) + " " + why);
  };
  if (!std::isfinite(s.dt) || s.dt <= 0.0) fail("dt", s.dt, "must be a positive time step");
  if (s.dt > 0.1) fail("dt", s.dt, "is too large for the robot (at most 0.1 s)");
  if (!std::isfinite(s.duration) || s.duration <= 0.0)
    fail("duration", s.duration, "must be positive");
  if (s.duration / s.dt > 1e8) fail("duration", s.duration, "needs more than 1e8 steps at this dt");
  if (s.duration < s.dt) fail("duration", s.duration, "is shorter than one step dt");
  if (!std::isfinite(s.theta_fall) || s.theta_fall <= 0.0 ||
      s.theta_fall >= std::numbers::pi / 2.0)
    fail("theta_fall", s.theta_fall, "must lie in (0, pi/2) rad");
  for (std::size_t i = 0; i < s.initial.size(); ++i)
    if (!std::isfinite(s.initial[i])) fail("initial state", s.initial[i], "is not finite");
  if (std::abs(s.initial[kTheta]) >= s.theta_fall)
    fail("theta0", s.initial[kTheta], "is already past the fall angle");
  const auto& r = s.reference;
  for (double v : {r.amplitude, r.omega, r.phase, r.offset, r.start})
    if (!std::isfinite(v)) fail("reference", v, "is not finite");
  // Finite is not enough: a 1e308 m step or start position makes every episode's squared error
  // overflow, so every candidate would fail with no word of why. 1e6 m is far beyond any robot
  // and keeps ISE = e^2 * duration finite for the longest episode allowed (1e8 steps of 0.1 s).
  constexpr double kMaxDistance = 1e6;
  const std::pair<const char*, double> distances[] = {{"amplitude", r.amplitude},
                                                      {"offset", r.offset},
                                                      {"x0", s.initial[kX]},
                                                      {"x_dot0", s.initial[kXDot]},
                                                      {"theta_dot0", s.initial[kThetaDot]}};
  for (const auto& [field, v] : distances)
    if (std::abs(v) > kMaxDistance)
      fail(field, v, "is beyond +-1e6, more than any episode can hold");
  // Sampled at dt, a faster sine is another, aliased, sine.
  if (r.kind == ReferenceProfile::Kind::sine && std::abs(r.omega) * s.dt > std::numbers::pi)
    fail("omega", r.omega, "is above pi/dt, too fast to be sampled at this dt");
}

}  // namespace tuner
