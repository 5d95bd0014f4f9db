// A plugin that says it is an optimizer but makes a controller factory.
#define ECHO_PLUGIN_VERSION "1.0.0"
#include "tuner/controller.hpp"
#include "tuner/plugin.hpp"

namespace {
class NotAnOptimizer final : public tuner::ControllerFactory {
 public:
  tuner::ParameterList parameters() const override { return {}; }
  std::unique_ptr<tuner::Controller> create(std::span<const double>,
                                            const tuner::ControllerSetup&) const override {
    return nullptr;
  }
};
}  // namespace

TUNER_PLUGIN(tuner::PluginKind::optimizer, "mislabelled", "1.0.0", "wrong factory type",
             NotAnOptimizer)
