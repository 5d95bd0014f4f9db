// The one option table and the request store (issue 27): the command line is one layer of given
// values over a config file's, each value remembering where it came from.
#include "request_values.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "cli_binding.hpp"
#include "request_options.hpp"
#include "tuner/error.hpp"

namespace tuner::app {
namespace {

RequestValues parsed(CLI::App& app, const CliBinding& binding, std::vector<std::string> args) {
  std::reverse(args.begin(), args.end());  // CLI11 takes a reversed vector
  app.parse(args);
  return binding.given();
}

TEST(OptionTable, NamesAreUniqueAndTheProblemOptionsAreSharedByTuneAndSimulate) {
  for (const OptionList* table : {&tune_options(), &simulate_options(), &plugins_options()}) {
    std::set<std::string> names;
    for (const RequestOption& o : *table) EXPECT_TRUE(names.insert(o.name).second) << o.name;
  }
  const OptionList problem = problem_options("x");
  for (std::size_t i = 0; i < problem.size(); ++i) {
    EXPECT_EQ(tune_options()[i].name, problem[i].name);
    EXPECT_EQ(simulate_options()[i].name, problem[i].name);
    EXPECT_EQ(tune_options()[i].kind, problem[i].kind);
  }
  EXPECT_EQ(tune_options()[3].default_text, kDefaultTuneController);
  EXPECT_EQ(simulate_options()[3].default_text, kDefaultSimulateController);
}

TEST(CliBinding, DeclaresEveryRowAndGivesOnlyWhatTheCommandLineGave) {
  CLI::App app;
  const CliBinding binding(app, tune_options());
  for (const RequestOption& o : tune_options())
    EXPECT_NE(app.get_option_no_throw("--" + o.name), nullptr) << o.name;
  const RequestValues given =
      parsed(app, binding, {"--seed", "3", "--set", "M=1", "--set=b=2", "--quiet"});
  ASSERT_TRUE(given.scalar("seed"));
  EXPECT_EQ(given.scalar("seed")->text, "3");
  EXPECT_EQ(given.scalar("seed")->where, "--seed");
  const std::vector<Given> set = given.list("set");
  ASSERT_EQ(set.size(), 2u);
  EXPECT_EQ(set[1].text, "b=2");
  EXPECT_EQ(set[1].where, "--set b=2");
  EXPECT_TRUE(given.flag("quiet"));
  // An option not given has no value, its --help default included: a config file's stays.
  EXPECT_FALSE(given.scalar("optimizer"));
  EXPECT_FALSE(given.flag("no-warm-start"));
}

TEST(RequestValues, TheGivenValuesReplaceAConfigFilesWholeListsIncluded) {
  RequestValues request(tune_options());
  request.load_config(nlohmann::json{{"seed", 7},
                                     {"optimizer", "pso"},
                                     {"scenario", {"step", "sine"}},
                                     {"set", {{"M", 2}}},
                                     {"quiet", true}},
                      "config file 'c.json'");
  RequestValues given(tune_options());
  given.set_scalar("seed", {"3", "--seed"});
  given.set_list("scenario", {{"disturbance", "--scenario disturbance"}});
  request.overlay(given);
  EXPECT_EQ(request.scalar("seed")->where, "--seed");
  EXPECT_EQ(request.count("seed", 0, 10), 3u);
  ASSERT_EQ(request.list("scenario").size(), 1u);  // replaced, not appended to
  EXPECT_EQ(request.list("scenario")[0].text, "disturbance");
  EXPECT_EQ(request.text("optimizer", ""), "pso");  // not given: the file's
  EXPECT_EQ(request.scalar("optimizer")->where, "config file 'c.json': optimizer");
  ASSERT_EQ(request.list("set").size(), 1u);
  EXPECT_EQ(request.list("set")[0].text, "M=2");
  EXPECT_TRUE(request.flag("quiet"));
}

TEST(RequestValues, AnUnknownKeyListsTheTablesOthersInOrderButNoFileToChainTo) {
  RequestValues request(plugins_options());
  try {
    request.load_config(nlohmann::json{{"colour", 1}}, "config file 'c.json'");
    FAIL() << "an unknown key was taken";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(),
                 "config file 'c.json': unknown key 'colour' (known: json, plant, plant-card, "
                 "plugin-dir)");
  }
  RequestValues tune(tune_options());
  EXPECT_THROW(tune.load_config(nlohmann::json{{"resume", "x"}}, "f"), UsageError);
  EXPECT_THROW(tune.load_value("quiet", "yes", "keyword quiet"), UsageError);  // a flag: a bool
}

}  // namespace
}  // namespace tuner::app
