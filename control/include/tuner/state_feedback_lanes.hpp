#pragma once
// StateFeedbackController over kLaneWidth lanes (one gain vector per lane), for the
// state-feedback and lqr controllers' lanes. A lane computes StateFeedbackLaw::input with the
// same operations in the same order, so it gives the scalar law's bits for the same state.
#include <cstddef>
#include <functional>
#include <span>

#include "tuner/control_export.hpp"
#include "tuner/lanes.hpp"
#include "tuner/linear_model.hpp"

namespace tuner {

class TUNER_CONTROL_EXPORT StateFeedbackLanes final : public ControllerLanes {
 public:
  // How a candidate's gains become its law (state-feedback: K itself; lqr: K from the Riccati
  // equation); it throws, as the factory's create() would, for gains it refuses. Every lane's law
  // must share the operating point, input and tracked states of the first one set.
  using MakeLaw = std::function<StateFeedbackLaw(std::span<const double> gains)>;
  explicit StateFeedbackLanes(MakeLaw make_law) : make_law_(std::move(make_law)) {}

  void set_gains(std::size_t lane, std::span<const double> gains) override;
  void update(const LaneValues& t, const LaneState& s, const LaneReference& ref,
              const LaneMask& active, LaneValues& u) override;

 private:
  MakeLaw make_law_;
  StateFeedbackLaw shared_;  // the operating point, input and tracked states of every lane
  bool have_law_ = false;
  LaneState gain_;  // gain_[i][l]: lane l's gain on state i
};

}  // namespace tuner
