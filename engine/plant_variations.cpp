#include "plant_variations.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>

#include "report.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"
#include "tuner/option_table.hpp"

namespace tuner::app {

namespace {

// Corners double with each range: beyond this many ranges they outnumber any useful sample.
constexpr std::size_t kMaxCornerRanges = 10;

VaryRange parse_range(const Given& g) {
  const auto [name, range] = split_assignment(g.text, g.where);
  const std::size_t colon = range.find(':');
  if (colon == std::string::npos)
    throw UsageError(g.where + ": a variation must be NAME=LO:HI, not '" + g.text + "'");
  VaryRange r{name, parse_number(range.substr(0, colon), g.where),
              parse_number(range.substr(colon + 1), g.where), g.where};
  if (!(r.lower < r.upper))
    throw UsageError(g.where + ": LO " + format_number(r.lower) + " is not below HI " +
                     format_number(r.upper) + " (a fixed value is --set " + name + "=VALUE)");
  return r;
}

// A uniform number in [0, 1) from 53 bits of the generator: the same on every standard library
// (std::uniform_real_distribution is not).
double unit_interval(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// A permutation of 0..n-1 by Fisher-Yates, with the same portable draws.
std::vector<std::size_t> permutation(std::size_t n, std::mt19937_64& rng) {
  std::vector<std::size_t> p(n);
  std::iota(p.begin(), p.end(), std::size_t{0});
  for (std::size_t i = n; i > 1; --i) {
    const auto j = static_cast<std::size_t>(unit_interval(rng) * static_cast<double>(i));
    std::swap(p[i - 1], p[std::min(j, i - 1)]);
  }
  return p;
}

}  // namespace

VaryOptions vary_options(const RequestValues& request) {
  VaryOptions o;
  for (const Given& g : request.list("vary")) {
    VaryRange r = parse_range(g);
    for (const VaryRange& earlier : o.ranges)
      if (earlier.name == r.name)
        throw UsageError(g.where + ": '" + r.name + "' is varied twice (also " + earlier.where +
                         ")");
    o.ranges.push_back(std::move(r));
  }
  // By name: a config file's object (a report's, a checkpoint's) lists them so, and the design
  // must not depend on the order they were typed in.
  std::ranges::sort(o.ranges, {}, &VaryRange::name);
  if (const auto n = request.count("vary-samples", 1, 1'000'000)) o.samples = *n;
  o.corners = request.flag("vary-corners");
  if (o.corners && o.ranges.size() > kMaxCornerRanges)
    throw UsageError("--vary-corners: " + std::to_string(o.ranges.size()) + " ranges make 2^" +
                     std::to_string(o.ranges.size()) + " corners; at most " +
                     std::to_string(kMaxCornerRanges) + " ranges");
  return o;
}

std::vector<std::vector<Setting>> variation_sets(const VaryOptions& options, std::uint64_t seed,
                                                 const ParameterList& plant_parameters) {
  for (const VaryRange& r : options.ranges) {
    const auto index = find_parameter(plant_parameters, r.name);
    if (!index)
      throw UsageError(r.where + ": the plant has no parameter '" + r.name +
                       "' (plant: " + parameter_names(plant_parameters) + ")");
    const ParameterSpec& p = plant_parameters[*index];
    for (const double bound : {r.lower, r.upper})
      if (!std::isfinite(bound) || bound < p.lower || bound > p.upper)
        throw UsageError(r.where + ": " + out_of_range_message(p, bound));
  }
  std::vector<std::vector<Setting>> sets;
  if (!options.given()) return sets;
  // A Latin hypercube: each range cut into `samples` strata, one point in each, the strata
  // paired across ranges by a permutation per range. Its own generator, so the optimizer's
  // stream from the same seed is untouched.
  std::mt19937_64 rng(seed);
  const std::size_t n = options.samples;
  std::vector<std::vector<std::size_t>> strata;
  for (std::size_t d = 0; d < options.ranges.size(); ++d) strata.push_back(permutation(n, rng));
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<Setting> set;
    for (std::size_t d = 0; d < options.ranges.size(); ++d) {
      const VaryRange& r = options.ranges[d];
      const double u =
          (static_cast<double>(strata[d][i]) + unit_interval(rng)) / static_cast<double>(n);
      set.push_back({r.name, r.lower + u * (r.upper - r.lower), r.where});
    }
    sets.push_back(std::move(set));
  }
  if (options.corners)
    for (std::size_t mask = 0; mask < (std::size_t{1} << options.ranges.size()); ++mask) {
      std::vector<Setting> set;
      for (std::size_t d = 0; d < options.ranges.size(); ++d) {
        const VaryRange& r = options.ranges[d];
        set.push_back({r.name, (mask >> d) & 1U ? r.upper : r.lower, r.where + " (a corner)"});
      }
      sets.push_back(std::move(set));
    }
  return sets;
}

void add_vary_config(nlohmann::json& config, const VaryOptions& options) {
  if (!options.given()) return;
  nlohmann::json vary = nlohmann::json::object();
  for (const VaryRange& r : options.ranges) vary[r.name] = {r.lower, r.upper};
  config["vary"] = vary;
  config["vary-samples"] = options.samples;
  if (options.corners) config["vary-corners"] = true;
}

nlohmann::json variations_json(const std::vector<std::vector<Setting>>& sets,
                               const std::vector<nlohmann::json>& set_results) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t k = 0; k < sets.size(); ++k) {
    nlohmann::json values = nlohmann::json::object();
    for (const Setting& v : sets[k]) values[v.key] = v.value;
    nlohmann::json entry{{"set", k}, {"values", values}};
    entry.update(set_results[k]);
    out.push_back(std::move(entry));
  }
  return out;
}

std::string variations_line(const nlohmann::json& variations) {
  std::size_t feasible = 0, verified = 0;
  const bool skipped = variations.front()["verification"]["skipped"].get<bool>();
  std::map<std::string, std::pair<double, std::size_t>> worst;  // scenario -> ISE, set
  for (const nlohmann::json& v : variations) {
    feasible += v["feasible"].get<bool>() ? 1 : 0;
    verified += !skipped && v["verification"]["holds"].get<bool>() ? 1 : 0;
    for (const auto& [scenario, m] : v["metrics"].items()) {
      const double ise = m["ise"].get<double>();
      const auto it = worst.find(scenario);
      if (it == worst.end() || ise > it->second.first)
        worst[scenario] = {ise, v["set"].get<std::size_t>()};
    }
  }
  std::string names;
  for (const auto& [name, range] : variations.front()["values"].items())
    names += (names.empty() ? "" : ", ") + name;
  std::string line = "plant variations: " + std::to_string(variations.size()) + " sets of " +
                     names + ": feasible on " + std::to_string(feasible) +
                     (skipped ? ", not verified" : ", verified on " + std::to_string(verified)) +
                     "; worst ISE:";
  for (const auto& [scenario, w] : worst)
    line +=
        " " + scenario + " " + short_number(w.first) + " (set " + std::to_string(w.second) + ")";
  return line;
}

}  // namespace tuner::app
