// tuner campaign FILE.json: the command line read into the campaign runner's options
// (campaign_run.hpp), which runs the grid and says how it went on stdout and stderr.
#include <iostream>

#include "campaign_run.hpp"
#include "commands.hpp"
#include "common_options.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner::app {

namespace {

CampaignOptions parse_campaign_args(std::vector<std::string> args, bool& help) {
  CLI::App app{"Run a grid of independent tuning runs, one report each, and an index of them.",
               "tuner campaign"};
  app.footer(
      "The campaign file gives the grid (controller, optimizer, seed, scenario), the options\n"
      "common to every run (the keys of a tuner --config file) and the output folder. Run it\n"
      "again to go on: completed runs are kept, interrupted ones resume from their checkpoints.\n"
      "Under mpirun, rank 0 hands whole runs out to the ranks (docs/campaigns.md).");
  CampaignOptions o;
  app.add_option("FILE", o.file, "the campaign file (JSON)")->required();
  app.add_option("--output", o.output, "the output folder, instead of the file's")
      ->type_name("DIR");
  app.add_option("--threads", o.threads, "worker threads of each run (default: the options')")
      ->type_name("INT");
  app.add_flag("--quiet", o.quiet, "no line per run");
  std::string timeout;
  app.add_option("--worker-timeout", timeout,
                 "under mpirun: a worker silent this long inside a run is lost (default 300)")
      ->type_name("SECONDS");
  std::string on_loss;
  app.add_option("--on-worker-loss", on_loss,
                 "under mpirun: continue (a lost worker's run is run again by another rank; the "
                 "default) or abort (the campaign ends with exit 3)")
      ->type_name("continue|abort");
  help = !parse_command_line(app, std::move(args));
  if (!on_loss.empty()) {
    if (on_loss != "continue" && on_loss != "abort")
      throw UsageError("--on-worker-loss: '" + on_loss + "' is not continue or abort");
    o.survive_loss = on_loss == "continue";
  }
  if (!timeout.empty()) {
    o.worker_timeout_s = parse_number(timeout, "--worker-timeout");
    if (!(o.worker_timeout_s > 0.0))
      throw UsageError("--worker-timeout: must be positive seconds, not " + timeout);
  }
  return o;
}

}  // namespace

int run_campaign(std::vector<std::string> args, const std::atomic<bool>* stop) {
  bool help = false;
  const CampaignOptions o = parse_campaign_args(std::move(args), help);
  if (help) return 0;
  return run_campaign(o, stop, std::cout, std::cerr);
}

}  // namespace tuner::app
