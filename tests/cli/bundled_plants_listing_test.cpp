// `tuner plugins --json` lists the cartpole, dc-motor and double-cartpole plants with their
// dimensions, state names and units, terminal conditions and own scenarios.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_tuner.hpp"

namespace tuner::testing {
namespace {

using json = nlohmann::json;

struct Expected {
  std::string name;
  std::vector<std::pair<std::string, std::string>> states;  // name, unit
  std::string terminal_state, limit_parameter, scenario;
};

TEST(PluginsListing, ListsTheBundledPlantsWithTheirShapes) {
  const TunerFolder dir;
  const auto r = dir.run("plugins --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json listing = json::parse(r.out);
  const std::vector<Expected> expected = {
      {"cartpole",
       {{"x", "m"}, {"x_dot", "m/s"}, {"theta", "rad"}, {"theta_dot", "rad/s"}},
       "theta",
       "theta_fall",
       "push"},
      {"dc-motor", {{"theta", "rad"}, {"omega", "rad/s"}, {"i", "A"}}, "i", "I_trip", "load"},
      {"double-cartpole",
       {{"x", "m"},
        {"x_dot", "m/s"},
        {"theta1", "rad"},
        {"theta1_dot", "rad/s"},
        {"theta2", "rad"},
        {"theta2_dot", "rad/s"}},
       "theta1",
       "theta_fall",
       "push"}};
  for (const Expected& e : expected) {
    const json* plant = nullptr;
    for (const json& p : listing["plugins"])
      if (p["kind"] == "plant" && p["name"] == e.name) plant = &p;
    ASSERT_NE(plant, nullptr) << e.name << " is not listed";
    const json& shape = (*plant)["shape"];
    EXPECT_EQ(shape["dimension"], e.states.size()) << e.name;
    ASSERT_EQ(shape["states"].size(), e.states.size()) << e.name;
    for (std::size_t i = 0; i < e.states.size(); ++i) {
      EXPECT_EQ(shape["states"][i]["name"], e.states[i].first) << e.name;
      EXPECT_EQ(shape["states"][i]["unit"], e.states[i].second) << e.name;
    }
    EXPECT_EQ(shape["terminal"]["state"], e.terminal_state) << e.name;
    EXPECT_EQ(shape["terminal"]["limit_parameter"], e.limit_parameter) << e.name;
    bool has_scenario = false;
    for (const json& s : shape["scenarios"]) has_scenario |= s["name"] == e.scenario;
    EXPECT_TRUE(has_scenario) << e.name << " offers no '" << e.scenario << "'";
  }
}

TEST(PluginsListing, ListsMaglevsOperatingPointWindowsAndDefaultStep) {
  const TunerFolder dir;
  const auto r = dir.run("plugins --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json listing = json::parse(r.out);
  const json* plant = nullptr;
  for (const json& p : listing["plugins"])
    if (p["kind"] == "plant" && p["name"] == "maglev") plant = &p;
  ASSERT_NE(plant, nullptr) << "maglev is not listed";
  const json& shape = (*plant)["shape"];
  EXPECT_EQ(shape["operating_point"], json::parse("[0.01, 0.0, 1.0]"));
  EXPECT_EQ(shape["operating_input"], 10.0);
  EXPECT_EQ(shape["default_step"], -0.002);
  EXPECT_TRUE(shape["terminal"].is_null());
  ASSERT_EQ(shape["terminal_windows"].size(), 2u);
  EXPECT_EQ(shape["terminal_windows"][0]["what"], "hit the magnet");
  EXPECT_EQ(shape["terminal_windows"][0]["lower_parameter"], "z_min");
  EXPECT_EQ(shape["terminal_windows"][1]["upper_parameter"], "z_max");
  // double-cartpole watches its upper link through a window beside its legacy condition.
  for (const json& p : listing["plugins"])
    if (p["kind"] == "plant" && p["name"] == "double-cartpole") {
      ASSERT_EQ(p["shape"]["terminal_windows"].size(), 1u);
      EXPECT_EQ(p["shape"]["terminal_windows"][0]["state"], "theta2");
      EXPECT_EQ(p["shape"]["terminal_windows"][0]["lower_parameter"], "-theta_fall");
    }
}

TEST(PluginsListing, DoubleCartpoleEndsWhenItsUpperLinkFallsAlone) {
  // No feedback, the lower link upright, the upper one 0.49 rad over: the upper link passes
  // theta_fall = 0.5 first, which the |theta1| condition alone would not see.
  const TunerFolder dir;
  const auto r = dir.run(
      "simulate --plant double-cartpole --controller state-feedback --gains=0,0,0,0,0,0 "
      "--set theta20=0.49 --duration 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("fell (upper link fell) at t = "), std::string::npos) << r.out;
}

}  // namespace
}  // namespace tuner::testing
