// A controller plugin whose factory exists but returns no controller.
#include "tuner/controller.hpp"
#include "tuner/plugin.hpp"

namespace {
class NoControllerFactory final : public tuner::ControllerFactory {
 public:
  tuner::ParameterList parameters() const override {
    return {{"unused", 0.0, -1.0, 1.0, "", "never read"}};
  }
  std::unique_ptr<tuner::Controller> create(std::span<const double>,
                                            const tuner::ControllerSetup&) const override {
    return nullptr;
  }
};
}  // namespace

TUNER_PLUGIN(tuner::PluginKind::controller, "no-controller", "1.0.0", "returns no controller",
             NoControllerFactory)
