// A campaign's runner: a grid of independent tuning runs, one report and checkpoint each in the
// output folder, and an index of them rewritten as each run ends (docs/campaigns.md). Each run
// is the engine's tune from a request store: the campaign's options and grid values as JSON
// (Campaign::configure), its outputs as given values.
#include "campaign_run.hpp"

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>

#include "atomic_file.hpp"
#include "campaign_file.hpp"
#include "campaign_lock.hpp"
#include "campaign_queue.hpp"
#include "checkpoint.hpp"
#include "engine.hpp"
#include "report.hpp"
#include "report_file.hpp"
#include "run_identity.hpp"
#include "tune_plan.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"
#include "tuner/version.hpp"

namespace tuner::app {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kIndexSchemaVersion = 1;

// One run as a process runs it: a campaign of that one run (run 0: the campaign's options, the
// run's grid values and their places in the file, the output folder) and the campaign's
// --threads. Made from the run's request, never from the campaign file, so that a worker rank
// needs no campaign file (and rank 0 plans each run from the request it hands out).
struct RequestedRun {
  Campaign campaign;
  std::string threads;  // empty: the options' or tuner's default
};

// Run `i`'s request: its configuration and what it is given, as JSON.
json run_request_json(const Campaign& c, const CampaignOptions& o, std::size_t i) {
  const CampaignRun& run = c.runs[i];
  return {
      {"source", c.source}, {"output", c.output.string()}, {"options", c.options}, {"id", run.id},
      {"grid", run.grid},   {"places", run.places},        {"threads", o.threads}};
}

RequestedRun requested_run(const json& request) {
  RequestedRun r;
  Campaign& c = r.campaign;
  c.source = request.at("source").get<std::string>();
  c.output = request.at("output").get<std::string>();
  c.options = request.at("options");
  CampaignRun run;
  run.id = request.at("id").get<std::string>();
  run.grid = request.at("grid");
  run.places = request.at("places").get<std::vector<std::string>>();
  c.runs.push_back(std::move(run));
  r.threads = request.at("threads").get<std::string>();
  return r;
}

// What a run is given besides its configuration (Campaign::configure): its outputs, quiet, and
// the campaign's --threads, each named as the option it is.
RequestValues given_values(const RequestedRun& r, bool resume) {
  const Campaign& c = r.campaign;
  RequestValues given(tune_options());
  given.set_scalar("report", {c.report_path(0).string(), "--report"});
  given.set_scalar("checkpoint", {c.checkpoint_path(0).string(), "--checkpoint"});
  given.set_flag("quiet", true);
  if (resume) given.set_scalar("resume", {c.checkpoint_path(0).string(), "--resume"});
  if (!r.threads.empty()) given.set_scalar("threads", {r.threads, "--threads"});
  return given;
}

// A run's error as the campaign says it: at the place of the grid value it names (an unknown
// controller 'nope' is grid.controller[1]), else at the run; errors that already name the
// campaign file (its options, a grid value's type) as they are.
UsageError run_error(const Campaign& c, std::size_t i, const std::string& message) {
  if (message.starts_with(c.source)) return UsageError(message);
  const CampaignRun& run = c.runs[i];
  std::size_t entry = 0;
  for (const auto& [axis, value] : run.grid.items()) {
    const std::string& place = run.places[entry++];
    if (value.is_string() &&
        message.find("'" + value.get<std::string>() + "'") != std::string::npos)
      return UsageError(c.source + ": " + place + ": " + message);
  }
  return UsageError(c.source + ": run '" + run.id + "': " + message);
}

// The run's identity (what its checkpoint and report record), from its plan.
RunIdentity plan_run(const RequestedRun& r) {
  PlanHooks hooks;
  hooks.configure = [&](RequestValues& request) { r.campaign.configure(request, 0); };
  try {
    return plan(given_values(r, false), hooks).identity;
  } catch (const UsageError& e) {
    throw run_error(r.campaign, 0, e.what());
  }
}

// Where a run stands before the campaign goes on: done (its report is final), to resume from
// its checkpoint, or to start.
struct RunState {
  json entry;  // its line in the index
  bool done = false;
};

json outcome_of_report(const json& report) {
  json out{{"status", report.at("status")},
           {"evaluations", report.at("evaluations")},
           {"best_cost", report.at("result").at("best").at("cost")}};
  return out;
}

// A report of one of these statuses is the run's last word: a rerun keeps it (a run whose every
// episode failed would fail again).
bool final_status(const json& status) { return status == "completed" || status == "failed"; }

// What a rerun leaves as it is: a run with a final report (not one that failed with an error
// instead, whose `message` the index holds: a rerun tries it again).
bool settled(const json& entry) {
  return final_status(entry["status"]) && !entry.contains("message");
}

// Reads what the output folder already holds of run `i`; refuses (UsageError) a report or
// checkpoint of another run.
RunState run_state(const Campaign& c, std::size_t i, const RunIdentity& planned) {
  RunState state;
  state.entry = {{"id", c.runs[i].id},
                 {"grid", c.runs[i].grid},
                 {"config", planned.report_view().at("config")},
                 {"status", "pending"},
                 {"report", c.report_path(i).filename().string()},
                 {"checkpoint", c.checkpoint_path(i).filename().string()},
                 {"best_cost", nullptr},
                 {"evaluations", nullptr}};
  const fs::path report = c.report_path(i);
  try {
    if (fs::exists(report)) {
      const std::string what = "report '" + report.string() + "'";
      const json doc = read_report(
          report, what,
          {"command", "config", "scenarios", "plugins", "status", "evaluations", "result.best"});
      if (!doc.is_object() || doc.value("command", "") != "tune" || !doc.contains("config") ||
          !doc.contains("plugins") || !doc.contains("result"))
        throw UsageError(what + " is not a tune report (remove it, or give another output " +
                         "folder)");
      if (const auto d = first_difference(report_view(doc), planned.report_view()))
        throw UsageError(what + " is of another run: " + *d);
      if (final_status(doc.at("status"))) {
        state.entry.update(outcome_of_report(doc));
        state.done = true;
      }
    }
    if (!state.done && fs::exists(c.checkpoint_path(i))) {
      check_same_run(read_checkpoint(c.checkpoint_path(i).string()), planned.checkpoint_view());
      state.entry["status"] = "interrupted";  // run_one resumes it
    }
  } catch (const UsageError& e) {
    throw UsageError(c.source + ": run '" + c.runs[i].id + "': " + e.what());
  } catch (const json::exception& e) {
    throw UsageError(c.source + ": run '" + c.runs[i].id + "': report '" + report.string() +
                     "' is not a tune report (" + e.what() + ")");
  }
  return state;
}

// Refuses an output folder that is no folder or holds the index of another campaign.
void check_output_folder(const Campaign& c) {
  const std::string where = c.source + ": output '" + c.output.string() + "'";
  if (fs::exists(c.output) && !fs::is_directory(c.output))
    throw UsageError(where + " is not a folder");
  if (!fs::exists(c.index_path())) return;
  const std::string what = "campaign index '" + c.index_path().string() + "'";
  const json index = read_report(c.index_path(), what, {"command", "campaign"});
  if (!index.is_object() || index.value("command", "") != "campaign" || !index.contains("campaign"))
    throw UsageError(where + ": " + what + " is not a campaign index");
  if (const auto d = first_difference(index["campaign"], c.identity()))
    throw UsageError(where + " holds another campaign: " + *d +
                     " (give another output folder, or run that campaign's file)");
}

json index_json(const Campaign& c, const std::vector<RunState>& runs) {
  json entries = json::array(), left = json::array();
  json counts{{"completed", 0}, {"failed", 0}, {"interrupted", 0}, {"pending", 0}};
  for (const RunState& r : runs) {
    entries.push_back(r.entry);
    const std::string status = r.entry["status"];
    counts[status] = counts[status].get<int>() + 1;
    if (!settled(r.entry)) left.push_back(r.entry["id"]);
  }
  return {{"schema_version", kIndexSchemaVersion},
          {"tool_version", kToolVersion},
          {"command", "campaign"},
          {"campaign", c.identity()},
          {"runs", entries},
          {"counts", counts},
          {"left", left}};
}

void write_index(const Campaign& c, const std::vector<RunState>& runs) {
  AtomicFile file(c.index_path(), "campaign index");
  write_json(file.stream(), index_json(c, runs));
  file.commit();
}

// TUNER_TEST_CAMPAIGN_STOP_AFTER_BATCHES=N: a SIGINT to this process after its N-th evaluated
// batch, counted over the campaign, so a test interrupts a run at a known point;
// TUNER_TEST_CAMPAIGN_STOP_SIGNAL=S sends signal S instead (9: a worker killed inside a run).
// Under mpirun only workers take it: rank 0 runs a lost worker's run again unharmed.
std::uint64_t test_stop_after_batches() {
  const char* rank = std::getenv("OMPI_COMM_WORLD_RANK");
  if (rank && std::string(rank) == "0") return 0;
  const char* text = std::getenv("TUNER_TEST_CAMPAIGN_STOP_AFTER_BATCHES");
  return text ? std::strtoull(text, nullptr, 10) : 0;
}

int test_stop_signal() {
  const char* text = std::getenv("TUNER_TEST_CAMPAIGN_STOP_SIGNAL");
  return text ? std::atoi(text) : SIGINT;
}

// One run, in whichever process the hand-out gives it to: its outcome for the index.
json run_one(const RequestedRun& r, const std::atomic<bool>* stop,
             const std::function<void()>& after_batch) {
  const Campaign& c = r.campaign;
  static std::uint64_t batches = 0;
  static const std::uint64_t stop_after = test_stop_after_batches();
  json report;
  TuneHooks hooks;
  hooks.stop = stop;
  hooks.report = &report;
  hooks.err = &std::cerr;  // a run's warnings
  hooks.configure = [&](RequestValues& request) { c.configure(request, 0); };
  hooks.on_batch = [&after_batch] {
    after_batch();
    if (stop_after > 0 && ++batches == stop_after) std::raise(test_stop_signal());
  };
  try {
    const bool resume = fs::exists(c.checkpoint_path(0));
    tune(given_values(r, resume), hooks);
    json outcome = outcome_of_report(report);
    outcome["resumed"] = resume;  // for the line said as it ends, not for the index
    return outcome;
  } catch (const std::exception& e) {
    return {{"status", "failed"}, {"message", e.what()}};
  }
}

// The campaign as this process reads it, every run checked and planned, and what the output
// folder holds of each, before anything is written.
struct PreparedCampaign {
  Campaign campaign;
  std::vector<json> requests;  // by run: what the run is handed out as (run_request_json)
  std::vector<RunState> runs;
  std::vector<std::size_t> todo;       // the runs not done
  std::unique_ptr<CampaignLock> lock;  // rank 0's, from before it reads what the folder holds
};

// The folder's lock, for the process that writes the folder: taken before what the folder holds
// is read when it exists, else once it is made (lock_output_folder).
void lock_output_folder(PreparedCampaign& p) {
  const Campaign& c = p.campaign;
  if (!p.lock && fs::is_directory(c.output))
    p.lock =
        std::make_unique<CampaignLock>(c.output, c.source + ": output '" + c.output.string() + "'");
}

PreparedCampaign prepare_campaign(const CampaignOptions& o) {
  PreparedCampaign p{read_campaign(o.file), {}, {}, {}, {}};
  Campaign& c = p.campaign;
  if (!o.output.empty()) c.output = o.output;
  // First: a folder another campaign is writing is refused naming that campaign's process,
  // whatever its index says yet.
  lock_output_folder(p);
  check_output_folder(c);
  for (std::size_t i = 0; i < c.runs.size(); ++i) {
    p.requests.push_back(run_request_json(c, o, i));
    p.runs.push_back(run_state(c, i, plan_run(requested_run(p.requests.back()))));
    if (!p.runs.back().done) p.todo.push_back(i);
  }
  return p;
}

void print_run_line(std::ostream& out, const Campaign& c, std::size_t i, const json& outcome,
                    std::size_t ended, bool resumed) {
  out << "campaign: [" << ended << "/" << c.runs.size() << "] " << c.runs[i].id
      << (resumed ? " (from its checkpoint)" : "") << ": " << outcome["status"].get<std::string>();
  if (outcome.contains("best_cost") && outcome["best_cost"].is_number())
    out << ", best cost " << outcome["best_cost"].get<double>();
  if (outcome.contains("message")) out << ": " << outcome["message"].get<std::string>();
  out << std::endl;
}

// The campaign's end on stderr and its exit status: 130 with runs left (interrupted), 3 with
// failed runs, else 0.
int finish(std::ostream& out, std::ostream& err, const CampaignOptions& o, const Campaign& c,
           const std::vector<RunState>& runs) {
  std::size_t left = 0, failed = 0;
  for (const RunState& r : runs) {
    left += !final_status(r.entry["status"]);  // not run to its end: interrupted or pending
    failed += r.entry["status"] == "failed";
  }
  if (left > 0) {
    err << "tuner: campaign interrupted: " << left << " of " << c.runs.size()
        << " runs left (listed in " << c.index_path().string() << "); go on with: tuner campaign "
        << o.file << (o.output.empty() ? "" : " --output " + o.output) << '\n';
    return 130;
  }
  if (failed > 0) {
    err << "tuner: campaign: " << failed << " of " << c.runs.size() << " runs failed (see "
        << c.index_path().string() << ")\n";
    return 3;
  }
  if (!o.quiet)
    out << "campaign: all " << c.runs.size() << " runs done; index " << c.index_path().string()
        << std::endl;
  return 0;
}

}  // namespace

