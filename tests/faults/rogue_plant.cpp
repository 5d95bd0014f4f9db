// A plant plugin that misbehaves where TUNER_TEST_FAULT says (rogue_fault.hpp): a double
// integrator x'' = Va with a tilt that obeys theta'' = a * theta, otherwise.
#include "rogue_fault.hpp"
#include "tuner/plant.hpp"
#include "tuner/plugin.hpp"

namespace {

class RoguePlant final : public tuner::Plant {
 public:
  RoguePlant(double a, rogue::Fault fault) : a_(a), fault_(std::move(fault)) {}
  tuner::State derivative(const tuner::State& s, const tuner::PlantInput& in) const override {
    rogue::maybe_throw(fault_, "derivative");
    return {s[tuner::kXDot], in.voltage, s[tuner::kThetaDot], a_ * s[tuner::kTheta]};
  }
  double disturbance(double) const override {
    rogue::maybe_throw(fault_, "disturbance");
    return 0.0;
  }
  double limit_voltage(double v) const override {
    rogue::maybe_throw(fault_, "limit_voltage");
    return v;
  }

 private:
  double a_;
  rogue::Fault fault_;
};

class RoguePlantFactory final : public tuner::PlantFactory {
 public:
  RoguePlantFactory() : fault_(rogue::fault_for("plant")) { rogue::maybe_throw(fault_, "factory"); }
  tuner::ParameterList parameters() const override {
    rogue::maybe_throw(fault_, "parameters");
    return {{"a", 0.0, -10.0, 10.0, "1/s^2", "tilt stiffness: theta'' = a * theta"}};
  }
  std::unique_ptr<tuner::Plant> create(std::span<const double> values) const override {
    rogue::maybe_throw(fault_, "create");
    return std::make_unique<RoguePlant>(values[0], fault_);
  }

 private:
  rogue::Fault fault_;
};

}  // namespace

TUNER_PLUGIN(tuner::PluginKind::plant, "rogue", "1.0.0",
             "misbehaves where TUNER_TEST_FAULT says (plugin-boundary tests)", RoguePlantFactory)
