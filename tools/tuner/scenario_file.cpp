#include "scenario_file.hpp"

#include <numbers>

#include <nlohmann/json.hpp>

#include "input_file.hpp"
#include "tuner/error.hpp"

namespace tuner::app {

using nlohmann::json;

namespace {

void refuse_unknown_keys(const json& object, std::initializer_list<const char*> known,
                         const std::string& where) {
  for (const auto& [key, value] : object.items()) {
    bool ok = false;
    std::string names;
    for (const char* k : known) {
      ok = ok || key == k;
      names += (names.empty() ? "" : ", ") + std::string(k);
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

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& where,
                        const std::string& default_name) {
  const json doc = parse_input_json(text, where);
  if (!doc.is_object()) throw UsageError(where + ": a scenario file holds one JSON object");
  refuse_unknown_keys(doc, {"name", "reference", "plant", "duration", "dt", "initial", "theta_fall"},
                      where);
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
  s.theta_fall = number(doc, "theta_fall", where, s.theta_fall);
  if (doc.contains("initial")) {
    const json& init = object_field(doc, "initial", where);
    const std::string init_where = where + ": initial";
    refuse_unknown_keys(init, {"x", "x_dot", "theta", "theta_dot"}, init_where);
    s.initial = {number(init, "x", init_where, 0.0), number(init, "x_dot", init_where, 0.0),
                 number(init, "theta", init_where, 0.0),
                 number(init, "theta_dot", init_where, 0.0)};
  }
  validate(s, where);
  return s;
}

Scenario load_scenario_file(const std::filesystem::path& path) {
  const std::string where = "scenario file '" + path.string() + "'";
  return parse_scenario(read_input_file(path, where), where, path.stem().string());
}

Scenario resolve_scenario(const std::string& name_or_file) {
  if (name_or_file.size() > 5 && name_or_file.ends_with(".json"))
    return load_scenario_file(name_or_file);
  return builtin_scenario(name_or_file);
}

}  // namespace tuner::app
