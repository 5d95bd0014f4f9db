#pragma once
// The tuner sub-commands: each translates its command line into a request store, calls the
// engine (engine.hpp) and prints. Each returns the process exit status and throws UsageError
// (exit 2) or RunError (exit 3) for bad input and failures.
#include <atomic>
#include <string>
#include <vector>

namespace tuner::app {

int run_tune(std::vector<std::string> args, const std::atomic<bool>* stop);
int run_simulate(std::vector<std::string> args);
int run_plugins(std::vector<std::string> args);
// tuner campaign FILE.json: every run of a grid, in this process or over MPI ranks.
int run_campaign(std::vector<std::string> args, const std::atomic<bool>* stop);

}  // namespace tuner::app
