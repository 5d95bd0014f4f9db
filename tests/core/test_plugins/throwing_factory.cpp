// A plugin whose factory throws when created.
#include <stdexcept>

#include "tuner/controller.hpp"
#include "tuner/plugin.hpp"

namespace {
class ThrowingFactory final : public tuner::ControllerFactory {
 public:
  ThrowingFactory() { throw std::runtime_error("no licence for this controller"); }
  tuner::ParameterList parameters() const override { return {}; }
  std::unique_ptr<tuner::Controller> create(std::span<const double>,
                                            const tuner::ControllerSetup&) const override {
    return nullptr;
  }
};
}  // namespace

TUNER_PLUGIN(tuner::PluginKind::controller, "throwing", "1.0.0", "factory throws",
             ThrowingFactory)
