// A plant plugin that misbehaves where TUNER_TEST_FAULT says (rogue_fault.hpp): a double
// integrator x'' = Va with a tilt that obeys theta'' = a * theta, otherwise; it falls at
// |theta| >= theta_fall.
#include <limits>

#include "rogue_fault.hpp"
#include "tuner/lanes.hpp"
#include "tuner/plant.hpp"
#include "tuner/plugin.hpp"

namespace {

tuner::PlantShape rogue_shape() {
  tuner::PlantShape s;
  s.states = {
      {"x", "m", ""}, {"x_dot", "m/s", ""}, {"theta", "rad", ""}, {"theta_dot", "rad/s", ""}};
  s.input = {"Va", "V", "input"};
  s.terminal = tuner::TerminalCondition{2, "theta_fall", "fell"};
  s.position_tilt = tuner::PositionTiltIndices{0, 1, 2, 3};
  s.operating_point = tuner::State(4);
  return s;
}

// The plant's lanes, one lane at a time through the scalar plant; TUNER_TEST_FAULT=plant.lanes.half
// makes step() write only the first half of the lanes (a kernel with a wrong loop bound), and
// plant.lanes.limit_half limit_input() the same.
class RoguePlantLanes final : public tuner::PlantLanes {
 public:
  RoguePlantLanes(const tuner::Plant& plant, bool half, bool limit_half)
      : plant_(plant), half_(half), limit_half_(limit_half) {}
  void step(const tuner::LaneState& s, const tuner::LaneValues& u,
            const tuner::LaneValues& disturbance, double dt,
            tuner::LaneState& next) const override {
    next.resize(s.size());
    const std::size_t written = half_ ? tuner::kLaneWidth / 2 : tuner::kLaneWidth;
    for (std::size_t l = 0; l < written; ++l)
      next.set_lane(l, plant_.step(s.lane(l), {u[l], disturbance[l]}, dt));
  }
  void affine(const tuner::LaneState& s, const tuner::LaneValues& disturbance,
              tuner::LaneAffineModel& out) const override {
    out.f.resize(s.size());
    out.b.resize(s.size());
    for (std::size_t l = 0; l < tuner::kLaneWidth; ++l) {
      const tuner::AffineModel m = plant_.affine(s.lane(l), disturbance[l]);
      out.f.set_lane(l, m.f);
      out.b.set_lane(l, m.b);
    }
  }
  void limit_input(const tuner::LaneValues& commanded, tuner::LaneValues& u) const override {
    const std::size_t written = limit_half_ ? tuner::kLaneWidth / 2 : tuner::kLaneWidth;
    for (std::size_t l = 0; l < written; ++l) u[l] = plant_.limit_input(commanded[l]);
  }

 private:
  const tuner::Plant& plant_;
  bool half_, limit_half_;
};

class RoguePlant final : public tuner::Plant {
 public:
  RoguePlant(double a, rogue::Fault fault)
      : a_(a),
        fault_(std::move(fault)),
        lanes_(*this, fault_.entry == "lanes" && fault_.how == "half",
               fault_.entry == "lanes" && fault_.how == "limit_half") {}
  const tuner::PlantShape& shape() const override { return shape_; }
  tuner::State derivative(const tuner::State& s, const tuner::PlantInput& in) const override {
    rogue::maybe_throw(fault_, "derivative");
    // `nan`: a derivative that is not a number from the first step: the episode ends non-finite.
    if (fault_.entry == "derivative" && fault_.how == "nan")
      return {s[1], in.u, s[3], std::numeric_limits<double>::quiet_NaN()};
    return {s[1], in.u, s[3], a_ * s[2]};
  }
  double disturbance(double) const override {
    rogue::maybe_throw(fault_, "disturbance");
    return 0.0;
  }
  double limit_input(double v) const override {
    rogue::maybe_throw(fault_, "limit_input");
    return v;
  }
  // Lanes only for the lane faults of either kind (rogue::lanes_wanted), so that every other
  // fault runs on the scalar path it was written for.
  const tuner::PlantLanes* lanes() const override {
    return rogue::lanes_wanted() ? &lanes_ : nullptr;
  }

