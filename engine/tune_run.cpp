// The tune run: from the request store to the report (engine.hpp: tune).
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>
#include <thread>

#include "atomic_file.hpp"
#include "checkpoint.hpp"
#include "engine.hpp"
#include "gain_layout.hpp"
#include "input_figures.hpp"
#include "input_file.hpp"
#include "margin_constraints.hpp"
#include "margins_report.hpp"
#include "mpi_run.hpp"
#include "plant_variations.hpp"
#include "registry_setup.hpp"
#include "report.hpp"
#include "report_file.hpp"
#include "run_warnings.hpp"
#include "tune_request.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"
#include "tuner/option_table.hpp"
#include "tuner/tuning.hpp"
#include "tuner/version.hpp"
#include "verification.hpp"
#include "warm_start.hpp"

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

// Scenario name -> every plant parameter as that scenario simulates it (the nominal plant's).
json plant_values_json(const Problem& problem) {
  json out = json::object();
  for (std::size_t j = 0; j < problem.evaluation.cases.size(); ++j)
    out[problem.evaluation.cases[j].scenario.name] =
        gains_json(problem.plant_factory->parameters(), problem.plant_values[j]);
  return out;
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

std::string best_gains_warning(const std::vector<ScenarioCase>& cases,
                               const std::vector<EpisodeResult>& best_episodes,
                               const PlantShape& shape) {
  std::string line;
  for (std::size_t j = 0; j < cases.size(); ++j) {
    const std::string& scenario = cases[j].scenario.name;
    const EpisodeResult& e = best_episodes[j];
    if (e.status == EpisodeStatus::completed) continue;
    line += line.empty() ? "with the best gains " : "; ";
    if (e.status == EpisodeStatus::fell || e.status == EpisodeStatus::non_finite) {
      std::ostringstream time;  // 6 digits, as the summary prints times
      time << e.end_time;
      line += end_phrase(e, shape) + " in scenario '" + scenario + "' at t = " + time.str() + " s";
    } else
      line += "the episode failed in scenario '" + scenario + "': " + e.message;
  }
  return line;
}

// "phi=1, k=2": gains with their names, for messages.
std::string gains_text(const ParameterList& params, std::span<const double> values) {
  std::string text;
  for (std::size_t i = 0; i < params.size(); ++i)
    text += (i ? ", " : "") + params[i].name + "=" + format_number(values[i]);
  return text;
}

// The command that goes on with a kept checkpoint, its path quoted for a POSIX shell when it
// holds anything but plain characters.
std::string resume_command(const std::string& checkpoint_path) {
  const bool plain =
      !checkpoint_path.empty() &&
      checkpoint_path.find_first_not_of(
          "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._/-+=:,@") ==
          std::string::npos;
  if (plain) return "tuner --resume " + checkpoint_path;
  std::string quoted = "'";
  for (char c : checkpoint_path) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return "tuner --resume " + quoted + "'";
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
bool writes_report_file(const RequestValues& request, const TuneHooks& hooks) {
  const auto report = request.scalar("report");
  if (report && report->text == kNoReport) return false;
  return !hooks.report || report;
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

// ---- The steps of a run: parse -> problem -> plan -> tune -> best -> report ----

// Step parse: the values given (the command line, Python's keywords), over a config file, a
// report's configuration or a checkpoint's. Returns the checkpoint a --resume names.
struct LoadedRequest {
  RequestValues request{tune_options()};
  std::optional<Checkpoint> checkpoint;
};

LoadedRequest load_configuration(const RequestValues& given, const TuneHooks& hooks) {
  LoadedRequest loaded;
  RequestValues& request = loaded.request;
  request.overlay(given);
  refuse_report_over_config(request, writes_report_file(request, hooks));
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
        request, writes_report_file(request, hooks));  // a config file may name the report
  }
  return loaded;
}

// Step problem: the plugins, the episodes, the gains searched and the constraints, checked.
struct TuneProblem {
  Problem problem;  // as searched: with --vary, every scenario on every set
  // The plant without --vary (the same as `problem` without it): the report's scenarios, plant
  // values, metrics and time responses are its, so `tuner simulate --from-report` repeats them.
  Problem nominal;
  std::vector<std::vector<Setting>> variations;  // the sets (plant_variations.hpp)
  std::shared_ptr<const OptimizerFactory> optimizer_factory;
  ParameterList controller_params;
  GainLayout layout;
  std::vector<Scenario> scenarios;
};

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
// evaluation counts and the configuration the report and a checkpoint record.
struct TunePlan {
  OptimizerSetup setup;
  ParameterList option_params;
  std::vector<StartRow> start_rows;  // the defaults (unless skipped) and the user's
  bool defaults_start = false;       // the defaults are the first of them
  std::vector<std::string> warnings;
  std::size_t planned_evaluations = 0;
  json config;
  // The problem the search evaluates, with the start rows pinned: what the evaluator is prepared
  // with and the checkpoint records.
  ProblemDescription description;
};

TunePlan plan_run(TuneProblem& p, const TuneRequest& s) {
  TunePlan plan;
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
  plan.config = config_json(s, p.controller_params, p.layout, plan.option_params, setup.options,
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

// Integration steps of one candidate that stays up in every scenario.
std::size_t full_candidate_steps(const std::vector<ScenarioCase>& cases) {
  std::size_t steps = 0;
  for (const ScenarioCase& c : cases) steps += c.scenario.steps();
  return steps;
}

// Step tune: the search, with the progress line, the checkpoint and the caller's hooks.
struct SearchRun {
  TuningResult result;
  int threads = 0;
  std::string backend;
  json evaluator;      // the report's "evaluator"
  bool lanes = false;  // the search ran lane groups
  StartOutcome start;  // the start rows the first batch left out (none checked on a resume)
  std::vector<std::string> loss_warnings;  // MPI workers lost and gone on without
};

// The evaluator of the run, prepared with its problem: oneTBB here, or MPI over the job's ranks
// (which sends the description to the workers).
std::unique_ptr<Evaluator> make_evaluator(const PluginRegistry& registry, const TuneRequest& s,
                                          std::ostream* err, const TunePlan& plan,
                                          const std::vector<ScenarioCase>& cases, MpiRun* mpi) {
  std::unique_ptr<Evaluator> evaluator;
  if (mpi) {
    MpiOptions options = s.mpi;
    if (options.worker_timeout_s <= 0.0)
      options.worker_timeout_s =
          default_worker_timeout(full_candidate_steps(cases) * plan.setup.population);
    evaluator = mpi->make_evaluator(s.threads, options);
  } else {
    evaluator = make_tbb_evaluator(s.threads);
  }
  evaluator = constrain_margins(std::move(evaluator), s.margin_constraints);
  if (s.threads > evaluator->threads() && err)
    *err << "tuner: warning: --threads " << s.threads << " is more than the "
         << evaluator->threads() << " cores this run may use; it uses " << evaluator->threads()
         << "\n";
  evaluator->prepare(registry, plan.description);
  return evaluator;
}

// Test hook TUNER_TEST_HOLD_FILE=F: after each iteration (its checkpoint written), the run waits
// while the file F exists, so a test signals a run that is certainly live, however fast the
// machine (docs/reliability.md). Never set it outside a test.
void hold_while_test_file_exists() {
  const char* path = std::getenv("TUNER_TEST_HOLD_FILE");
  std::error_code ignored;
  while (path != nullptr && std::filesystem::exists(path, ignored))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

SearchRun run_search(TuneProblem& p, const TunePlan& plan, Optimizer& optimizer,
                     Evaluator& evaluator, const TuneRequest& s, const json& run,
                     const std::optional<Checkpoint>& checkpoint, const TuneHooks& hooks,
                     MpiRun* mpi) {
  BatchSpec space{s.optimizer_name, plan.setup.box, {}};
  for (std::size_t i : p.layout.free_indices()) space.names.push_back(p.controller_params[i].name);
  TuningBudget budget;
  budget.max_evaluations = s.max_evaluations.value_or(0);
  budget.target_cost = s.target_cost;
  budget.time_limit_s = s.time_limit;

  std::optional<CheckpointWriter> checkpoint_writer;
  if (checkpoint) {
    check_same_run(*checkpoint, run);
    replay(optimizer, *checkpoint);
  }
  if (!s.checkpoint_path.empty())
    checkpoint_writer.emplace(s.checkpoint_path, run, checkpoint ? &*checkpoint : nullptr);
  SearchRun out;
  // A resumed run's first batch was checked when it was first run.
  bool first_batch = !checkpoint && !plan.start_rows.empty();
  TuningCallbacks callbacks;
  callbacks.on_batch = [&](const Batch& b, std::span<const double> costs) {
    if (first_batch) {
      first_batch = false;
      out.start = check_first_batch(plan.start_rows, plan.setup.initial, b);
      const std::string warning = out.start.warning(s.optimizer_name, plan.start_rows.size());
      if (!warning.empty() && hooks.err) *hooks.err << "tuner: warning: " << warning << std::endl;
    }
    if (checkpoint_writer) checkpoint_writer->record(b, costs);
    if (hooks.on_batch) hooks.on_batch();
  };
  const TuningResult* resumed_state =
      checkpoint && !checkpoint->state.history.empty() ? &checkpoint->state : nullptr;
  const std::unique_ptr<TuneProgress> progress =
      hooks.progress ? hooks.progress({s.quiet, plan.setup.iterations, plan.planned_evaluations,
                                       p.problem.evaluation.cases.size(),
                                       full_candidate_steps(p.problem.evaluation.cases)})
                     : nullptr;
  callbacks.on_iteration = [&](const HistoryEntry& h, const TuningResult& state) {
    if (progress) progress->update(h, state.steps);
    if (checkpoint_writer) checkpoint_writer->write(state);
    if (hooks.on_iteration) hooks.on_iteration(history_entry_json(h));
    hold_while_test_file_exists();
  };
  out.result =
      tuner::tune(optimizer, space, evaluator, budget, callbacks, hooks.stop, resumed_state);
  if (progress) progress->finish();
  out.threads = evaluator.threads();
  out.backend = evaluator.backend();
  out.evaluator = mpi ? mpi->report_json()
                      : json{{"backend", "tbb"}, {"ranks", 1}, {"threads_per_rank", {out.threads}}};
  if (mpi) out.loss_warnings = mpi->loss_warnings();
  out.lanes = evaluator.problem().lanes && lanes_available(evaluator.problem());
  return out;
}

// Step best: the best candidate again, per scenario, for its metrics, constraints and time
// responses, and the warnings about it.
struct BestRun {
  std::vector<double> gains;  // every controller parameter
  json metrics = json::object();
  json trajectories = json::object();
  std::vector<std::string> constraint_lines, broken;
  bool feasible = false;
  std::vector<std::string> peaks;       // per scenario: the watched state's peak, for the summary
  std::vector<EpisodeResult> episodes;  // per scenario
  Verification verification;            // the nominal plant's
  ResultStability stability;
  json variations = json::array();  // the report's `variations` (empty without --vary)
  bool verified = false;            // the verification holds on the nominal plant and on every set
  std::string fall_warning;  // also said on stderr: a run whose best gains fall is no clean success
};

// One plant set of --vary: every scenario again with the best gains on it.
struct SetRun {
  json metrics = json::object();  // per scenario, as result.metrics
  bool feasible = true;           // every scenario completes and keeps every constraint
  std::string fall_warning;
  Verification verification;
};

// "M=3.2, R=2.1": a set's values, for warnings.
std::string set_text(const std::vector<Setting>& set) {
  std::string text;
  for (const Setting& v : set)
    text += (text.empty() ? "" : ", ") + v.key + "=" + short_number(v.value);
  return text;
}

// Set k's cases of the searched problem (scenario-major: ProblemSpec::variations).
SetRun simulate_set(const EvaluationProblem& searched, const TuneProblem& p, std::size_t k,
                    std::span<const double> free_gains, const VerifyOptions& verify) {
  SetRun run;
  EvaluationProblem set_problem = searched;
  set_problem.cases.clear();
  for (std::size_t j = k; j < searched.cases.size(); j += p.variations.size())
    set_problem.cases.push_back(searched.cases[j]);
  const std::vector<Constraint>& constraints = searched.objective.constraints;
  std::vector<EpisodeResult> episodes;
  for (const ScenarioCase& c : set_problem.cases) {
    const EpisodeResult e = evaluate_episode(set_problem, free_gains, c);
    json m = episode_json(e, p.problem.shape);
    if (!constraints.empty()) {
      m["constraints"] = constraints_json(constraints, e, c.scenario);
      for (const json& held : m["constraints"])
        run.feasible = run.feasible && held["holds"].get<bool>();
    }
    run.feasible = run.feasible && e.status == EpisodeStatus::completed;
    run.metrics[c.scenario.name] = std::move(m);
    episodes.push_back(e);
  }
  run.fall_warning = best_gains_warning(set_problem.cases, episodes, p.problem.shape);
  run.verification = verify_result(set_problem, free_gains, p.problem.shape, verify);
  return run;
}

// `searched` is the problem the search evaluated: the best candidate runs through the same
// free-gains expansion as in the search, on the nominal plant and on every --vary set.
// The best candidate's episodes, verification, margins and --vary sets are independent: they run
// as jobs on the evaluator's threads (Evaluator::run_jobs), each writing its own slot, and are
// put together below in a fixed order, so the report is the same at any thread count.
BestRun simulate_best(const TuneProblem& p, Evaluator& evaluator, const TuneRequest& s,
                      const TuningResult& result, std::vector<std::string>& warnings) {
  const EvaluationProblem& searched = evaluator.problem();
  BestRun best;
  best.gains = p.layout.expand(result.best_gains);
  const std::vector<Constraint>& constraints = searched.objective.constraints;
  const std::vector<ScenarioCase>& nominal = p.nominal.evaluation.cases;
  EvaluationProblem nominal_problem = searched;
  nominal_problem.cases = nominal;
  std::vector<EpisodeResult> episodes(nominal.size());
  std::vector<json> trajectories(nominal.size());
  std::vector<SetRun> set_runs(p.variations.size());
  best.verification = start_verification(nominal_problem, s.verify);
  std::vector<std::function<void()>> jobs;
  for (std::size_t j = 0; j < nominal.size(); ++j)
    jobs.emplace_back([&, j] {
      const ScenarioCase& c = nominal[j];
      TrajectoryRecorder recorder(p.problem.shape,
                                  s.trajectory_points == 0
                                      ? 1
                                      : decimation_stride(c.scenario.steps(), s.trajectory_points));
      episodes[j] = evaluate_episode(searched, result.best_gains, c, &recorder);
      recorder.finish();
      trajectories[j] = recorder.to_json();
    });
  for (std::size_t j = 0; j < best.verification.scenarios.size(); ++j)
    jobs.emplace_back([&, j] {
      verify_scenario(best.verification, nominal_problem, result.best_gains, j, p.problem.shape);
    });
  jobs.emplace_back([&] { best.stability = result_stability(searched, result.best_gains); });
  for (std::size_t k = 0; k < p.variations.size(); ++k)
    jobs.emplace_back(
        [&, k] { set_runs[k] = simulate_set(searched, p, k, result.best_gains, s.verify); });
  evaluator.run_jobs(jobs);

  bool any_fell = false;
  for (std::size_t j = 0; j < nominal.size(); ++j) {
    const ScenarioCase& c = nominal[j];
    const EpisodeResult& e = episodes[j];
    any_fell = any_fell || e.status != EpisodeStatus::completed;
    best.metrics[c.scenario.name] = episode_json(e, p.problem.shape);
    best.peaks.push_back(watched_peak(e.metrics, p.problem.shape));
    if (!constraints.empty())
      best.metrics[c.scenario.name]["constraints"] = constraints_json(constraints, e, c.scenario);
    best.trajectories[c.scenario.name] = std::move(trajectories[j]);
  }
  // Feasible: upright everywhere and every constraint holds (the same test the cost bands use).
  for (std::size_t j = 0; j < nominal.size(); ++j)
    for (const json& k :
         best.metrics[nominal[j].scenario.name].value("constraints", json::array())) {
      const std::string line =
          constraint_line(k, nominal[j].scenario.name, episodes[j], p.problem.shape);
      best.constraint_lines.push_back(line);
      if (!k["holds"].get<bool>()) best.broken.push_back(line);
    }
  best.fall_warning = best_gains_warning(nominal, episodes, p.problem.shape);
  if (!best.fall_warning.empty()) warnings.push_back(best.fall_warning);
  for (const Constraint& k : s.margin_constraints) {
    const ConstraintCheck check = check_margin_constraint(k, best.stability.margins);
    const std::string line = margin_constraint_line(k, check);
    best.constraint_lines.push_back(line);
    if (!check.holds) best.broken.push_back(line);
  }
  // Feasible on the nominal plant (the sets are judged below): upright, every constraint kept.
  best.feasible = !any_fell && best.broken.empty();
  for (std::string& w : verification_warnings(best.verification)) warnings.push_back(std::move(w));
  best.verified = best.verification.holds();
  std::vector<json> set_results;
  for (std::size_t k = 0; k < p.variations.size(); ++k) {
    const SetRun& run = set_runs[k];
    best.feasible = best.feasible && run.feasible;
    best.verified = best.verified && run.verification.holds();
    const std::string prefix =
        "plant set " + std::to_string(k) + " (" + set_text(p.variations[k]) + "): ";
    if (!run.fall_warning.empty()) warnings.push_back(prefix + run.fall_warning);
    for (std::string& w : verification_warnings(run.verification)) warnings.push_back(prefix + w);
    set_results.push_back({{"metrics", run.metrics},
                           {"feasible", run.feasible},
                           {"verification", verification_json(run.verification, p.problem.shape)}});
  }
  if (!p.variations.empty()) best.variations = variations_json(p.variations, set_results);
  for (std::string& w : edge_warnings(p.layout, result.best_gains))
    warnings.push_back(std::move(w));
  for (std::string& w : near_fall_warnings(p.scenarios, episodes, p.problem.shape))
    warnings.push_back(std::move(w));
  best.episodes = std::move(episodes);
  return best;
}

// The nominal plant's verification; with --vary, `holds` only when every set's holds too.
json report_verification_json(const BestRun& best, const PlantShape& shape) {
  json v = verification_json(best.verification, shape);
  if (!best.variations.empty()) {
    v["nominal_holds"] = v["holds"];
    v["holds"] = best.verified;
  }
  return v;
}

// The wall time of the run's steps around the search (the report's timing; docs/benchmarks.md
// puts them together with the search's own).
struct RunPhases {
  double setup_s = 0.0;  // from the command line to the first batch's ask
  double best_s = 0.0;   // the re-simulation of the best candidate
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Step report: the JSON document of the run.
// The report's warm_start: whether the controller's defaults started the search (asked for and
// in the first batch), the start rows handed to the optimizer, how many its first batch held and
// which it left out.
json warm_start_json(const TuneRequest& s, const TunePlan& plan, const StartOutcome& start) {
  const bool defaults_left_out = plan.defaults_start && !start.missing.empty() &&
                                 start.missing.front() == plan.start_rows.front().where;
  return {{"defaults", s.warm_start && !defaults_left_out},
          {"rows", plan.start_rows.size()},
          {"in_first_batch", plan.start_rows.size() - start.missing.size()},
          {"left_out", start.missing}};
}

json report_json(const TuneRequest& s, const TuneProblem& p, const TunePlan& plan,
                 const SearchRun& search, const BestRun& best, const json& scenarios,
                 const json& plugins, const RunPhases& phases) {
  const TuningResult& result = search.result;
  json history = json::array();
  for (const HistoryEntry& h : result.history) history.push_back(history_entry_json(h));
  const double wall = result.wall_s > 0.0 ? result.wall_s : 1e-9;
  return {
      {"schema_version", kReportSchemaVersion},
      {"tool_version", kToolVersion},
      {"command", "tune"},
      {"config", plan.config},
      {"seed", s.seed},
      {"threads", search.threads},
      {"backend", search.backend},
      {"evaluator", search.evaluator},
      {"lanes", {{"used", search.lanes}, {"width", search.lanes ? lane_group_size() : 1}}},
      {"plugins", plugins},
      {"shape", shape_json(p.problem.shape)},
      {"parameters", parameters_json(p.controller_params)},
      {"scenarios", scenarios},
      {"plant_values", plant_values_json(p.nominal)},
      {"model_values", gains_json(p.problem.plant_factory->parameters(), p.problem.model_values)},
      {"history", history},
      {"result",
       {{"best",
         {{"cost", result.best_cost}, {"gains", gains_json(p.controller_params, best.gains)}}},
        {"feasible", best.feasible},
        {"metrics", best.metrics},
        {"trajectory", best.trajectories}}},
      {"verification", report_verification_json(best, p.problem.shape)},
      {"stability", stability_json(best.stability, s.margin_constraints)},
      {"variations", best.variations},
      {"warm_start", warm_start_json(s, plan, search.start)},
      {"warnings", plan.warnings},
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
        {"steps_per_s", static_cast<double>(result.steps) / wall},
        {"lane_steps", result.lane_steps},
        {"lane_efficiency", result.lane_steps == 0 ? json(nullptr)
                                                   : json(static_cast<double>(result.steps) /
                                                          static_cast<double>(result.lane_steps))},
        {"setup_s", phases.setup_s},
        {"evaluation_s", result.evaluation_s},
        {"best_s", phases.best_s}}},
  };
}

// The summary on stdout (none with --quiet, whose warnings go to stderr) and the closing lines
// on stderr; returns the exit status.
int print_summary(const TuneRequest& s, const TuneProblem& p, const TunePlan& plan,
                  const TuningResult& result, const BestRun& best,
                  const std::optional<std::filesystem::path>& report, const TuneHooks& hooks) {
  // --quiet, or no stream given: written nowhere.
  std::ostream out(s.quiet || !hooks.out ? nullptr : hooks.out->rdbuf());
  std::ostream err(hooks.err ? hooks.err->rdbuf() : nullptr);
  out << s.optimizer_name << " on " << s.spec.controller << ": " << to_string(result.status)
      << " (stop_reason: " << result.stop_reason << ") after "
      << result.history.size() - (result.history.empty() ? 0 : 1) << " iterations, "
      << evaluations_text(result, s.max_evaluations) << ", " << result.wall_s << " s\n  best cost "
      << format_number(result.best_cost) << "  gains";
  for (std::size_t i = 0; i < best.gains.size(); ++i)
    out << ' ' << p.controller_params[i].name << '=' << format_number(best.gains[i]);
  out << '\n';
  for (std::size_t j = 0; j < p.nominal.evaluation.cases.size(); ++j) {
    const std::string& name = p.nominal.evaluation.cases[j].scenario.name;
    const json& m = best.metrics[name];
    out << "  " << name << ": " << m["status"].get<std::string>() << ", ISE "
        << m["ise"].get<double>() << ", " << best.peaks[j] << ", "
        << input_figures(best.episodes[j].metrics, p.problem.shape) << "\n";
  }
  const std::string unlimited =
      no_input_limit_line(p.nominal.evaluation.cases, best.episodes, p.problem.shape);
  if (!unlimited.empty()) out << "  " << unlimited << '\n';
  const bool constrained =
      !p.problem.evaluation.objective.constraints.empty() || !s.margin_constraints.empty();
  if (constrained && !best.feasible) {
    out << "  infeasible: nothing found meets every constraint; the best candidate "
        << (!best.broken.empty()      ? "breaks"
            : best.variations.empty() ? "meets them but falls"
                                      : "meets them on the nominal plant, not on every "
                                        "plant set (variations in the report)")
        << '\n';
    for (const std::string& b : best.broken) out << "    " << b << '\n';
  } else if (constrained) {
    out << "  feasible: every constraint holds in every scenario\n";
    for (const std::string& b : best.constraint_lines) out << "    " << b << '\n';
  }
  out << "  " << verification_line(best.verification) << '\n';
  if (!best.variations.empty()) out << "  " << variations_line(best.variations) << '\n';
  out << "  " << stability_line(best.stability) << '\n';
  if (report) out << "  report: " << report->string() << '\n';
  // Under --quiet the warnings go to stderr, except after a run in which every episode failed:
  // its one stderr line is the failure (the warnings are in the report).
  const bool warn = !s.quiet || result.status != TuningStatus::failed;
  for (const std::string& w : plan.warnings)
    if (w != best.fall_warning && warn)
      (s.quiet ? err << "tuner: warning: " : out << "  warning: ") << w << '\n';
  out.flush();
  if (result.status == TuningStatus::failed) {
    err << "tuner: every episode failed; the first: "
        << (result.failures.empty() ? "no message" : result.failures.front()) << '\n';
    return 3;
  }
  if (!best.fall_warning.empty()) err << "tuner: warning: " << best.fall_warning << '\n';
  if (result.status == TuningStatus::interrupted) {
    if (!s.checkpoint_path.empty())
      err << "tuner: interrupted; the checkpoint is kept, go on with: "
          << resume_command(s.checkpoint_path) << '\n';
    return 130;
  }
  if (s.verify.required && !best.verified) {
    err << "tuner: --require-verified: "
        << (best.verification.skipped ? "the verification was skipped (--verify-horizon 0)"
                                      : "the best gains do not pass their verification")
        << (report ? " (report written: " + report->string() + ")" : "") << '\n';
    return 3;
  }
  return 0;
}

}  // namespace

int tune(const RequestValues& given, const TuneHooks& hooks) {
  const auto run_start = std::chrono::steady_clock::now();
  RunPhases phases;
  const LoadedRequest loaded = load_configuration(given, hooks);
  const RequestValues& request = loaded.request;
  const std::optional<Checkpoint>& checkpoint = loaded.checkpoint;
  if (hooks.every_problem)
    if (const std::vector<std::string> problems = validate(request); problems.size() > 1) {
      std::string lines = problems.front();
      for (std::size_t i = 1; i < problems.size(); ++i) lines += "\n" + problems[i];
      throw UsageError(lines);
    }
  const TuneRequest s = resolve_tune_request(request);
  check_evaluator_started(s.evaluator, s.evaluator_where, hooks.mpi);

  const PluginRegistry registry = make_registry(request);
  TuneProblem p = checkpoint && checkpoint->identity.contains("problem")
                      ? resumed_tune_problem(registry, s, *checkpoint)
                      : build_tune_problem(registry, s);
  // Python's evaluate: the problem as checked, with the controller's full parameter vector, on
  // the lane path where the run's would be (--lanes).
  if (hooks.problem_only) {
    p.problem.evaluation.lanes = s.lanes;
    hooks.problem_only(p.problem, s.threads);
    return 0;
  }
  check_verify_horizon(s.verify, p.scenarios);
  TunePlan plan = plan_run(p, s);
  std::unique_ptr<Optimizer> optimizer = p.optimizer_factory->create(plan.setup);
  preflight_fixed_gains(p, s, plan.defaults_start);
  json scenarios = json::array();
  for (const Scenario& scenario : p.scenarios)
    scenarios.push_back(scenario_json(scenario, p.problem.shape));
  const json plugins = run_plugins_json(registry, s);
  // The run as a checkpoint records it; check_same_run compares what makes two runs the same.
  const json run = checkpoint_run(plan.config, to_json(plan.description),
                                  optimizer_identity_json(registry, s.optimizer_name));
  if (hooks.plan_only) {
    hooks.plan_only({run, report_run(plan.config, scenarios, plugins)});
    return 0;
  }

  // Checked now, so an unwritable report fails before any work; its temporary file is made only
  // when it is written, so a run killed before leaves none.
  std::optional<std::filesystem::path> report;
  if (writes_report_file(request, hooks)) {
    AtomicFile::check_writable(s.report_path, "report");
    report = s.report_path;
  }
  // Only now: a run refused above prints its one error line and no warnings.
  print_registry_warnings(registry, hooks.err);

  const std::unique_ptr<Evaluator> evaluator =
      make_evaluator(registry, s, hooks.err, plan, p.problem.evaluation.cases, hooks.mpi);
  phases.setup_s = seconds_since(run_start);
  const SearchRun search =
      run_search(p, plan, *optimizer, *evaluator, s, run, checkpoint, hooks, hooks.mpi);
  const std::string start_warning = search.start.warning(s.optimizer_name, plan.start_rows.size());
  if (!start_warning.empty()) plan.warnings.push_back(start_warning);
  for (const std::string& w : search.loss_warnings) plan.warnings.push_back(w);
  const auto best_start = std::chrono::steady_clock::now();
  const BestRun best = simulate_best(p, *evaluator, s, search.result, plan.warnings);
  phases.best_s = seconds_since(best_start);
  json doc = report_json(s, p, plan, search, best, scenarios, plugins, phases);
  if (report) {
    AtomicFile file(*report, "report");
    write_json(file.stream(), doc);
    file.commit();
  }
  if (hooks.report) {
    *hooks.report = std::move(doc);
    return search.result.status == TuningStatus::interrupted ? 130 : 0;
  }
  return print_summary(s, p, plan, search.result, best, report, hooks);
}

}  // namespace tuner::app