int run_campaign(const CampaignOptions& o, const std::atomic<bool>* stop, std::ostream& out,
                 std::ostream& err) {
  const std::unique_ptr<RunHandOut> hand_out =
      make_run_hand_out(o.worker_timeout_s, o.survive_loss);
  const RunOne run = [&](const json& request) {
    // A run handed out after a stop is not started: it stays pending.
    if (stop && stop->load()) return json{{"status", "pending"}};
    return run_one(requested_run(request), stop, [&] { hand_out->at_work(); });
  };
  if (!hand_out->root()) {
    // A worker rank: every run from the request rank 0 sends (checked and planned before any
    // starts, so that a plugin missing on this node is found then); no campaign file read.
    hand_out->serve(
        [](const json& requests) {
          for (const json& request : requests) (void)plan_run(requested_run(request));
        },
        run);
    return 0;
  }
  PreparedCampaign p = prepare_campaign(o);
  const Campaign& c = p.campaign;
  hand_out->check_workers(p.requests);
  std::error_code error;
  fs::create_directories(c.output, error);
  if (error)
    throw UsageError(c.source + ": output '" + c.output.string() + "' cannot be made (" +
                     error.message() + ")");
  lock_output_folder(p);  // a folder made just now: two campaigns that made it race here
  write_index(c, p.runs);
  if (!o.quiet)
    out << "campaign: " << c.runs.size() << " runs, " << c.runs.size() - p.todo.size()
        << " done before, " << p.todo.size() << " to run; index " << c.index_path().string()
        << std::endl;
  std::size_t ended = c.runs.size() - p.todo.size();
  hand_out->run(
      p.todo, [&](std::size_t i) { return p.requests[i]; }, run,
      [&](std::size_t i, const json& outcome) {
        if (outcome["status"] == "pending") return;  // not started: the index says so already
        json entry = outcome;
        const bool resumed = entry.value("resumed", false);
        entry.erase("resumed");
        p.runs[i].entry.erase("message");  // a failure's, from before this run
        p.runs[i].entry.update(entry);
        write_index(c, p.runs);
        ++ended;
        if (!o.quiet) print_run_line(out, c, i, entry, ended, resumed);
      });
  for (const std::string& w : hand_out->loss_warnings()) err << "tuner: warning: " << w << '\n';
  return finish(out, err, o, c, p.runs);
}

}  // namespace tuner::app
