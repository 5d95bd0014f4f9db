// The campaign's runs in this process, one after the other: the build without MPI.
#include "campaign_queue.hpp"

namespace tuner::app {

bool campaign_root() { return true; }

void run_campaign_runs(const std::vector<std::size_t>& todo, const RunOne& run_one,
                       const RunEnded& ended, const std::atomic<bool>* stop) {
  for (std::size_t run : todo) {
    if (stop && stop->load()) return;
    ended(run, run_one(run));
  }
}

}  // namespace tuner::app
