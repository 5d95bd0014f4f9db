// A controller that returns its one gain as the voltage: for registry and lifetime tests.
#include "tuner/controller.hpp"
#include "tuner/plugin.hpp"

namespace {
class Echo final : public tuner::Controller {
 public:
  explicit Echo(double v) : v_(v) {}
  double update(double, const tuner::State&, const tuner::Reference&) override { return v_; }

 private:
  double v_;
};
class EchoFactory final : public tuner::ControllerFactory {
 public:
  tuner::ParameterList parameters() const override {
    return {{"voltage", 0.0, -1.0, 1.0, "V", "the constant voltage"}};
  }
  std::unique_ptr<tuner::Controller> create(std::span<const double> gains,
                                            const tuner::ControllerSetup&) const override {
    return std::make_unique<Echo>(gains[0]);
  }
};
}  // namespace

#ifndef ECHO_PLUGIN_VERSION
#define ECHO_PLUGIN_VERSION "1.0.0"
#endif
TUNER_PLUGIN(tuner::PluginKind::controller, "echo", ECHO_PLUGIN_VERSION, "constant voltage",
             EchoFactory)
