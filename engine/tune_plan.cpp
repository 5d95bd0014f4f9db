// A tune run's plan (tune_plan.hpp): parse -> problem -> search setup -> identity.
#include "tune_plan.hpp"

#include <cmath>
#include <filesystem>

#include "atomic_file.hpp"
#include "input_file.hpp"
#include "margin_constraints.hpp"
#include "margins_report.hpp"
#include "mpi_run.hpp"
#include "plant_variations.hpp"
#include "registry_setup.hpp"
#include "report.hpp"
#include "report_file.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"
#include "tuner/option_table.hpp"
#include "verification.hpp"

namespace tuner::app {

namespace {

using nlohmann::json;

constexpr const char* kNoReport = "none";  // --report none: the run writes no report

// The optimizer's option values: its defaults, then --opt, each checked against its range.
std::vector<double> optimizer_options(const ParameterList& params,
                                      const std::vector<NamedNumber>& given,
                                      const std::string& optimizer) {
  std::vector<double> values = default_values(params);
  for (const NamedNumber& n : given) {
    const auto i = find_parameter(params, n.name);
    if (!i)
      throw UsageError(n.where + ": optimizer '" + optimizer + "' has no option '" + n.name +
                       "' (it has: " + (params.empty() ? "none" : parameter_names(params)) + ")");
    if (n.value < params[*i].lower || n.value > params[*i].upper)
      throw UsageError(n.where + ": " + out_of_range_message(params[*i], n.value));
    values[*i] = n.value;
  }
  return values;
}

json config_json(const TuneRequest& s, const ParameterList& controller_params,
                 const GainLayout& layout, const ParameterList& option_params,
                 const std::vector<double>& option_values, std::size_t population,
                 std::size_t iterations, const std::vector<StartRow>& user_rows) {
  // The request as given, with what planning resolved in place of what was given: the whole box,
  // every optimizer option, the iterations and population, and the starting candidates as
  // values (an --initial-from report becomes its row), so a resume needs neither the report nor
  // the same defaults.
  json c = identity_json(s);
  json bounds = json::object();
  for (std::size_t j = 0; j < layout.free_indices().size(); ++j)
    bounds[controller_params[layout.free_indices()[j]].name] = {layout.natural_box().lower[j],
                                                                layout.natural_box().upper[j]};
  json opt = json::object();
  for (std::size_t i = 0; i < option_params.size(); ++i)
    opt[option_params[i].name] = option_values[i];
  c["bounds"] = bounds;
  c["opt"] = opt;
  c["iterations"] = iterations;
  c["population"] = population;
  c.erase("initial-from");
  json initial = json::array();
  for (const StartRow& row : user_rows) initial.push_back(row_text(row.values));
  if (initial.empty())
    c.erase("initial");
  else
    c["initial"] = initial;
  return c;
}

// The metric names of the cost and the constraints against the plant's watched state (parsed
// before the plant was known).
void check_metric_names(const TuneRequest& s, const std::string& watched) {
  // Refused before the plant was known: parsed again, the error now naming its metrics.
  for (const Given& g : s.unparsed_costs) (void)parse_cost(g.text, g.where, watched);
  for (const Given& g : s.unparsed_constraints) (void)parse_constraint(g.text, g.where, watched);
  if (!s.unparsed_error.empty()) throw UsageError(s.unparsed_error);
  for (const auto& [name, weight] : s.spec.objective.weights) {
    try {
      check_metric_name(name, watched);
    } catch (const UsageError& e) {
      throw UsageError(s.cost_where + ": " + e.what());
    }
  }
  for (std::size_t i = 0; i < s.spec.objective.constraints.size(); ++i) {
    try {
      check_metric_name(s.spec.objective.constraints[i].metric, watched);
    } catch (const UsageError& e) {
      throw UsageError(s.constraint_sources[i] + ": " + e.what());
    }
  }
}
// "phi=1, k=2": gains with their names, for messages.
std::string gains_text(const ParameterList& params, std::span<const double> values) {
  std::string text;
  for (std::size_t i = 0; i < params.size(); ++i)
    text += (i ? ", " : "") + params[i].name + "=" + format_number(values[i]);
  return text;
}
// --config FILE: a config file, or a tune report, whose "config" (the run as it was resolved:
// docs/report.md) is then read as one. Anything else that tuner writes is refused by name.
// Read as a report (whatever it is, it may be one); a config file keeps the limit of one.
void load_config_or_report(RequestValues& request, const std::string& path) {
  const std::string file = "config file '" + path + "'";
  const json doc = read_report(path, file);
  const bool is_output = doc.is_object() && doc.contains("schema_version") &&
                         doc.contains("command") && doc["command"].is_string();
  if (!is_output) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(path, ec) &&
        std::filesystem::file_size(path, ec) > kMaxInputFileBytes && !ec)
      throw UsageError(file + " is larger than the limit of " + std::to_string(kMaxInputFileBytes) +
                       " bytes (and is no tune report)");
    return request.load_config(doc, file);
  }
  const std::string command = doc["command"].get<std::string>();
  if (command != "tune")
    throw UsageError(file + ": a '" + command +
                     "' summary, not a config file or a tune report (its run cannot be tuned)");
  if (!doc.contains("config") || !doc["config"].is_object())
    throw UsageError(file + ": a tune report without a \"config\" object");
  request.load_config(doc["config"], "report '" + path + "': config");
}

