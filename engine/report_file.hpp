#pragma once
// Reading back a JSON document tuner wrote (a tune report, a campaign index): one reader with
// one size limit for `--config REPORT.json`, `--initial-from`, `simulate --from-report` and
// campaigns, keeping only the parts the caller uses (a report's time responses are most of it).
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tuner::app {

// Reports hold the time responses of every scenario, every step with --samples all: hundreds
// of MB for long episodes. 1 GiB still refuses a wrong path (a disk image, a device) at once.
inline constexpr std::size_t kMaxReportBytes = std::size_t{1} << 30;

// The parts of a report to keep, as paths of keys from the top: "config", "result.best". A
// part names a whole subtree; an empty list keeps everything.
using ReportParts = std::vector<std::string>;

// The JSON document in `path`, with only `parts` kept; `what` names it in errors ("report
// 'r.json'"). Throws UsageError as read_input_file and parse_input_json do, with the limit
// kMaxReportBytes.
nlohmann::json read_report(const std::filesystem::path& path, const std::string& what,
                           const ReportParts& parts = {});

}  // namespace tuner::app
