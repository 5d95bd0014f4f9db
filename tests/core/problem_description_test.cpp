// The plain-data problem description: to JSON text and back, rebuilt from a fresh registry, it
// evaluates a batch exactly as the problem it describes; what does not fit is refused by name.
#include "tuner/problem_description.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "gain_layout.hpp"
#include "problem_builder.hpp"
#include "tuner/error.hpp"

namespace tuner {
namespace {

using nlohmann::json;

// Two scenarios shortened by --set, a plant value and a model value set, a fixed gain, a gain
// searched on a log scale that the plugin declares linear (besides mismc's own log-scale phi and
// gamma), a constraint and the max aggregate.
struct Described {
  app::Problem problem;
  std::unique_ptr<app::GainLayout> layout;
  ProblemDescription description;
  std::vector<double> warm;  // the free values of the pinned warm-start row, natural units
};

Described describe_test_problem(const PluginRegistry& registry) {
  app::ProblemSpec spec;
  spec.plant = "twsb";
  spec.controller = "mismc";
  spec.scenarios = {"step", "sine"};
  spec.settings = {{"duration", 1.5, "--set duration=1.5"},
                   {"Mp", 6.5, "--set Mp=6.5"},
                   {"model.Mp", 6.25, "--set model.Mp=6.25"}};
  spec.objective.aggregate = Aggregate::max;
  spec.objective.constraints = {parse_constraint("max_abs_theta<=0.3", "test", "theta")};
  Described d;
  d.problem = app::build_problem(registry, spec);
  const std::vector<app::BoundSetting> bounds{{"k_theta", 10.0, 100.0, "test"}};
  const ParameterList params = app::with_scales(d.problem.controller_parameters,
                                                {{"k_theta", ParameterScale::log, "test"}}, bounds);
  d.layout = std::make_unique<app::GainLayout>(
      params, bounds, std::vector<app::FixSetting>{{"lambda_theta", 1.25, "test"}});
  // The defaults, with a phi whose log10 does not come back to it: only the pinned row does.
  const std::vector<std::size_t>& free = d.layout->free_indices();
  for (std::size_t i : free) d.warm.push_back(params[i].default_value);
  const std::size_t phi =
      std::find(free.begin(), free.end(), *find_parameter(params, "phi")) - free.begin();
  for (double v = 0.7; v < 0.99; v += 0.001)
    if (std::pow(10.0, std::log10(v)) != v) {
      d.warm[phi] = v;
      break;
    }
  d.layout->pin(d.warm);
  d.description = app::describe(d.problem, d.layout->map());
  return d;
}

// The pinned row, and candidates spread over the box in search coordinates.
Batch test_batch(const app::GainLayout& layout, const std::vector<double>& warm) {
  const Box& box = layout.box();
  Batch batch(5, box.dim());
  const std::vector<double> pinned = layout.map().layout().pinned.front().search;
  std::copy(pinned.begin(), pinned.end(), batch.row(0).begin());
  for (std::size_t i = 1; i < batch.size(); ++i)
    for (std::size_t j = 0; j < box.dim(); ++j)
      batch.row(i)[j] = box.lower[j] + (box.upper[j] - box.lower[j]) *
                                           std::fmod(0.137 * static_cast<double>(i * 7 + j), 1.0);
  EXPECT_EQ(warm.size(), box.dim());
  return batch;
}

bool same_bytes(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bytes(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || same_bytes(*a, *b));
}
// Every metric, bit for bit (the struct has padding, so not one memcmp).
bool same_bytes(const EpisodeMetrics& a, const EpisodeMetrics& b) {
  return same_bytes(a.ise, b.ise) && same_bytes(a.iae, b.iae) && same_bytes(a.itae, b.itae) &&
         same_bytes(a.ise_watched, b.ise_watched) && same_bytes(a.settling_time, b.settling_time) &&
         same_bytes(a.overshoot, b.overshoot) && same_bytes(a.max_abs_watched, b.max_abs_watched) &&
         same_bytes(a.control_effort, b.control_effort) && same_bytes(a.max_abs_u, b.max_abs_u) &&
         same_bytes(a.max_abs_u_commanded, b.max_abs_u_commanded) &&
         same_bytes(a.total_variation_u, b.total_variation_u) &&
         same_bytes(a.final_abs_error, b.final_abs_error);
}

void expect_identical(const BatchResult& a, const BatchResult& b) {
  ASSERT_EQ(a.episodes.size(), b.episodes.size());
  for (std::size_t k = 0; k < a.episodes.size(); ++k) {
    const EpisodeResult& x = a.episodes[k];
    const EpisodeResult& y = b.episodes[k];
    EXPECT_EQ(x.status, y.status) << k;
    EXPECT_EQ(x.message, y.message) << k;
    EXPECT_EQ(x.steps, y.steps) << k;
    EXPECT_TRUE(same_bytes(x.end_time, y.end_time)) << k;
    EXPECT_TRUE(same_bytes(x.metrics, y.metrics)) << "episode " << k;
  }
  ASSERT_EQ(a.costs.size(), b.costs.size());
  EXPECT_EQ(0, std::memcmp(a.costs.data(), b.costs.data(), a.costs.size() * sizeof(double)));
  EXPECT_EQ(a.steps, b.steps);
  // Not a batch of falls and failures only: the comparison is of simulated episodes.
  std::size_t completed = 0;
  for (const EpisodeResult& e : a.episodes) completed += e.status == EpisodeStatus::completed;
  EXPECT_GE(completed, 2u);
}

class Description : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new PluginRegistry({TUNER_TEST_PLUGIN_DIR});
    described_ = new Described(describe_test_problem(*registry_));
  }
  static void TearDownTestSuite() {
    delete described_;
    delete registry_;
  }
  static const Described& d() { return *described_; }
  static const PluginRegistry& registry() { return *registry_; }
  // The message of the UsageError or RunError `f` throws, checked to be one line.
  template <class Error, class F>
  static std::string refusal(F f) {
    try {
      f();
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
      return m;
    }
    ADD_FAILURE() << "nothing thrown";
    return "";
  }

