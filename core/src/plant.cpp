#include "tuner/plant.hpp"

#include <cmath>
#include <set>

#include "tuner/error.hpp"
#include "tuner/format.hpp"
#include "tuner/metric_table.hpp"

namespace tuner {

Plant::~Plant() = default;
PlantEpisode::~PlantEpisode() = default;

std::unique_ptr<PlantEpisode> Plant::start_episode(const State&) const { return nullptr; }

bool Plant::linearization(const State&, double, std::span<double>, std::span<double>) const {
  return false;
}

AffineModel Plant::affine(const State& s, double disturbance) const {
  const State at_zero = derivative(s, {0.0, disturbance});
  const State at_one = derivative(s, {1.0, disturbance});
  AffineModel m{at_zero, at_one};
  for (std::size_t i = 0; i < m.b.size(); ++i) m.b[i] = at_one[i] - at_zero[i];
  return m;
}

State Plant::step(const State& s, const PlantInput& in, double dt) const {
  return rk4_step([this](const State& x, const PlantInput& u) { return derivative(x, u); }, s, in,
                  dt);
}

std::vector<TerminalWindow> end_conditions(const PlantShape& shape) {
  std::vector<TerminalWindow> out;
  if (shape.terminal) {
    const TerminalCondition& c = *shape.terminal;
    out.push_back({c.state, "-" + c.limit_parameter, c.limit_parameter, c.what});
  }
  out.insert(out.end(), shape.terminal_windows.begin(), shape.terminal_windows.end());
  return out;
}

void validate(const PlantShape& shape, const std::string& where) {
  const std::size_t n = shape.states.size();
  if (n == 0 || n > kMaxStateDim)
    throw UsageError(where + ": declares " + std::to_string(n) + " states (a plant has 1 to " +
                     std::to_string(kMaxStateDim) + ")");
  const auto index = [&](const std::string& what, std::size_t i) {
    if (i >= n)
      throw UsageError(where + ": " + what + " = " + std::to_string(i) +
                       " is out of range for its " + std::to_string(n) + " states (0 to " +
                       std::to_string(n - 1) + ")");
  };
  index("tracked_state", shape.tracked_state);
  if (shape.terminal) index("terminal state", shape.terminal->state);
  for (std::size_t w = 0; w < shape.terminal_windows.size(); ++w) {
    const TerminalWindow& win = shape.terminal_windows[w];
    const std::string name = "terminal window " + std::to_string(w) + " ('" + win.what + "')";
    index(name + " state", win.state);
    if (win.lower_parameter.empty() && win.upper_parameter.empty())
      throw UsageError(where + ": " + name + " has neither a lower nor an upper bound parameter");
  }
  if (!std::isfinite(shape.default_step) || shape.default_step == 0.0)
    throw UsageError(where + ": default_step = " + format_number(shape.default_step) +
                     " must be finite and non-zero (the generic step's size in the tracked "
                     "state's unit)");
  if (shape.position_tilt) {
    const PositionTiltIndices& p = *shape.position_tilt;
    index("position_tilt.position", p.position);
    index("position_tilt.velocity", p.velocity);
    index("position_tilt.tilt", p.tilt);
    index("position_tilt.tilt_rate", p.tilt_rate);
  }
  std::set<std::string> names;
  for (const Quantity& q : shape.states) {
    if (q.name.empty()) throw UsageError(where + ": a state has an empty name");
    if (!names.insert(q.name).second)
      throw UsageError(where + ": two states are named '" + q.name + "'");
  }
  if (shape.input.name.empty()) throw UsageError(where + ": the input has an empty name");
  if (shape.operating_point.size() != n)
    throw UsageError(where + ": the operating point has " +
                     std::to_string(shape.operating_point.size()) + " elements for " +
                     std::to_string(n) + " states");
  check_metric_names(shape, where);
}

}  // namespace tuner
