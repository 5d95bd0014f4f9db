#pragma once
// The progress line on a terminal: iteration, evaluations, best cost, episodes/s, time left.
#include <cstddef>

#include "tuner/tuning.hpp"

namespace tuner::app {

class ProgressLine {
 public:
  // Shown only when stderr is a terminal and not quiet.
  ProgressLine(bool quiet, std::size_t total_iterations, std::size_t total_evaluations,
               std::size_t scenarios);
  void update(const HistoryEntry& entry);
  void finish();  // ends the line

 private:
  bool enabled_;
  std::size_t total_iterations_, total_evaluations_, scenarios_;
  bool printed_ = false;
};

}  // namespace tuner::app
