// Plants that do not rest at zero: the generic and own scenarios moved to the operating point and
// scaled by the default step, the terminal windows as numbers and their refusals, the shape's
// refusals of a bad default step or window.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "tuner/error.hpp"
#include "tuner/plant.hpp"
#include "tuner/scenario.hpp"

namespace tuner {
namespace {

// A maglev-like shape: the gap z tracked, 10 mm at rest, a 2 mm default step toward zero, two
// one-sided windows on z.
PlantShape levitated() {
  PlantShape s;
  s.states = {{"z", "m", ""}, {"z_dot", "m/s", ""}, {"i", "A", ""}};
  s.input = {"u", "V", ""};
  s.operating_point = State{0.01, 0.0, 1.0};
  s.operating_input = 10.0;
  s.terminal_windows = {{0, "z_min", "", "hit the magnet"}, {0, "", "z_max", "dropped"}};
  s.default_step = -0.002;
  PlantScenario load;
  load.name = "load";
  s.scenarios = {load};  // its reference: the default, one default step at t = 0
  return s;
}

const std::vector<std::string> kNames{"z_min", "z_max"};

std::string refusal(const PlantShape& shape, const std::vector<double>& values) {
  try {
    terminal_bounds(shape, kNames, values, "plant 'p'");
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(OperatingPoint, GenericScenariosStartFromItAndScaleWithTheDefaultStep) {
  const PlantShape shape = levitated();
  const Scenario step = named_scenario("step", shape);
  EXPECT_DOUBLE_EQ(step.reference.amplitude, 0.008);  // 10 mm - 2 mm
  const Scenario sine = named_scenario("sine", shape);
  EXPECT_DOUBLE_EQ(sine.reference.amplitude, -0.001);  // half a step
  EXPECT_DOUBLE_EQ(sine.reference.offset, 0.01);       // about the operating point
  const Scenario load = named_scenario("load", shape);
  EXPECT_DOUBLE_EQ(load.reference.amplitude, 0.008);
  // Fitted to the plant without an initial state, it starts at the operating point.
  Scenario fitted = step;
  fit_to_plant(fitted, shape, "test");
  EXPECT_EQ(fitted.initial, shape.operating_point);
  EXPECT_DOUBLE_EQ(*step_size(step.reference, fitted.initial[0]), -0.002);
}

TEST(OperatingPoint, APlantAtRestAtZeroWithAUnitStepKeepsTheGenericScenariosBitForBit) {
  PlantShape shape = levitated();
  shape.operating_point = State(3);
  shape.default_step = 1.0;
  for (const Scenario& generic : generic_scenarios()) {
    const Scenario s = named_scenario(generic.name, shape);
    EXPECT_EQ(s.reference.amplitude, generic.reference.amplitude);
    EXPECT_EQ(s.reference.offset, generic.reference.offset);
  }
}

TEST(OperatingPoint, WindowsBecomeBoundsInEndConditionOrder) {
  PlantShape shape = levitated();
  shape.terminal = TerminalCondition{1, "v_max", "overspeed"};  // condition 0
  const auto bounds = terminal_bounds(shape, {"z_min", "z_max", "v_max"}, {0.002, 0.03, 5.0}, "p");
  ASSERT_EQ(bounds.size(), 2u);  // the legacy condition stays Scenario::terminal_limit's
  EXPECT_EQ(bounds[0].condition, 1u);
  EXPECT_EQ(bounds[0].lower, 0.002);
  EXPECT_EQ(bounds[0].upper, std::numeric_limits<double>::infinity());
  EXPECT_EQ(bounds[1].condition, 2u);
  EXPECT_EQ(bounds[1].upper, 0.03);
  const auto ends = end_conditions(shape);
  ASSERT_EQ(ends.size(), 3u);
  EXPECT_EQ(ends[0].lower_parameter, "-v_max");
  EXPECT_EQ(ends[2].what, "dropped");
  // A leading '-' negates the parameter: the legacy condition as a window.
  PlantShape symmetric = levitated();
  symmetric.terminal_windows = {{1, "-v_max", "v_max", "overspeed"}};
  const auto sym = terminal_bounds(symmetric, {"v_max"}, {5.0}, "p");
  EXPECT_EQ(sym.at(0).lower, -5.0);
  EXPECT_EQ(sym.at(0).upper, 5.0);
}

TEST(OperatingPoint, AnOperatingPointOutsideItsWindowOrAnInvertedWindowIsRefused) {
  const PlantShape shape = levitated();
  EXPECT_EQ(refusal(shape, {0.002, 0.03}), "");
  EXPECT_EQ(refusal(shape, {0.02, 0.03}),
            "plant 'p': the operating point z = 0.01 is outside its terminal window 'hit the "
            "magnet' on z (z_min = 0.02 to inf)");
  PlantShape both = shape;
  both.terminal_windows = {{0, "z_max", "z_min", "inverted"}};
  EXPECT_NE(refusal(both, {0.002, 0.03}).find("has its lower bound at or above its upper one"),
            std::string::npos);
  PlantShape unknown = shape;
  unknown.terminal_windows = {{0, "gap_min", "", "hit"}};
  EXPECT_NE(refusal(unknown, {0.002, 0.03}).find("names the parameter 'gap_min'"),
            std::string::npos);
}

TEST(OperatingPoint, AnInitialStateOutsideAWindowIsRefused) {
  const PlantShape shape = levitated();
  Scenario s = named_scenario("step", shape);
  s.terminal_bounds = terminal_bounds(shape, kNames, {0.002, 0.03}, "p");
  s.initial = State{0.001, 0.0, 1.0};
  EXPECT_THROW(fit_to_plant(s, shape, "test"), UsageError);
  s.initial = State{0.005, 0.0, 1.0};
  EXPECT_NO_THROW(fit_to_plant(s, shape, "test"));
}

TEST(OperatingPoint, TheShapeRefusesAZeroOrNonFiniteStepAndAWindowWithoutBounds) {
  for (const double step : {0.0, std::numeric_limits<double>::quiet_NaN(), HUGE_VAL}) {
    PlantShape shape = levitated();
    shape.default_step = step;
    EXPECT_THROW(validate(shape, "the shape"), UsageError) << step;
  }
  PlantShape open = levitated();
  open.terminal_windows = {{0, "", "", "never"}};
  EXPECT_THROW(validate(open, "the shape"), UsageError);
  PlantShape out = levitated();
  out.terminal_windows = {{3, "z_min", "", "hit"}};
  EXPECT_THROW(validate(out, "the shape"), UsageError);
  EXPECT_NO_THROW(validate(levitated(), "the shape"));
}

}  // namespace
}  // namespace tuner
