#pragma once
// JSON pieces shared by the tuning report and the simulation summary (docs/report.md).
#include <cstddef>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "tuner/constraint.hpp"
#include "tuner/episode.hpp"
#include "tuner/parameter.hpp"
#include "tuner/registry.hpp"

namespace tuner::app {

inline constexpr int kReportSchemaVersion = 1;

nlohmann::json metrics_json(const EpisodeMetrics& metrics);
nlohmann::json episode_json(const EpisodeResult& result);
nlohmann::json scenario_json(const Scenario& scenario);
nlohmann::json gains_json(const ParameterList& params, std::span<const double> values);
nlohmann::json parameters_json(const ParameterList& params);
nlohmann::json plugin_json(const PluginInfo& info);
// Each constraint that applies to the scenario, on this episode: text, value (null for a step
// that never settled), counted value, violation and whether it holds. An episode that fell
// holds none.
nlohmann::json constraints_json(std::span<const Constraint> constraints,
                                const EpisodeResult& episode, const Scenario& scenario);
// One line of the run's summary for an entry of constraints_json: "step: max_abs_theta 0.41
// breaks max_abs_theta<=0.3 by 0.11 (37 % of the bound)", or "... holds (bound 0.3)".
std::string constraint_line(const nlohmann::json& entry, const std::string& scenario, bool upright);

// Keeps every `stride`-th sample of an episode, and always the last one.
class TrajectoryRecorder final : public TrajectorySink {
 public:
  explicit TrajectoryRecorder(std::size_t stride = 1) : stride_(stride == 0 ? 1 : stride) {}
  void record(double t, const State& s, double voltage, const Reference& ref,
              double force) override;
  void finish();  // appends the last sample if the stride skipped it
  nlohmann::json to_json() const;
  // The CSV's columns, by name, in the CSV's order.
  std::vector<std::pair<std::string, std::vector<double>>> columns() const;
  void write_csv(std::ostream& out) const;

 private:
  struct Row {
    double t;
    State s;
    double u, x_ref, x_ref_dot, force;
  };
  std::size_t stride_;
  std::size_t count_ = 0;
  std::vector<Row> rows_;
  Row last_{};
  bool last_kept_ = true;
};

// Stride that keeps at most `max_points` samples of an episode of `steps` steps.
std::size_t decimation_stride(std::size_t steps, std::size_t max_points);

// JSON with doubles at full precision (nlohmann prints round-trip precision already).
void write_json(std::ostream& out, const nlohmann::json& doc);

}  // namespace tuner::app
