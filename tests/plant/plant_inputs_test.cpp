// The twsb plant's inputs and configuration: the force pulse's timing on the step grid, the
// voltage limit, the parameter list and the refusal of bad values.
#include <gtest/gtest.h>

#include <numbers>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tuner/error.hpp"
#include "twsb_test_support.hpp"

namespace tuner::twsb {
namespace {

using testing::make_twsb;

TEST(TwsbDisturbance, PulseActsExactlyOnTheStepsItCovers) {
  // t_k = k * dt; a pulse from t0 = 2 s lasting 0.1 s acts on k = 2000 .. 2099.
  const double dt = 1e-3;
  const TwsbPlant p = make_twsb({{"F", 30.0}, {"F_start", 2.0}, {"F_duration", 0.1}});
  EXPECT_EQ(p.disturbance(1998 * dt), 0.0);
  EXPECT_EQ(p.disturbance(1999 * dt), 0.0);
  EXPECT_EQ(p.disturbance(2000 * dt), 30.0);
  EXPECT_EQ(p.disturbance(2001 * dt), 30.0);
  EXPECT_EQ(p.disturbance(2099 * dt), 30.0);
  EXPECT_EQ(p.disturbance(2100 * dt), 0.0);
  EXPECT_EQ(p.disturbance(2101 * dt), 0.0);
  int active = 0;
  for (int k = 0; k < 10000; ++k) active += p.disturbance(k * dt) != 0.0;
  EXPECT_EQ(active, 100);
}

TEST(TwsbDisturbance, PulseLengthInStepsIsDurationOverDtDespiteRounding) {
  // In floating point 0.1 + 0.05 = 0.15000000000000002 > 150 * 1e-3 = 0.15, so a literal
  // t_k < t0 + d would let this pulse act on 51 steps; edges are compared with a 1e-9 s
  // tolerance, far below any step, and every pulse of this grid lasts exactly d/dt steps.
  const double dt = 1e-3;
  for (int start_tenths = 1; start_tenths <= 30; ++start_tenths) {
    for (int duration_hundredths = 1; duration_hundredths <= 50; ++duration_hundredths) {
      const double t0 = start_tenths / 10.0;
      const double d = duration_hundredths / 100.0;
      const TwsbPlant p = make_twsb({{"F", -5.0}, {"F_start", t0}, {"F_duration", d}});
      int active = 0, first = -1;
      for (int k = 0; k < 4000; ++k) {
        if (p.disturbance(k * dt) == 0.0) continue;
        if (first < 0) first = k;
        ++active;
      }
      ASSERT_EQ(active, duration_hundredths * 10) << "t0 = " << t0 << ", d = " << d;
      ASSERT_EQ(first, start_tenths * 100) << "t0 = " << t0 << ", d = " << d;
    }
  }
}

TEST(TwsbDisturbance, DefaultDurationMeansConstantFromStart) {
  const TwsbPlant p = make_twsb({{"F", 2.5}, {"F_start", 1.0}});
  EXPECT_EQ(p.disturbance(0.999), 0.0);
  EXPECT_EQ(p.disturbance(1.0), 2.5);
  EXPECT_EQ(p.disturbance(1e9), 2.5);
  EXPECT_EQ(make_twsb().disturbance(5.0), 0.0);  // F = 0 by default
}

TEST(TwsbVoltageLimit, ClipsOnlyWhenSet) {
  const TwsbPlant unlimited = make_twsb();
  EXPECT_EQ(unlimited.limit_input(1000.0), 1000.0);
  EXPECT_EQ(unlimited.limit_input(-1000.0), -1000.0);
  const TwsbPlant limited = make_twsb({{"Vmax", 12.0}});
  EXPECT_EQ(limited.limit_input(30.0), 12.0);
  EXPECT_EQ(limited.limit_input(-30.0), -12.0);
  EXPECT_EQ(limited.limit_input(5.0), 5.0);
  EXPECT_EQ(limited.limit_input(-12.0), -12.0);
}

TEST(TwsbParameters, NamesOrderAndDefaults) {
  const ParameterList params = TwsbFactory().parameters();
  const std::vector<std::string> names = {"Mp", "Mw",      "Ke",         "Km",  "l", "R",
                                          "r",  "g",       "Iw",         "M",   "y", "F",
                                          "Z",  "F_start", "F_duration", "Vmax",
                                          "theta_fall"};
  const std::vector<double> defaults = {6.0, 0.3, 0.0458, 0.0458, 0.2,   2.49, 0.077, 9.81, 0.0017,
                                        0.0, 0.0, 0.0,    0.4,    0.0,   1e300, 0.0,  0.5};
  ASSERT_EQ(params.size(), names.size());
  for (std::size_t i = 0; i < params.size(); ++i) {
    EXPECT_EQ(params[i].name, names[i]);
    EXPECT_EQ(params[i].default_value, defaults[i]) << names[i];
    EXPECT_LE(params[i].lower, params[i].default_value) << names[i];
    EXPECT_GE(params[i].upper, params[i].default_value) << names[i];
    EXPECT_FALSE(params[i].description.empty()) << names[i];
  }
  EXPECT_EQ(params[10].lower, 0.0);  // y in [0, 2]
  EXPECT_EQ(params[10].upper, 2.0);
  EXPECT_LT(params[16].upper, std::numbers::pi / 2.0);  // theta_fall below a quarter turn
}

// The UsageError message for creating a plant with one value changed.
std::string refusal(const std::string& name, double value) {
  try {
    make_twsb({{name, value}});
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(TwsbParameters, BadValuesAreRefusedByName) {
  EXPECT_NE(refusal("M", -1.0).find("M = -1"), std::string::npos) << refusal("M", -1.0);
  EXPECT_NE(refusal("y", 2.5).find("y = 2.5"), std::string::npos) << refusal("y", 2.5);
  EXPECT_NE(refusal("r", 0.0).find("r = 0"), std::string::npos) << refusal("r", 0.0);
  EXPECT_NE(refusal("Mp", 0.0).find("Mp = 0"), std::string::npos) << refusal("Mp", 0.0);
  EXPECT_NE(refusal("Vmax", -3.0).find("Vmax = -3"), std::string::npos);
  EXPECT_NE(refusal("F_duration", -1.0).find("F_duration"), std::string::npos);
  EXPECT_EQ(refusal("M", 0.0), "(accepted)");
  EXPECT_EQ(refusal("y", 2.0), "(accepted)");
}

TEST(TwsbParameters, FactoryRefusesWrongCountAndNonFiniteValues) {
  const TwsbFactory factory;
  std::vector<double> values = default_values(factory.parameters());
  EXPECT_NO_THROW(factory.create(values));
  std::vector<double> short_values(values.begin(), values.end() - 1);
  EXPECT_THROW(factory.create(short_values), UsageError);
  values[4] = std::numeric_limits<double>::quiet_NaN();  // l
  try {
    factory.create(values);
    FAIL() << "NaN accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("l = nan"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tuner::twsb