 private:
  static PluginRegistry* registry_;
  static Described* described_;
};
PluginRegistry* Description::registry_ = nullptr;
Described* Description::described_ = nullptr;

TEST_F(Description, ThroughJsonTextAndAFreshRegistryEvaluatesABatchByteForByte) {
  // The problem as the tuner searched it before descriptions: its own plants, the free gains.
  EvaluationProblem original = d().problem.evaluation;
  original.controller = restrict_to_free(d().problem.controller_factory, d().layout->map());
  const std::string text = to_json(d().description).dump();
  const ProblemDescription back = problem_description_from_json(json::parse(text), "test");
  EXPECT_EQ(to_json(back).dump(), text);  // every double exactly

  const PluginRegistry fresh({TUNER_TEST_PLUGIN_DIR});
  const Batch batch = test_batch(*d().layout, d().warm);
  BatchResult expected, got;
  const auto a = make_tbb_evaluator(2);
  a->prepare_local(original);
  a->evaluate_batch(batch, expected);
  const auto b = make_tbb_evaluator(1);
  b->prepare(fresh, back);
  b->evaluate_batch(batch, got);
  expect_identical(expected, got);

  // The episodes are those of the description: two scenarios of 1.5 s, Mp as set, the model's.
  ASSERT_EQ(b->problem().cases.size(), 2u);
  EXPECT_EQ(b->problem().cases[1].scenario.name, "sine");
  EXPECT_EQ(b->problem().cases[0].scenario.duration, 1.5);
  EXPECT_EQ(back.cases[0].plant_values[0], 6.5);
  EXPECT_EQ(back.model_values[0], 6.25);
  EXPECT_EQ(back.objective.aggregate, Aggregate::max);
  ASSERT_EQ(back.objective.constraints.size(), 1u);
  EXPECT_EQ(back.objective.constraints[0].text, "max_abs_theta<=0.3");
  // The candidates are not all alike, and the fixed value and the pinned row survived the trip.
  EXPECT_NE(got.costs[1], got.costs[2]);
  const FreeGainMap map(back.gains, "test");
  const std::vector<double> full = map.expand(batch.row(0));
  for (std::size_t j = 0; j < d().warm.size(); ++j)
    EXPECT_EQ(full[back.gains.free[j]], d().warm[j]) << j;
  EXPECT_EQ(full[*find_parameter(back.gains.parameters, "lambda_theta")], 1.25);
  EXPECT_TRUE(map.space().is_log(std::find(back.gains.free.begin(), back.gains.free.end(),
                                           *find_parameter(back.gains.parameters, "k_theta")) -
                                 back.gains.free.begin()));
}