// Whether two paths name one file: the same file if both exist, else the same absolute path.
bool same_file(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::absolute(a, ec).lexically_normal() == fs::absolute(b, ec).lexically_normal();
}

// A run must not write its report over the file --config reads (a report's own path is the
// default --report): refused before anything is read or run.
// Whether the run writes a report file: not with --report none, and from Python (which keeps the
// report in memory) only with a --report.
bool writes_report_file(const RequestValues& request, bool report_in_memory) {
  const auto report = request.scalar("report");
  if (report && report->text == kNoReport) return false;
  return !report_in_memory || report;
}

void refuse_report_over_config(const RequestValues& request, bool writes_report) {
  const auto config = request.scalar("config");
  if (!config || !writes_report) return;
  const auto report = request.scalar("report");
  if (!same_file(config->text, report ? report->text : "tuner-report.json")) return;
  throw UsageError("--config " + config->text + ": this run would write its report over it (" +
                   (report ? "--report " + report->text : "the default --report") +
                   "); name another with --report FILE");
}

// ---- The steps of a plan: parse -> problem -> search setup -> identity ----

// Step parse: the values given (the command line, Python's keywords), over a config file, a
// report's configuration or a checkpoint's. Returns the checkpoint a --resume names.
struct LoadedRequest {
  RequestValues request{tune_options()};
  std::optional<Checkpoint> checkpoint;
};

LoadedRequest load_configuration(const RequestValues& given, const PlanHooks& hooks) {
  LoadedRequest loaded;
  RequestValues& request = loaded.request;
  request.overlay(given);
  refuse_report_over_config(request, writes_report_file(request, hooks.report_in_memory));
  if (const auto resume = request.scalar("resume")) {
    if (request.scalar("config"))
      throw UsageError(resume->where + ": cannot be combined with --config (the checkpoint " +
                       "holds the configuration)");
    Checkpoint checkpoint = read_checkpoint(resume->text);
    // The run's configuration, with its plugin folders (absolute: found from any working
    // folder) unless --plugin-dir names others; a time limit bounds one session, not the search,
    // so a resumed run has none unless given again.
    json config = checkpoint.identity.at("config");
    config.erase("time-limit");
    request.load_config(config, checkpoint.source);
    if (hooks.configure) hooks.configure(request);
    request.overlay(given);  // a changed setting is then refused by check_same_run
    loaded.checkpoint = std::move(checkpoint);
    return loaded;
  }
  if (hooks.configure) {
    if (const auto config = request.scalar("config"))
      throw UsageError(config->where + ": a campaign's run takes its configuration from the " +
                       "campaign file");
    hooks.configure(request);
    request.overlay(given);
  } else if (const auto config = request.scalar("config")) {
    load_config_or_report(request, config->text);
    request.overlay(given);  // the given values win over the file
    refuse_report_over_config(
        request,
        writes_report_file(request, hooks.report_in_memory));  // a config file may name the report
  }
  return loaded;
}

// Step problem: the plugins, the episodes, the gains searched and the constraints, checked.

// The problem with and without the --vary sets.
std::pair<Problem, Problem> varied_and_nominal(const PluginRegistry& registry, const TuneRequest& s,
                                               std::vector<std::vector<Setting>>& variations) {
  variations = variation_sets(s.vary, s.seed, registry.plant(s.spec.plant)->parameters());
  Problem nominal = build_problem(registry, s.spec);
  if (variations.empty()) return {nominal, nominal};
  ProblemSpec varied = s.spec;
  varied.variations = variations;
  return {build_problem(registry, varied), std::move(nominal)};
}

TuneProblem build_tune_problem(const PluginRegistry& registry, const TuneRequest& s) {
  std::vector<std::vector<Setting>> variations;
  auto [problem, nominal] = varied_and_nominal(registry, s, variations);
  auto optimizer_factory = registry.optimizer(s.optimizer_name);
  check_metric_names(s, watched_state_name(problem.shape));
  ParameterList controller_params = problem.controller_parameters;
  const std::string controller = "controller '" + s.spec.controller + "'";
  check_declared_scales(controller_params, controller);
  GainLayout layout(with_scales(controller_params, s.scales, s.bounds), s.bounds, s.fixed,
                    controller);
  std::vector<Scenario> scenarios;
  for (const ScenarioCase& c : nominal.evaluation.cases) scenarios.push_back(c.scenario);
  for (std::size_t i = 0; i < s.spec.objective.constraints.size(); ++i)
    check_constraint_targets(s.spec.objective.constraints[i], scenarios, s.constraint_sources[i]);
  for (const std::string& where : s.margin_sources)
    require_linearization(nominal.evaluation, default_values(controller_params), s.spec.controller,
                          where);
  return {std::move(problem),           std::move(nominal),           std::move(variations),
          std::move(optimizer_factory), std::move(controller_params), std::move(layout),
          std::move(scenarios)};
}

