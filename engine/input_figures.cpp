#include "input_figures.hpp"

#include "report.hpp"

namespace tuner::app {

std::string input_figures(const EpisodeMetrics& m, const PlantShape& shape) {
  const std::string unit = with_unit(shape.input.unit);
  return "max |" + shape.input.name + "| " + short_number(m.max_abs_u) + unit + " applied, " +
         short_number(m.max_abs_u_commanded) + unit + " commanded";
}

namespace {

// The plant passes any input through: asked the largest finite double, it applies it. (A limit
// of 0 meaning "none" is one plant's convention; this asks the plant itself.) A limit_input()
// that throws is a plugin fault its episodes already report: no line is said about it here.
bool limits_no_input(const Plant& plant) {
  constexpr double kHuge = 1e300;
  try {
    return plant.limit_input(kHuge) == kHuge && plant.limit_input(-kHuge) == -kHuge;
  } catch (...) {
    return false;
  }
}

}  // namespace

std::string no_input_limit_line(const std::vector<ScenarioCase>& cases,
                                const std::vector<EpisodeResult>& episodes,
                                const PlantShape& shape) {
  double peak = -1.0;
  std::string where;
  for (std::size_t j = 0; j < cases.size(); ++j) {
    if (!limits_no_input(*cases[j].plant)) continue;
    const double u = episodes[j].metrics.max_abs_u_commanded;
    if (u > peak) peak = u, where = cases[j].scenario.name;
  }
  if (peak < 0.0) return "";
  std::string line = shape.input.name + " peaked at " + short_number(peak) +
                     with_unit(shape.input.unit) + " (scenario '" + where +
                     "'); the plant has no input limit";
  if (!shape.input_limit_parameter.empty())
    line += ": --set " + shape.input_limit_parameter + "=LIMIT for a real actuator";
  return line;
}

}  // namespace tuner::app
