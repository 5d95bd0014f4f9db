#pragma once
// The tuner sub-commands. Each returns the process exit status and throws UsageError (exit 2)
// or RunError (exit 3) for bad input and failures.
#include <atomic>
#include <string>
#include <vector>

namespace tuner::app {

int run_simulate(std::vector<std::string> args);
int run_tune(std::vector<std::string> args, const std::atomic<bool>* stop);
int run_plugins(std::vector<std::string> args);

}  // namespace tuner::app