// The same for a resumed run: the problem the checkpoint recorded, not resolved again from the
// configuration (a scenario file or a plugin's defaults may have changed since; the plugins are
// checked against the recorded ones). Checked when the run started, so not checked again.
TuneProblem resumed_tune_problem(const PluginRegistry& registry, const TuneRequest& s,
                                 const Checkpoint& checkpoint) {
  const ProblemDescription description =
      problem_description_from_json(checkpoint.identity.at("problem"), checkpoint.source);
  Problem problem;
  try {
    problem = problem_from_description(registry, description);
  } catch (const RunError& e) {  // the installed plugins are not the run's: a refusal
    throw UsageError(checkpoint.source + ": " + e.what());
  }
  check_metric_names(s, watched_state_name(problem.shape));
  auto optimizer_factory = registry.optimizer(s.optimizer_name);
  ParameterList controller_params = problem.controller_parameters;
  GainLayout layout(FreeGainMap(description.gains, checkpoint.source + ": problem.gains"));
  // The searched cases are the recorded ones; the nominal plant and the sets, which only the
  // report reads, come from the recorded configuration (the sets from its seed, as before).
  std::vector<std::vector<Setting>> variations;
  Problem nominal = problem;
  if (s.vary.given()) nominal = varied_and_nominal(registry, s, variations).second;
  std::vector<Scenario> scenarios;
  for (const ScenarioCase& c : nominal.evaluation.cases) scenarios.push_back(c.scenario);
  return {std::move(problem),           std::move(nominal),           std::move(variations),
          std::move(optimizer_factory), std::move(controller_params), std::move(layout),
          std::move(scenarios)};
}

// Refuses (UsageError) gains that the controller refuses or that fail their episode: the
// defaults with the --fix values (the fixed ones are in every candidate, the defaults are the
// first when the warm start holds them), one episode in the first scenario. A run from them
// would fail every episode, or start from a candidate that cannot be simulated.
// The episode is outside the search: it draws no random number and is in no count.
void preflight_fixed_gains(const TuneProblem& p, const TuneRequest& s, bool defaults_start) {
  if (!defaults_start && s.fixed.empty()) return;
  std::vector<double> gains = default_values(p.controller_params);
  std::string where = "the defaults of controller '" + s.spec.controller + "'";
  for (const FixSetting& f : s.fixed) {
    gains[*find_parameter(p.controller_params, f.name)] = f.value;
    where += std::string(&f == &s.fixed.front() ? " with " : ", ") + f.where;
  }
  const EpisodeResult e =
      evaluate_episode(p.problem.evaluation, gains, p.problem.evaluation.cases.front());
  if (e.status != EpisodeStatus::failed) return;
  throw UsageError(where + ": the gains " + gains_text(p.controller_params, gains) +
                   " fail their episode in scenario '" +
                   p.problem.evaluation.cases.front().scenario.name + "': " + e.message);
}

