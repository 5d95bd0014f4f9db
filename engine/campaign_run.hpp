#pragma once
// `tuner campaign`'s runner (campaign_run.cpp): every run of a campaign file, in this process or
// over MPI ranks, one report and checkpoint each, and the index.
#include <atomic>
#include <ostream>
#include <string>

namespace tuner::app {

struct CampaignOptions {
  std::string file;
  std::string output;   // empty: the campaign file's
  std::string threads;  // empty: the options' or tuner's default
  bool quiet = false;
  // Under mpirun: a worker silent this long inside a run (it speaks after every batch) is lost.
  double worker_timeout_s = 300.0;
  bool survive_loss = true;  // --on-worker-loss continue: a lost worker's run goes to another rank
};

// Runs the campaign; a line per run and the end on `out`, what went wrong on `err`. Returns the
// exit status: 0, 3 with failed runs, 130 with runs left (interrupted).
int run_campaign(const CampaignOptions& o, const std::atomic<bool>* stop, std::ostream& out,
                 std::ostream& err);

}  // namespace tuner::app
