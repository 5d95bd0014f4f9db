// The typed tune request (issue 27): one config schema both ways, and every problem of a request
// listed where the command stops at the first.
#include "tune_request.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tune_worker.hpp"
#include "tuner/error.hpp"

namespace tuner::app {
namespace {

using nlohmann::json;

// Most options, each away from its default, as a config file gives them.
json busy_config() {
  return json{{"controller", "ismc"},
              {"optimizer", "pso"},
              {"scenario", {"step", "disturbance"}},
              {"aggregate", "cvar:0.5"},
              {"cost", "ise+0.01*control_effort"},
              {"constraint", {"max_abs_theta<=0.3", "gain_margin_db>=6"}},
              {"bounds", {{"k_x", {0.1, 2.0}}}},
              {"fix", {{"phi", 0.9}}},
              {"scale", {{"k_theta", "linear"}}},
              {"opt", {{"w", 0.5}}},
              {"iterations", 12},
              {"population", 20},
              {"max-evaluations", 300},
              {"target-cost", 0.25},
              {"time-limit", 5},
              {"seed", 7},
              {"set", {{"M", 9}}},
              {"vary", {"M=8:10"}},
              {"vary-samples", 4},
              {"verify-horizon", 20},
              {"require-verified", true},
              {"samples", "all"},
              {"lanes", "off"},
              {"no-warm-start", true},
              {"initial", {"1,2,3"}},
              {"threads", 2},
              {"on-worker-loss", "abort"},
              {"report", "r.json"},
              {"checkpoint", "c.jsonl"},
              {"quiet", true}};
}

TEST(TuneRequest, ToJsonIsAConfigThatResolvesToTheSameRequest) {
  const json given = busy_config();
  const TuneRequest r = tune_request_from_json(given, "config file busy.json");
  EXPECT_EQ(r.spec.controller, "ismc");
  EXPECT_EQ(r.spec.scenarios, (std::vector<std::string>{"step", "disturbance"}));
  EXPECT_EQ(r.spec.objective.constraints.size(), 1u);
  EXPECT_EQ(r.margin_constraints.size(), 1u);
  ASSERT_EQ(r.bounds.size(), 1u);
  EXPECT_EQ(r.bounds[0].lower, 0.1);
  EXPECT_EQ(*r.iterations, 12u);
  EXPECT_EQ(r.seed, 7u);
  EXPECT_EQ(r.threads, 2);
  EXPECT_FALSE(r.lanes);
  EXPECT_FALSE(r.warm_start);
  EXPECT_FALSE(r.mpi.survive_loss);
  EXPECT_EQ(r.trajectory_points, 0u);
  EXPECT_EQ(r.vary.samples, 4u);
  EXPECT_EQ(*r.verify.horizon_s, 20.0);
  const json once = to_json(r);
  // Every key given comes back with the value it resolved to.
  for (const auto& [key, value] : given.items())
    EXPECT_TRUE(once.contains(key)) << key << " missing from " << once.dump();
  EXPECT_EQ(once.at("seed"), 7);
  EXPECT_EQ(once.at("lanes"), "off");
  EXPECT_EQ(to_json(tune_request_from_json(once, "to_json")), once);
}

TEST(TuneRequest, TheDefaultsAreARequestOfTheirOwn) {
  const TuneRequest r = tune_request_from_json(json::object(), "an empty config");
  EXPECT_EQ(r.spec.plant, kDefaultPlant);
  EXPECT_EQ(r.spec.controller, kDefaultTuneController);
  EXPECT_EQ(r.optimizer_name, kDefaultOptimizer);
  EXPECT_EQ(r.seed, kDefaultSeed);
  EXPECT_TRUE(r.lanes);
  EXPECT_EQ(to_json(tune_request_from_json(to_json(r), "to_json")), to_json(r));
}

TEST(TuneRequest, ValidateListsEveryProblemAndResolveThrowsTheFirst) {
  RequestValues given(tune_options());
  given.load_config(json{{"lanes", "maybe"}, {"seed", "x"}, {"iterations", 0}, {"plant", "twsb"}},
                    "config file bad.json");
  const std::vector<std::string> problems = validate(given);
  ASSERT_EQ(problems.size(), 3u);
  // In the option order of the resolution, each naming its key and where it came from.
  EXPECT_NE(problems[0].find("iterations"), std::string::npos) << problems[0];
  EXPECT_NE(problems[1].find("seed"), std::string::npos) << problems[1];
  EXPECT_NE(problems[2].find("lanes"), std::string::npos) << problems[2];
  for (const std::string& p : problems) EXPECT_NE(p.find("bad.json"), std::string::npos) << p;
  try {
    (void)resolve_tune_request(given);
    FAIL() << "a request with problems resolved";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), problems[0]);
  }
  EXPECT_TRUE(validate(RequestValues(tune_options())).empty());
}

// What an MPI worker takes of the request (it reads no command line): the plugin folders and the
// plant card absolute (a worker may start in another folder), --threads; nothing else, so a
// worker's own options cannot change the run.
TEST(TuneRequest, AWorkersRequestIsItsPluginsAndThreads) {
  RequestValues given(tune_options());
  given.load_config(json{{"plugin-dir", {"plugins/here"}},
                         {"plant-card", "cards/m.fmu.json"},
                         {"threads", 3},
                         {"seed", 9},
                         {"max-evaluations", 40}},
                    "config file w.json");
  const TuneRequest r = resolve_tune_request(given);
  const std::string cwd = std::filesystem::current_path().string();
  const json sent = worker_request_json(r, given);
  EXPECT_EQ(sent, (json{{"plugin-dir", {cwd + "/plugins/here"}},
                        {"plant-card", cwd + "/cards/m.fmu.json"},
                        {"threads", 3}}));
  // read back as a worker does: the same folders and threads
  RequestValues received(tune_options());
  received.load_config(sent, "the request from rank 0");
  const TuneRequest back = resolve_tune_request(received);
  EXPECT_EQ(back.plugin_dirs, r.plugin_dirs);
  EXPECT_EQ(back.threads, 3);
  EXPECT_EQ(worker_request_json(back, received), sent);
  // the defaults: no folder, no card, each rank's share of its host
  const RequestValues none(tune_options());
  EXPECT_EQ(worker_request_json(resolve_tune_request(none), none), json::object());
}

}  // namespace
}  // namespace tuner::app
