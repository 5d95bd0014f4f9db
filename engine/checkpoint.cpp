#include "checkpoint.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "atomic_file.hpp"
#include "file_kind.hpp"
#include "input_file.hpp"
#include "report.hpp"
#include "run_identity.hpp"
#include "tuner/error.hpp"
#include "tuner/version.hpp"

namespace tuner::app {

namespace {

using nlohmann::json;

// Format 2 identifies the run by its problem description (format 1: by the scenarios' report
// form and the plugins' list); a format-1 checkpoint is refused, naming both formats.
// 3: iterations record the lane forecast; 4: as the candidates it is made from.
constexpr int kCheckpointFormat = 4;

std::string hex(std::uint64_t v) {
  std::ostringstream s;
  s << std::hex << v;
  return s.str();
}

// JSON has no infinity: a cost that is not finite is stored as null and read back as +inf.
json cost_json(double c) { return std::isfinite(c) ? json(c) : json(nullptr); }
double cost_value(const json& j) {
  return j.is_null() ? std::numeric_limits<double>::infinity() : j.get<double>();
}

json history_json(const HistoryEntry& h) {
  return {h.iteration,
          h.evaluations,
          cost_json(h.best_cost),
          cost_json(h.iteration_best),
          cost_json(h.mean_cost),
          h.fallen,
          h.wall_s};
}

HistoryEntry history_from_json(const json& h) {
  return {h.at(0).get<std::size_t>(), h.at(1).get<std::size_t>(), cost_value(h.at(2)),
          cost_value(h.at(3)),        cost_value(h.at(4)),        h.at(5).get<std::size_t>(),
          h.at(6).get<double>()};
}

// The line that ends an iteration: its history entry and the run's totals at that point.
// The candidates the lane groups are forecast from: their rows with every digit (JSON numbers
// round-trip doubles), so the resumed run forms the groups the uninterrupted one did.
json lane_forecast_json(const LaneForecast& f) {
  return {{"dim", f.dim}, {"cases", f.cases}, {"rows", f.rows}, {"steps", f.steps}};
}

LaneForecast lane_forecast_from_json(const json& j) {
  return {j.at("dim").get<std::size_t>(), j.at("cases").get<std::size_t>(),
          j.at("rows").get<std::vector<double>>(), j.at("steps").get<std::vector<std::size_t>>()};
}

json iteration_line(const TuningResult& s) {
  return {{"iteration", history_json(s.history.back())},
          {"best_gains", s.best_gains},
          {"best_cost", cost_json(s.best_cost)},
          {"evaluations", s.evaluations},
          {"episodes", s.episodes},
          {"failed_episodes", s.failed_episodes},
          {"failures", s.failures},
          {"steps", s.steps},
          {"lane_steps", s.lane_steps},
          {"lane_forecast", lane_forecast_json(s.lane_forecast)},
          {"wall_s", s.wall_s},
          {"cpu_s", s.cpu_s}};
}

void take_iteration_line(const json& j, TuningResult& s) {
  s.history.push_back(history_from_json(j.at("iteration")));
  s.best_gains = j.at("best_gains").get<std::vector<double>>();
  s.best_cost = cost_value(j.at("best_cost"));
  s.evaluations = j.at("evaluations").get<std::size_t>();
  s.episodes = j.at("episodes").get<std::size_t>();
  s.failed_episodes = j.at("failed_episodes").get<std::size_t>();
  s.failures = j.at("failures").get<std::vector<std::string>>();
  s.steps = j.at("steps").get<std::size_t>();
  s.lane_steps = j.at("lane_steps").get<std::size_t>();
  s.lane_forecast = lane_forecast_from_json(j.at("lane_forecast"));
  s.wall_s = j.at("wall_s").get<double>();
  s.cpu_s = j.at("cpu_s").get<double>();
}

json batch_line(const RecordedBatch& b) {
  json costs = json::array();
  for (double c : b.costs) costs.push_back(cost_json(c));
  return {{"digest", hex(b.digest)}, {"costs", costs}};
}

json header_line(const json& identity) {
  return {{"checkpoint_format", kCheckpointFormat},
          {"tool_version", kToolVersion},
          {"api_version", kApiVersion},
          {"run", identity}};
}

// What must be the same for a checkpoint to resume: its run but the plugin folders.
json identity_of(const json& run) {
  if (!run.is_object() || !run.contains("config") || !run["config"].is_object()) return run;
  json identity = checkpoint_view(run.at("config"), run.value("problem", json()),
                                  run.value("optimizer", json()));
  identity["config"].erase("plugin-dir");
  return identity;
}

}  // namespace

std::optional<std::string> first_difference(const json& was, const json& now,
                                            const std::string& at) {
  if (was == now) return std::nullopt;
  if (was.is_object() && now.is_object()) {
    for (const auto& [key, value] : was.items()) {
      const std::string path = at.empty() ? key : at + "." + key;
      if (!now.contains(key)) return path + " is " + value.dump() + " there but unset here";
      if (auto d = first_difference(value, now[key], path)) return d;
    }
    for (const auto& [key, value] : now.items())
      if (!was.contains(key))
        return (at.empty() ? key : at + "." + key) + " is unset there but " + value.dump() +
               " here";
  }
  if (was.is_array() && now.is_array() && was.size() == now.size())
    for (std::size_t i = 0; i < was.size(); ++i)
      if (auto d = first_difference(was[i], now[i], at + "[" + std::to_string(i) + "]")) return d;
  return (at.empty() ? std::string("the run") : at) + " is " + was.dump() + " there but " +
         now.dump() + " here";
}

std::uint64_t batch_digest(const Batch& batch) {
  // FNV-1a over the candidates' bytes: any difference in any bit of any gain changes it.
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  const std::size_t shape[2] = {batch.size(), batch.dim()};
  mix(shape, sizeof shape);
  for (std::size_t i = 0; i < batch.size(); ++i)
    mix(batch.row(i).data(), batch.row(i).size() * sizeof(double));
  return h;
}

Checkpoint read_checkpoint(const std::string& path) {
  Checkpoint c;
  c.source = "checkpoint '" + path + "'";
  c.state.best_cost = std::numeric_limits<double>::infinity();
  // A resumed run rewrites its checkpoint: only a plain file is read (a FIFO would block the
  // read, a device never ends, a symbolic link may lead a shared folder's run anywhere).
  if (const auto special = special_file_at(path); special && special != "a directory")
    throw UsageError(c.source + " is " + *special + ", not a regular file");
  // A checkpoint holds every cost of the run: 10^6 evaluations are some 25 MB of text.
  const std::string text = read_input_file(path, c.source, std::size_t{1} << 30);
  std::vector<std::string> lines;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = text.find('\n', at);
    if (end == std::string::npos) break;  // a torn last line: the run died while appending it
    lines.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  if (lines.empty()) throw UsageError(c.source + ": not a tuner checkpoint (empty)");
  auto parse_line = [&](std::size_t i) {
    try {
      return json::parse(lines[i]);
    } catch (const json::parse_error&) {
      throw UsageError(c.source + ": line " + std::to_string(i + 1) + " is not valid JSON");
    }
  };
  const json header = parse_line(0);
  if (!header.is_object() || !header.contains("checkpoint_format"))
    throw UsageError(c.source + ": not a tuner checkpoint (no checkpoint_format)");
  std::size_t line = 1;
  try {
    if (header.at("checkpoint_format") != kCheckpointFormat)
      throw UsageError(c.source + ": checkpoint format " + header.at("checkpoint_format").dump() +
                       ", this tuner reads format " + std::to_string(kCheckpointFormat) +
                       (header.at("checkpoint_format") == 1
                            ? " (format 1 records no problem description: run it again)"
                            : ""));
    const std::string tool = header.at("tool_version").get<std::string>();
    if (tool != kToolVersion)
      throw UsageError(c.source + ": written by tuner " + tool + ", this is tuner " + kToolVersion +
                       " (resume with the version that wrote it)");
    c.identity = header.at("run");
    std::vector<RecordedBatch> pending;
    std::size_t recorded = 0, first_pending = 1;
    for (; line < lines.size(); ++line) {
      const json record = parse_line(line);
      if (record.contains("digest")) {
        RecordedBatch b;
        b.digest = std::stoull(record.at("digest").get<std::string>(), nullptr, 16);
        for (const json& cost : record.at("costs")) b.costs.push_back(cost_value(cost));
        recorded += b.costs.size();
        pending.push_back(std::move(b));
        continue;
      }
      take_iteration_line(record, c.state);
      if (recorded != c.state.evaluations)
        throw UsageError(c.source + ": line " + std::to_string(line + 1) + ": its batches hold " +
                         std::to_string(recorded) + " costs but its state counts " +
                         std::to_string(c.state.evaluations) + " evaluations");
      for (RecordedBatch& b : pending) c.batches.push_back(std::move(b));
      pending.clear();
      c.record_lines.insert(c.record_lines.end(), lines.begin() + first_pending,
                            lines.begin() + line + 1);
      first_pending = line + 1;
    }
  } catch (const json::exception& e) {
    throw UsageError(c.source + ": line " + std::to_string(line + 1) + " is malformed (" +
                     std::string(e.what()) + ")");
  } catch (const std::logic_error& e) {  // stoull
    throw UsageError(c.source + ": line " + std::to_string(line + 1) +
                     ": malformed batch digest (" + std::string(e.what()) + ")");
  }
  return c;
}

void check_same_run(const Checkpoint& checkpoint, const json& run) {
  const json was = identity_of(checkpoint.identity), now = identity_of(run);
  if (const auto d = first_difference(was, now, ""))
    throw UsageError(checkpoint.source + " is from another run: " + *d +
                     " (a resumed run keeps the configuration it started with)");
}

void replay(Optimizer& optimizer, const Checkpoint& checkpoint) {
  for (std::size_t i = 0; i < checkpoint.batches.size(); ++i) {
    const RecordedBatch& recorded = checkpoint.batches[i];
    if (optimizer.finished())
      throw UsageError(checkpoint.source + ": the optimizer finished before batch " +
                       std::to_string(i) + " of " + std::to_string(checkpoint.batches.size()));
    const Batch& batch = optimizer.ask();
    if (batch.size() != recorded.costs.size() || batch_digest(batch) != recorded.digest)
      throw UsageError(checkpoint.source + ": batch " + std::to_string(i) +
                       " asked for now differs from the recorded one (digest " +
                       hex(batch_digest(batch)) + ", recorded " + hex(recorded.digest) +
                       "): the optimizer plugin does not replay this run");
    optimizer.tell(recorded.costs);
  }
  if (checkpoint.state.history.empty()) return;  // a run stopped before its first iteration
  const std::size_t iteration = checkpoint.state.history.back().iteration;
  if (optimizer.iteration() != iteration)
    throw UsageError(checkpoint.source + ": replay ends at iteration " +
                     std::to_string(optimizer.iteration()) + ", the checkpoint at " +
                     std::to_string(iteration));
}

CheckpointWriter::CheckpointWriter(std::filesystem::path path, const json& identity,
                                   const Checkpoint* resumed)
    : path_(std::move(path)) {
  {
    AtomicFile file(path_, "checkpoint");
    file.stream() << header_line(identity).dump() << '\n';
    // The resumed record rewritten whole: its unfinished iteration and torn line are dropped.
    if (resumed)
      for (const std::string& line : resumed->record_lines) file.stream() << line << '\n';
    out_ = file.commit_and_keep_open();
  }
}

void CheckpointWriter::record(const Batch& batch, std::span<const double> costs) {
  pending_ += batch_line({batch_digest(batch), {costs.begin(), costs.end()}}).dump();
  pending_ += '\n';
}

void CheckpointWriter::write(const TuningResult& state) {
  // One write of whole lines, then a flush: a kill leaves at worst a torn last line.
  pending_ += iteration_line(state).dump();
  pending_ += '\n';
  *out_ << pending_;
  out_->flush();
  pending_.clear();
  if (!*out_) throw RunError("cannot append to checkpoint '" + path_.string() + "'");
}

}  // namespace tuner::app
