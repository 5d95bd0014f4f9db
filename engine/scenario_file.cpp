#include "scenario_file.hpp"

#include <nlohmann/json.hpp>
#include <numbers>

#include "input_file.hpp"
#include "tuner/error.hpp"

namespace tuner::app {

using nlohmann::json;

namespace {

void refuse_unknown_keys(const json& object, const std::vector<std::string>& known,
                         const std::string& where) {
  for (const auto& [key, value] : object.items()) {
    bool ok = false;
    std::string names;
    for (const std::string& k : known) {
      ok = ok || key == k;
      names += (names.empty() ? "" : ", ") + k;
    }
    if (!ok) throw UsageError(where + ": unknown key '" + key + "' (known: " + names + ")");
  }
}

double number(const json& object, const char* key, const std::string& where, double fallback,
              bool required = false) {
  if (!object.contains(key)) {
    if (required) throw UsageError(where + ": missing field '" + key + "'");
    return fallback;
  }
  const json& v = object.at(key);
  if (!v.is_number())
    throw UsageError(where + ": field '" + key + "' must be a number, not " + v.dump());
  return v.get<double>();
}

const json& object_field(const json& parent, const char* key, const std::string& where) {
  const json& v = parent.at(key);
  if (!v.is_object())
    throw UsageError(where + ": field '" + key + "' must be an object, not " + v.dump());
  return v;
}

// "initial": {"<state name>": value, ...} (a state left out starts at the operating point) or
// [s0, ..., s(n-1)] (all of them); offsets from the operating point when `relative`.
State initial_state(const json& init, const PlantShape& shape, bool relative,
                    const std::string& where) {
  const std::size_t n = shape.size();
  State s = shape.operating_point;
  const auto set = [&](std::size_t i, double v) { s[i] = relative ? s[i] + v : v; };
  if (init.is_array()) {
    if (init.size() != n)
      throw UsageError(where + ": has " + std::to_string(init.size()) + " values, the plant has " +
                       std::to_string(n) + " states (" + state_names(shape) + ")");
    for (std::size_t i = 0; i < n; ++i) {
      if (!init[i].is_number())
        throw UsageError(where + ": value " + std::to_string(i) + " must be a number, not " +
                         init[i].dump());
      set(i, init[i].get<double>());
    }
    return s;
  }
  if (!init.is_object())
    throw UsageError(where + " must be an object of state values or an array of " +
                     std::to_string(n) + " numbers, not " + init.dump());
  std::vector<std::string> names;
  for (const Quantity& q : shape.states) names.push_back(q.name);
  refuse_unknown_keys(init, names, where);
  for (std::size_t i = 0; i < n; ++i)
    if (init.contains(names[i])) set(i, number(init, names[i].c_str(), where, 0.0));
  return s;
}

// "relative_to": "zero" (the default: values as written) or "operating_point" (the initial
// state and the reference's levels are offsets from the plant's operating point).
bool relative_to_operating_point(const json& doc, const std::string& where) {
  if (!doc.contains("relative_to")) return false;
  const json& v = doc["relative_to"];
  if (v == "zero") return false;
  if (v == "operating_point") return true;
  throw UsageError(where + ": relative_to = " + v.dump() +
                   " must be \"zero\" (absolute values) or \"operating_point\"");
}

}  // namespace

std::string state_names(const PlantShape& shape) {
  std::string names;
  for (const Quantity& q : shape.states) names += (names.empty() ? "" : ", ") + q.name;
  return names;
}

Scenario parse_scenario(const std::string& text, const std::string& where,
                        const std::string& default_name, const PlantShape& shape,
                        const std::string& plant) {
  const json doc = parse_input_json(text, where);
  if (!doc.is_object()) throw UsageError(where + ": a scenario file holds one JSON object");
  // The terminal limit parameter (twsb: theta_fall) may stand at the top level, as files written
  // before plants declared their shape have it: it is a plant override like the others.
  const std::string limit_key = shape.terminal ? shape.terminal->limit_parameter : "";
  std::vector<std::string> keys{"name", "reference", "plant",      "duration",
                                "dt",   "initial",   "relative_to"};
  if (!limit_key.empty()) keys.push_back(limit_key);
  refuse_unknown_keys(doc, keys, where);
  Scenario s;
  s.name = default_name;
  s.source = where;
  if (doc.contains("name")) {
    if (!doc["name"].is_string() || doc["name"].get<std::string>().empty())
      throw UsageError(where + ": field 'name' must be a non-empty string");
    s.name = doc["name"].get<std::string>();
  }
  if (!doc.contains("reference")) throw UsageError(where + ": missing field 'reference'");
  const json& ref = object_field(doc, "reference", where);
  const std::string ref_where = where + ": reference";
  if (!ref.contains("kind") || !ref["kind"].is_string())
    throw UsageError(ref_where + ": missing field 'kind' (step or sine)");
  const std::string kind = ref["kind"].get<std::string>();
  if (kind == "step") {
    refuse_unknown_keys(ref, {"kind", "amplitude", "start", "initial"}, ref_where);
    s.reference.kind = ReferenceProfile::Kind::step;
    s.reference.amplitude = number(ref, "amplitude", ref_where, 1.0, true);
    s.reference.start = number(ref, "start", ref_where, 0.0);
    s.reference.offset = number(ref, "initial", ref_where, 0.0);
  } else if (kind == "sine") {
    refuse_unknown_keys(ref, {"kind", "amplitude", "omega", "phase", "offset"}, ref_where);
    s.reference.kind = ReferenceProfile::Kind::sine;
    s.reference.amplitude = number(ref, "amplitude", ref_where, 0.0, true);
    s.reference.omega = number(ref, "omega", ref_where, std::numbers::pi / 2.0, true);
    s.reference.phase = number(ref, "phase", ref_where, 0.0);
    s.reference.offset = number(ref, "offset", ref_where, 0.0);
  } else {
    throw UsageError(ref_where + ": unknown kind '" + kind + "' (known: step, sine)");
  }
  if (doc.contains("plant")) {
    for (const auto& [key, value] : object_field(doc, "plant", where).items()) {
      if (!value.is_number())
        throw UsageError(where + ": plant." + key + " must be a number, not " + value.dump());
      s.plant_overrides.emplace_back(key, value.get<double>());
    }
  }
  s.duration = number(doc, "duration", where, 0.0, true);
  s.dt = number(doc, "dt", where, s.dt);
  if (!limit_key.empty() && doc.contains(limit_key))
    s.plant_overrides.emplace_back(limit_key, number(doc, limit_key.c_str(), where, 0.0));
  const bool relative = relative_to_operating_point(doc, where);
  s.initial = doc.contains("initial")
                  ? initial_state(doc["initial"], shape, relative,
                                  where + ": initial" +
                                      (plant.empty() ? "" : " (states of plant '" + plant + "')"))
                  : shape.operating_point;
  if (relative && shape.tracked_state < shape.operating_point.size()) {
    const double origin = shape.operating_point[shape.tracked_state];
    s.reference.offset += origin;
    if (s.reference.kind == ReferenceProfile::Kind::step) s.reference.amplitude += origin;
  }
  validate(s, where);
  return s;
}

Scenario load_scenario_file(const std::filesystem::path& path, const PlantShape& shape,
                            const std::string& plant) {
  const std::string where = "scenario file '" + path.string() + "'";
  return parse_scenario(read_input_file(path, where), where, path.stem().string(), shape, plant);
}

Scenario resolve_scenario(const std::string& name_or_file, const PlantShape& shape,
                          const std::string& plant) {
  if (name_or_file.size() > 5 && name_or_file.ends_with(".json"))
    return load_scenario_file(name_or_file, shape, plant);
  return named_scenario(name_or_file, shape);
}

}  // namespace tuner::app
