#pragma once
// The integral sliding-mode law of tuner/sliding_mode.hpp over kLaneWidth lanes (one candidate's
// gains per lane), for controllers that offer lanes (ismc, mismc). Each lane does the operations
// of IntegralSlidingMode::update in the same order, so that for the same state and model a lane's
// terms and ISMC voltage have the same bits as the scalar law's.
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

  // Lane `lane` runs `options` (valid: sliding_mode_options() checked them) from its start: its
  // integrators and previous errors reset, its next update() the first of its episode (the
  // other lanes go on). Only the gains, phi and the enabled loops may differ between lanes; dt,
  // min_input_gain and the indices are the constructor's.
  void set_lane(std::size_t lane, const IntegralSlidingModeOptions& options);

  // The terms of one loop over every lane that a law built on ISMC's needs (mismc replaces the
  // switching term): SlidingLoopTerms' fields of the same names.
  struct LoopTerms {
    LaneValues equivalent, switching, s, input_gain;
  };
  using Terms = std::array<LoopTerms, kLoopCount>;

  // One control step of every lane (IntegralSlidingMode::update), lane l for reference
  // ref.lane(l): each loop's terms and ISMC's voltage per lane. Throws RunError if an active lane's
  // enabled loop has |b_q| < min_input_gain or a b_q that is not finite (the scalar law's
  // condition; the engine then runs the group on the scalar path, which says which).
  const Terms& update(const LaneState& s, const LaneReference& ref, const LaneAffineModel& model,
                      const LaneMask& active);

  // From the last update: its terms, ISMC's voltage (the sum over each lane's enabled loops of
  // equivalent + switching), and 1 or 0 per lane for whether loop q is enabled.
  const Terms& terms() const { return terms_; }
  const LaneValues& ismc_voltage() const { return ismc_voltage_; }
  const LaneValues& enabled(std::size_t q) const { return loops_[q].enabled; }

 private:
  struct Loop {
    LaneValues lambda, k, l1, l2, z_rate_gain, z_euler_gain, z, previous_error;
    LaneValues enabled;  // 1 or 0: a double, so that the select vectorizes
  };
  IntegralSlidingModeOptions options_;
  std::array<Loop, kLoopCount> loops_{};
  LaneValues phi_;
  Terms terms_{};
  LaneValues ismc_voltage_;
  LaneValues started_;  // 1 once a lane's first update ran since its set_lane, else 0
};

}  // namespace tuner
