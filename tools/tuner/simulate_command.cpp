// tuner simulate: one episode, a CSV time response and a JSON summary.
#include <iomanip>
#include <iostream>

#include "atomic_file.hpp"
#include "commands.hpp"
#include "common_options.hpp"
#include "report.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"
#include "tuner/version.hpp"

namespace tuner::app {

namespace {

// With `capture`, the outputs go there instead of the files and stdout.
int simulate(std::vector<std::string> args, SimulateCapture* capture) {
  CLI::App app{"Simulate one closed-loop episode of a controller with given gains.",
               "tuner simulate"};
  app.footer(
      "Examples:\n"
      "  tuner simulate                                  # LQR on the 1 m step, defaults\n"
      "  tuner simulate --controller state-feedback --gains=-10,-20,-90,-15 --scenario sine\n"
      "  tuner simulate --controller ismc --scenario disturbance --trajectory d.csv\n"
      "Gains follow the controller's parameter order (tuner plugins lists it); without --gains\n"
      "the controller's defaults are used. Negative values need no '=': --gains -1,2.\n"
      "The CSV's row k holds t_k = k*dt, the state at t_k and the voltage applied from t_k to\n"
      "t_(k+1); the last row is t = duration.");
  Request request;
  add_problem_options(app, request, "lqr");
  request.add_scalar(app, "gains", "V1,V2,...: the controller's parameters in order");
  request.add_scalar(app, "scenario", "step, sine, disturbance or a scenario file .json", "step");
  request.add_scalar(app, "trajectory", "CSV time response", "tuner-trajectory.csv");
  request.add_scalar(app, "summary", "JSON summary of the episode's metrics", "tuner-summary.json");
  if (!parse_command_line(app, std::move(args))) return 0;
  request.take_command_line();

  const PluginRegistry registry = make_registry(request);
  ProblemSpec spec;
  spec.plant = request.text("plant", "twsb");
  spec.controller = request.text("controller", "lqr");
  spec.scenarios = {request.text("scenario", "step")};
  spec.settings = problem_settings(request);
  const Problem problem = build_problem(registry, spec);

  const ParameterList& params = problem.controller_parameters;
  std::vector<double> gains = default_values(params);
  if (const auto g = request.scalar("gains")) {
    gains = parse_number_list(g->text, g->where);
    check_values(params, gains, g->where + " (" + spec.controller + ")");
  }

  // Open both outputs before running, so a bad path fails before any work and leaves nothing.
  std::optional<AtomicFile> csv, summary;
  if (!capture) {
    csv.emplace(request.text("trajectory", "tuner-trajectory.csv"), "trajectory");
    summary.emplace(request.text("summary", "tuner-summary.json"), "summary");
  }
  // Only once the input is known good: a refused run prints its one error line and nothing else.
  print_registry_warnings(registry);

  const ScenarioCase& scenario_case = problem.evaluation.cases.front();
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
      {"episode", episode_json(result, problem.shape)},
  };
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
  const std::string y_unit = problem.shape.states[problem.shape.tracked_state].unit;
  std::cout << std::setprecision(6) << spec.controller << " on " << scenario_case.scenario.name
            << ": " << to_string(result.status) << " at t = " << result.end_time << " s"
            << (result.message.empty() ? "" : " (" + result.message + ")") << "\n"
            << "  ISE " << m.ise << with_unit(squared(y_unit) + " s") << ", IAE " << m.iae
            << with_unit(y_unit + (y_unit.empty() ? "" : " ") + "s") << ", "
            << watched_peak(m, problem.shape) << ", " << input_peak(m, problem.shape);
  if (m.settling_time) std::cout << ", settling " << *m.settling_time << " s";
  std::cout << "\n  wrote " << csv->target().string() << " and " << summary->target().string()
            << '\n';
  if (result.status != EpisodeStatus::failed) return 0;
  // The files hold the episode up to the fault; stderr says why it stopped.
  std::cerr << "tuner: " << failure << '\n';
  return 3;
}

}  // namespace

int run_simulate(std::vector<std::string> args) { return simulate(std::move(args), nullptr); }

int run_simulate(std::vector<std::string> args, SimulateCapture& capture) {
  return simulate(std::move(args), &capture);
}

}  // namespace tuner::app