 private:
  double a_;
  rogue::Fault fault_;
  tuner::PlantShape shape_ = rogue_shape();
  RoguePlantLanes lanes_;
};

class RoguePlantFactory final : public tuner::PlantFactory {
 public:
  RoguePlantFactory() : fault_(rogue::fault_for("plant")) { rogue::maybe_throw(fault_, "factory"); }
  tuner::ParameterList parameters() const override {
    rogue::maybe_throw(fault_, "parameters");
    tuner::ParameterList params{
        {"a", 0.0, -10.0, 10.0, "1/s^2", "tilt stiffness: theta'' = a * theta"},
        {"theta_fall", 0.5, 1e-9, 1.5, "rad", "|theta| >= theta_fall is a fall"}};
    // plant.parameters.x0: a parameter named as state x's initial-state key.
    if (fault_.entry == "parameters" && fault_.how == "x0")
      params.push_back({"x0", 0.0, -1.0, 1.0, "m", "collides with the initial-state key of x"});
    return params;
  }
  // TUNER_TEST_FAULT=plant.shape.<how>: a throw as elsewhere, or a shape the engine must refuse:
  // `empty` (no state), `big` (13 states), `tracked` or `terminal` (an index out of range),
  // `metric` (the watched tilt named u, whose max_abs_u would be the input's metric), `step0` or
  // `stepnan` (a default step of 0 or NaN), `window_inverted` (a terminal window whose lower
  // bound is above its upper one), `window_op` (a window its operating point is outside of),
  // `limit` or `terminal_parameter` (an input-limit or terminal parameter that parameters()
  // does not list).
  tuner::PlantShape shape() const override {
    tuner::PlantShape s = rogue_shape();
    if (fault_.entry != "shape") return s;
    if (fault_.how == "empty") {
      s.states.clear();
    } else if (fault_.how == "big") {
      s.states.resize(13);
      // name.assign(1, 's') + append, not "s" + to_string(i) or = "u": GCC 12 sees an
      // overlapping memcpy in the inlined char-pointer forms (-Wrestrict, a false positive).
      for (std::size_t i = 0; i < s.states.size(); ++i)
        s.states[i].name.assign(1, 's').append(std::to_string(i));
    } else if (fault_.how == "tracked") {
      s.tracked_state = 7;
    } else if (fault_.how == "terminal") {
      s.terminal->state = 4;
    } else if (fault_.how == "metric") {
      s.states[2].name.assign(1, 'u');
    } else if (fault_.how == "step0") {
      s.default_step = 0.0;
    } else if (fault_.how == "stepnan") {
      s.default_step = std::numeric_limits<double>::quiet_NaN();
    } else if (fault_.how == "window_inverted") {
      s.terminal_windows = {{2, "theta_fall", "-theta_fall", "tipped"}};
    } else if (fault_.how == "window_op") {
      s.terminal_windows = {{0, "theta_fall", "", "ran back"}};
    } else if (fault_.how == "limit") {
      s.input_limit_parameter = "Umax";
    } else if (fault_.how == "terminal_parameter") {
      s.terminal->limit_parameter = "theta_max";
    } else {
      rogue::maybe_throw(fault_, "shape");
    }
    return s;
  }
  std::unique_ptr<tuner::Plant> create(std::span<const double> values) const override {
    rogue::maybe_throw(fault_, "create");
    return std::make_unique<RoguePlant>(values[0], fault_);
  }

 private:
  rogue::Fault fault_;
};

}  // namespace

#ifndef ROGUE_PLANT_VERSION
#define ROGUE_PLANT_VERSION "1.0.0"  // another for the copy in plugins-v2 (CMakeLists.txt)
#endif

TUNER_PLUGIN(tuner::PluginKind::plant, "rogue", ROGUE_PLANT_VERSION,
             "misbehaves where TUNER_TEST_FAULT says (plugin-boundary tests)", RoguePlantFactory)
