// What the controllers need of a plant: ismc and mismc refuse, once at start
// (ControllerFactory::check_plant), a plant without a position-and-tilt structure; state
// feedback takes any. And a loop switched off by its gains has no effect.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "closed_loop.hpp"
#include "ismc.hpp"
#include "mismc.hpp"
#include "support/position_tilt.hpp"
#include "tuner/error.hpp"
#include "twsb.hpp"

namespace tuner {
namespace {

PlantShape motor_shape() {
  PlantShape shape;
  shape.states = {{"i", "A", "armature current"}, {"w", "rad/s", "speed"}};
  return shape;
}

TEST(CheckPlant, SlidingModeNeedsAPositionAndTiltPlantAndSaysSoInOneLine) {
  const ismc::IsmcFactory ismc;
  const mismc::MismcFactory mismc;
  const std::pair<const char*, const ControllerFactory*> factories[] = {{"ismc", &ismc},
                                                                        {"mismc", &mismc}};
  for (const auto& [name, factory] : factories) {
    EXPECT_NO_THROW(factory->check_plant(testing::position_tilt_shape())) << name;
    try {
      factory->check_plant(motor_shape());
      ADD_FAILURE() << name << " accepted a plant without position and tilt";
    } catch (const UsageError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(name, 0), 0u) << what;
      EXPECT_NE(what.find("position-and-tilt"), std::string::npos) << what;
      EXPECT_NE(what.find("states are i, w"), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}

// Index of a parameter of ismc by name.
std::size_t ismc_index(const std::string& name) {
  return find_parameter(ismc::ismc_parameters(), name).value();
}

// The voltages of a 3 s ISMC run on the robot from a 0.05 rad tilt toward reference `x_d`,
// from position x0.
std::vector<double> ismc_voltages(const std::vector<double>& gains, double x0, double x_d) {
  const twsb::TwsbPlant plant{twsb::TwsbParameters{}};
  auto c = ismc::IsmcFactory().create(gains, {&plant, 1e-3, &plant.shape()});
  std::vector<double> va;
  test::run_closed_loop(
      plant, *c,
      [x_d](double) {
        return Reference{x_d, 0.0, 0.0};
      },
      3000, 1e-3, State{x0, 0.0, 0.05, 0.0},
      [&](long, double, const State&, double v) { va.push_back(v); });
  return va;
}

TEST(Ismc, PositionLoopOffIgnoresThePosition) {
  std::vector<double> gains = default_values(ismc::ismc_parameters());
  // With the x loop on, where the robot is and where it should go change the voltage.
  EXPECT_NE(ismc_voltages(gains, 0.0, 0.0), ismc_voltages(gains, 0.3, 1.0));
  for (const char* name : {"k_x", "l1_x", "l2_x"}) gains[ismc_index(name)] = 0.0;
  const std::vector<double> balance = ismc_voltages(gains, 0.0, 0.0);
  ASSERT_EQ(balance.size(), 3000u);  // it balances: no fall
  // Off, neither does: the same voltages to the bit, wherever the robot starts or is sent.
  EXPECT_EQ(balance, ismc_voltages(gains, 0.3, 1.0));
  // And lambda_x, the x loop's last gain, plays no part either.
  gains[ismc_index("lambda_x")] = 7.0;
  EXPECT_EQ(balance, ismc_voltages(gains, 0.3, 1.0));
}

TEST(Ismc, BothLoopsOffIsRefused) {
  std::vector<double> gains = default_values(ismc::ismc_parameters());
  for (const char* name : {"k_x", "l1_x", "l2_x", "k_theta", "l1_theta", "l2_theta"})
    gains[ismc_index(name)] = 0.0;
  const twsb::TwsbPlant plant{twsb::TwsbParameters{}};
  EXPECT_THROW(ismc::IsmcFactory().create(gains, {&plant, 1e-3, &plant.shape()}), UsageError);
}

}  // namespace
}  // namespace tuner
