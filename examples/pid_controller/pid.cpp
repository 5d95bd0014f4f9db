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
#include <memory>
#include <span>

#include "tuner/controller.hpp"
#include "tuner/error.hpp"
#include "tuner/parameter.hpp"
#include "tuner/plugin.hpp"

namespace {

enum Gain { kpTheta, kiTheta, kdTheta, kpX, kiX, kdX, kGainCount };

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

class PidFactory final : public tuner::ControllerFactory {
 public:
  // Once at start: a plant without a position and a tilt is refused with one line (exit 2).
  void check_plant(const tuner::PlantShape& shape) const override {
    if (!shape.position_tilt)
      throw tuner::UsageError("pid: needs a position-and-tilt plant (its shape declares no "
                              "position_tilt)");
  }

  // Name, default, search box [lower, upper], unit, description; the order is the gain order.
  tuner::ParameterList parameters() const override {
    return {
        {"kp_theta", 258.0, 0.0, 1000.0, "V/rad", "tilt: proportional gain"},
        {"ki_theta", 0.0, 0.0, 500.0, "V/(rad s)", "tilt: integral gain"},
        {"kd_theta", 32.0, 0.0, 150.0, "V s/rad", "tilt: derivative gain"},
        {"kp_x", 32.0, 0.0, 150.0, "V/m", "position: proportional gain on x - x_d"},
        {"ki_x", 0.0, 0.0, 50.0, "V/(m s)", "position: integral gain"},
        {"kd_x", 40.0, 0.0, 200.0, "V s/m", "position: derivative gain on x_dot - x_d_dot"},
    };
  }

  std::unique_ptr<tuner::Controller> create(std::span<const double> gains,
                                            const tuner::ControllerSetup& setup) const override {
    tuner::check_values(parameters(), gains, "pid");  // count and finiteness
    if (!(setup.dt > 0.0)) throw tuner::UsageError("pid: the control period must be > 0");
    const tuner::PlantShape* shape = tuner::plant_shape(setup);
    if (shape == nullptr || !shape->position_tilt)
      throw tuner::UsageError("pid: needs a position-and-tilt plant");
    return std::make_unique<Pid>(gains, setup.dt, *shape->position_tilt);
  }
};

}  // namespace

TUNER_PLUGIN(tuner::PluginKind::controller, "pid", "1.0.0", "PID on tilt plus PID on position",
             PidFactory)