TEST_F(Description, APinnedRowIsNeededForTheWarmStartToBeExact) {
  // Without its pinned row the warm start expands to a neighbour of the gains it was given:
  // the row the description carries is what makes every process simulate the same gains.
  FreeGainLayout unpinned = d().description.gains;
  ASSERT_EQ(unpinned.pinned.size(), 1u);
  const std::vector<double> search = unpinned.pinned.front().search;
  unpinned.pinned.clear();
  const std::vector<double> full = FreeGainMap(unpinned, "test").expand(search);
  bool differs = false;
  for (std::size_t j = 0; j < d().warm.size(); ++j)
    differs = differs || full[unpinned.free[j]] != d().warm[j];
  EXPECT_TRUE(differs);
}

TEST_F(Description, ARowOfAnotherWidthIsRefusedNotReadPastItsEnd) {
  const FreeGainMap map(d().description.gains, "test");
  const std::size_t free = d().description.gains.free.size();
  const std::vector<double> short_row(free - 1, 1.0), long_row(free + 1, 1.0);
  EXPECT_THROW(map.expand(short_row), std::invalid_argument);
  EXPECT_THROW(map.expand(long_row), std::invalid_argument);
  // The restricted factory too (it expands before the controller sees the gains).
  const auto factory = restrict_to_free(d().problem.controller_factory, map);
  EXPECT_THROW(factory->create(short_row, ControllerSetup{}), std::invalid_argument);
}

