#pragma once
// The one table of every command's options: name, kind, help and the default --help shows. The
// CLI declares its CLI11 options from it (cli_binding.hpp), the request store checks config keys
// against it (request_values.hpp), the Python module takes its keywords from it and a campaign's
// "options" are its keys. Adding an option is one row here and its reading in the run's resolve.
#include <string>
#include <vector>

namespace tuner::app {

enum class ValueKind {
  scalar,  // one value: --seed 3
  list,    // repeatable, items in order: --scenario step --scenario sine
  flag,    // given or not: --quiet
};

struct RequestOption {
  std::string name;  // the long option without "--", and the config key
  ValueKind kind;
  std::string help;          // one line, as --help shows it
  std::string default_text;  // what --help names as the default ("" for none); not applied here
};

using OptionList = std::vector<RequestOption>;

inline constexpr const char* kDefaultTuneController = "mismc";
inline constexpr const char* kDefaultSimulateController = "lqr";
inline constexpr const char* kDefaultOptimizer = "mcs";
inline constexpr const char* kDefaultPlant = "twsb";
inline constexpr unsigned long long kDefaultSeed = 1;
inline constexpr unsigned long long kReportTrajectoryPoints = 2001;  // --samples

// --plugin-dir, --plant, --plant-card, --controller, --set, --duration, --dt, --theta0: the
// options of every command that builds a problem; `default_controller` is the command's.
OptionList problem_options(const std::string& default_controller);
// tuner [tune]: the problem options, then the run's.
const OptionList& tune_options();
// tuner simulate.
const OptionList& simulate_options();
// tuner plugins.
const OptionList& plugins_options();

}  // namespace tuner::app
