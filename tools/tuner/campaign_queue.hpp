#pragma once
// How a campaign's runs are handed out: one after the other in this process, or, under mpirun
// with more than one rank, whole runs to the ranks as they become free (campaign_mpi.cpp). The
// campaign's logic (what a run is, the index) stays the same either way.
#include <atomic>
#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

namespace tuner::app {

// Runs one run of the campaign where it is called and returns its outcome (small JSON: status,
// best cost); its report and checkpoint it writes itself.
using RunOne = std::function<nlohmann::json(std::size_t run)>;
// Called as each run ends, in the process that writes the index.
using RunEnded = std::function<void(std::size_t run, const nlohmann::json& outcome)>;

// True in the process that writes the index and prints: the only one, or MPI rank 0.
bool campaign_root();

// Runs `todo` (run numbers, in order) and calls `ended` as each ends. Once `stop` is set no run
// is started; the runs in flight end interrupted (their own stop is `stop`).
void run_campaign_runs(const std::vector<std::size_t>& todo, const RunOne& run_one,
                       const RunEnded& ended, const std::atomic<bool>* stop);

}  // namespace tuner::app
