// An out-of-tree controller: a PID on the tilt plus a PID on the position error.
//
//     Va = kp_theta theta + ki_theta int(theta) + kd_theta theta_dot
//        + kp_x (x - x_d) + ki_x int(x - x_d) + kd_x (x_dot - x_d_dot)
//
// The signs are those of the robot (docs/plant.md): a forward tilt (theta > 0) needs a forward
// voltage to drive the wheels back under the body, and, because the robot must lean toward
// where it goes, a position error also needs a voltage of its own sign (the first move is away
// from the target). With the integral gains at 0 the defaults are the state-feedback plugin's
// gain, which keeps the nominal robot upright.
//
// It needs a position-and-tilt plant: check_plant() refuses another at start, and create() reads
// where x, x_dot, theta and theta_dot sit from the plant's shape (PlantShape::position_tilt).
//
// It also offers lanes (tuner/lanes.hpp): the same law for 8 candidates per call, which the
// engine uses on a plant with lanes (the bundled twsb). Each lane keeps its own integrators and
// starts them afresh in set_gains, since the engine starts a new candidate in a lane as soon as
// the previous one's episode ends.
#include <array>
#include <memory>
#include <span>

#include "tuner/controller.hpp"
#include "tuner/error.hpp"
#include "tuner/lanes.hpp"
#include "tuner/parameter.hpp"
#include "tuner/plugin.hpp"

namespace {

enum Gain { kpTheta, kiTheta, kdTheta, kpX, kiX, kdX, kGainCount };

// Name, default, search box [lower, upper], unit, description; the order is the gain order.
tuner::ParameterList pid_parameters() {
  return {
      {"kp_theta", 258.0, 0.0, 1000.0, "V/rad", "tilt: proportional gain"},
      {"ki_theta", 0.0, 0.0, 500.0, "V/(rad s)", "tilt: integral gain"},
      {"kd_theta", 32.0, 0.0, 150.0, "V s/rad", "tilt: derivative gain"},
      {"kp_x", 32.0, 0.0, 150.0, "V/m", "position: proportional gain on x - x_d"},
      {"ki_x", 0.0, 0.0, 50.0, "V/(m s)", "position: integral gain"},
      {"kd_x", 40.0, 0.0, 200.0, "V s/m", "position: derivative gain on x_dot - x_d_dot"},
  };
}

class Pid final : public tuner::Controller {
 public:
  Pid(std::span<const double> gains, double dt, const tuner::PositionTiltIndices& at)
      : dt_(dt), at_(at) {
    for (int i = 0; i < kGainCount; ++i) k_[i] = gains[i];
  }

  double update(double, const tuner::State& s, const tuner::Reference& ref) override {
    const double e_theta = s[at_.tilt];  // the desired tilt is 0
    const double e_x = s[at_.position] - ref.value;
    // Rectangle rule with the error at t: the integral includes the current sample.
    int_theta_ += e_theta * dt_;
    int_x_ += e_x * dt_;
    return k_[kpTheta] * e_theta + k_[kiTheta] * int_theta_ + k_[kdTheta] * s[at_.tilt_rate] +
           k_[kpX] * e_x + k_[kiX] * int_x_ + k_[kdX] * (s[at_.velocity] - ref.rate);
  }

 private:
  double k_[kGainCount];
  double dt_;
  tuner::PositionTiltIndices at_;
  double int_theta_ = 0.0;  // one instance per episode: integrators start at 0 every episode
  double int_x_ = 0.0;
};

// The same law over the lanes: the operations of Pid::update in the same order, lane by lane, so
// that a lane gives the scalar controller's bits (a plain loop the compiler vectorizes).
class PidLanes final : public tuner::ControllerLanes {
 public:
  PidLanes(double dt, const tuner::PositionTiltIndices& at) : dt_(dt), at_(at) {}

  void set_gains(std::size_t lane, std::span<const double> gains) override {
    tuner::check_values(pid_parameters(), gains, "pid");  // refused as create() refuses
    for (int i = 0; i < kGainCount; ++i) k_[i][lane] = gains[i];
    int_theta_[lane] = 0.0;  // a new candidate's episode in this lane: its integrators at 0
    int_x_[lane] = 0.0;
  }

  void update(const tuner::LaneValues& /*t*/, const tuner::LaneState& s,
              const tuner::LaneReference& ref, const tuner::LaneMask& /*active*/,
              tuner::LaneValues& u) override {
    for (std::size_t l = 0; l < tuner::kLaneWidth; ++l) {
      const double e_theta = s[at_.tilt][l];
      const double e_x = s[at_.position][l] - ref.value[l];
      int_theta_[l] += e_theta * dt_;
      int_x_[l] += e_x * dt_;
      u[l] = k_[kpTheta][l] * e_theta + k_[kiTheta][l] * int_theta_[l] +
             k_[kdTheta][l] * s[at_.tilt_rate][l] + k_[kpX][l] * e_x + k_[kiX][l] * int_x_[l] +
             k_[kdX][l] * (s[at_.velocity][l] - ref.rate[l]);
    }
  }

 private:
  std::array<tuner::LaneValues, kGainCount> k_{};
  double dt_;
  tuner::PositionTiltIndices at_;
  tuner::LaneValues int_theta_, int_x_;
};

class PidFactory final : public tuner::ControllerFactory {
 public:
  // Once at start: a plant without a position and a tilt is refused with one line (exit 2).
  void check_plant(const tuner::PlantShape& shape) const override {
    if (!shape.position_tilt)
      throw tuner::UsageError(
          "pid: needs a position-and-tilt plant (its shape declares no "
          "position_tilt)");
  }

  tuner::ParameterList parameters() const override { return pid_parameters(); }

  std::unique_ptr<tuner::Controller> create(std::span<const double> gains,
                                            const tuner::ControllerSetup& setup) const override {
    tuner::check_values(parameters(), gains, "pid");  // count and finiteness
    return std::make_unique<Pid>(gains, period(setup), indices(setup));
  }

  // The lanes, for the same setups create() serves.
  std::unique_ptr<tuner::ControllerLanes> create_lanes(
      const tuner::ControllerSetup& setup) const override {
    return std::make_unique<PidLanes>(period(setup), indices(setup));
  }

 private:
  static double period(const tuner::ControllerSetup& setup) {
    if (!(setup.dt > 0.0)) throw tuner::UsageError("pid: the control period must be > 0");
    return setup.dt;
  }
  static const tuner::PositionTiltIndices& indices(const tuner::ControllerSetup& setup) {
    const tuner::PlantShape* shape = tuner::plant_shape(setup);
    if (shape == nullptr || !shape->position_tilt)
      throw tuner::UsageError("pid: needs a position-and-tilt plant");
    return *shape->position_tilt;
  }
};

}  // namespace

TUNER_PLUGIN(tuner::PluginKind::controller, "pid", "1.0.0", "PID on tilt plus PID on position",
             PidFactory)
