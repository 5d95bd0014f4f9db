// The typed simulate request (issue 27): its defaults, one config schema both ways, and every
// problem of a request listed where the command stops at the first.
#include "simulate_request.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tuner/error.hpp"

namespace tuner::app {
namespace {

using nlohmann::json;

RequestValues config_values(const json& doc, const std::string& where) {
  RequestValues given(simulate_options());
  given.load_config(doc, where);
  return given;
}

TEST(SimulateRequest, NothingGivenIsTheCommandsDefaultEpisode) {
  const RequestValues none(simulate_options());
  EXPECT_TRUE(validate_simulate(none).empty());
  const SimulateRequest r = resolve_simulate_request(none);
  EXPECT_EQ(r.plant, "twsb");
  EXPECT_EQ(r.controller, "lqr");
  EXPECT_EQ(r.scenario, "step");
  EXPECT_TRUE(r.scenario_where.empty());
  EXPECT_FALSE(r.gains.has_value());
  EXPECT_FALSE(r.from_report.has_value());
  EXPECT_FALSE(r.plant_card.has_value());
  EXPECT_TRUE(r.plugin_dirs.empty());
  EXPECT_TRUE(r.settings.empty());
  EXPECT_EQ(r.trajectory_path, "tuner-trajectory.csv");
  EXPECT_EQ(r.summary_path, "tuner-summary.json");
}

TEST(SimulateRequest, SettingsKeepTheirOrderAndWhere) {
  RequestValues given(simulate_options());
  given.set_scalar("dt", {"0.002", "--dt"});
  given.set_list("set", {{"M=9", "--set M=9"}, {"theta0=0.05", "--set theta0=0.05"}});
  given.set_scalar("duration", {"4", "--duration"});
  const SimulateRequest r = resolve_simulate_request(given);
  ASSERT_EQ(r.settings.size(), 4u);
  // --set first, then the shorthands in the option table's order (as tune resolves them).
  const std::vector<std::string> keys{"M", "theta0", "duration", "dt"};
  const std::vector<double> values{9, 0.05, 4, 0.002};
  const std::vector<std::string> wheres{"--set M=9", "--set theta0=0.05", "--duration", "--dt"};
  for (std::size_t i = 0; i < keys.size(); ++i) {
    EXPECT_EQ(r.settings[i].key, keys[i]);
    EXPECT_EQ(r.settings[i].value, values[i]);
    EXPECT_EQ(r.settings[i].where, wheres[i]);
  }
}

TEST(SimulateRequest, EveryProblemIsListedInOptionOrderWithWhereItCameFrom) {
  const RequestValues given = config_values(json{{"summary", ""},
                                                 {"gains", "1,x,3"},
                                                 {"theta0", "tilt"},
                                                 {"dt", "fast"},
                                                 {"set", {{"M", "heavy"}}},
                                                 {"plant", ""}},
                                            "config file bad.json");
  const std::vector<std::string> problems = validate_simulate(given);
  const std::vector<std::string> expected{"config file bad.json: plant: empty value",
                                          "config file bad.json: set.M: 'heavy' is not a number",
                                          "config file bad.json: dt: 'fast' is not a number",
                                          "config file bad.json: theta0: 'tilt' is not a number",
                                          "config file bad.json: gains: 'x' is not a number",
                                          "config file bad.json: summary: empty value"};
  EXPECT_EQ(problems, expected);
}

TEST(SimulateRequest, TheThrownProblemIsTheFirstListed) {
  RequestValues given(simulate_options());
  given.set_scalar("duration", {"long", "--duration"});
  given.set_scalar("gains", {"1,,2", "--gains"});
  const std::vector<std::string> problems = validate_simulate(given);
  ASSERT_EQ(problems.size(), 2u);
  try {
    resolve_simulate_request(given);
    FAIL() << "resolved";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), problems.front());
  }
  try {
    resolve_simulate_request(given, Problems::every);
    FAIL() << "resolved";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), problems[0] + "\n" + problems[1]);
  }
  // One problem alone is the command's one line, whichever way it is asked for.
  RequestValues one(simulate_options());
  one.set_scalar("duration", {"long", "--duration"});
  EXPECT_THROW(
      {
        try {
          resolve_simulate_request(one, Problems::every);
        } catch (const UsageError& e) {
          EXPECT_EQ(std::string(e.what()), validate_simulate(one).front());
          EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
          throw;
        }
      },
      UsageError);
}

