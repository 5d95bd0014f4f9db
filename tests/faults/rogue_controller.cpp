// A controller plugin that misbehaves where TUNER_TEST_FAULT says (rogue_fault.hpp): a PD law on
// the position, Va = k_x (x - x_d) + k_v x_dot, otherwise.
#include "rogue_fault.hpp"
#include "tuner/controller.hpp"
#include "tuner/plugin.hpp"

namespace {

class RogueController final : public tuner::Controller {
 public:
  RogueController(double k_x, double k_v, rogue::Fault fault)
      : k_x_(k_x), k_v_(k_v), fault_(std::move(fault)) {}
  double update(double, const tuner::State& s, const tuner::Reference& ref) override {
    rogue::maybe_throw(fault_, "update");
    return k_x_ * (s[0] - ref.value) + k_v_ * s[1];  // x and x_dot
  }

 private:
  double k_x_, k_v_;
  rogue::Fault fault_;
};

class RogueControllerFactory final : public tuner::ControllerFactory {
 public:
  RogueControllerFactory() : fault_(rogue::fault_for("controller")) {
    rogue::maybe_throw(fault_, "factory");
  }
  tuner::ParameterList parameters() const override {
    rogue::maybe_throw(fault_, "parameters");
    return {{"k_x", -4.0, -10.0, 0.0, "V/m", "position gain"},
            {"k_v", -4.0, -10.0, 0.0, "V s/m", "velocity gain"}};
  }
  std::unique_ptr<tuner::Controller> create(std::span<const double> gains,
                                            const tuner::ControllerSetup&) const override {
    rogue::maybe_throw(fault_, "create");
    return std::make_unique<RogueController>(gains[0], gains[1], fault_);
  }

 private:
  rogue::Fault fault_;
};

}  // namespace

TUNER_PLUGIN(tuner::PluginKind::controller, "rogue", "1.0.0",
             "misbehaves where TUNER_TEST_FAULT says (plugin-boundary tests)",
             RogueControllerFactory)
