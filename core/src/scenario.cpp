#include "tuner/scenario.hpp"

#include <cmath>
#include <numbers>

#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner {

std::size_t Scenario::steps() const {
  return static_cast<std::size_t>(std::llround(duration / dt));
}

const std::vector<Scenario>& generic_scenarios() {
  static const std::vector<Scenario> scenarios = [] {
    Scenario step;
    step.name = "step";
    step.reference = {ReferenceProfile::Kind::step, 1.0};

    Scenario sine;
    sine.name = "sine";
    sine.reference.kind = ReferenceProfile::Kind::sine;
    sine.reference.amplitude = 0.5;
    sine.reference.omega = std::numbers::pi / 2.0;
    return std::vector<Scenario>{step, sine};
  }();
  return scenarios;
}

namespace {

// A reference for a plant at rest at zero with a unit step, moved to the plant's operating point
// and scaled by its default step. For twsb (0 and 1) every value keeps its bits: 0 + 1 * v = v.
ReferenceProfile for_plant(ReferenceProfile r, const PlantShape& shape) {
  const double origin = shape.operating_point.size() > shape.tracked_state
                            ? shape.operating_point[shape.tracked_state]
                            : 0.0;
  const double unit = shape.default_step;
  r.amplitude =
      r.kind == ReferenceProfile::Kind::step ? origin + unit * r.amplitude : unit * r.amplitude;
  r.offset = origin + unit * r.offset;
  return r;
}

}  // namespace

Scenario named_scenario(const std::string& name, const PlantShape& shape) {
  std::string names;
  for (Scenario s : generic_scenarios()) {
    if (s.name == name) {
      s.reference = for_plant(s.reference, shape);
      return s;
    }
    names += (names.empty() ? "" : ", ") + s.name;
  }
  for (const PlantScenario& p : shape.scenarios) {
    if (p.name == name) {
      Scenario s;
      s.name = p.name;
      s.reference = for_plant(p.reference, shape);
      s.plant_overrides = p.plant_overrides;
      s.duration = p.duration;
      return s;
    }
    names += ", " + p.name;
  }
  throw UsageError("unknown scenario '" + name + "' (this plant offers: " + names +
                   "; or give a scenario file ending in .json)");
}

void validate(const Scenario& s, const std::string& where) {
  auto fail = [&](const std::string& field, double v, const std::string& why) {
    throw UsageError(where + ": " + field + " = " + format_number(v) + " " + why);
  };
  if (!std::isfinite(s.dt) || s.dt <= 0.0) fail("dt", s.dt, "must be a positive time step");
  if (s.dt > 0.1) fail("dt", s.dt, "is too large (at most 0.1 s)");
  if (!std::isfinite(s.duration) || s.duration <= 0.0)
    fail("duration", s.duration, "must be positive");
  if (s.duration / s.dt > 1e8) fail("duration", s.duration, "needs more than 1e8 steps at this dt");
  if (s.duration < s.dt) fail("duration", s.duration, "is shorter than one step dt");
  const auto& r = s.reference;
  for (double v : {r.amplitude, r.omega, r.phase, r.offset, r.start})
    if (!std::isfinite(v)) fail("reference", v, "is not finite");
  // Finite is not enough: a 1e308 step or start value makes every episode's squared error
  // overflow, so every candidate would fail with no word of why. 1e6 is far beyond any plant's
  // output and keeps ISE = e^2 * duration finite for the longest episode allowed (1e8 steps of
  // 0.1 s).
  constexpr double kMaxDistance = 1e6;
  for (const auto& [field, v] : {std::pair{"amplitude", r.amplitude}, {"offset", r.offset}})
    if (std::abs(v) > kMaxDistance)
      fail(field, v, "is beyond +-1e6, more than any episode can hold");
  // Sampled at dt, a faster sine is another, aliased, sine.
  if (r.kind == ReferenceProfile::Kind::sine && std::abs(r.omega) * s.dt > std::numbers::pi)
    fail("omega", r.omega, "is above pi/dt, too fast to be sampled at this dt");
}