TEST(SimulateRequest, FromReportWithPlantControllerOrGainsIsRefusedNamingEach) {
  RequestValues given(simulate_options());
  given.set_scalar("from-report", {"r.json", "--from-report"});
  given.set_scalar("plant", {"twsb", "--plant"});
  given.set_scalar("gains", {"1,2", "--gains"});
  const std::vector<std::string> expected{
      "--plant: cannot be combined with --from-report (the report gives its plant)",
      "--gains: cannot be combined with --from-report (the report gives its gains)"};
  EXPECT_EQ(validate_simulate(given), expected);
  // From a config, the key it came from.
  const RequestValues config =
      config_values(json{{"from-report", "r.json"}, {"controller", "ismc"}}, "config file c.json");
  EXPECT_EQ(validate_simulate(config),
            std::vector<std::string>{"config file c.json: controller: cannot be combined with "
                                     "--from-report (the report gives its controller)"});
  // The scenario is then one of the report's, looked up by the run.
  RequestValues scenario(simulate_options());
  scenario.set_scalar("from-report", {"r.json", "--from-report"});
  scenario.set_scalar("scenario", {"sine", "--scenario"});
  const SimulateRequest r = resolve_simulate_request(scenario);
  EXPECT_EQ(*r.from_report, "r.json");
  EXPECT_EQ(r.scenario, "sine");
  EXPECT_EQ(r.scenario_where, "--scenario");
}

void expect_same(const SimulateRequest& a, const SimulateRequest& b) {
  EXPECT_EQ(a.plant, b.plant);
  EXPECT_EQ(a.controller, b.controller);
  EXPECT_EQ(a.scenario, b.scenario);
  // Whether it was given matters only with a report, whose first scenario is the default.
  if (a.from_report) EXPECT_EQ(a.scenario_where.empty(), b.scenario_where.empty());
  EXPECT_EQ(a.gains, b.gains);
  EXPECT_EQ(a.from_report, b.from_report);
  EXPECT_EQ(a.trajectory_path, b.trajectory_path);
  EXPECT_EQ(a.summary_path, b.summary_path);
  EXPECT_EQ(a.plant_card.has_value(), b.plant_card.has_value());
  if (a.plant_card && b.plant_card) EXPECT_EQ(a.plant_card->text, b.plant_card->text);
  ASSERT_EQ(a.plugin_dirs.size(), b.plugin_dirs.size());
  for (std::size_t i = 0; i < a.plugin_dirs.size(); ++i)
    EXPECT_EQ(a.plugin_dirs[i].text, b.plugin_dirs[i].text);
  ASSERT_EQ(a.settings.size(), b.settings.size());
  for (std::size_t i = 0; i < a.settings.size(); ++i) {
    EXPECT_EQ(a.settings[i].key, b.settings[i].key);
    EXPECT_EQ(a.settings[i].value, b.settings[i].value);  // exactly: the text is exact
  }
}

TEST(SimulateRequest, ToJsonIsAConfigThatResolvesToTheSameRequest) {
  RequestValues given(simulate_options());
  given.set_list("plugin-dir", {{"plugins", "--plugin-dir plugins"}});
  given.set_scalar("plant-card", {"card.json", "--plant-card"});
  given.set_scalar("controller", {"state-feedback", "--controller"});
  // Values whose shortest text is long, and one set twice (the later wins when built).
  given.set_scalar("gains", {"-10.1,0.1,-1e-7,3.0000000000000004", "--gains"});
  given.set_list("set", {{"M=0.30000000000000004", "--set M=0.30000000000000004"},
                         {"duration=7", "--set duration=7"}});
  given.set_scalar("duration", {"5", "--duration"});
  given.set_scalar("scenario", {"sine", "--scenario"});
  given.set_scalar("trajectory", {"t.csv", "--trajectory"});
  given.set_scalar("summary", {"s.json", "--summary"});
  const SimulateRequest r = resolve_simulate_request(given);
  ASSERT_TRUE(r.gains.has_value());
  EXPECT_EQ(*r.gains, (std::vector<double>{-10.1, 0.1, -1e-7, 3.0000000000000004}));
  const json doc = to_json(r);
  EXPECT_EQ(doc.at("controller"), "state-feedback");
  EXPECT_EQ(doc.at("set"), (json{"M=0.30000000000000004", "duration=7", "duration=5"}));
  const SimulateRequest again = simulate_request_from_json(doc, "config file round.json");
  expect_same(r, again);
  EXPECT_EQ(to_json(again), doc);
  EXPECT_EQ(again.gains_where, "config file round.json: gains");

  // The defaults written out resolve to the defaults.
  const SimulateRequest defaults = resolve_simulate_request(RequestValues(simulate_options()));
  expect_same(simulate_request_from_json(to_json(defaults), "config file d.json"), defaults);
}

TEST(SimulateRequest, AReportsRequestRoundTripsWithoutWhatTheReportGives) {
  RequestValues given(simulate_options());
  given.set_scalar("from-report", {"tuner-report.json", "--from-report"});
  given.set_scalar("dt", {"0.002", "--dt"});
  const SimulateRequest r = resolve_simulate_request(given);
  const json doc = to_json(r);
  for (const char* key : {"plant", "controller", "gains", "scenario"})
    EXPECT_FALSE(doc.contains(key)) << key;
  const SimulateRequest again = simulate_request_from_json(doc, "config file r.json");
  expect_same(r, again);
  EXPECT_TRUE(again.scenario_where.empty());  // still the report's first scenario
}

}  // namespace
}  // namespace tuner::app
