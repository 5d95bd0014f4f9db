#include "tuner/state_feedback_lanes.hpp"

#include "tuner/error.hpp"

namespace tuner {

void StateFeedbackLanes::set_gains(std::size_t lane, std::span<const double> gains) {
  const StateFeedbackLaw law = make_law_(gains);
  if (!have_law_) {
    shared_ = law;
    gain_ = LaneState(law.gain.size());
    have_law_ = true;
  } else if (law.gain.size() != gain_.size() || !(law.operating_point == shared_.operating_point) ||
             law.operating_input != shared_.operating_input || law.tracked != shared_.tracked ||
             law.tracked_rate != shared_.tracked_rate || law.feedforward != shared_.feedforward ||
             !(law.steady_state == shared_.steady_state) ||
             law.steady_input != shared_.steady_input) {
    throw RunError("state feedback lanes: the lanes' laws differ in more than their gains");
  }
  for (std::size_t i = 0; i < gain_.size(); ++i) gain_[i][lane] = law.gain[i];
}

void StateFeedbackLanes::update(double /*t*/, const LaneState& s, const Reference& ref,
                                const LaneMask& /*active*/, LaneValues& u) {
  // StateFeedbackLaw::input: feedback summed over i in order, then subtracted from u_ref.
  LaneValues feedback;
  for (std::size_t i = 0; i < gain_.size(); ++i) {
    const double target = shared_.target(i, ref);
    for (std::size_t l = 0; l < kLaneWidth; ++l) feedback[l] += gain_[i][l] * (s[i][l] - target);
  }
  const double u_ref = shared_.reference_input(ref);
  for (std::size_t l = 0; l < kLaneWidth; ++l) u[l] = u_ref - feedback[l];
}

}  // namespace tuner
