#pragma once
// A campaign file: a grid of independent tuning runs (controllers x optimizers x seeds x
// scenarios), the options common to all of them and the folder their outputs go to
// (docs/campaigns.md). Parsing checks the file's shape; each run's configuration is checked
// later, by the tune command itself (CampaignRun::configure).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "request_values.hpp"

namespace tuner::app {

// The grid's axes, in the order runs are listed and their ids are made.
inline constexpr const char* kCampaignAxes[] = {"controller", "optimizer", "seed", "scenario"};

struct CampaignRun {
  std::string id;                   // from its grid values: the stem of its report and checkpoint
  nlohmann::json grid;              // axis -> its value, for the axes the grid has
  std::vector<std::string> places;  // per grid entry: where its value is ("grid.seed[1]")
};

struct Campaign {
  std::string source;  // "campaign file 'FILE'", for messages
  std::filesystem::path output;
  nlohmann::json options = nlohmann::json::object();
  nlohmann::json grid = nlohmann::json::object();
  std::vector<CampaignRun> runs;

  // What makes two campaigns the same for an output folder: the grid and the options, less
  // those that change no run's result (threads, a session's time limit).
  nlohmann::json identity() const;
  // Loads run `i`'s configuration into a tune request: the options, then its grid values, each
  // named by its place in the file.
  void configure(RequestValues& request, std::size_t i) const;
  std::filesystem::path report_path(std::size_t i) const;
  std::filesystem::path checkpoint_path(std::size_t i) const;
  std::filesystem::path index_path() const;
};

// Reads and checks a campaign file; throws UsageError naming the bad value and its place (an
// unknown key, an empty grid or axis, a value given twice, an option the campaign sets itself).
Campaign read_campaign(const std::string& path);

}  // namespace tuner::app
