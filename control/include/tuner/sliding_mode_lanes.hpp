#pragma once
// The integral sliding-mode law of tuner/sliding_mode.hpp over kLaneWidth lanes (one candidate's
// gains per lane), for controllers that offer lanes (ismc). Each lane does the operations of
// IntegralSlidingMode::update and ismc_voltage() in the same order, so that for the same state
// and model a lane's voltage has the same bits as the scalar law's.
#include <array>
#include <cstddef>

#include "tuner/control_export.hpp"
#include "tuner/lanes.hpp"
#include "tuner/sliding_mode.hpp"

namespace tuner {

class TUNER_CONTROL_EXPORT IntegralSlidingModeLanes {
 public:
  // Every lane starts with `options` (its gains replaced by set_lane); throws UsageError if they
  // are not valid.
  explicit IntegralSlidingModeLanes(const IntegralSlidingModeOptions& options);

  // Lane `lane` runs `options` (valid: sliding_mode_options() checked them). Only the gains, phi
  // and the enabled loops may differ between lanes; dt, min_input_gain and the indices are the
  // constructor's.
  void set_lane(std::size_t lane, const IntegralSlidingModeOptions& options);

  // One control step of every lane and ISMC's voltage per lane. Throws RunError if an active
  // lane's enabled loop has |b_q| < min_input_gain or a b_q that is not finite (the scalar law's
  // condition; the engine then runs the group on the scalar path, which says which).
  void ismc_voltage(const LaneState& s, const Reference& ref, const LaneAffineModel& model,
                    const LaneMask& active, LaneValues& va);

 private:
  struct Loop {
    LaneValues lambda, k, l1, l2, z_rate_gain, z_euler_gain, z, previous_error;
    LaneValues enabled;  // 1 or 0: a double, so that the select vectorizes
  };
  IntegralSlidingModeOptions options_;
  std::array<Loop, kLoopCount> loops_{};
  LaneValues phi_;
  bool started_ = false;
};

}  // namespace tuner
