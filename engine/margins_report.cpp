#include "margins_report.hpp"

#include <cmath>
#include <exception>

#include "margin_constraints.hpp"
#include "report.hpp"

namespace tuner::app {

namespace {

using nlohmann::json;

json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json matrix_json(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

std::string db_text(double db) {
  if (std::isinf(db)) return db > 0 ? "+inf dB" : "-inf dB";
  // Appended, not "+" + a temporary: GCC 12's -Wrestrict misreads the latter.
  std::string text = db > 0 ? "+" : "";
  text += short_number(db);
  text += " dB";
  return text;
}

}  // namespace

ResultStability result_stability(const EvaluationProblem& problem, std::span<const double> gains) {
  ResultStability out;
  if (!problem.model || problem.cases.empty()) return out;
  const ControllerSetup setup{problem.model.get(), problem.cases.front().scenario.dt,
                              &problem.model->shape()};
  try {
    out.controller = problem.controller->linearization(gains, setup);
    out.offered = out.controller.has_value();
    if (!out.offered) return out;
    out.plant = operating_point_linearization(*problem.model);
    out.margins = stability_margins(close_loop(out.plant, *out.controller, "the controller"));
  } catch (const std::exception& e) {
    out.offered = true;
    out.error = e.what();
  }
  return out;
}

json stability_json(const ResultStability& s, std::span<const Constraint> constraints) {
  json j = {{"offered", s.offered}};
  if (!constraints.empty()) {
    json list = json::array();
    for (const Constraint& k : constraints) {
      const ConstraintCheck check = check_margin_constraint(k, s.margins);
      list.push_back({{"constraint", k.text},
                      {"metric", k.metric},
                      {"bound", k.bound},
                      {"value", finite_or_null(check.value)},
                      {"violation", check.violation},
                      {"holds", check.holds}});
    }
    j["constraints"] = list;
  }
  if (!s.error.empty()) j["error"] = s.error;
  if (!s.margins) return j;
  const StabilityMargins& m = *s.margins;
  j["spectral_abscissa"] = m.spectral_abscissa;
  j["gain_margin_db"] = {{"upper", finite_or_null(m.gain_margin_upper_db)},
                         {"lower", finite_or_null(m.gain_margin_lower_db)}};
  j["phase_margin_deg"] = finite_or_null(m.phase_margin_deg);
  j["disk_margin"] = m.disk_margin;
  const ControllerLinearization& c = *s.controller;
  j["linearization"] = {
      {"plant", {{"A", matrix_json(s.plant.A)}, {"B", matrix_json(s.plant.B)}}},
      {"controller", {{"order", c.order}, {"Ac", c.Ac}, {"Bc", c.Bc}, {"Cc", c.Cc}, {"Dc", c.Dc}}}};
  return j;
}

std::string stability_line(const ResultStability& s) {
  if (!s.offered) return "stability margins: the controller offers no linearization";
  if (!s.margins) return "stability margins: the linearization failed: " + s.error;
  const StabilityMargins& m = *s.margins;
  std::string line = "stability at the operating point: spectral abscissa " +
                     short_number(m.spectral_abscissa) + " 1/s";
  if (!m.stable()) return line + " (the linearized closed loop is unstable: every margin 0)";
  return line + ", gain margin " + db_text(m.gain_margin_lower_db) + " / " +
         db_text(m.gain_margin_upper_db) + ", phase margin " +
         (std::isfinite(m.phase_margin_deg) ? short_number(m.phase_margin_deg) + " deg"
                                            : std::string("inf (|L| never crosses 1)")) +
         ", disk margin " + short_number(m.disk_margin);
}

}  // namespace tuner::app
