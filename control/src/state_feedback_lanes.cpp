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

void StateFeedbackLanes::update(const LaneValues& /*t*/, const LaneState& s,
                                const LaneReference& ref, const LaneMask& /*active*/,
                                LaneValues& u) {
  // StateFeedbackLaw::input per lane at its own reference: feedback summed over i in order,
  // then subtracted from u_ref.
  for (std::size_t l = 0; l < kLaneWidth; ++l) {
    const Reference r = ref.lane(l);
    double feedback = 0.0;
    for (std::size_t i = 0; i < gain_.size(); ++i)
      feedback += gain_[i][l] * (s[i][l] - shared_.target(i, r));
    u[l] = shared_.reference_input(r) - feedback;
  }
}

}  // namespace tuner
