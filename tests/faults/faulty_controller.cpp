// A controller plugin that misbehaves on purpose, for the plugin-fault tests. Its one parameter
// `mode` picks what it does from t = 0.5 s on:
//   [0, 1)    returns 0 V (a well-behaved controller; the robot rests at the start)
//   [1, 2)    throws std::runtime_error
//   [2, 2.5)  returns NaN
//   [2.5, 3]  returns +infinity (a plant with a voltage limit would clamp it if unchecked)
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "tuner/controller.hpp"
#include "tuner/format.hpp"
#include "tuner/plugin.hpp"

namespace {

constexpr double kFaultTime = 0.5;

class Faulty final : public tuner::Controller {
 public:
  explicit Faulty(double mode) : mode_(mode) {}
  double update(double t, const tuner::State&, const tuner::Reference&) override {
    if (mode_ < 1.0 || t < kFaultTime) return 0.0;
    if (mode_ < 2.0)
      throw std::runtime_error("faulty: mode " + tuner::format_number(mode_) + " throws");
    if (mode_ < 2.5) return std::numeric_limits<double>::quiet_NaN();
    return std::numeric_limits<double>::infinity();
  }

 private:
  double mode_;
};

class FaultyFactory final : public tuner::ControllerFactory {
 public:
  tuner::ParameterList parameters() const override {
    return {{"mode", 0.0, 0.0, 3.0, "", "0-1 ok, 1-2 throws, 2-2.5 NaN, 2.5-3 inf"}};
  }
  std::unique_ptr<tuner::Controller> create(std::span<const double> gains,
                                            const tuner::ControllerSetup&) const override {
    return std::make_unique<Faulty>(gains[0]);
  }
};

}  // namespace

TUNER_PLUGIN(tuner::PluginKind::controller, "faulty", "1.0.0",
             "misbehaves on purpose (plugin-fault tests)", FaultyFactory)
