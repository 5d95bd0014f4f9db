#pragma once
// The progress line on a terminal: iteration, evaluations, best cost, episodes/s, time left.
#include <cstddef>

#include "tuner/tuning.hpp"

namespace tuner::app {

// Seconds left, from the time per simulated step so far and the steps of the evaluations left,
// each taken at its full length (every scenario to its end). Early candidates fall within a few
// steps, so a time per episode would promise far too little; a swarm that converges keeps its
// robots up, which is what the full length assumes. 0 when nothing is left or nothing ran yet.
double seconds_left(double wall_s, std::size_t steps_done, std::size_t evaluations_done,
                    std::size_t total_evaluations, std::size_t steps_per_evaluation);

class ProgressLine {
 public:
  // Shown only when stderr is a terminal and not quiet. steps_per_evaluation: the integration
  // steps of one candidate that stays up in every scenario.
  ProgressLine(bool quiet, std::size_t total_iterations, std::size_t total_evaluations,
               std::size_t scenarios, std::size_t steps_per_evaluation);
  // steps_done: the integration steps of the run so far.
  void update(const HistoryEntry& entry, std::size_t steps_done);
  void finish();  // ends the line

 private:
  bool enabled_;
  std::size_t total_iterations_, total_evaluations_, scenarios_, steps_per_evaluation_;
  bool printed_ = false;
};

}  // namespace tuner::app