TEST_F(Description, AnotherPluginVersionOrAPIVersionIsRefusedNamingThePlugin) {
  ProblemDescription other = d().description;
  other.controller.version = "9.9.9";
  std::string m = refusal<RunError>([&] { build_evaluation_problem(registry(), other); });
  EXPECT_NE(m.find("controller 'mismc' is version " + d().description.controller.version +
                   ", the problem needs version 9.9.9"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("tuner-mismc"), std::string::npos) << m;  // the file
  other = d().description;
  other.plant.api_version += 1;
  m = refusal<RunError>([&] { build_evaluation_problem(registry(), other); });
  EXPECT_NE(m.find("plant 'twsb' is built for plugin API"), std::string::npos) << m;
}

TEST_F(Description, AMissingPluginIsRefusedNamingItAndWhatIsInstalled) {
  ProblemDescription other = d().description;
  other.plant.name = "no-such-plant";
  const std::string m = refusal<RunError>([&] { build_evaluation_problem(registry(), other); });
  EXPECT_NE(m.find("plant 'no-such-plant' version 1.0.0 of the problem is not installed"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("twsb"), std::string::npos) << m;
}

TEST_F(Description, PlantValuesThatDoNotFitThePlantAreRefused) {
  ProblemDescription other = d().description;
  other.cases[1].plant_values.pop_back();
  const std::string m = refusal<RunError>([&] { build_evaluation_problem(registry(), other); });
  EXPECT_NE(m.find("scenario 'sine' has 16 plant values, the plant 17 parameters"),
            std::string::npos)
      << m;
}

TEST_F(Description, AGainLayoutOfOtherParametersThanTheControllersIsRefused) {
  ProblemDescription other = d().description;
  other.gains.parameters[0].name = "kappa";
  const std::string m = refusal<RunError>([&] { build_evaluation_problem(registry(), other); });
  EXPECT_NE(m.find("controller 'mismc' has the parameters lambda_x, "), std::string::npos) << m;
  EXPECT_NE(m.find("the problem kappa, lambda_theta"), std::string::npos) << m;
}

TEST_F(Description, AMalformedDescriptionIsRefusedNamingTheKey) {
  const json good = to_json(d().description);
  const auto refused = [&](const std::function<void(json&)>& spoil) {
    json doc = good;
    spoil(doc);
    return refusal<UsageError>([&] { problem_description_from_json(doc, "problem.json"); });
  };
  EXPECT_EQ(refused([](json& j) { j["cases"][1]["scenario"]["dt"] = "fast"; }),
            "problem.json: cases[1].scenario.dt: is not a number (\"fast\")");
  EXPECT_EQ(refused([](json& j) { j["gains"].erase("free"); }),
            "problem.json: gains.free: is missing");
  EXPECT_EQ(refused([](json& j) { j["objective"]["aggregate"] = "median"; }),
            "problem.json: objective.aggregate: 'median' is none of mean, max, cvar");
  EXPECT_EQ(refused([](json& j) { j["objective"]["aggregate"] = "cvar"; }),
            "problem.json: objective.cvar_fraction: is missing");
  EXPECT_EQ(refused([](json& j) { j["controller"]["kind"] = "plant"; }),
            "problem.json: controller.kind: is 'plant', not 'controller'");
  EXPECT_EQ(refused([](json& j) { j["plant"]["api_version"] = -3; }),
            "problem.json: plant.api_version: is not a whole number from 0 to 4294967295 (-3)");
  EXPECT_NE(refused([](json& j) { j["gains"]["free"].push_back(0); }).find("problem.json: gains"),
            std::string::npos);
  EXPECT_NE(refused([](json& j) {
              j["cases"][0]["scenario"]["dt"] = -1.0;
            }).find("problem.json: cases[0].scenario"),
            std::string::npos);
  EXPECT_EQ(refused([](json& j) { j = json::array(); }),
            "problem.json: the description: is not an object");
}

// A CVaR aggregate keeps its fraction through the description (MPI workers, checkpoints).
TEST_F(Description, ACvarAggregateKeepsItsFraction) {
  ProblemDescription description = d().description;
  description.objective.aggregate = Aggregate::cvar;
  description.objective.cvar_fraction = 0.375;
  const ProblemDescription back =
      problem_description_from_json(json::parse(to_json(description).dump()), "problem.json");
  EXPECT_EQ(back.objective.aggregate, Aggregate::cvar);
  EXPECT_EQ(back.objective.cvar_fraction, 0.375);
}

TEST(DescriptionNumbers, InfinitiesAndNaNSurviveTheirJsonForm) {
  ProblemDescription d;
  d.plant = {PluginKind::plant, "p", "1", 3};
  d.controller = {PluginKind::controller, "c", "1", 3};
  d.model_values = {std::numeric_limits<double>::infinity(), -0.0, 1e-300};
  Scenario s;
  s.name = "step";
  s.initial = State{0.1};
  d.cases = {{s, {std::nan(""), -std::numeric_limits<double>::infinity()}}};
  d.gains.parameters = {{"k", 1, 0, 2, "", ""}};
  d.gains.values = {1};
  d.gains.free = {0};
  d.gains.box = {{0}, {2}};
  const ProblemDescription back =
      problem_description_from_json(json::parse(to_json(d).dump()), "test");
  EXPECT_EQ(back.model_values[0], std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::signbit(back.model_values[1]));
  EXPECT_EQ(back.model_values[2], 1e-300);
  EXPECT_TRUE(std::isnan(back.cases[0].plant_values[0]));
  EXPECT_EQ(back.cases[0].plant_values[1], -std::numeric_limits<double>::infinity());
  EXPECT_EQ(back.cases[0].scenario.terminal_limit, std::numeric_limits<double>::infinity());
  EXPECT_EQ(back.cases[0].scenario.initial, State{0.1});
}

}  // namespace
}  // namespace tuner
