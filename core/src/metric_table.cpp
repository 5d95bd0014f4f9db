#include "tuner/metric_table.hpp"

#include <array>
#include <cmath>

#include "tuner/error.hpp"

namespace tuner {

namespace {

using M = EpisodeMetrics;
constexpr bool kFixed = false, kOfWatched = true;

// One row per metric, in the report's order.
constexpr std::array kMetrics{
    MetricInfo{"ise", kFixed, "[e]^2 s",
               "integral of e^2, e = r - y the tracking error of the tracked output y; "
               "trapezoidal rule over the samples",
               &M::ise},
    MetricInfo{"iae", kFixed, "[e] s", "integral of |e|", &M::iae},
    MetricInfo{"itae", kFixed, "[e] s^2", "integral of t |e|", &M::itae},
    MetricInfo{"ise_", kOfWatched, "[w]^2 s",
               "integral of w^2 for the watched state w: the terminal state, or the tracked one "
               "for a plant without terminal condition",
               &M::ise_watched},
    MetricInfo{"settling_time", kFixed, "s",
               "step references only: first sample time after which y stays within 2 % of the "
               "step size of the target; null if it never does",
               nullptr, &M::settling_time, HUGE_VAL},
    MetricInfo{"overshoot", kFixed, "%",
               "step references only: largest excursion past the target, in percent of the step "
               "size",
               nullptr, &M::overshoot, 0.0},
    MetricInfo{"max_abs_", kOfWatched, "[w]", "largest |w|", &M::max_abs_watched},
    MetricInfo{"control_effort", kFixed, "[u]^2 s",
               "integral of u^2 (exact for the input held over each step)", &M::control_effort},
    MetricInfo{"max_abs_u", kFixed, "[u]", "largest |u| applied, after the plant's input limit",
               &M::max_abs_u},
    MetricInfo{"max_abs_u_commanded", kFixed, "[u]",
               "largest |u| the controller commanded, before the limit: above the limit when it "
               "saturates",
               &M::max_abs_u_commanded},
    MetricInfo{"total_variation_u", kFixed, "[u]", "sum of |u_k - u_(k-1)|: chattering",
               &M::total_variation_u},
    MetricInfo{"final_abs_error", kFixed, "[e]", "|e| at the last sample", &M::final_abs_error},
    MetricInfo{"tail_abs_error", kFixed, "[e]",
               "largest |e| over the last 20 % of the episode (the last |e| if it ended before)",
               &M::tail_abs_error},
    MetricInfo{"settled", kFixed, "",
               "1 if the episode ran to its end with |e| within the settling band (2 % of the "
               "step size; 0.02 for a step of 0) over its last 20 %, else 0; for a sine: with the "
               "largest |e| there at most 2 % of the amplitude above that of the 20 % before",
               &M::settled},
};

void replace_all(std::string& text, std::string_view from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at)) {
    text.replace(at, from.size(), to);
    at += to.size();
  }
}

}  // namespace

std::span<const MetricInfo> metric_table() { return kMetrics; }

const Quantity& watched_state(const PlantShape& shape) {
  return shape.states.at(shape.terminal ? shape.terminal->state : shape.tracked_state);
}

const std::string& watched_state_name(const PlantShape& shape) { return watched_state(shape).name; }

const MetricInfo* find_metric(std::string_view name) {
  for (const MetricInfo& metric : metric_table())
    if (!metric.of_watched_state && metric.name == name) return &metric;
  for (const MetricInfo& metric : metric_table())
    if (metric.of_watched_state && name.size() > metric.name.size() &&
        name.starts_with(metric.name))
      return &metric;
  return nullptr;
}

std::string metric_name(const MetricInfo& metric, std::string_view watched) {
  std::string name(metric.name);
  if (metric.of_watched_state) name += watched;
  return name;
}

std::string squared_unit(const std::string& unit) {
  if (unit.empty()) return "";
  const bool simple = unit.find_first_of(" /*^") == std::string::npos;
  return (simple ? unit : "(" + unit + ")") + "^2";
}

std::string metric_unit(const MetricInfo& metric, const PlantShape& shape) {
  const std::string& e = shape.states.at(shape.tracked_state).unit;
  const std::string& w = watched_state(shape).unit;
  const std::string& u = shape.input.unit;
  std::string unit(metric.unit);
  // Squares first, so that "[e]" does not also replace the start of "[e]^2".
  replace_all(unit, "[e]^2", squared_unit(e));
  replace_all(unit, "[w]^2", squared_unit(w));
  replace_all(unit, "[u]^2", squared_unit(u));
  replace_all(unit, "[e]", e);
  replace_all(unit, "[w]", w);
  replace_all(unit, "[u]", u);
  // A dimensionless quantity leaves " s" or " s^2" behind.
  const std::size_t first = unit.find_first_not_of(' ');
  return first == std::string::npos ? "" : unit.substr(first);
}

void check_metric_names(const PlantShape& shape, const std::string& where) {
  const std::string& watched = watched_state_name(shape);
  for (const MetricInfo& own : metric_table()) {
    if (!own.of_watched_state) continue;
    const std::string name = metric_name(own, watched);
    for (const MetricInfo& fixed : metric_table())
      if (!fixed.of_watched_state && fixed.name == name)
        throw UsageError(where + ": the watched state '" + watched + "' would report " + name +
                         ", which names another metric; rename the state");
  }
}

}  // namespace tuner
