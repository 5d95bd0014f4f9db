// One simulated episode from the typed request (simulate_request.hpp): a CSV time response and a
// JSON summary.
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "atomic_file.hpp"
#include "engine.hpp"
#include "input_figures.hpp"
#include "margins_report.hpp"
#include "registry_setup.hpp"
#include "report.hpp"
#include "report_run.hpp"
#include "simulate_request.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"
#include "tuner/metric_table.hpp"
#include "tuner/version.hpp"
#include "verification.hpp"

namespace tuner::app {

namespace {

// The problem: the report's (its scenario `report_index`) or the request's, with the request's
// settings last, over the report's.
ProblemSpec simulate_spec(const SimulateRequest& request, const std::optional<ReportRun>& from,
                          std::size_t report_index) {
  ProblemSpec spec;
  if (from) {
    spec.plant = from->plant;
    spec.controller = from->controller;
    spec.scenarios = {from->scenario_sources[report_index]};
    spec.settings = from->settings;
  } else {
    spec.plant = request.plant;
    spec.controller = request.controller;
    spec.scenarios = {request.scenario};
  }
  spec.settings.insert(spec.settings.end(), request.settings.begin(), request.settings.end());
  return spec;
}

// The report's best gains, --gains, or the controller's defaults, checked against `params`.
std::vector<double> simulate_gains(const SimulateRequest& request,
                                   const std::optional<ReportRun>& from,
                                   const ParameterList& params, const std::string& controller) {
  if (from) {
    const std::vector<double> gains = report_gains(*from, params);
    check_values(params, gains, from->what + ": result.best.gains");
    return gains;
  }
  if (!request.gains) return default_values(params);
  check_values(params, *request.gains, request.gains_where + " (" + controller + ")");
  return *request.gains;
}

}  // namespace

int simulate(const RequestValues& given, SimulateCapture* capture, std::ostream* out_stream,
             std::ostream* err_stream) {
  return simulate(resolve_simulate_request(given), capture, out_stream, err_stream);
}

int simulate(const SimulateRequest& request, SimulateCapture* capture, std::ostream* out_stream,
             std::ostream* err_stream) {
  std::ostream out(out_stream ? out_stream->rdbuf() : nullptr);
  std::ostream err(err_stream ? err_stream->rdbuf() : nullptr);
  std::optional<ReportRun> from;
  if (request.from_report) from = read_report_run(*request.from_report);
  const PluginRegistry registry = make_registry(request.plugin_dirs, request.plant_card,
                                                from ? from->plugin_dirs : std::vector<Given>{});
  if (from) check_report_plugins(*from, registry);
  std::optional<Given> scenario;
  if (!request.scenario_where.empty()) scenario = Given{request.scenario, request.scenario_where};
  const std::size_t report_index = from ? report_scenario_index(*from, scenario) : 0;
  const ProblemSpec spec = simulate_spec(request, from, report_index);
  const Problem problem = build_problem(registry, spec);
  // Settings given over the report's make another episode: nothing to compare it with.
  if (from && request.settings.empty()) check_same_scenario(*from, report_index, problem);
  const ParameterList& params = problem.controller_parameters;
  const std::vector<double> gains = simulate_gains(request, from, params, spec.controller);
  const ScenarioCase& scenario_case = problem.evaluation.cases.front();
  const std::vector<Constraint> constraints =
      from ? report_constraints(*from) : std::vector<Constraint>{};

  // Open both outputs before running, so a bad path fails before any work and leaves nothing.
  std::optional<AtomicFile> csv, summary;
  if (!capture) {
    csv.emplace(request.trajectory_path, "trajectory");
    summary.emplace(request.summary_path, "summary");
  }
  // Only once the input is known good: a refused run prints its one error line and nothing else.
  print_registry_warnings(registry, err_stream);

  TrajectoryRecorder recorder(problem.shape);
  const EpisodeResult result =
      evaluate_episode(problem.evaluation, gains, scenario_case, &recorder);
  recorder.finish();

  nlohmann::json doc{
      {"schema_version", kReportSchemaVersion},
      {"tool_version", kToolVersion},
      {"command", "simulate"},
      {"plant", spec.plant},
      {"controller", spec.controller},
      {"gains", gains_json(params, gains)},
      {"shape", shape_json(problem.shape)},
      {"scenario", scenario_json(scenario_case.scenario, problem.shape)},
      {"plant_values",
       gains_json(problem.plant_factory->parameters(), problem.plant_values.front())},
      {"model_values", gains_json(problem.plant_factory->parameters(), problem.model_values)},
      {"episode", episode_json(result, problem.shape)},
  };
  // The CSV relative to the summary's folder, so that tools/plot finds it from anywhere.
  if (csv)
    doc["trajectory_csv"] =
        std::filesystem::absolute(csv->target())
            .lexically_relative(std::filesystem::absolute(summary->target()).parent_path())
            .string();
  if (from) {
    doc["from_report"] = {{"report", *request.from_report},
                          {"scenario", from->scenario_names[report_index]}};
    if (!constraints.empty())
      doc["episode"]["constraints"] = constraints_json(constraints, result, scenario_case.scenario);
  }
  // The verdict a tune's verification gives a scenario: a 30-s simulation of a 10-s run's report
  // says what its verification over 3 episodes said.
  const Verdict verdict = judge_episode(result, scenario_case.scenario, constraints, problem.shape);
  doc["verdict"] = verdict_json(verdict, scenario_case.scenario, problem.shape);
  const ResultStability stability = result_stability(problem.evaluation, gains);
  doc["stability"] = stability_json(stability);
  const std::string failure = "the episode failed: " + result.message;
  if (capture) {
    capture->summary = std::move(doc);
    capture->trajectory = recorder.columns();
    if (result.status == EpisodeStatus::failed) throw RunError(failure);
    return 0;
  }
  recorder.write_csv(csv->stream());
  write_json(summary->stream(), doc);
  csv->commit();
  summary->commit();

  const EpisodeMetrics& m = result.metrics;
  out << std::setprecision(6) << spec.controller << " on " << scenario_case.scenario.name << ": "
      << to_string(result.status)
      << (result.status == EpisodeStatus::fell && end_verb(result, problem.shape) != "fell"
              ? " (" + end_verb(result, problem.shape) + ")"
              : std::string())
      << " at t = " << result.end_time << " s"
      << (result.message.empty() ? "" : " (" + result.message + ")") << "\n"
      << "  ISE " << m.ise << with_unit(metric_unit(*find_metric("ise"), problem.shape)) << ", IAE "
      << m.iae << with_unit(metric_unit(*find_metric("iae"), problem.shape)) << ", "
      << watched_peak(m, problem.shape) << ", " << input_figures(m, problem.shape);
  if (m.settling_time) out << ", settling " << *m.settling_time << " s";
  for (const nlohmann::json& k : doc["episode"].value("constraints", nlohmann::json::array()))
    out << "\n  " << constraint_line(k, scenario_case.scenario.name, result, problem.shape);
  out << "\n  verdict: "
      << (verdict.holds ? "holds (completed, settled, every constraint kept)"
                        : "does NOT hold: " + verdict.failure);
  out << "\n  " << stability_line(stability);
  const std::string unlimited =
      no_input_limit_line(problem.evaluation.cases, {result}, problem.shape);
  if (!unlimited.empty()) out << "\n  " << unlimited;
  out << "\n  wrote " << csv->target().string() << " and " << summary->target().string() << '\n';
  if (result.status != EpisodeStatus::failed) return 0;
  // The files hold the episode up to the fault; stderr says why it stopped.
  err << "tuner: " << failure << '\n';
  return 3;
}

}  // namespace tuner::app
