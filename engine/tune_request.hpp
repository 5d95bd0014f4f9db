#pragma once
// The tune request, typed: every option of `tuner tune` resolved from the values given (a
// request store: the command line, a config file, keywords, a campaign's entry, a checkpoint's
// configuration), each default inline, each value checked where it can be without the plugins.
// validate() lists every problem of a store, each naming its value and where it came from;
// resolve_tune_request() throws the first of them, in the same order, so the command's one-line
// errors are those of the list's first line.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gain_layout.hpp"
#include "mpi_run.hpp"
#include "plant_variations.hpp"
#include "problem_builder.hpp"
#include "request_options.hpp"
#include "request_steps.hpp"
#include "request_values.hpp"
#include "tuner/constraint.hpp"
#include "verification.hpp"

namespace tuner::app {

struct TuneRequest {
  ProblemSpec spec;
  std::string optimizer_name;
  std::string cost_text;
  std::vector<BoundSetting> bounds;
  std::vector<FixSetting> fixed;
  std::vector<ScaleSetting> scales;
  std::vector<NamedNumber> options;
  std::vector<std::string> constraint_sources;  // where each objective constraint came from
  std::vector<Constraint> margin_constraints;   // on the stability margins (margin_constraints.hpp)
  std::vector<std::string> margin_sources;      // where each came from
  std::string cost_where;                       // where the cost came from
  // A cost or constraint refused before the plant was known: parsed again against the plant's
  // metrics (check_metric_names), so that the refusal lists the names it really has.
  std::vector<Given> unparsed_costs, unparsed_constraints;
  std::string unparsed_error;
  bool warm_start = true;  // the defaults are a starting candidate
  std::vector<Given> initial;
  std::optional<Given> initial_from;
  std::optional<std::uint64_t> iterations, population, max_evaluations;
  std::string max_evaluations_where = "--max-evaluations";  // or a config file's key
  std::optional<double> target_cost;
  double time_limit = 0.0;
  std::uint64_t seed = kDefaultSeed;
  int threads = 0;
  std::string evaluator = "tbb";  // tbb or mpi
  std::string evaluator_where = "--evaluator";
  MpiOptions mpi;
  bool lanes = true;  // lane groups where the plant and the controller offer them
  std::string report_path = "tuner-report.json";
  std::string checkpoint_path;  // empty: none
  bool quiet = false;
  std::vector<std::string> plugin_dirs;
  std::optional<std::string> samples;                       // as given: a count, or "all"
  std::size_t trajectory_points = kReportTrajectoryPoints;  // 0: every step
  VerifyOptions verify;  // the best gains over a longer horizon, after the search
  VaryOptions vary;      // plant uncertainty: the sets every scenario runs on
};

// Every problem of `given` as a tune request, in option order; empty when it resolves.
std::vector<std::string> validate(const RequestValues& given);

// The typed request; throws the first problem validate() lists, or with Problems::every all of
// them, one per line (UsageError).
TuneRequest resolve_tune_request(const RequestValues& given, Problems problems = Problems::first);

// The request in the config schema (the long options as keys, as a config file holds them):
// identity_json, then how this process runs it (threads, the evaluator and its MPI settings,
// report, checkpoint, quiet). tune_request_from_json(to_json(r)) resolves to r again.
nlohmann::json to_json(const TuneRequest& request);
// The options that make the run what it is, as given: what a report's "config" records before
// planning fills in the optimizer's options, the whole box, the iterations and population and
// the starting rows (config_json in tune_run.cpp).
nlohmann::json identity_json(const TuneRequest& request);
// A config object read as a config file is (`where` names it in errors), resolved.
TuneRequest tune_request_from_json(const nlohmann::json& doc, const std::string& where);

}  // namespace tuner::app
