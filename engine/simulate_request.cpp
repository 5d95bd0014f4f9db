#include "simulate_request.hpp"

#include "registry_setup.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner::app {

namespace {

using Step = RequestStep<SimulateRequest>;  // request_steps.hpp

// A report gives its plant, controller and gains: one given too is refused, naming it.
void refuse_with_report(const RequestValues& r, const char* key) {
  if (!r.scalar("from-report")) return;
  if (const auto g = r.scalar(key))
    throw UsageError(g->where + ": cannot be combined with --from-report (the report gives its " +
                     key + ")");
}

template <std::size_t I>
void shorthand_step(const RequestValues& r, SimulateRequest& s) {
  if (std::optional<Setting> v = shorthand_setting(r, kSettingShorthands[I]))
    s.settings.push_back(*v);
}

constexpr Step kSteps[] = {
    // First, as the command has always refused these before reading any other value.
    [](const RequestValues& r, SimulateRequest&) { refuse_with_report(r, "plant"); },
    [](const RequestValues& r, SimulateRequest&) { refuse_with_report(r, "controller"); },
    [](const RequestValues& r, SimulateRequest&) { refuse_with_report(r, "gains"); },
    [](const RequestValues& r, SimulateRequest& s) {
      s.plugin_dirs = r.list("plugin-dir");
      s.plant_card = r.scalar("plant-card");
    },
    [](const RequestValues& r, SimulateRequest& s) { s.plant = r.text("plant", kDefaultPlant); },
    [](const RequestValues& r, SimulateRequest& s) {
      s.controller = r.text("controller", kDefaultSimulateController);
    },
    [](const RequestValues& r, SimulateRequest& s) {
      s.settings = set_settings(r);  // the first step to write them: before the shorthands
    },
    shorthand_step<0>,
    shorthand_step<1>,
    shorthand_step<2>,
    [](const RequestValues& r, SimulateRequest& s) {
      if (const auto g = r.scalar("gains")) {
        s.gains = parse_number_list(g->text, g->where);
        s.gains_where = g->where;
      }
    },
    [](const RequestValues& r, SimulateRequest& s) {
      if (const auto g = r.scalar("scenario")) {
        // With --from-report, one of the report's scenarios: the run looks it up there and
        // lists the ones it has.
        s.scenario = r.scalar("from-report") ? g->text : r.text("scenario", "step");
        s.scenario_where = g->where;
      }
    },
    [](const RequestValues& r, SimulateRequest& s) {
      if (const auto g = r.scalar("from-report")) s.from_report = g->text;
    },
    [](const RequestValues& r, SimulateRequest& s) {
      s.trajectory_path = r.text("trajectory", "tuner-trajectory.csv");
    },
    [](const RequestValues& r, SimulateRequest& s) {
      s.summary_path = r.text("summary", "tuner-summary.json");
    },
};

}  // namespace

std::vector<std::string> validate_simulate(const RequestValues& given) {
  return step_problems<SimulateRequest>(given, kSteps);
}

SimulateRequest resolve_simulate_request(const RequestValues& given, Problems problems) {
  return resolve_steps<SimulateRequest>(given, kSteps, problems);
}

nlohmann::json to_json(const SimulateRequest& s) {
  using nlohmann::json;
  json c{{"trajectory", s.trajectory_path}, {"summary", s.summary_path}};
  json dirs = json::array();
  for (const Given& d : s.plugin_dirs) dirs.push_back(d.text);
  if (!dirs.empty()) c["plugin-dir"] = dirs;
  if (s.plant_card) c["plant-card"] = s.plant_card->text;
  // A list keeps the order, so a --set given twice (or with its shorthand) resolves as it did.
  json set = json::array();
  for (const Setting& v : s.settings) set.push_back(v.key + "=" + format_exact(v.value));
  if (!set.empty()) c["set"] = set;
  // With --from-report, only a scenario given picks one (the report's first otherwise).
  if (!s.scenario_where.empty() || !s.from_report) c["scenario"] = s.scenario;
  if (s.from_report) {
    c["from-report"] = *s.from_report;
    return c;  // the report gives the plant, the controller and the gains
  }
  c["plant"] = s.plant;
  c["controller"] = s.controller;
  if (s.gains) {
    std::string gains;
    for (const double g : *s.gains) {
      if (!gains.empty()) gains += ',';
      gains += format_exact(g);
    }
    c["gains"] = gains;
  }
  return c;
}

SimulateRequest simulate_request_from_json(const nlohmann::json& doc, const std::string& where) {
  RequestValues given(simulate_options());
  given.load_config(doc, where);
  return resolve_simulate_request(given);
}

}  // namespace tuner::app
