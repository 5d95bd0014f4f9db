// The metric table is the one list of metrics: the cost names, the report's metrics objects and
// docs/report.md's table all follow it, and a plant whose watched-state metric would take a
// fixed metric's name is refused.
#include "tuner/metric_table.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "report.hpp"
#include "tuner/error.hpp"
#include "tuner/objective.hpp"

namespace tuner {
namespace {

// A position-and-tilt plant that falls on `watched`.
PlantShape shape_watching(const std::string& watched) {
  PlantShape s;
  s.states = {{"x", "m", ""}, {"x_dot", "m/s", ""}, {watched, "rad", ""}, {"w_dot", "rad/s", ""}};
  s.input = {"Va", "V", ""};
  s.tracked_state = 0;
  s.terminal = TerminalCondition{2, "fall", "fell"};
  s.operating_point = State(4);
  return s;
}

// Every field of EpisodeMetrics a different value, so a metric that reads the wrong one shows.
EpisodeMetrics distinct_metrics() {
  EpisodeMetrics m;
  m.ise = 1, m.iae = 2, m.itae = 3, m.ise_watched = 4, m.settling_time = 5, m.overshoot = 6;
  m.max_abs_watched = 7, m.control_effort = 8, m.max_abs_u = 9, m.max_abs_u_commanded = 10;
  m.total_variation_u = 11, m.final_abs_error = 12, m.tail_abs_error = 13, m.settled = 14;
  return m;
}

// What each metric of distinct_metrics() must read, by its name in the report and in a cost
// (watched state theta): written from EpisodeMetrics's fields, not from the table, so a row that
// reads another row's field shows.
const std::map<std::string, double> kExpected{{"ise", 1},
                                              {"iae", 2},
                                              {"itae", 3},
                                              {"ise_theta", 4},
                                              {"settling_time", 5},
                                              {"overshoot", 6},
                                              {"max_abs_theta", 7},
                                              {"control_effort", 8},
                                              {"max_abs_u", 9},
                                              {"max_abs_u_commanded", 10},
                                              {"total_variation_u", 11},
                                              {"final_abs_error", 12},
                                              {"tail_abs_error", 13},
                                              {"settled", 14}};

TEST(MetricTable, EachMetricReadsItsOwnField) {
  const EpisodeMetrics m = distinct_metrics();
  std::set<std::string> names;
  for (const MetricInfo& metric : metric_table()) {
    const std::string name = metric_name(metric, "theta");
    ASSERT_EQ(find_metric(name), &metric) << name;
    ASSERT_TRUE(kExpected.count(name)) << name << " is not a field of EpisodeMetrics";
    EXPECT_EQ(metric_value(m, name), kExpected.at(name)) << name << " reads another field";
    names.insert(name);
  }
  EXPECT_EQ(names.size(), kExpected.size());  // every field of EpisodeMetrics has its metric
}

TEST(MetricTable, CostNamesAndReportKeysAreTheTable) {
  const PlantShape shape = shape_watching("theta");
  const std::vector<std::string> names = cost_metric_names("theta");
  ASSERT_EQ(names.size(), metric_table().size());
  const nlohmann::json j = app::metrics_json(distinct_metrics(), shape);
  ASSERT_EQ(j.size(), names.size());
  for (const std::string& name : names) {
    ASSERT_TRUE(j.contains(name)) << name;
    ASSERT_TRUE(kExpected.count(name)) << name;
    EXPECT_EQ(j[name].get<double>(), kExpected.at(name)) << name;
  }
  // A step-only metric that is missing is null in the report, its when_missing in a cost.
  EpisodeMetrics unsettled = distinct_metrics();
  unsettled.settling_time.reset();
  EXPECT_TRUE(app::metrics_json(unsettled, shape)["settling_time"].is_null());
  EXPECT_EQ(metric_value(unsettled, "settling_time"), HUGE_VAL);
}

TEST(MetricTable, UnitsFollowThePlant) {
  const PlantShape shape = shape_watching("theta");
  EXPECT_EQ(metric_unit(*find_metric("ise"), shape), "m^2 s");
  EXPECT_EQ(metric_unit(*find_metric("itae"), shape), "m s^2");
  EXPECT_EQ(metric_unit(*find_metric("ise_theta"), shape), "rad^2 s");
  EXPECT_EQ(metric_unit(*find_metric("control_effort"), shape), "V^2 s");
  EXPECT_EQ(metric_unit(*find_metric("overshoot"), shape), "%");
  PlantShape unitless = shape;
  unitless.states[0].unit = "";
  unitless.input.unit = "m/s";
  EXPECT_EQ(metric_unit(*find_metric("ise"), unitless), "s");
  EXPECT_EQ(metric_unit(*find_metric("final_abs_error"), unitless), "");
  EXPECT_EQ(metric_unit(*find_metric("control_effort"), unitless), "(m/s)^2 s");
}

TEST(MetricTable, WatchedStateNamedLikeAFixedMetricIsRefused) {
  for (const std::string watched : {"u", "u_commanded"}) {
    try {
      validate(shape_watching(watched), "plant 'p'");
      ADD_FAILURE() << watched << " was accepted";
    } catch (const UsageError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("plant 'p': the watched state '" + watched + "' would report max_abs_" +
                          watched),
                std::string::npos)
          << what;
      EXPECT_EQ(what.find('\n'), std::string::npos);
    }
  }
  EXPECT_NO_THROW(validate(shape_watching("theta"), "plant 'p'"));
  EXPECT_NO_THROW(validate(shape_watching("uu"), "plant 'p'"));
}

// docs/report.md's rows for the metrics, as the table renders them: `name` (ise_<w> for the
// watched state's), the unit in [e], [w], [u], the description with markdown's pipes escaped.
std::vector<std::string> rendered_rows() {
  std::vector<std::string> rows;
  for (const MetricInfo& metric : metric_table()) {
    std::string text;
    for (char c : metric.description) text += c == '|' ? std::string("\\|") : std::string(1, c);
    rows.push_back("| `" + metric_name(metric, "<w>") + "` | " + std::string(metric.unit) + " | " +
                   text + " |");
  }
  return rows;
}

TEST(MetricTable, DocsReportTableIsTheTable) {
  std::ifstream in(std::string(TUNER_TEST_SOURCE_DIR) + "/docs/report.md");
  ASSERT_TRUE(in) << "cannot read docs/report.md";
  std::set<std::string> names;
  for (const MetricInfo& metric : metric_table()) names.insert(metric_name(metric, "<w>"));
  std::vector<std::string> documented;
  for (std::string line; std::getline(in, line);) {
    if (!line.starts_with("| `")) continue;
    const std::size_t end = line.find('`', 3);
    if (end != std::string::npos && names.count(line.substr(3, end - 3)))
      documented.push_back(line);
  }
  const std::vector<std::string> expected = rendered_rows();
  std::string want;
  for (const std::string& row : expected) want += row + "\n";
  EXPECT_EQ(documented, expected) << "docs/report.md's metric rows differ from the metric table "
                                     "(core/src/metric_table.cpp); they should read:\n"
                                  << want;
}

}  // namespace
}  // namespace tuner
