// Dumps, for every plant plugin found in the build, its operating-point linearization, LQR
// weights (the lqr plugin's defaults for that plant and a few seeded draws from its box) and our
// solve_care's solution, as JSON on stdout: check_care_against_scipy.py solves the same
// equations with scipy.linalg.solve_continuous_are and compares. A new plant is covered by
// being built, nothing to add here.
#include <Eigen/Core>
#include <cmath>
#include <exception>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "lqr.hpp"
#include "tuner/linear_model.hpp"
#include "tuner/registry.hpp"

namespace {

using nlohmann::json;

json to_json(const Eigen::MatrixXd& M) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) row.push_back(M(i, j));
    rows.push_back(row);
  }
  return rows;
}

// The defaults, then `draws` weight vectors log-uniform in each weight's box (fixed seed).
std::vector<std::vector<double>> weight_cases(const tuner::ParameterList& params, int draws) {
  std::vector<std::vector<double>> cases{tuner::default_values(params)};
  std::mt19937_64 rng(14);
  for (int d = 0; d < draws; ++d) {
    std::vector<double> w;
    for (const tuner::ParameterSpec& p : params) {
      std::uniform_real_distribution<double> u(std::log10(p.lower), std::log10(p.upper));
      w.push_back(std::pow(10.0, u(rng)));
    }
    cases.push_back(w);
  }
  return cases;
}

json plant_cases(const tuner::PluginRegistry& registry, const std::string& name) {
  const auto factory = registry.plant(name);
  const auto plant = tuner::make_plant(factory, tuner::default_values(factory->parameters()));
  const tuner::PlantShape& shape = plant->shape();
  const tuner::LinearModel lin = tuner::operating_point_linearization(*plant);
  const tuner::ParameterList params = tuner::lqr::lqr_parameters(shape);
  json out = json::array();
  int index = 0;
  for (const std::vector<double>& w : weight_cases(params, 4)) {
    const auto n = static_cast<Eigen::Index>(shape.states.size());
    const Eigen::MatrixXd Q = Eigen::Map<const Eigen::VectorXd>(w.data(), n).asDiagonal();
    const Eigen::MatrixXd R = Eigen::MatrixXd::Constant(1, 1, w.back());
    json c{{"plant", name},
           {"case", index++ == 0 ? "defaults" : "draw " + std::to_string(index - 1)},
           {"A", to_json(lin.A)},
           {"B", to_json(lin.B)},
           {"Q", to_json(Q)},
           {"R", to_json(R)}};
    try {
      c["X"] = to_json(tuner::solve_care(lin.A, lin.B, Q, R));
    } catch (const std::exception& e) {
      c["error"] = e.what();
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: care_dump PLUGIN_DIR\n";
    return 2;
  }
  try {
    const tuner::PluginRegistry registry({argv[1]});
    json all = json::array();
    for (const std::string& name : registry.names(tuner::PluginKind::plant))
      for (json& c : plant_cases(registry, name)) all.push_back(std::move(c));
    std::cout << all.dump() << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "care_dump: " << e.what() << "\n";
    return 3;
  }
}