void fit_to_plant(Scenario& s, const PlantShape& shape, const std::string& where) {
  const std::size_t n = shape.size();
  if (s.initial.empty()) s.initial = shape.operating_point;
  if (s.initial.size() != n)
    throw UsageError(where + ": the initial state has " + std::to_string(s.initial.size()) +
                     " values, the plant has " + std::to_string(n) + " states");
  constexpr double kMaxDistance = 1e6;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string field = "initial " + shape.states[i].name;
    const double v = s.initial[i];
    if (!std::isfinite(v))
      throw UsageError(where + ": " + field + " = " + format_number(v) + " is not finite");
    const bool terminal_state = shape.terminal && shape.terminal->state == i;
    if (!terminal_state && std::abs(v) > kMaxDistance)
      throw UsageError(where + ": " + field + " = " + format_number(v) +
                       " is beyond +-1e6, more than any episode can hold");
  }
  const std::vector<TerminalWindow> ends = end_conditions(shape);
  for (const TerminalBound& b : s.terminal_bounds) {
    const double v = s.initial[b.state];
    if (v <= b.lower || v >= b.upper)
      throw UsageError(where + ": initial " + shape.states[b.state].name + " = " +
                       format_number(v) + " is outside the terminal window '" +
                       ends.at(b.condition).what + "' (" + format_number(b.lower) + ", " +
                       format_number(b.upper) + ")");
  }
  if (!shape.terminal) return;
  const TerminalCondition& term = *shape.terminal;
  if (!(s.terminal_limit > 0.0) || std::isnan(s.terminal_limit))
    throw UsageError(where + ": " + term.limit_parameter + " = " + format_number(s.terminal_limit) +
                     " must be positive");
  if (std::abs(s.initial[term.state]) >= s.terminal_limit)
    throw UsageError(where + ": initial " + shape.states[term.state].name + " = " +
                     format_number(s.initial[term.state]) + " is already at or past " +
                     term.limit_parameter + " = " + format_number(s.terminal_limit));
}

}  // namespace tuner

namespace tuner {

std::vector<TerminalBound> terminal_bounds(const PlantShape& shape,
                                           const std::vector<std::string>& names,
                                           const std::vector<double>& values,
                                           const std::string& where) {
  const std::vector<TerminalWindow> ends = end_conditions(shape);
  std::vector<TerminalBound> out;
  // The legacy condition (index 0 when present) is Scenario::terminal_limit's.
  for (std::size_t c = shape.terminal ? 1 : 0; c < ends.size(); ++c) {
    const TerminalWindow& w = ends[c];
    const auto bound = [&](const std::string& spec, double open) {
      if (spec.empty()) return std::pair{open, std::string()};
      const bool negative = spec.front() == '-';
      const std::string name = negative ? spec.substr(1) : spec;
      for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return std::pair{negative ? -values[i] : values[i], spec + " = "};
      std::string known;
      for (const std::string& k : names) known += (known.empty() ? "" : ", ") + k;
      throw UsageError(where + ": terminal window '" + w.what + "' names the parameter '" + name +
                       "', which the plant does not have (it has: " + known + ")");
    };
    const auto [lower, lower_name] = bound(w.lower_parameter, -HUGE_VAL);
    const auto [upper, upper_name] = bound(w.upper_parameter, HUGE_VAL);
    const std::string state = shape.states.at(w.state).name;
    const std::string window = "terminal window '" + w.what + "' on " + state + " (" + lower_name +
                               format_number(lower) + " to " + upper_name + format_number(upper) +
                               ")";
    if (!(lower < upper))
      throw UsageError(where + ": " + window + " has its lower bound at or above its upper one");
    const double op = shape.operating_point[w.state];
    if (!(op > lower && op < upper))
      throw UsageError(where + ": the operating point " + state + " = " + format_number(op) +
                       " is outside its " + window);
    out.push_back({w.state, lower, upper, c});
  }
  return out;
}

}  // namespace tuner
