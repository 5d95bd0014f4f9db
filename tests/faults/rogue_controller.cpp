// A controller plugin that misbehaves where TUNER_TEST_FAULT says (rogue_fault.hpp): a PD law on
// the position, Va = k_x (x - x_d) + k_v x_dot, otherwise.
#include "rogue_fault.hpp"
#include "tuner/controller.hpp"
#include "tuner/lanes.hpp"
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

// The same law over lanes; TUNER_TEST_FAULT=controller.lanes.half makes update() write only the
// first half of the lanes (a kernel with a wrong loop bound), controller.lanes.leak adds a drift
// per lane that set_gains never resets (a lane that carries one candidate's state into the next).
class RogueControllerLanes final : public tuner::ControllerLanes {
 public:
  RogueControllerLanes(bool half, bool leak) : half_(half), leak_(leak) {}
  void set_gains(std::size_t lane, std::span<const double> gains) override {
    k_x_[lane] = gains[0];
    k_v_[lane] = gains[1];
  }
  void update(const tuner::LaneValues&, const tuner::LaneState& s, const tuner::LaneReference& ref,
              const tuner::LaneMask&, tuner::LaneValues& u) override {
    const std::size_t written = half_ ? tuner::kLaneWidth / 2 : tuner::kLaneWidth;
    for (std::size_t l = 0; l < written; ++l)
      u[l] = k_x_[l] * (s[0][l] - ref.value[l]) + k_v_[l] * s[1][l];
    if (leak_)
      for (std::size_t l = 0; l < written; ++l) {
        u[l] += drift_[l];
        drift_[l] += 1e-3;
      }
  }

 private:
  bool half_, leak_;
  tuner::LaneValues drift_;
  tuner::LaneValues k_x_, k_v_;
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
  // Lanes only for the lane faults of either kind (rogue::lanes_wanted).
  std::unique_ptr<tuner::ControllerLanes> create_lanes(
      const tuner::ControllerSetup&) const override {
    if (!rogue::lanes_wanted()) return nullptr;
    return std::make_unique<RogueControllerLanes>(fault_.entry == "lanes" && fault_.how == "half",
                                                  fault_.entry == "lanes" && fault_.how == "leak");
  }

 private:
  rogue::Fault fault_;
};

}  // namespace

TUNER_PLUGIN(tuner::PluginKind::controller, "rogue", "1.0.0",
             "misbehaves where TUNER_TEST_FAULT says (plugin-boundary tests)",
             RogueControllerFactory)
