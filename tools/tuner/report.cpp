#include "report.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "tuner/format.hpp"

namespace tuner::app {

using nlohmann::json;

namespace {
json optional_number(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }
json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
}  // namespace

json metrics_json(const EpisodeMetrics& m) {
  return json{{"ise", m.ise},
              {"iae", m.iae},
              {"itae", m.itae},
              {"ise_theta", m.ise_theta},
              {"settling_time", optional_number(m.settling_time)},
              {"overshoot", optional_number(m.overshoot)},
              {"max_abs_theta", m.max_abs_theta},
              {"control_effort", m.control_effort},
              {"max_abs_u", m.max_abs_u},
              {"max_abs_u_commanded", m.max_abs_u_commanded},
              {"total_variation_u", m.total_variation_u},
              {"final_abs_error", m.final_abs_error}};
}

json episode_json(const EpisodeResult& r) {
  json j = metrics_json(r.metrics);
  j["status"] = to_string(r.status);
  j["fell"] = r.status == EpisodeStatus::fell;
  j["end_time"] = r.end_time;
  j["steps"] = r.steps;
  if (!r.message.empty()) j["message"] = r.message;
  return j;
}

json scenario_json(const Scenario& s) {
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
  return json{{"name", s.name},
              {"reference", ref},
              {"plant", plant},
              {"duration", s.duration},
              {"dt", s.dt},
              {"initial",
               {{"x", s.initial[kX]},
                {"x_dot", s.initial[kXDot]},
                {"theta", s.initial[kTheta]},
                {"theta_dot", s.initial[kThetaDot]}}},
              {"theta_fall", s.theta_fall}};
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

namespace {
// Four significant digits: a summary line for a person (the report keeps every digit).
std::string short_number(double v) {
  std::ostringstream out;
  out << std::setprecision(4) << v;
  return out.str();
}
}  // namespace

std::string constraint_line(const json& entry, const std::string& scenario, bool upright) {
  const std::string metric = entry["metric"].get<std::string>();
  const std::string text = entry["constraint"].get<std::string>();
  const double bound = entry["bound"].get<double>();
  const double counted = entry["counted"].get<double>();
  std::string value = entry["value"].is_null()
                          ? "never settles (counted as " + short_number(counted) + " s)"
                          : short_number(entry["value"].get<double>());
  std::string line = scenario + ": " + metric + " " + value;
  if (!upright) return line + ": the robot falls, so " + text + " does not hold";
  if (entry["holds"].get<bool>()) return line + " holds " + text;
  const double excess = std::abs(counted - bound);
  return line + " breaks " + text + " by " + short_number(excess) + " (" +
         short_number(100.0 * entry["violation"].get<double>()) + " % of the bound)";
}

void TrajectoryRecorder::record(double t, const State& s, double voltage, const Reference& ref,
                                double force) {
  const Row row{t, s, voltage, ref.x, ref.x_dot, force};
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
  json t = json::array(), x = json::array(), x_dot = json::array(), theta = json::array(),
       theta_dot = json::array(), u = json::array(), x_ref = json::array(), e_x = json::array(),
       force = json::array();
  for (const Row& r : rows_) {
    t.push_back(r.t);
    x.push_back(number_or_null(r.s[kX]));
    x_dot.push_back(number_or_null(r.s[kXDot]));
    theta.push_back(number_or_null(r.s[kTheta]));
    theta_dot.push_back(number_or_null(r.s[kThetaDot]));
    u.push_back(number_or_null(r.u));
    x_ref.push_back(r.x_ref);
    e_x.push_back(number_or_null(r.x_ref - r.s[kX]));
    force.push_back(r.force);
  }
  return json{
      {"t", t}, {"x", x},         {"x_dot", x_dot}, {"theta", theta}, {"theta_dot", theta_dot},
      {"u", u}, {"x_ref", x_ref}, {"e_x", e_x},     {"force", force}};
}

std::vector<std::pair<std::string, std::vector<double>>> TrajectoryRecorder::columns() const {
  std::vector<std::pair<std::string, std::vector<double>>> out;
  const auto column = [&](const char* name, auto value) {
    std::vector<double> v;
    v.reserve(rows_.size());
    for (const Row& r : rows_) v.push_back(value(r));
    out.emplace_back(name, std::move(v));
  };
  column("t", [](const Row& r) { return r.t; });
  column("x", [](const Row& r) { return r.s[kX]; });
  column("x_dot", [](const Row& r) { return r.s[kXDot]; });
  column("theta", [](const Row& r) { return r.s[kTheta]; });
  column("theta_dot", [](const Row& r) { return r.s[kThetaDot]; });
  column("u", [](const Row& r) { return r.u; });
  column("x_ref", [](const Row& r) { return r.x_ref; });
  column("e_x", [](const Row& r) { return r.x_ref - r.s[kX]; });
  column("x_ref_dot", [](const Row& r) { return r.x_ref_dot; });
  column("force", [](const Row& r) { return r.force; });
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
