// A controller plugin that declares a log-scale gain whose box reaches 0: refused at start.
#include "tuner/controller.hpp"
#include "tuner/plugin.hpp"

namespace {
class Zero final : public tuner::Controller {
 public:
  double update(double, const tuner::State&, const tuner::Reference&) override { return 0.0; }
};
class LogZeroFactory final : public tuner::ControllerFactory {
 public:
  tuner::ParameterList parameters() const override {
    return {{"weight", 1.0, 0.0, 10.0, "", "log scale from 0: impossible",
             tuner::ParameterScale::log}};
  }
  std::unique_ptr<tuner::Controller> create(std::span<const double>,
                                            const tuner::ControllerSetup&) const override {
    return std::make_unique<Zero>();
  }
};
}  // namespace

TUNER_PLUGIN(tuner::PluginKind::controller, "log-zero", "1.0.0",
             "a log-scale parameter with lower bound 0", LogZeroFactory)
