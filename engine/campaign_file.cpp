#include "campaign_file.hpp"

#include <algorithm>
#include <cctype>
#include <iterator>
#include <map>
#include <unordered_map>

#include "input_file.hpp"
#include "tuner/error.hpp"

namespace tuner::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kTopKeys = "grid, options, output";
// Options a campaign sets for each run itself.
constexpr const char* kPerRunOptions[] = {"report", "checkpoint", "resume", "config"};
// Options of the evaluator over MPI ranks: a campaign hands out whole runs instead.
constexpr const char* kRankOptions[] = {"evaluator", "worker-timeout", "mpi-root-evaluates",
                                        "on-worker-loss"};
// Options that change no run's result: a campaign run again with other values is the same one.
constexpr const char* kSessionOptions[] = {"threads", "time-limit", "quiet"};
// Every run is listed, checked and indexed before the first starts: a grid of more runs than this
// (four axes of 11 values make 14641) is refused rather than left to exhaust time and memory.
constexpr std::size_t kMaxCampaignRuns = 10'000;

bool is_axis(const std::string& key) {
  return std::ranges::find(kCampaignAxes, key) != std::end(kCampaignAxes);
}

std::string axis_names() {
  std::string names;
  for (const char* a : kCampaignAxes) names += (names.empty() ? "" : ", ") + std::string(a);
  return names;
}

// A value as a file name may hold it: letters, digits and . + - kept, anything else '-'.
std::string file_safe(std::string text) {
  for (char& c : text)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '+' && c != '-') c = '-';
  return text;
}

// One scenario as a run id names it: its name, or a scenario file's stem.
std::string scenario_label(const std::string& scenario) {
  return scenario.ends_with(".json") ? fs::path(scenario).stem().string() : scenario;
}

// The part of a run id that an axis value gives ("ismc", "s3", "step+sine"); throws UsageError
// for a value of the wrong type, naming its place.
std::string id_part(const std::string& axis, const json& value, const std::string& where) {
  if (axis == "seed") {
    if (!value.is_number_integer() && !value.is_number_unsigned() && !value.is_string())
      throw UsageError(where + " must be a whole number, not " + value.dump());
    return "s" + (value.is_string() ? value.get<std::string>() : value.dump());
  }
  if (axis == "scenario" && value.is_array()) {
    if (value.empty()) throw UsageError(where + " is an empty list of scenarios");
    std::string label;
    for (std::size_t j = 0; j < value.size(); ++j) {
      if (!value[j].is_string() || value[j].get<std::string>().empty())
        throw UsageError(where + "[" + std::to_string(j) + "] must be a scenario name or file, " +
                         "not " + value[j].dump());
      label += (j ? "+" : "") + scenario_label(value[j].get<std::string>());
    }
    return label;
  }
  if (!value.is_string() || value.get<std::string>().empty())
    throw UsageError(where + " must be a " + axis + " name" +
                     (axis == "scenario" ? " or file, or a list of them" : "") + ", not " +
                     value.dump());
  const std::string text = value.get<std::string>();
  return axis == "scenario" ? scenario_label(text) : text;
}

void check_options(const json& options, const json& grid, const std::string& source) {
  if (!options.is_object())
    throw UsageError(source + ": options must be an object of tuner options (the keys of a " +
                     "config file), not " + options.dump());
  for (const auto& [key, value] : options.items()) {
    const std::string where = source + ": options: " + key;
    if (std::ranges::find(kPerRunOptions, key) != std::end(kPerRunOptions))
      throw UsageError(where + ": set by the campaign for each run (in its output folder)");
    if (std::ranges::find(kRankOptions, key) != std::end(kRankOptions))
      throw UsageError(where + ": a campaign hands out whole runs to the MPI ranks, each run " +
                       "evaluated by oneTBB on its rank (docs/campaigns.md)");
    if (grid.contains(key))
      throw UsageError(where + ": also given in the grid (each run takes it from the grid)");
  }
}

}  // namespace

json Campaign::identity() const {
  json kept = options;
  for (const char* k : kSessionOptions) kept.erase(k);
  return {{"grid", grid}, {"options", kept}};
}

void Campaign::configure(RequestValues& request, std::size_t i) const {
  request.load_config(options, source + ": options");
  const CampaignRun& run = runs[i];
  std::size_t entry = 0;
  for (const auto& [axis, value] : run.grid.items())
    request.load_value(axis, value, source + ": " + run.places[entry++]);
}

