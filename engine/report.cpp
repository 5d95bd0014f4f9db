#include "report.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "tuner/format.hpp"
#include "tuner/objective.hpp"

namespace tuner::app {

using nlohmann::json;

namespace {
json optional_number(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }
json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
}  // namespace

json metrics_json(const EpisodeMetrics& m, const PlantShape& shape) {
  const std::string& watched = watched_state_name(shape);
  json j = json::object();
  for (const MetricInfo& metric : metric_table())
    j[metric_name(metric, watched)] = optional_number(metric.read(m));
  return j;
}

std::string end_phrase(const EpisodeResult& result, const PlantShape& shape) {
  return (result.status == EpisodeStatus::non_finite ? "the state " : "the plant ") +
         end_verb(result, shape);
}

json episode_json(const EpisodeResult& r, const PlantShape& shape) {
  json j = metrics_json(r.metrics, shape);
  j["status"] = to_string(r.status);
  j["fell"] = r.status == EpisodeStatus::fell;  // a terminal condition, never a non-finite state
  if (r.status != EpisodeStatus::completed) j["ended"] = end_verb(r, shape);
  j["end_time"] = r.end_time;
  j["steps"] = r.steps;
  if (!r.message.empty()) j["message"] = r.message;
  return j;
}

json scenario_json(const Scenario& s, const PlantShape& shape) {
  json ref;
  if (s.reference.kind == ReferenceProfile::Kind::step) {
    ref = {{"kind", "step"},
           {"amplitude", s.reference.amplitude},
           {"start", s.reference.start},
           {"initial", s.reference.offset}};
  } else {
    ref = {{"kind", "sine"},
           {"amplitude", s.reference.amplitude},
           {"omega", s.reference.omega},
           {"phase", s.reference.phase},
           {"offset", s.reference.offset}};
  }
  json plant = json::object();
  for (const auto& [k, v] : s.plant_overrides) plant[k] = v;
  json initial = json::object();
  for (std::size_t i = 0; i < shape.size() && i < s.initial.size(); ++i)
    initial[shape.states[i].name] = s.initial[i];
  json j{{"name", s.name},         {"reference", ref}, {"plant", plant},
         {"duration", s.duration}, {"dt", s.dt},       {"initial", initial}};
  // The terminal limit in force (the plant parameter's value after overrides), under its name.
  if (shape.terminal) j[shape.terminal->limit_parameter] = s.terminal_limit;
  return j;
}

namespace {
json quantity_json(const Quantity& q) {
  return json{{"name", q.name}, {"unit", q.unit}, {"description", q.description}};
}
}  // namespace

json shape_json(const PlantShape& shape) {
  json states = json::array();
  for (const Quantity& q : shape.states) states.push_back(quantity_json(q));
  const Quantity& tracked = shape.states.at(shape.tracked_state);
  json j{{"dimension", shape.size()},
         {"states", states},
         {"input", quantity_json(shape.input)},
         {"input_limit_parameter", shape.input_limit_parameter},
         {"tracked_output", {{"state", tracked.name}, {"unit", tracked.unit}}},
         {"terminal", nullptr},
         {"position_tilt", shape.position_tilt.has_value()},
         {"operating_point",
          std::vector<double>(shape.operating_point.begin(), shape.operating_point.end())},
         {"operating_input", shape.operating_input}};
  if (shape.terminal)
    j["terminal"] = {{"state", shape.states.at(shape.terminal->state).name},
                     {"limit_parameter", shape.terminal->limit_parameter},
                     {"what", shape.terminal->what}};
  json windows = json::array();
  for (const TerminalWindow& w : shape.terminal_windows)
    windows.push_back({{"state", shape.states.at(w.state).name},
                       {"lower_parameter", w.lower_parameter},
                       {"upper_parameter", w.upper_parameter},
                       {"what", w.what}});
  j["terminal_windows"] = windows;
  j["default_step"] = shape.default_step;
  json scenarios = json::array();
  for (const Scenario& s : generic_scenarios())
    scenarios.push_back({{"name", s.name}, {"generic", true}});
  for (const PlantScenario& s : shape.scenarios) {
    json overrides = json::object();
    for (const auto& [k, v] : s.plant_overrides) overrides[k] = v;
    scenarios.push_back({{"name", s.name},
                         {"generic", false},
                         {"description", s.description},
                         {"plant", overrides}});
  }
  j["scenarios"] = scenarios;
  // The metric table for this plant: what each metrics object holds, with the plant's units.
  json metrics = json::array();
  for (const MetricInfo& metric : metric_table())
    metrics.push_back({{"name", metric_name(metric, watched_state_name(shape))},
                       {"unit", metric_unit(metric, shape)},
                       {"description", metric.description}});
  j["metrics"] = metrics;
  return j;
}

json gains_json(const ParameterList& params, std::span<const double> values) {
  json j = json::object();
  for (std::size_t i = 0; i < params.size() && i < values.size(); ++i)
    j[params[i].name] = values[i];
  return j;
}

json parameters_json(const ParameterList& params) {
  json j = json::array();
  for (const auto& p : params)
    j.push_back({{"name", p.name},
                 {"default", number_or_null(p.default_value)},
                 {"lower", number_or_null(p.lower)},
                 {"upper", number_or_null(p.upper)},
                 {"unit", p.unit},
                 {"description", p.description},
                 {"scale", to_string(p.scale)}});
  return j;
}

json plugin_json(const PluginInfo& info) {
  return json{{"kind", to_string(info.kind)},
              {"name", info.name},
              {"version", info.version},
              {"api_version", info.api_version},
              {"path", info.path.string()}};
}

json constraints_json(std::span<const Constraint> constraints, const EpisodeResult& episode,
                      const Scenario& scenario) {
  json out = json::array();
  for (const Constraint& c : constraints) {
    if (!constraint_applies(c, scenario)) continue;
    const ConstraintCheck check = check_constraint(c, episode, scenario);
    const bool up = episode.status == EpisodeStatus::completed;
    out.push_back({{"constraint", c.text},
                   {"metric", c.metric},
                   {"bound", c.bound},
                   {"value", number_or_null(check.value)},
                   {"counted", number_or_null(check.counted)},
                   {"violation", number_or_null(check.violation)},
                   {"holds", up && check.holds}});
  }
  return out;
}

std::string short_number(double v) {
  std::ostringstream out;
  out << std::setprecision(4) << v;
  return out.str();
}

std::string constraint_line(const json& entry, const std::string& scenario,
                            const EpisodeResult& episode, const PlantShape& shape) {
  const bool completed = episode.status == EpisodeStatus::completed;
  const std::string metric = entry["metric"].get<std::string>();
  const std::string text = entry["constraint"].get<std::string>();
  const double bound = entry["bound"].get<double>();
  const double counted = entry["counted"].get<double>();
  std::string value = entry["value"].is_null()
                          ? "never settles (counted as " + short_number(counted) + " s)"
                          : short_number(entry["value"].get<double>());
  std::string line = scenario + ": " + metric + " " + value;
  if (!completed)
    return line + ": " + (episode.status == EpisodeStatus::fell ? "the plant " : "the episode ") +
           end_verb(episode, shape) + ", so " + text + " does not hold";
  if (entry["holds"].get<bool>()) return line + " holds " + text;
  const double excess = std::abs(counted - bound);
  return line + " breaks " + text + " by " + short_number(excess) + " (" +
         short_number(100.0 * entry["violation"].get<double>()) + " % of the bound)";
}

std::string with_unit(const std::string& unit) {
  const std::size_t first = unit.find_first_not_of(' ');
  if (first == std::string::npos) return "";
  // Appended to a one-space string rather than " " + substr(): GCC 12 reads the inlined
  // operator+(const char*, string&&) as an overlapping memcpy (-Wrestrict, a false positive).
  std::string out(1, ' ');
  out.append(unit, first);
  return out;
}

namespace {
std::string peak(const std::string& name, double value, const std::string& unit) {
  std::ostringstream out;
  out << std::setprecision(6) << "max |" << name << "| " << value << with_unit(unit);
  return out.str();
}
}  // namespace

std::string watched_peak(const EpisodeMetrics& m, const PlantShape& shape) {
  const Quantity& w = watched_state(shape);
  return peak(w.name, m.max_abs_watched, w.unit);
}

void TrajectoryRecorder::record(double t, const State& s, double u, const Reference& ref,
                                double disturbance) {
  const Row row{t, s, u, ref.value, ref.rate, disturbance};
  last_kept_ = count_ % stride_ == 0;
  if (last_kept_) rows_.push_back(row);
  last_ = row;
  ++count_;
}

void TrajectoryRecorder::finish() {
  if (!last_kept_) rows_.push_back(last_);
  last_kept_ = true;
}

json TrajectoryRecorder::to_json() const {
  json out = json::object();
  for (const auto& [name, values] : columns()) {
    json column = json::array();
    for (double v : values) column.push_back(number_or_null(v));
    out[name] = std::move(column);
  }
  return out;
}

std::vector<std::pair<std::string, std::vector<double>>> TrajectoryRecorder::columns() const {
  std::vector<std::pair<std::string, std::vector<double>>> out;
  const auto column = [&](std::string name, auto value) {
    std::vector<double> v;
    v.reserve(rows_.size());
    for (const Row& r : rows_) v.push_back(value(r));
    out.emplace_back(std::move(name), std::move(v));
  };
  const std::size_t tracked = shape_.tracked_state;
  const std::string& y = shape_.states[tracked].name;
  column("t", [](const Row& r) { return r.t; });
  for (std::size_t i = 0; i < shape_.size(); ++i)
    column(shape_.states[i].name, [i](const Row& r) { return r.s[i]; });
  column("u", [](const Row& r) { return r.u; });
  column(y + "_ref", [](const Row& r) { return r.ref; });
  column("e_" + y, [tracked](const Row& r) { return r.ref - r.s[tracked]; });
  column(y + "_ref_dot", [](const Row& r) { return r.ref_rate; });
  column("disturbance", [](const Row& r) { return r.disturbance; });
  return out;
}

void TrajectoryRecorder::write_csv(std::ostream& out) const {
  const auto cols = columns();
  for (std::size_t j = 0; j < cols.size(); ++j) out << (j ? "," : "") << cols[j].first;
  out << '\n';
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    for (std::size_t j = 0; j < cols.size(); ++j)
      out << (j ? "," : "") << format_exact(cols[j].second[i]);
    out << '\n';
  }
}

std::size_t decimation_stride(std::size_t steps, std::size_t max_points) {
  if (max_points < 2 || steps + 1 <= max_points) return 1;
  return (steps + max_points - 2) / (max_points - 1);
}

void write_json(std::ostream& out, const json& doc) { out << doc.dump(2) << '\n'; }

}  // namespace tuner::app
