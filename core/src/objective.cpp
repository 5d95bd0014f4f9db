#include "tuner/objective.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <vector>

#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner {

std::vector<std::string> cost_metric_names(const std::string& watched) {
  std::vector<std::string> names;
  for (const MetricInfo& metric : metric_table()) names.push_back(metric_name(metric, watched));
  return names;
}

void check_metric_name(const std::string& name, const std::string& watched) {
  // No plant known yet: any ise_<state> or max_abs_<state> may be the watched state's.
  if (watched.empty() && find_metric(name)) return;
  const std::vector<std::string> names = cost_metric_names(watched);
  if (std::find(names.begin(), names.end(), name) != names.end()) return;
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw UsageError("unknown metric '" + name + "' (known for this plant: " + known + ")");
}

double metric_value(const EpisodeMetrics& m, std::string_view name) {
  if (const MetricInfo* metric = find_metric(name))
    return metric->read(m).value_or(metric->when_missing);
  throw UsageError("unknown metric '" + std::string(name) + "'");
}

double Objective::episode_cost(const EpisodeResult& result, double duration) const {
  switch (result.status) {
    case EpisodeStatus::failed:
      return kFailedCost;
    case EpisodeStatus::fell:
    case EpisodeStatus::non_finite:  // ended early like a fall, for the same cost
      return kFallCostBase * (2.0 - std::clamp(result.end_time / duration, 0.0, 1.0)) + 1.0;
    case EpisodeStatus::completed:
      break;
  }
  double cost = 0.0;
  // A term weighed zero is left out, not added as 0 * value: a settling time that never comes
  // (+inf) would make the sum NaN and fail every episode.
  for (const auto& [name, weight] : weights)
    if (weight != 0.0) cost += weight * metric_value(result.metrics, name);
  if (std::isnan(cost)) return kFailedCost;
  // Capped so that an absurd stay-up cost still ranks better than any fall.
  return std::min(cost, std::nextafter(kFallCostBase, 0.0));
}

double Objective::combine(std::span<const double> costs) const {
  if (costs.empty()) return kFailedCost;
  if (aggregate == Aggregate::max) return *std::max_element(costs.begin(), costs.end());
  if (aggregate == Aggregate::cvar) {
    std::vector<double> worst(costs.begin(), costs.end());
    const auto n = static_cast<double>(worst.size());
    const auto k = std::clamp<std::size_t>(
        static_cast<std::size_t>(std::ceil(cvar_fraction * n - 1e-9)), 1, worst.size());
    std::ranges::sort(worst, std::greater<>());
    double sum = 0.0;
    for (std::size_t i = 0; i < k; ++i) sum += worst[i];  // serial, worst first: reproducible
    return sum / static_cast<double>(k);
  }
  double sum = 0.0;
  for (double c : costs) sum += c;  // serial, in scenario order: reproducible
  return sum / static_cast<double>(costs.size());
}

std::vector<std::pair<std::string, double>> parse_cost(const std::string& text,
                                                       const std::string& where,
                                                       const std::string& watched) {
  // Terms are split at '+', except the sign of an exponent (1e+2: a digit or point, 'e', '+');
  // spaces around terms, names and weights are allowed ("ise + 0.1 * iae").
  const auto trimmed = [](const std::string& t) {
    const std::size_t first = t.find_first_not_of(" \t");
    return first == std::string::npos ? std::string()
                                      : t.substr(first, t.find_last_not_of(" \t") - first + 1);
  };
  const auto is_exponent_sign = [&text](std::size_t at) {
    return at >= 2 && (text[at - 1] == 'e' || text[at - 1] == 'E') &&
           (std::isdigit(static_cast<unsigned char>(text[at - 2])) || text[at - 2] == '.');
  };
  std::vector<std::pair<std::string, double>> terms;
  std::size_t start = 0;
  while (true) {
    std::size_t plus = text.find('+', start);
    while (plus != std::string::npos && is_exponent_sign(plus)) plus = text.find('+', plus + 1);
    const std::string term = text.substr(start, plus == std::string::npos ? plus : plus - start);
    const std::size_t star = term.find('*');
    const std::string name = trimmed(star == std::string::npos ? term : term.substr(star + 1));
    const double weight =
        star == std::string::npos
            ? 1.0
            : parse_number(trimmed(term.substr(0, star)), where + " (weight of " + name + ")");
    if (weight < 0.0)
      throw UsageError(where + ": weight " + format_number(weight) + " of " + name +
                       " is negative");
    try {
      check_metric_name(name, watched);
    } catch (const UsageError& e) {
      throw UsageError(where + ": " + e.what());
    }
    terms.emplace_back(name, weight);
    if (plus == std::string::npos) break;
    start = plus + 1;
  }
  // All weights zero (0*ise, -0*ise) would rank every candidate equal: nothing to tune.
  if (std::all_of(terms.begin(), terms.end(), [](const auto& t) { return t.second == 0.0; }))
    throw UsageError(where + ": '" + text + "' weighs every metric zero, so every cost is 0");
  return terms;
}

Aggregate parse_aggregate(const std::string& text, const std::string& where) {
  if (text == "mean") return Aggregate::mean;
  if (text == "max") return Aggregate::max;
  throw UsageError(where + ": unknown aggregate '" + text + "' (known: mean, max, cvar:FRACTION)");
}

void parse_aggregate_into(const std::string& text, const std::string& where, Objective& objective) {
  if (!text.starts_with("cvar:")) {
    objective.aggregate = parse_aggregate(text, where);
    return;
  }
  const double fraction = parse_number(std::string_view(text).substr(5), where);
  if (!(fraction > 0.0 && fraction <= 1.0))
    throw UsageError(where + ": " + text + ": the CVaR fraction must be above 0 and at most 1");
  objective.aggregate = Aggregate::cvar;
  objective.cvar_fraction = fraction;
}

std::string aggregate_text(const Objective& objective) {
  switch (objective.aggregate) {
    case Aggregate::max:
      return "max";
    case Aggregate::cvar:
      return "cvar:" + format_exact(objective.cvar_fraction);
    case Aggregate::mean:
      break;
  }
  return "mean";
}

}  // namespace tuner