fs::path Campaign::report_path(std::size_t i) const { return output / (runs[i].id + ".json"); }
fs::path Campaign::checkpoint_path(std::size_t i) const {
  return output / (runs[i].id + ".checkpoint");
}
fs::path Campaign::index_path() const { return output / "campaign-index.json"; }

Campaign read_campaign(const std::string& path) {
  Campaign c;
  c.source = "campaign file '" + path + "'";
  const json doc = parse_input_json(read_input_file(path, c.source), c.source);
  if (!doc.is_object())
    throw UsageError(c.source + ": a campaign file holds one JSON object (keys: " + kTopKeys + ")");
  for (const auto& [key, value] : doc.items())
    if (key != "grid" && key != "options" && key != "output")
      throw UsageError(c.source + ": unknown key '" + key + "' (known: " + kTopKeys + ")");
  if (!doc.contains("output") || !doc["output"].is_string() ||
      doc["output"].get<std::string>().empty())
    throw UsageError(c.source + ": output " +
                     (doc.contains("output") ? doc["output"].dump() + " is not a folder name"
                                             : std::string("is missing")) +
                     " (the folder of the runs' reports and the index)");
  c.output = doc["output"].get<std::string>();
  if (!doc.contains("grid") || !doc["grid"].is_object() || doc["grid"].empty())
    throw UsageError(c.source + ": grid is empty: it needs at least one of " + axis_names() +
                     ", each a non-empty list");
  c.grid = doc["grid"];
  std::size_t run_count = 1;
  for (const auto& [axis, values] : c.grid.items()) {
    const std::string where = c.source + ": grid." + axis;
    if (!is_axis(axis))
      throw UsageError(c.source + ": grid: unknown key '" + axis + "' (known: " + axis_names() +
                       ")");
    if (!values.is_array() || values.empty())
      throw UsageError(where + " is empty: the grid needs a non-empty list of values for it, not " +
                       values.dump());
    run_count *= values.size();  // each factor <= the file's size: no overflow before the check
    if (run_count > kMaxCampaignRuns)
      throw UsageError(c.source + ": grid: more than " + std::to_string(kMaxCampaignRuns) +
                       " runs (the axes up to " + axis + " make " + std::to_string(run_count) +
                       "); split the campaign");
    std::map<json, std::size_t> first_at;  // json's order: 1 and 1.0 are one value, as with ==
    for (std::size_t i = 0; i < values.size(); ++i)
      if (const auto [it, added] = first_at.emplace(values[i], i); !added)
        throw UsageError(where + "[" + std::to_string(i) + "]: " + values[i].dump() +
                         " is given twice (also at [" + std::to_string(it->second) + "])");
  }
  c.options = doc.value("options", json::object());
  check_options(c.options, c.grid, c.source);

  // Every combination, the first axis slowest: controller, optimizer, seed, scenario.
  std::vector<std::string> axes;
  for (const char* a : kCampaignAxes)
    if (c.grid.contains(a)) axes.push_back(a);
  std::vector<std::size_t> at(axes.size(), 0);
  std::unordered_map<std::string, std::size_t> run_with_id;
  for (bool more = true; more;) {
    CampaignRun run;
    run.grid = json::object();
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const json& value = c.grid[axes[a]][at[a]];
      const std::string place = "grid." + axes[a] + "[" + std::to_string(at[a]) + "]";
      run.id += (a ? "_" : "") + file_safe(id_part(axes[a], value, c.source + ": " + place));
      run.grid[axes[a]] = value;
    }
    // json objects iterate by key: the places in the same order, for configure().
    for (const auto& [axis, value] : run.grid.items()) {
      const std::size_t a = std::ranges::find(axes, axis) - axes.begin();
      run.places.push_back("grid." + axis + "[" + std::to_string(at[a]) + "]");
    }
    if (const auto [it, added] = run_with_id.emplace(run.id, c.runs.size()); !added)
      throw UsageError(c.source + ": grid: runs " + c.runs[it->second].grid.dump() + " and " +
                       run.grid.dump() + " have the same id '" + run.id +
                       "' (scenario files of the same name in other folders?)");
    c.runs.push_back(std::move(run));
    more = false;
    for (std::size_t a = axes.size(); a-- > 0;) {
      if (++at[a] < c.grid[axes[a]].size()) {
        more = true;
        break;
      }
      at[a] = 0;
    }
  }
  return c;
}

}  // namespace tuner::app