// Step plan: the optimizer's setup (options, population, starting batch, iterations), the
// evaluation counts, and the configuration the report and a checkpoint record (`config`).
SearchSetup plan_search(TuneProblem& p, const TuneRequest& s, json& config) {
  SearchSetup plan;
  const OptimizerFactory& factory = *p.optimizer_factory;
  plan.option_params = factory.parameters();
  OptimizerSetup& setup = plan.setup;
  setup.box = p.layout.box();
  setup.options = optimizer_options(plan.option_params, s.options, s.optimizer_name);
  setup.seed = s.seed;
  setup.population = s.population ? *s.population : factory.default_population();
  const std::vector<StartRow> user_rows =
      user_start_rows(s.initial, s.initial_from, p.layout, s.spec.controller);
  if (s.warm_start) {
    std::string skipped;
    if (auto defaults = default_start_row(p.layout, skipped)) {
      plan.start_rows.push_back(std::move(*defaults));
      plan.defaults_start = true;
    } else
      plan.warnings.push_back(skipped);
  }
  plan.start_rows.insert(plan.start_rows.end(), user_rows.begin(), user_rows.end());
  setup.initial = start_batch(plan.start_rows, p.layout, setup.population);
  // After start_batch: the description holds the layout with its pinned rows.
  plan.description = describe(p.problem, p.layout.map());
  plan.description.lanes = s.lanes;
  const std::size_t init = factory.initial_evaluations(setup.population);
  const std::size_t per_iteration = factory.evaluations_per_iteration(setup.population);
  const auto below = [&](const char* what, std::size_t needed) {
    return UsageError(s.max_evaluations_where + ": " + std::to_string(*s.max_evaluations) +
                      " is below " + what + s.optimizer_name + " with population " +
                      std::to_string(setup.population) + " (" + std::to_string(needed) +
                      " evaluations)");
  };
  if (s.iterations) {
    if (s.max_evaluations && *s.max_evaluations < init) throw below("the first batch of ", init);
    setup.iterations = *s.iterations;
  } else if (s.max_evaluations) {
    // The budget alone sets T, so the schedules that depend on t/T run their whole course.
    if (*s.max_evaluations < init + per_iteration)
      throw below("one iteration of ", init + per_iteration);
    setup.iterations = (*s.max_evaluations - init) / per_iteration;
  } else {
    setup.iterations = factory.default_iterations();
  }
  plan.planned_evaluations = std::min<std::size_t>(
      init + setup.iterations * per_iteration, s.max_evaluations ? *s.max_evaluations : SIZE_MAX);
  config = config_json(s, p.controller_params, p.layout, plan.option_params, setup.options,
                       setup.population, setup.iterations, user_rows);
  return plan;
}

// The plugins of the run, as the report and a checkpoint name them.
json run_plugins_json(const PluginRegistry& registry, const TuneRequest& s) {
  json plugins = json::array();
  for (const auto& p : registry.plugins())
    if ((p.info().kind == PluginKind::plant && p.info().name == s.spec.plant) ||
        (p.info().kind == PluginKind::controller && p.info().name == s.spec.controller) ||
        (p.info().kind == PluginKind::optimizer && p.info().name == s.optimizer_name))
      plugins.push_back(plugin_json(p.info()));
  return plugins;
}

// The optimizer as a checkpoint identifies it (the plant and controller are in the problem).
json optimizer_identity_json(const PluginRegistry& registry, const std::string& name) {
  return to_json(plugin_identity(*registry.find(PluginKind::optimizer, name)));
}

}  // namespace

RequestValues load_request(const RequestValues& given, const PlanHooks& hooks,
                           std::optional<Checkpoint>& checkpoint) {
  LoadedRequest loaded = load_configuration(given, hooks);
  checkpoint = std::move(loaded.checkpoint);
  return std::move(loaded.request);
}

TunePlan plan(const RequestValues& given, const PlanHooks& hooks, PlanDepth depth) {
  const auto started = std::chrono::steady_clock::now();
  std::optional<Checkpoint> checkpoint;
  RequestValues values = load_request(given, hooks, checkpoint);
  TuneRequest request =
      resolve_tune_request(values, hooks.every_problem ? Problems::every : Problems::first);
  check_evaluator_started(request.evaluator, request.evaluator_where, hooks.mpi);
  auto registry = std::make_shared<const PluginRegistry>(make_registry(values));
  TuneProblem problem = checkpoint && checkpoint->identity.contains("problem")
                            ? resumed_tune_problem(*registry, request, *checkpoint)
                            : build_tune_problem(*registry, request);
  TunePlan plan{.started = started,
                .values = std::move(values),
                .checkpoint = std::move(checkpoint),
                .request = std::move(request),
                .registry = std::move(registry),
                .problem = std::move(problem),
                // Filled below, at PlanDepth::run only.
                .search = {},
                .optimizer = nullptr,
                .identity = {},
                .report_file = std::nullopt,
                .mpi = hooks.mpi};
  const TuneRequest& s = plan.request;
  const PluginRegistry& registry_ref = *plan.registry;
  TuneProblem& p = plan.problem;
  if (depth == PlanDepth::problem) {
    // Python's Evaluation: on the lane path where the run's would be.
    p.problem.evaluation.lanes = s.lanes;
    return plan;
  }

  check_verify_horizon(s.verify, p.scenarios);
  plan.search = plan_search(p, s, plan.identity.config);
  plan.optimizer = p.optimizer_factory->create(plan.search.setup);
  preflight_fixed_gains(p, s, plan.search.defaults_start);
  plan.identity.problem = to_json(plan.search.description);
  plan.identity.optimizer = optimizer_identity_json(registry_ref, s.optimizer_name);
  plan.identity.scenarios = json::array();
  for (const Scenario& scenario : p.scenarios)
    plan.identity.scenarios.push_back(scenario_json(scenario, p.problem.shape));
  plan.identity.plugins = run_plugins_json(registry_ref, s);
  if (writes_report_file(plan.values, hooks.report_in_memory)) plan.report_file = s.report_path;
  return plan;
}

}  // namespace tuner::app
