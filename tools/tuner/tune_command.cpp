// tuner [tune]: the command line translated into a request store for the engine's tune run, with
// the progress line on a terminal and the summary on stdout.
#include <csignal>
#include <iostream>
#include <memory>

#include "cli_binding.hpp"
#include "commands.hpp"
#include "common_options.hpp"
#include "engine.hpp"
#include "mpi_launch.hpp"
#include "mpi_run.hpp"
#include "progress_line.hpp"
#include "tuner/error.hpp"

namespace tuner::app {

namespace {

const char* const kTuneFooter =
    "Commands:\n"
    "  tuner [tune] [options]     tune (this help); the default command\n"
    "  tuner simulate [options]   one episode, a CSV time response (tuner simulate --help)\n"
    "  tuner plugins [--json]     the installed plugins and their parameters\n"
    "  tuner campaign FILE.json   a grid of runs, one report each (tuner campaign --help)\n"
    "Examples:\n"
    "  tuner --optimizer mcs --controller mismc\n"
    "  tuner --optimizer mpso --controller ismc --scenario step --scenario disturbance \\\n"
    "        --scenario sine --aggregate max --max-evaluations 3000 --seed 7\n"
    "  tuner --controller state-feedback --bounds k_x=-100:0 --fix k_x_dot=-20 --threads 2\n"
    "  tuner --config tuner-report.json --report rerun.json   (a report's run again)\n"
    "Plugins are found in --plugin-dir folders, then $TUNER_PLUGIN_PATH (colon-separated),\n"
    "then the plugin folder of this installation.";

// The progress line, for the engine's run.
class TerminalProgress final : public TuneProgress {
 public:
  explicit TerminalProgress(const ProgressPlan& p)
      : line_(p.quiet, p.iterations, p.evaluations, p.scenarios, p.steps_per_evaluation) {}
  void update(const HistoryEntry& entry, std::size_t steps_done) override {
    line_.update(entry, steps_done);
  }
  void finish() override { line_.finish(); }

 private:
  ProgressLine line_;
};

// A worker rank of `--evaluator mpi`: its request comes from rank 0 with the problem, and its
// own command line is not read (rank 0 alone parses, prints --help or --version and refuses bad
// input; its work queue then tells the workers to quit). Prints nothing: rank 0 reports, a
// failure on this rank included. Signals are rank 0's to act on.
int tune_worker(MpiRun& mpi) {
  std::signal(SIGINT, SIG_IGN);
  std::signal(SIGTERM, SIG_IGN);
  return serve_tune_worker(mpi);
}

}  // namespace

int run_tune(std::vector<std::string> args, const std::atomic<bool>* stop) {
  std::unique_ptr<MpiRun> mpi;
  // Launch detection only: whether this process is one rank of an MPI job (every rank decides it
  // the same way from the same launch). A worker's request is rank 0's, sent as JSON.
  if (wants_mpi(args)) {
    mpi = MpiRun::start();
    if (mpi->rank() > 0) return tune_worker(*mpi);
  }
  CLI::App app{"Tune a controller's gains with an optimizer; write a JSON report.", "tuner"};
  app.footer(kTuneFooter);
  const CliBinding binding(app, tune_options());
  if (!parse_command_line(app, std::move(args))) return 0;
  TuneHooks hooks;
  hooks.stop = stop;
  hooks.out = &std::cout;
  hooks.err = &std::cerr;
  hooks.mpi = mpi.get();
  hooks.progress = [](const ProgressPlan& plan) -> std::unique_ptr<TuneProgress> {
    return std::make_unique<TerminalProgress>(plan);
  };
  return tune(binding.given(), hooks);
}

}  // namespace tuner::app
