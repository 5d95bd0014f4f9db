#pragma once
// The Adalines of MISMC over kLaneWidth lanes (one candidate per lane), beside the lane
// sliding-mode law (tuner/sliding_mode_lanes.hpp): each lane does the operations of
// MismcController::update after the law's terms, in the same order, so that a lane's voltage and
// weights have the scalar controller's bits.
#include <array>
#include <cstddef>

#include "adaline.hpp"
#include "tuner/lanes.hpp"
#include "tuner/sliding_mode_lanes.hpp"

namespace tuner::mismc {

class AdalineLanes {
 public:
  // Lane `lane` learns with `options` (valid: AdalineOptions::is_valid) from its initial
  // weights, in both loops.
  void set_lane(std::size_t lane, const AdalineOptions& options);

  // MISMC's voltage per lane from the law's last update: for each enabled loop q,
  // y_q = W_q . [switching_q, 1] and Va += equivalent_q + y_q; then W_q learns from the LMS
  // error s_q / b_q (Adaline::learn, a non-finite input or error leaving W_q as it is).
  void voltage(const IntegralSlidingModeLanes& law, LaneValues& va);

  // Weight i of loop q, per lane.
  const LaneValues& weights(std::size_t q, std::size_t i) const { return loops_[q].w[i]; }

 private:
  struct Loop {
    std::array<LaneValues, 2> w;
  };
  std::array<Loop, kLoopCount> loops_{};
  LaneValues learning_rate_, weight_limit_;
};

}  // namespace tuner::mismc
