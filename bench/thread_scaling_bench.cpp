// Whole tuning runs on 1 and 2 threads, in pairs (issue 31): the paper-size ISMC run on lanes
// (`tuner --optimizer mpso --controller ismc --scenario step --seed 1`, 630 evaluations) and the
// default run (MCS on MISMC, scalar, 1,025 evaluations), each run as the command runs it (plugins
// loaded, problem built, search, re-simulation of the best, report written to a file), in this
// process. Publishes the medians of each run's wall time and of its parts, from the report's
// timing (setup_s, wall_s and evaluation_s of the search, best_s) and, for the report's writing,
// what is left of the command's time, and the median ratios 1 thread / 2 threads of the whole
// command and of the search alone.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "engine.hpp"
#include "request_options.hpp"

namespace tuner::bench {
namespace {

// One run's wall times, in s.
struct RunTimes {
  double command = 0.0;                                              // tune, start to end
  double setup = 0.0;                                                // timing.setup_s
  double search = 0.0;                                               // timing.wall_s
  double evaluation = 0.0;                                           // timing.evaluation_s
  double best = 0.0;                                                 // timing.best_s
  double report() const { return command - setup - search - best; }  // the report and summary
};

// The run `tuner OPTIONS --threads N --quiet --report FILE` (OPTIONS: a config file's keys) as
// the engine runs it for the command, with no summary shown (the suite's JSON goes to stdout).
RunTimes run_command(const nlohmann::json& options, int threads, const std::string& report) {
  app::RequestValues given(app::tune_options());
  given.load_config(options, "benchmark options");
  given.load_value("threads", threads, "benchmark threads");
  given.load_value("quiet", true, "benchmark quiet");
  given.load_value("report", report, "benchmark report");
  nlohmann::json doc;
  app::TuneHooks hooks;
  hooks.report = &doc;
  RunTimes t;
  int status = 0;
  t.command = wall_seconds([&] { status = app::tune(given, hooks); });
  if (status != 0) throw std::runtime_error("tuner exited with status " + std::to_string(status));
  const nlohmann::json& timing = doc.at("timing");
  t.setup = timing.at("setup_s").get<double>();
  t.search = timing.at("wall_s").get<double>();
  t.evaluation = timing.at("evaluation_s").get<double>();
  t.best = timing.at("best_s").get<double>();
  return t;
}

void publish_parts(benchmark::State& state, const std::string& prefix,
                   const std::vector<RunTimes>& runs) {
  std::map<std::string, std::vector<double>> parts;
  for (const RunTimes& r : runs) {
    parts["command"].push_back(r.command);
    parts["setup"].push_back(r.setup);
    parts["search"].push_back(r.search);
    parts["search_serial"].push_back(r.search - r.evaluation);
    parts["best"].push_back(r.best);
    parts["report"].push_back(r.report());
  }
  for (auto& [name, values] : parts) state.counters[prefix + name + "_ms"] = 1e3 * median(values);
}

void BM_RunScaling(benchmark::State& state, const nlohmann::json& options) {
  const std::string report = (std::filesystem::temp_directory_path() /
                              ("tuner-bench-scaling-" + std::to_string(::getpid()) + ".json"))
                                 .string();
  std::vector<RunTimes> one, two;
  const OtherLoad others;
  for (auto _ : state) {
    for (std::size_t p = 0; p < settings().pairs; ++p) {
      one.push_back(run_command(options, 1, report));
      two.push_back(run_command(options, 2, report));
    }
  }
  std::filesystem::remove(report);
  state.counters["other_processes_cores"] = others.cores();
  std::vector<double> ratio_command, ratio_search;
  for (std::size_t i = 0; i < one.size(); ++i) {
    ratio_command.push_back(one[i].command / two[i].command);
    ratio_search.push_back(one[i].search / two[i].search);
  }
  state.counters["speedup_command"] = median(ratio_command);
  state.counters["speedup_search"] = median(ratio_search);
  state.counters["pairs"] = static_cast<double>(one.size());
  publish_parts(state, "threads_1_", one);
  publish_parts(state, "threads_2_", two);
}

const bool registered = [] {
  if (has_controller("ismc"))
    run_once(benchmark::RegisterBenchmark(
        "BM_RunScaling/mpso_ismc_step_seed1", BM_RunScaling,
        nlohmann::json{
            {"optimizer", "mpso"}, {"controller", "ismc"}, {"scenario", "step"}, {"seed", 1}}));
  if (has_controller("mismc"))
    run_once(benchmark::RegisterBenchmark("BM_RunScaling/default", BM_RunScaling,
                                          nlohmann::json::object()));
  return true;
}();

}  // namespace
}  // namespace tuner::bench
