#include "request_options.hpp"

#include "plant_variations.hpp"

namespace tuner::app {

namespace {

RequestOption scalar(std::string name, std::string help, std::string default_text = "") {
  return {std::move(name), ValueKind::scalar, std::move(help), std::move(default_text)};
}
RequestOption list(std::string name, std::string help) {
  return {std::move(name), ValueKind::list, std::move(help), ""};
}
RequestOption flag(std::string name, std::string help) {
  return {std::move(name), ValueKind::flag, std::move(help), ""};
}

RequestOption plugin_dir() {
  return list("plugin-dir", "also load plugins from DIR (searched first)");
}
RequestOption plant_card() {
  return scalar("plant-card", "the card of an FMU --plant (default: model.fmu.json)");
}

}  // namespace

OptionList problem_options(const std::string& default_controller) {
  return {plugin_dir(),
          scalar("plant", "plant plugin, or a plant file: model.fmu, model.json", kDefaultPlant),
          plant_card(),
          scalar("controller", "controller plugin", default_controller),
          list("set",
               "KEY=VALUE: a plant parameter (M=10), a scenario parameter (duration=5, "
               "theta0=0.1, amplitude=2) or the controller's model (model.M=10)"),
          scalar("duration", "episode duration in s (the scenario's: 10)"),
          scalar("dt", "integration and control step in s (the scenario's: 0.001)"),
          scalar("theta0", "initial tilt in rad (0)")};
}

const OptionList& tune_options() {
  static const OptionList options = [] {
    OptionList o = problem_options(kDefaultTuneController);
    const OptionList run{
        scalar("optimizer", "optimizer plugin", kDefaultOptimizer),
        list("scenario", "NAME or FILE.json: step, sine, disturbance (default: step)"),
        scalar("aggregate",
               "combine the costs of several scenarios (and --vary sets): mean, max, or "
               "cvar:FRACTION (the mean of the worst FRACTION of them)",
               "mean"),
        scalar("cost", "ise, iae, itae, or a weighted sum like ise+0.01*control_effort", "ise"),
        list("constraint",
             "METRIC<=VALUE, METRIC>=VALUE or SCENARIO:METRIC<=VALUE: ranked feasibility first"),
        flag("no-warm-start", "do not put the controller's default gains in the first batch"),
        list("initial",
             "V1,V2,... (every tuned gain, in order) or NAME=V,...: a starting candidate"),
        scalar("initial-from", "REPORT.json: its best gains are a starting candidate"),
        scalar("iterations", "optimizer iterations T (default: the optimizer's)"),
        scalar("population",
               "candidates per batch: particles, nests, DE members, CMA-ES lambda (default: the "
               "optimizer's)"),
        scalar("max-evaluations",
               "evaluation budget; alone, it also sets T to what the budget allows"),
        scalar("target-cost", "stop once the best cost is at or below this"),
        scalar("time-limit", "stop at the first iteration boundary after S seconds"),
        scalar("seed", "random seed: the same seed gives the same report",
               std::to_string(kDefaultSeed)),
        scalar("threads",
               "worker threads (default: all cores); with mpi, of every rank (default: its share "
               "of its host's cores)"),
        scalar("evaluator",
               "tbb (this machine) or mpi (every rank of an mpirun/srun job: docs/distributed.md)",
               "tbb"),
        scalar("worker-timeout",
               "SECONDS: with mpi, a worker silent this long while it holds work is lost "
               "(default: 60 s plus 10 us per integration step of a batch)"),
        scalar("on-worker-loss",
               "continue or abort: with mpi, a lost worker's work goes to the ranks left and the "
               "run completes (continue), or the run ends with exit 3 (abort)",
               "continue"),
        scalar("mpi-root-evaluates",
               "true or false: with mpi, rank 0 evaluates too (default: true)", "true"),
        scalar("lanes",
               "on or off: simulate candidates in lane groups (SIMD) where the plant and the "
               "controller offer lanes",
               "on"),
        list("bounds", "NAME=LO:HI: the search box of a controller parameter"),
        list("fix", "NAME=VALUE: hold a controller parameter out of the search"),
        list("scale",
             "NAME=linear or NAME=log: search a controller parameter on this scale instead of "
             "the plugin's (tuner plugins marks log ones)"),
        list("opt", "KEY=VALUE: an optimizer option (tuner plugins lists them)"),
        scalar("report", "the JSON report (none: no report; ./none names a file)",
               "tuner-report.json"),
        scalar("config",
               "FILE.json with the same keys as these options, or a tune report (its run again); "
               "the command line wins"),
        scalar("checkpoint", "FILE: the run's state, written after every iteration"),
        scalar("resume",
               "FILE: go on with the run a checkpoint holds, to its original budget (it keeps "
               "checkpointing there unless --checkpoint says otherwise)"),
        flag("quiet", "print nothing but errors and warnings (no progress, no summary)"),
        scalar("verify-horizon",
               "SECONDS: simulate the best gains again over this horizon in every scenario "
               "(default: 3 times each scenario's duration; 0: no verification)"),
        flag("require-verified",
             "exit 3 (the report still written) when the result does not pass its verification"),
        list("vary",
             "NAME=LO:HI: a plant parameter the search varies over this range (every scenario "
             "runs on every set; docs/tuning.md)"),
        scalar("vary-samples", "N: plant parameter sets drawn from the seed (a Latin hypercube)",
               std::to_string(kDefaultVarySamples)),
        flag("vary-corners", "add every corner of the --vary box to the sets"),
        scalar("samples",
               "N or all: time-response samples the report keeps per scenario (all: every step)",
               std::to_string(kReportTrajectoryPoints))};
    o.insert(o.end(), run.begin(), run.end());
    return o;
  }();
  return options;
}

const OptionList& simulate_options() {
  static const OptionList options = [] {
    OptionList o = problem_options(kDefaultSimulateController);
    const OptionList episode{
        scalar("gains", "V1,V2,...: the controller's parameters in order"),
        scalar("scenario",
               "step, sine, disturbance or a scenario file .json; with --from-report, one of the "
               "report's scenarios (default: its first)",
               "step"),
        scalar("from-report",
               "REPORT.json: simulate a tune report's best gains with its plant, controller, "
               "settings and scenario (the episode of its time response)"),
        scalar("trajectory", "CSV time response", "tuner-trajectory.csv"),
        scalar("summary", "JSON summary of the episode's metrics", "tuner-summary.json")};
    o.insert(o.end(), episode.begin(), episode.end());
    return o;
  }();
  return options;
}

const OptionList& plugins_options() {
  static const OptionList options{
      plugin_dir(), flag("json", "print the listing as JSON"),
      scalar("plant", "list only this plant: a plugin or a file (model.fmu, model.json)"),
      plant_card()};
  return options;
}

}  // namespace tuner::app
