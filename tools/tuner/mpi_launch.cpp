#include "mpi_launch.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "report_file.hpp"
#include "tuner/error.hpp"

namespace tuner::app {

using nlohmann::json;

namespace {

// The last value args give option `name` (--name VALUE or --name=VALUE), if any.
std::optional<std::string> last_value(const std::vector<std::string>& args,
                                      const std::string& name) {
  std::optional<std::string> value;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i].starts_with(name + "=")) value = args[i].substr(name.size() + 1);
    if (args[i] == name && i + 1 < args.size()) value = args[i + 1];
  }
  return value;
}

}  // namespace

bool wants_mpi(const std::vector<std::string>& args) {
  if (const auto evaluator = last_value(args, "--evaluator")) return *evaluator == "mpi";
  const auto config = last_value(args, "--config");
  if (!config) return false;
  // A file that cannot be read or is no config object is refused by the run itself (on one
  // rank with MPI: this decides only whether the job is one). A pipe is not read twice: the
  // run refuses its "evaluator": "mpi" (check_evaluator_started).
  std::error_code ec;
  if (!std::filesystem::is_regular_file(*config, ec)) return false;
  try {
    const json doc = read_report(*config, "config file '" + *config + "'", {"evaluator"});
    return doc.is_object() && doc.value("evaluator", json()) == "mpi";
  } catch (const UsageError&) {
    return false;
  }
}

}  // namespace tuner::app
