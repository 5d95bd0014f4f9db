// tuner [tune]: tune a controller's gains with an optimizer plugin and write a JSON report.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#include "atomic_file.hpp"
#include "checkpoint.hpp"
#include "commands.hpp"
#include "common_options.hpp"
#include "gain_layout.hpp"
#include "progress_line.hpp"
#include "report.hpp"
#include "run_warnings.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"
#include "tuner/tuning.hpp"
#include "tuner/version.hpp"
#include "warm_start.hpp"

namespace tuner::app {

namespace {

using nlohmann::json;

constexpr const char* kDefaultController = "mismc";
constexpr const char* kDefaultOptimizer = "mcs";
constexpr std::uint64_t kDefaultSeed = 1;
constexpr std::size_t kReportTrajectoryPoints = 2001;

struct TuneSetup {
  ProblemSpec spec;
  std::string optimizer_name;
  std::string cost_text;
  std::vector<BoundSetting> bounds;
  std::vector<FixSetting> fixed;
  std::vector<ScaleSetting> scales;
  std::vector<NamedNumber> options;
  std::vector<std::string> constraint_sources;  // where each objective constraint came from
  std::string cost_where;                       // where the cost came from
  bool warm_start = true;                       // the defaults are a starting candidate
  std::vector<Given> initial;
  std::optional<Given> initial_from;
  std::optional<std::uint64_t> iterations, population, max_evaluations;
  std::optional<double> target_cost;
  double time_limit = 0.0;
  std::uint64_t seed = kDefaultSeed;
  int threads = 0;
  std::string report_path = "tuner-report.json";
  std::string checkpoint_path;  // empty: none
  bool quiet = false;
  std::vector<std::string> plugin_dirs;
};

void add_tune_options(CLI::App& app, Request& r) {
  add_problem_options(app, r, kDefaultController);
  r.add_scalar(app, "optimizer", "optimizer plugin", kDefaultOptimizer);
  r.add_list(app, "scenario", "NAME or FILE.json: step, sine, disturbance (default: step)");
  r.add_scalar(app, "aggregate", "combine several scenarios' costs: mean or max", "mean");
  r.add_scalar(app, "cost", "ise, iae, itae, or a weighted sum like ise+0.01*control_effort",
               "ise");
  r.add_list(app, "constraint",
             "METRIC<=VALUE, METRIC>=VALUE or SCENARIO:METRIC<=VALUE: ranked feasibility first");
  r.add_flag(app, "no-warm-start", "do not put the controller's default gains in the first batch");
  r.add_list(app, "initial",
             "V1,V2,... (every tuned gain, in order) or NAME=V,...: a starting candidate");
  r.add_scalar(app, "initial-from", "REPORT.json: its best gains are a starting candidate");
  r.add_scalar(app, "iterations", "optimizer iterations T (default: the optimizer's)");
  r.add_scalar(app, "population",
               "candidates per batch: particles, nests, DE members, CMA-ES lambda (default: the "
               "optimizer's)");
  r.add_scalar(app, "max-evaluations",
               "evaluation budget; alone, it also sets T to what the budget allows");
  r.add_scalar(app, "target-cost", "stop once the best cost is at or below this");
  r.add_scalar(app, "time-limit", "stop at the first iteration boundary after S seconds");
  r.add_scalar(app, "seed", "random seed: the same seed gives the same report",
               std::to_string(kDefaultSeed));
  r.add_scalar(app, "threads", "worker threads (default: all cores)");
  r.add_list(app, "bounds", "NAME=LO:HI: the search box of a controller parameter");
  r.add_list(app, "fix", "NAME=VALUE: hold a controller parameter out of the search");
  r.add_list(app, "scale",
             "NAME=linear or NAME=log: search a controller parameter on this scale instead of "
             "the plugin's (tuner plugins marks log ones)");
  r.add_list(app, "opt", "KEY=VALUE: an optimizer option (tuner plugins lists them)");
  r.add_scalar(app, "report", "the JSON report", "tuner-report.json");
  r.add_scalar(app, "config",
               "FILE.json with the same keys as these options; the command line wins");
  r.add_scalar(app, "checkpoint", "FILE: the run's state, written after every iteration");
  r.add_scalar(app, "resume",
               "FILE: go on with the run a checkpoint holds, to its original budget (it keeps "
               "checkpointing there unless --checkpoint says otherwise)");
  r.add_flag(app, "quiet", "no progress line");
}

TuneSetup resolve(const Request& r) {
  TuneSetup s;
  s.spec.plant = r.text("plant", "twsb");
  s.spec.controller = r.text("controller", kDefaultController);
  s.optimizer_name = r.text("optimizer", kDefaultOptimizer);
  s.spec.scenarios.clear();
  for (const Given& g : r.list("scenario")) s.spec.scenarios.push_back(g.text);
  if (s.spec.scenarios.empty()) s.spec.scenarios = {"step"};
  s.spec.settings = problem_settings(r);
  s.cost_text = r.text("cost", "ise");
  const auto cost_where = r.scalar("cost");
  s.cost_where = cost_where ? cost_where->where : "--cost";
  // Names of the watched state's metrics (max_abs_<state>) are checked once the plant is known.
  s.spec.objective.weights = parse_cost(s.cost_text, s.cost_where, "");
  if (const auto a = r.scalar("aggregate"))
    s.spec.objective.aggregate = parse_aggregate(a->text, a->where);
  for (const Given& g : r.list("constraint")) {
    s.spec.objective.constraints.push_back(parse_constraint(g.text, g.where, ""));
    s.constraint_sources.push_back(g.where);
  }
  s.warm_start = !r.flag("no-warm-start");
  s.initial = r.list("initial");
  s.initial_from = r.scalar("initial-from");
  for (const Given& g : r.list("bounds")) {
    const auto [name, range] = split_assignment(g.text, g.where);
    const std::size_t colon = range.find(':');
    if (colon == std::string::npos)
      throw UsageError(g.where + ": bounds must be NAME=LO:HI, not '" + g.text + "'");
    s.bounds.push_back({name, parse_number(range.substr(0, colon), g.where),
                        parse_number(range.substr(colon + 1), g.where), g.where});
  }
  for (const Given& g : r.list("scale")) s.scales.push_back(parse_scale_setting(g.text, g.where));
  for (const NamedNumber& n : named_numbers(r.list("fix")))
    s.fixed.push_back({n.name, n.value, n.where});
  s.options = named_numbers(r.list("opt"));
  s.iterations = r.count("iterations", 1, 1'000'000);
  s.population = r.count("population", 2, 100'000);
  s.max_evaluations = r.count("max-evaluations", 1, 1'000'000'000);
  s.target_cost = r.number("target-cost");
  if (const auto t = r.number("time-limit")) {
    if (*t <= 0.0) throw UsageError(r.scalar("time-limit")->where + ": must be positive seconds");
    s.time_limit = *t;
  }
  if (const auto seed = r.count("seed", 0, UINT64_MAX)) s.seed = *seed;
  if (const auto t = r.scalar("threads")) {
    const double v = parse_number(t->text, t->where);
    if (v < 1 && v == std::floor(v)) throw UsageError(t->where + " " + t->text + ": must be >= 1");
    if (v < 1 || v > 1024 || v != static_cast<int>(v))
      throw UsageError(t->where + ": '" + t->text + "' is not a thread count from 1 to 1024");
    s.threads = static_cast<int>(v);
  }
  s.report_path = r.text("report", "tuner-report.json");
  s.checkpoint_path = r.text("checkpoint", r.text("resume", ""));
  s.quiet = r.flag("quiet");
  // Stored resolved, so that the report names them and a resume from another working folder
  // finds them (make_registry checks that they exist).
  for (const Given& d : r.list("plugin-dir"))
    s.plugin_dirs.push_back(
        d.text.empty() ? d.text : std::filesystem::absolute(d.text).lexically_normal().string());
  return s;
}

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
      throw UsageError(n.where + ": " + n.name + " = " + format_number(n.value) + " is outside [" +
                       format_number(params[*i].lower) + ", " + format_number(params[*i].upper) +
                       "]");
    values[*i] = n.value;
  }
  return values;
}

json config_json(const TuneSetup& s, const ParameterList& controller_params,
                 const GainLayout& layout, const ParameterList& option_params,
                 const std::vector<double>& option_values, std::size_t population,
                 std::size_t iterations, const std::vector<StartRow>& user_rows) {
  json set = json::object();
  for (const Setting& v : s.spec.settings) set[v.key] = v.value;
  json bounds = json::object();
  for (std::size_t j = 0; j < layout.free_indices().size(); ++j)
    bounds[controller_params[layout.free_indices()[j]].name] = {layout.natural_box().lower[j],
                                                                layout.natural_box().upper[j]};
  json fix = json::object();
  for (const FixSetting& f : s.fixed) fix[f.name] = f.value;
  json scale = json::object();
  for (const ScaleSetting& k : s.scales) scale[k.name] = to_string(k.scale);
  json opt = json::object();
  for (std::size_t i = 0; i < option_params.size(); ++i)
    opt[option_params[i].name] = option_values[i];
  json c{{"plant", s.spec.plant},
         {"controller", s.spec.controller},
         {"optimizer", s.optimizer_name},
         {"scenario", s.spec.scenarios},
         {"aggregate", s.spec.objective.aggregate == Aggregate::max ? "max" : "mean"},
         {"cost", s.cost_text},
         {"iterations", iterations},
         {"population", population},
         {"seed", s.seed},
         {"set", set},
         {"bounds", bounds},
         {"fix", fix},
         {"scale", scale},
         {"opt", opt}};
  json constraints = json::array();
  for (const Constraint& k : s.spec.objective.constraints) constraints.push_back(k.text);
  if (!constraints.empty()) c["constraint"] = constraints;
  // The starting candidates are part of the run: resolved to values (an --initial-from report
  // becomes its row), so a resume needs neither the report nor the same defaults.
  if (!s.warm_start) c["no-warm-start"] = true;
  json initial = json::array();
  for (const StartRow& row : user_rows) initial.push_back(row_text(row.values));
  if (!initial.empty()) c["initial"] = initial;
  if (s.max_evaluations) c["max-evaluations"] = *s.max_evaluations;
  if (s.target_cost) c["target-cost"] = *s.target_cost;
  if (s.time_limit > 0.0) c["time-limit"] = s.time_limit;
  if (!s.plugin_dirs.empty()) c["plugin-dir"] = s.plugin_dirs;
  return c;
}

json history_entry_json(const HistoryEntry& h) {
  return {{"iteration", h.iteration}, {"evaluations", h.evaluations},
          {"best_cost", h.best_cost}, {"iteration_best_cost", h.iteration_best},
          {"mean_cost", h.mean_cost}, {"fallen", h.fallen},
          {"wall_s", h.wall_s}};
}

// "1990 evaluations", and when whole batches stopped the run short of --max-evaluations, the
// budget too: "1990 evaluations of a budget of 2000 (the next batch would have exceeded it)".
std::string evaluations_text(const TuningResult& result,
                             const std::optional<std::uint64_t>& max_evaluations) {
  std::string text = std::to_string(result.evaluations) + " evaluations";
  if (max_evaluations && result.stop_reason == "evaluations" &&
      result.evaluations < *max_evaluations)
    text += " of a budget of " + std::to_string(*max_evaluations) +
            " (the next batch would have exceeded it)";
  return text;
}

// One line naming every scenario the best gains do not complete: where they fall, and when, or
// why they fail. Empty when they complete every scenario.
// The metric names of the cost and the constraints against the plant's watched state (parsed
// before the plant was known).
void check_metric_names(const TuneSetup& s, const std::string& watched) {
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

std::string best_gains_warning(const std::vector<ScenarioCase>& cases,
                               const std::vector<EpisodeResult>& best_episodes,
                               const PlantShape& shape) {
  std::string line;
  for (std::size_t j = 0; j < cases.size(); ++j) {
    const std::string& scenario = cases[j].scenario.name;
    const EpisodeResult& e = best_episodes[j];
    if (e.status == EpisodeStatus::completed) continue;
    line += line.empty() ? "with the best gains " : "; ";
    if (e.status == EpisodeStatus::fell) {
      std::ostringstream time;  // 6 digits, as the summary prints times
      time << e.end_time;
      const std::string what = shape.terminal ? shape.terminal->what : "ended";
      line += "the plant " + what + " in scenario '" + scenario + "' at t = " + time.str() + " s";
    } else
      line += "the episode failed in scenario '" + scenario + "': " + e.message;
  }
  return line;
}

}  // namespace

int run_tune(std::vector<std::string> args, const std::atomic<bool>* stop) {
  TuneHooks hooks;
  hooks.stop = stop;
  return run_tune(std::move(args), hooks);
}

int run_tune(std::vector<std::string> args, const TuneHooks& hooks) {
  CLI::App app{"Tune a controller's gains with an optimizer; write a JSON report.", "tuner"};
  app.footer(
      "Commands:\n"
      "  tuner [tune] [options]     tune (this help); the default command\n"
      "  tuner simulate [options]   one episode, a CSV time response (tuner simulate --help)\n"
      "  tuner plugins [--json]     the installed plugins and their parameters\n"
      "Examples:\n"
      "  tuner --optimizer mcs --controller mismc\n"
      "  tuner --optimizer mpso --controller ismc --scenario step --scenario disturbance \\\n"
      "        --scenario sine --aggregate max --max-evaluations 3000 --seed 7\n"
      "  tuner --controller state-feedback --bounds k_x=-100:0 --fix k_x_dot=-20 --threads 2\n"
      "Plugins are found in --plugin-dir folders, then $TUNER_PLUGIN_PATH (colon-separated),\n"
      "then the plugin folder of this installation.");
  Request request;
  add_tune_options(app, request);
  if (!parse_command_line(app, std::move(args))) return 0;
  request.take_command_line();
  std::optional<Checkpoint> checkpoint;
  if (const auto resume = request.scalar("resume")) {
    if (request.scalar("config"))
      throw UsageError(resume->where + ": cannot be combined with --config (the checkpoint " +
                       "holds the configuration)");
    checkpoint = read_checkpoint(resume->text);
    // The run's configuration, with its plugin folders (absolute: found from any working
    // folder) unless --plugin-dir names others; a time limit bounds one session, not the search,
    // so a resumed run has none unless given again.
    json config = checkpoint->identity.at("config");
    config.erase("time-limit");
    request.load_config(config, checkpoint->source);
    request.take_command_line();  // a changed setting is then refused by check_same_run
  } else if (const auto config = request.scalar("config")) {
    request.load_config(config->text);
    request.take_command_line();  // the command line wins over the file
  }
  const TuneSetup s = resolve(request);

  const PluginRegistry registry = make_registry(request);
  Problem problem = build_problem(registry, s.spec);
  const auto optimizer_factory = registry.optimizer(s.optimizer_name);
  check_metric_names(s, watched_state_name(problem.shape));
  const ParameterList& controller_params = problem.controller_parameters;
  check_declared_scales(controller_params, "controller '" + s.spec.controller + "'");
  GainLayout layout(with_scales(controller_params, s.scales, s.bounds), s.bounds, s.fixed,
                    "controller '" + s.spec.controller + "'");
  std::vector<Scenario> run_scenarios;
  for (const ScenarioCase& c : problem.evaluation.cases) run_scenarios.push_back(c.scenario);
  for (std::size_t i = 0; i < s.spec.objective.constraints.size(); ++i)
    check_constraint_targets(s.spec.objective.constraints[i], run_scenarios,
                             s.constraint_sources[i]);
  // Python's evaluate: the problem as checked, with the controller's full parameter vector.
  if (hooks.problem_only) {
    hooks.problem_only(problem, s.threads);
    return 0;
  }

  const ParameterList option_params = optimizer_factory->parameters();
  OptimizerSetup setup;
  setup.box = layout.box();
  setup.options = optimizer_options(option_params, s.options, s.optimizer_name);
  setup.seed = s.seed;
  setup.population = s.population ? *s.population : optimizer_factory->default_population();
  const std::vector<StartRow> user_rows =
      user_start_rows(s.initial, s.initial_from, layout, s.spec.controller);
  std::vector<StartRow> start_rows;
  std::vector<std::string> warnings;
  if (s.warm_start) {
    std::string skipped;
    if (auto defaults = default_start_row(layout, skipped))
      start_rows.push_back(std::move(*defaults));
    else
      warnings.push_back(skipped);
  }
  start_rows.insert(start_rows.end(), user_rows.begin(), user_rows.end());
  setup.initial = start_batch(start_rows, layout, setup.population);
  // After start_batch: the restricted factory holds a copy of the layout and its pinned rows.
  problem.evaluation.controller = restrict_to_free(problem.controller_factory, layout);
  const std::size_t init = optimizer_factory->initial_evaluations(setup.population);
  const std::size_t per_iteration = optimizer_factory->evaluations_per_iteration(setup.population);
  if (s.iterations) {
    if (s.max_evaluations && *s.max_evaluations < init)
      throw UsageError("--max-evaluations: " + std::to_string(*s.max_evaluations) +
                       " is below the first batch of " + s.optimizer_name + " with population " +
                       std::to_string(setup.population) + " (" + std::to_string(init) +
                       " evaluations)");
    setup.iterations = *s.iterations;
  } else if (s.max_evaluations) {
    // The budget alone sets T, so the schedules that depend on t/T run their whole course.
    if (*s.max_evaluations < init + per_iteration)
      throw UsageError("--max-evaluations: " + std::to_string(*s.max_evaluations) +
                       " is below one iteration of " + s.optimizer_name + " with population " +
                       std::to_string(setup.population) + " (" +
                       std::to_string(init + per_iteration) + " evaluations)");
    setup.iterations = (*s.max_evaluations - init) / per_iteration;
  } else {
    setup.iterations = optimizer_factory->default_iterations();
  }
  std::unique_ptr<Optimizer> optimizer = optimizer_factory->create(setup);
  BatchSpec space{s.optimizer_name, setup.box, {}};
  for (std::size_t i : layout.free_indices()) space.names.push_back(controller_params[i].name);
  const json config = config_json(s, controller_params, layout, option_params, setup.options,
                                  setup.population, setup.iterations, user_rows);

  std::optional<AtomicFile> report;  // opened now, so an unwritable one fails before any work
  if (!hooks.report || request.scalar("report")) report.emplace(s.report_path, "report");
  // Only now: a run refused above prints its one error line and no warnings.
  print_registry_warnings(registry);
  std::unique_ptr<Evaluator> evaluator = make_tbb_evaluator(s.threads);
  if (s.threads > evaluator->threads())
    std::cerr << "tuner: warning: --threads " << s.threads << " is more than the "
              << evaluator->threads() << " cores this run may use; it uses " << evaluator->threads()
              << "\n";
  TuningBudget budget;
  budget.max_evaluations = s.max_evaluations.value_or(0);
  budget.target_cost = s.target_cost;
  budget.time_limit_s = s.time_limit;
  const std::size_t planned = std::min<std::size_t>(
      init + setup.iterations * per_iteration, s.max_evaluations ? *s.max_evaluations : SIZE_MAX);
  json scenarios = json::array();
  for (const ScenarioCase& c : problem.evaluation.cases)
    scenarios.push_back(scenario_json(c.scenario, problem.shape));
  json plugins = json::array();
  for (const auto& p : registry.plugins())
    if ((p.info().kind == PluginKind::plant && p.info().name == s.spec.plant) ||
        (p.info().kind == PluginKind::controller && p.info().name == s.spec.controller) ||
        (p.info().kind == PluginKind::optimizer && p.info().name == s.optimizer_name))
      plugins.push_back(plugin_json(p.info()));
  // The run as a checkpoint records it; check_same_run compares what makes two runs the same.
  const json run = checkpoint_run(config, scenarios, plugins);

  TuningCallbacks callbacks;
  std::optional<CheckpointWriter> checkpoint_writer;
  if (checkpoint) {
    check_same_run(*checkpoint, run);
    replay(*optimizer, *checkpoint);
  }
  if (!s.checkpoint_path.empty())
    checkpoint_writer.emplace(s.checkpoint_path, run, checkpoint ? &*checkpoint : nullptr);
  callbacks.on_batch = [&](const Batch& b, std::span<const double> costs) {
    if (checkpoint_writer) checkpoint_writer->record(b, costs);
    if (hooks.on_batch) hooks.on_batch();
  };
  const TuningResult* resumed_state =
      checkpoint && !checkpoint->state.history.empty() ? &checkpoint->state : nullptr;
  ProgressLine progress(s.quiet, setup.iterations, planned, problem.evaluation.cases.size());
  callbacks.on_iteration = [&](const HistoryEntry& h, const TuningResult& state) {
    progress.update(h);
    if (checkpoint_writer) checkpoint_writer->write(state);
    if (hooks.on_iteration) hooks.on_iteration(history_entry_json(h));
  };
  const TuningResult result = tune(*optimizer, space, *evaluator, problem.evaluation, budget,
                                   callbacks, hooks.stop, resumed_state);
  progress.finish();

  // The best candidate again, per scenario, for its metrics and time responses.
  const std::vector<double> best = layout.expand(result.best_gains);
  json metrics = json::object(), trajectories = json::object();
  EvaluationProblem full = problem.evaluation;
  full.controller = problem.controller_factory;
  bool any_fell = false;
  const std::vector<Constraint>& constraints = full.objective.constraints;
  std::vector<EpisodeResult> best_episodes;
  for (const ScenarioCase& c : full.cases) {
    TrajectoryRecorder recorder(problem.shape,
                                decimation_stride(c.scenario.steps(), kReportTrajectoryPoints));
    const EpisodeResult e = evaluate_episode(full, best, c, &recorder);
    recorder.finish();
    any_fell = any_fell || e.status != EpisodeStatus::completed;
    metrics[c.scenario.name] = episode_json(e, problem.shape);
    if (!constraints.empty())
      metrics[c.scenario.name]["constraints"] = constraints_json(constraints, e, c.scenario);
    trajectories[c.scenario.name] = recorder.to_json();
    best_episodes.push_back(e);
  }
  // Feasible: upright everywhere and every constraint holds (the same test the cost bands use).
  std::vector<std::string> constraint_lines, broken;
  for (std::size_t j = 0; j < full.cases.size(); ++j)
    for (const json& k : metrics[full.cases[j].scenario.name].value("constraints", json::array())) {
      const std::string line =
          constraint_line(k, full.cases[j].scenario.name,
                          best_episodes[j].status == EpisodeStatus::completed, problem.shape);
      constraint_lines.push_back(line);
      if (!k["holds"].get<bool>()) broken.push_back(line);
    }
  const bool feasible = !any_fell && broken.empty();
  // Said on stderr too, after the summary: a run whose best gains fall is not a clean success.
  const std::string fall_warning = best_gains_warning(full.cases, best_episodes, problem.shape);
  if (!fall_warning.empty()) warnings.push_back(fall_warning);
  for (std::string& w : edge_warnings(layout, result.best_gains)) warnings.push_back(std::move(w));
  for (std::string& w : near_fall_warnings(run_scenarios, best_episodes, problem.shape))
    warnings.push_back(std::move(w));

  json history = json::array();
  for (const HistoryEntry& h : result.history) history.push_back(history_entry_json(h));
  const double wall = result.wall_s > 0.0 ? result.wall_s : 1e-9;
  json doc{
      {"schema_version", kReportSchemaVersion},
      {"tool_version", kToolVersion},
      {"command", "tune"},
      {"config", config},
      {"seed", s.seed},
      {"threads", evaluator->threads()},
      {"backend", evaluator->backend()},
      {"plugins", plugins},
      {"parameters", parameters_json(controller_params)},
      {"scenarios", scenarios},
      {"history", history},
      {"result",
       {{"best", {{"cost", result.best_cost}, {"gains", gains_json(controller_params, best)}}},
        {"feasible", feasible},
        {"metrics", metrics},
        {"trajectory", trajectories}}},
      {"warm_start", {{"defaults", s.warm_start}, {"rows", start_rows.size()}}},
      {"warnings", warnings},
      {"status", to_string(result.status)},
      {"stop_reason", result.stop_reason},
      {"evaluations", result.evaluations},
      {"max_evaluations", s.max_evaluations ? json(*s.max_evaluations) : json(nullptr)},
      {"failed_episodes", result.failed_episodes},
      {"failures", result.failures},
      {"timing",
       {{"wall_s", result.wall_s},
        {"cpu_s", result.cpu_s},
        {"episodes", result.episodes},
        {"steps", result.steps},
        {"episodes_per_s", static_cast<double>(result.episodes) / wall},
        {"steps_per_s", static_cast<double>(result.steps) / wall}}},
  };
  if (report) {
    write_json(report->stream(), doc);
    report->commit();
  }
  const int status = result.status == TuningStatus::interrupted ? 130 : 0;
  if (hooks.report) {
    *hooks.report = std::move(doc);
    return status;
  }

  std::cout << s.optimizer_name << " on " << s.spec.controller << ": " << to_string(result.status)
            << " (stop_reason: " << result.stop_reason << ") after "
            << result.history.size() - (result.history.empty() ? 0 : 1) << " iterations, "
            << evaluations_text(result, s.max_evaluations) << ", " << result.wall_s
            << " s\n  best cost " << format_number(result.best_cost) << "  gains";
  for (std::size_t i = 0; i < best.size(); ++i)
    std::cout << ' ' << controller_params[i].name << '=' << format_number(best[i]);
  std::cout << '\n';
  for (std::size_t j = 0; j < full.cases.size(); ++j) {
    const std::string& name = full.cases[j].scenario.name;
    const json& m = metrics[name];
    std::cout << "  " << name << ": " << m["status"].get<std::string>() << ", ISE "
              << m["ise"].get<double>() << ", "
              << watched_peak(best_episodes[j].metrics, problem.shape) << "\n";
  }
  if (!constraints.empty() && !feasible) {
    std::cout << "  infeasible: nothing found meets every constraint; the best candidate "
              << (broken.empty() ? "meets them but falls" : "breaks") << '\n';
    for (const std::string& b : broken) std::cout << "    " << b << '\n';
  } else if (!constraints.empty()) {
    std::cout << "  feasible: every constraint holds in every scenario\n";
    for (const std::string& b : constraint_lines) std::cout << "    " << b << '\n';
  }
  if (report) std::cout << "  report: " << report->target().string() << '\n';
  for (const std::string& w : warnings)
    if (w != fall_warning) std::cout << "  warning: " << w << '\n';
  std::cout.flush();
  if (result.status == TuningStatus::failed) {
    std::cerr << "tuner: every episode failed; the first: "
              << (result.failures.empty() ? "no message" : result.failures.front()) << '\n';
    return 3;
  }
  if (!fall_warning.empty()) std::cerr << "tuner: warning: " << fall_warning << '\n';
  return status;
}

}  // namespace tuner::app
