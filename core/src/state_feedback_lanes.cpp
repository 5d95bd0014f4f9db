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
             law.tracked_rate != shared_.tracked_rate) {
    throw RunError("state feedback lanes: the lanes' laws differ in more than their gains");
  }
  for (std::size_t i = 0; i < gain_.size(); ++i) gain_[i][lane] = law.gain[i];
}

void StateFeedbackLanes::update(double /*t*/, const LaneState& s, const Reference& ref,
                                const LaneMask& /*active*/, LaneValues& u) {
  // StateFeedbackLaw::input: feedback summed over i in order, then subtracted from u0.
  LaneValues feedback;
  for (std::size_t i = 0; i < gain_.size(); ++i) {
    double target = shared_.operating_point[i];
    if (i == shared_.tracked) target = ref.value;
    if (shared_.tracked_rate && i == *shared_.tracked_rate) target = ref.rate;
    for (std::size_t l = 0; l < kLaneWidth; ++l) feedback[l] += gain_[i][l] * (s[i][l] - target);
  }
  for (std::size_t l = 0; l < kLaneWidth; ++l) u[l] = shared_.operating_input - feedback[l];
}

}  // namespace tuner
