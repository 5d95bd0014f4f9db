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

// Metric names follow the plant: ise_<watched state>, max_abs_<watched state> (objective.hpp).
nlohmann::json metrics_json(const EpisodeMetrics& metrics, const PlantShape& shape);
nlohmann::json episode_json(const EpisodeResult& result, const PlantShape& shape);
// How an episode that fell or turned non-finite ended, as the messages say it: "the plant fell",
// "the plant hit the magnet", "the state became non-finite".
std::string end_phrase(const EpisodeResult& result, const PlantShape& shape);
nlohmann::json scenario_json(const Scenario& scenario, const PlantShape& shape);
// The plant's shape: dimension, states with units, input, tracked output, terminal condition,
// scenarios (the generic ones and the plant's own).
nlohmann::json shape_json(const PlantShape& shape);
nlohmann::json gains_json(const ParameterList& params, std::span<const double> values);
nlohmann::json parameters_json(const ParameterList& params);
nlohmann::json plugin_json(const PluginInfo& info);
// Each constraint that applies to the scenario, on this episode: text, value (null for a step
// that never settled), counted value, violation and whether it holds. An episode that fell
// holds none.
nlohmann::json constraints_json(std::span<const Constraint> constraints,
                                const EpisodeResult& episode, const Scenario& scenario);
// One line of the run's summary for an entry of constraints_json: "step: max_abs_u 41
// breaks max_abs_u<=30 by 11 (37 % of the bound)", or "... holds (bound 30)"; for an episode
// that did not complete, it says how it ended (end_verb: the end condition's what, "became
// non-finite").
std::string constraint_line(const nlohmann::json& entry, const std::string& scenario,
                            const EpisodeResult& episode, const PlantShape& shape);

// Text for a person, units from the plant's shape: " m" (or "" for no unit; squared_unit of
// metric_table.hpp squares one), "max |theta| 0.375 rad".
std::string with_unit(const std::string& unit);
// Four significant digits: a summary line for a person (the report keeps every digit).
std::string short_number(double v);
std::string watched_peak(const EpisodeMetrics& metrics, const PlantShape& shape);

// Keeps every `stride`-th sample of an episode, and always the last one. Columns: t, the
// plant's states by name, u (the input applied), <y>_ref, e_<y>, <y>_ref_dot for the tracked
// state y, and the disturbance.
class TrajectoryRecorder final : public TrajectorySink {
 public:
  explicit TrajectoryRecorder(const PlantShape& shape, std::size_t stride = 1)
      : shape_(shape), stride_(stride == 0 ? 1 : stride) {}
  void record(double t, const State& s, double u, const Reference& ref,
              double disturbance) override;
  void finish();  // appends the last sample if the stride skipped it
  nlohmann::json to_json() const;
  // The CSV's columns, by name, in the CSV's order.
  std::vector<std::pair<std::string, std::vector<double>>> columns() const;
  void write_csv(std::ostream& out) const;

 private:
  struct Row {
    double t;
    State s;
    double u, ref, ref_rate, disturbance;
  };
  PlantShape shape_;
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
