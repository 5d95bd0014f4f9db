#include "verification.hpp"

#include <cmath>
#include <sstream>

#include "report.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"
#include "tuner/scenario.hpp"

namespace tuner::app {

namespace {

using nlohmann::json;

// Six significant digits, as the summary prints times ("10.6 s").
std::string time_text(double t) {
  std::ostringstream out;
  out << t;
  return out.str();
}

std::string tracked_unit(const PlantShape& shape) {
  return with_unit(shape.states.at(shape.tracked_state).unit);
}

}  // namespace

VerifyOptions verify_options(const RequestValues& request) {
  VerifyOptions options;
  options.required = request.flag("require-verified");
  if (const auto h = request.scalar("verify-horizon")) {
    const double v = parse_number(h->text, h->where);
    if (!(v >= 0.0) || !std::isfinite(v))
      throw UsageError(h->where + " " + h->text +
                       ": must be 0 (no verification) or a positive number of seconds");
    options.horizon_s = v;
  }
  return options;
}

void check_verify_horizon(const VerifyOptions& options, std::span<const Scenario> scenarios) {
  if (options.horizon_s && *options.horizon_s == 0.0) return;
  for (const Scenario& scenario : scenarios) {
    Scenario longer = scenario;
    longer.duration = options.horizon_s.value_or(kVerifyEpisodes * scenario.duration);
    validate(longer, "--verify-horizon (scenario '" + scenario.name + "')");
  }
}

Verdict judge_episode(const EpisodeResult& episode, const Scenario& scenario,
                      std::span<const Constraint> constraints, const PlantShape& shape) {
  Verdict v;
  v.completed = episode.status == EpisodeStatus::completed;
  v.settled = v.completed && episode.metrics.settled == 1.0;
  if (!constraints.empty()) v.constraints = constraints_json(constraints, episode, scenario);
  std::vector<std::string> failures;
  if (episode.status == EpisodeStatus::fell || episode.status == EpisodeStatus::non_finite)
    failures.push_back(end_phrase(episode, shape) + " at t = " + time_text(episode.end_time) +
                       " s");
  else if (episode.status == EpisodeStatus::failed)
    failures.push_back("the episode failed: " + episode.message);
  if (v.completed && !v.settled) {
    const TailWindow tail = tail_window(scenario, shape);
    failures.push_back("it does not stay settled over t >= " + time_text(tail.start) +
                       " s: |e| reaches " + short_number(episode.metrics.tail_abs_error) +
                       tracked_unit(shape) + " (band " + short_number(tail.band) +
                       tracked_unit(shape) + ")");
  }
  if (v.completed)
    for (const json& k : v.constraints)
      if (!k["holds"].get<bool>())
        failures.push_back("it breaks " + k["constraint"].get<std::string>() + " (" +
                           k["metric"].get<std::string>() + " " +
                           (k["value"].is_null() ? std::string("never settles")
                                                 : short_number(k["value"].get<double>())) +
                           ")");
  for (const std::string& f : failures) v.failure += (v.failure.empty() ? "" : "; ") + f;
  v.holds = failures.empty();
  return v;
}

json verdict_json(const Verdict& verdict, const Scenario& scenario, const PlantShape& shape) {
  const TailWindow tail = tail_window(scenario, shape);
  json j{{"holds", verdict.holds},     {"completed", verdict.completed},
         {"settled", verdict.settled}, {"tail_start", tail.start},
         {"settling_band", tail.band}, {"constraints", verdict.constraints}};
  if (!verdict.holds) j["failure"] = verdict.failure;
  return j;
}

bool Verification::holds() const {
  if (skipped) return false;
  for (const Verdict& v : verdicts)
    if (!v.holds) return false;
  return true;
}

Verification start_verification(const EvaluationProblem& searched, const VerifyOptions& options) {
  Verification out;
  out.horizon_s = options.horizon_s;
  if (options.horizon_s && *options.horizon_s == 0.0) return out;
  out.skipped = false;
  for (const ScenarioCase& c : searched.cases) {
    Scenario longer = c.scenario;
    longer.duration = options.horizon_s.value_or(kVerifyEpisodes * c.scenario.duration);
    out.scenarios.push_back(std::move(longer));
  }
  out.episodes.resize(out.scenarios.size());
  out.verdicts.resize(out.scenarios.size());
  return out;
}

void verify_scenario(Verification& verification, const EvaluationProblem& searched,
                     std::span<const double> free_gains, std::size_t j, const PlantShape& shape) {
  ScenarioCase longer = searched.cases[j];
  longer.scenario = verification.scenarios[j];
  verification.episodes[j] = evaluate_episode(searched, free_gains, longer);
  verification.verdicts[j] = judge_episode(verification.episodes[j], longer.scenario,
                                           searched.objective.constraints, shape);
}

Verification verify_result(const EvaluationProblem& searched, std::span<const double> free_gains,
                           const PlantShape& shape, const VerifyOptions& options) {
  Verification out = start_verification(searched, options);
  for (std::size_t j = 0; j < out.scenarios.size(); ++j)
    verify_scenario(out, searched, free_gains, j, shape);
  return out;
}

json verification_json(const Verification& v, const PlantShape& shape) {
  json scenarios = json::object();
  for (std::size_t j = 0; j < v.scenarios.size(); ++j) {
    json entry = episode_json(v.episodes[j], shape);
    entry["horizon"] = v.scenarios[j].duration;
    entry.update(verdict_json(v.verdicts[j], v.scenarios[j], shape));
    scenarios[v.scenarios[j].name] = std::move(entry);
  }
  return {{"skipped", v.skipped},
          {"horizon_s", v.horizon_s ? json(*v.horizon_s) : json(nullptr)},
          {"episodes", v.horizon_s ? json(nullptr) : json(kVerifyEpisodes)},
          {"holds", v.skipped ? json(nullptr) : json(v.holds())},
          {"scenarios", scenarios}};
}

namespace {

std::string horizon_text(const Verification& v) {
  if (v.horizon_s) return time_text(*v.horizon_s) + " s";
  if (v.scenarios.empty()) return "3 episodes";
  bool same = true;
  for (const Scenario& s : v.scenarios) same = same && s.duration == v.scenarios[0].duration;
  return same ? time_text(v.scenarios[0].duration) + " s (3 episodes)" : "3 episodes";
}

}  // namespace

std::string verification_line(const Verification& v) {
  if (v.skipped) return "verification: skipped (--verify-horizon 0)";
  const std::string head = "verification over " + horizon_text(v) + ": ";
  if (v.holds())
    return head + "holds in every scenario (completed, settled, every constraint kept)";
  std::string failing;
  for (std::size_t j = 0; j < v.verdicts.size(); ++j)
    if (!v.verdicts[j].holds)
      failing += (failing.empty() ? "'" : ", '") + v.scenarios[j].name + "'";
  return head + "does NOT hold in scenario " + failing + " (warnings below)";
}

std::vector<std::string> verification_warnings(const Verification& v) {
  std::vector<std::string> out;
  for (std::size_t j = 0; j < v.verdicts.size(); ++j)
    if (!v.verdicts[j].holds)
      out.push_back("verification over " + time_text(v.scenarios[j].duration) + " s: scenario '" +
                    v.scenarios[j].name + "': " + v.verdicts[j].failure);
  return out;
}

}  // namespace tuner::app
