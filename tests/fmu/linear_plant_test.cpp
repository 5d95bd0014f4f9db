// A linear model from a file: its derivative is A s + B u and its linearization A and B exactly;
// a discrete one steps s[k+1] = A s[k] + B u[k]; bad matrices are refused naming the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tuner/error.hpp"
#include "tuner/linear_model.hpp"
#include "tuner/registry.hpp"

namespace tuner {
namespace {

std::string write_model(const std::string& name, const std::string& text) {
  const std::string path = TUNER_TEST_BINARY_DIR "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(LinearPlant, DerivativeAndLinearizationAreTheMatrices) {
  const PluginRegistry registry({TUNER_TEST_PLUGIN_DIR});
  const auto f = registry.plant(write_model(
      "lin2.json", R"({"A": [[0, 1], [-3, -0.7]], "B": [[0], [2]], "C": [[1, 0]], "D": [[0]],
                      "states": [{"name": "x", "unit": "m"}, "v"], "inputs": ["F"],
                      "operating_point": {"state": {"x": 1.3, "v": -0.2}, "input": 0.7}})"));
  EXPECT_EQ(f->shape().states[0].unit, "m");
  EXPECT_EQ(f->shape().input.name, "F");
  const auto plant = make_plant(f, default_values(f->parameters()));
  const State d = plant->derivative(State{0.5, -1.0}, {3.0, 0.0});
  EXPECT_DOUBLE_EQ(d[0], -1.0);
  EXPECT_DOUBLE_EQ(d[1], -3.0 * 0.5 + 0.7 + 2.0 * 3.0);
  const LinearModel lin = operating_point_linearization(*plant);
  // Exact, not differenced: away from 0 central differences round in the last digits.
  EXPECT_EQ(lin.A(1, 0), -3.0);
  EXPECT_EQ(lin.A(1, 1), -0.7);
  EXPECT_EQ(lin.B(1), 2.0);
}

TEST(LinearPlant, DiscreteModelStepsByItsMatricesAtItsStep) {
  const PluginRegistry registry({TUNER_TEST_PLUGIN_DIR});
  const auto f = registry.plant(
      write_model("lin-d.json", R"({"A": [[1, 0.1], [0, 0.9]], "B": [[0], [0.1]], "dt": 0.1})"));
  const auto plant = make_plant(f, default_values(f->parameters()));
  const State next = plant->step(State{1.0, 2.0}, {1.0, 0.0}, 0.1);
  EXPECT_DOUBLE_EQ(next[0], 1.2);
  EXPECT_DOUBLE_EQ(next[1], 1.9);
  EXPECT_THROW(plant->step(State{1.0, 2.0}, {1.0, 0.0}, 0.01), UsageError);
  EXPECT_THROW(plant->derivative(State{1.0, 2.0}, {1.0, 0.0}), UsageError);
}

TEST(LinearPlant, BadMatricesAreRefusedNamingTheKey) {
  const PluginRegistry registry({TUNER_TEST_PLUGIN_DIR});
  const auto message = [&](const std::string& name, const std::string& text) {
    try {
      registry.plant(write_model(name, text));
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("b1.json", R"({"A": [[0, 1], [0, 0]], "B": [[0], [1], [2]]})")
                .find("B must have 2 rows"),
            std::string::npos);
  EXPECT_NE(message("b2.json", R"({"A": [[0, 1], [0]], "B": [[0], [1]]})")
                .find("A row 1 has 1 columns, expected 2"),
            std::string::npos);
  EXPECT_NE(message("b3.json", R"({"A": [[0, 1e999], [0, 0]], "B": [[0], [1]]})")
                .find("number overflow"),  // JSON has no infinity: an overflow is refused
            std::string::npos);
  EXPECT_NE(message("b4.json", R"({"A": [[0, 1], [0, 0]], "B": [[], []]})").find("no input"),
            std::string::npos);
}

}  // namespace
}  // namespace tuner
