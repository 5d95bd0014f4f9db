#include "progress_line.hpp"

#include <unistd.h>

#include <cstdio>

namespace tuner::app {

double seconds_left(double wall_s, std::size_t steps_done, std::size_t evaluations_done,
                    std::size_t total_evaluations, std::size_t steps_per_evaluation) {
  if (steps_done == 0 || wall_s <= 0.0 || evaluations_done >= total_evaluations) return 0.0;
  const double steps_left = static_cast<double>(total_evaluations - evaluations_done) *
                            static_cast<double>(steps_per_evaluation);
  return wall_s / static_cast<double>(steps_done) * steps_left;
}

ProgressLine::ProgressLine(bool quiet, std::size_t total_iterations, std::size_t total_evaluations,
                           std::size_t scenarios, std::size_t steps_per_evaluation)
    : enabled_(!quiet && ::isatty(STDERR_FILENO)),
      total_iterations_(total_iterations),
      total_evaluations_(total_evaluations),
      scenarios_(scenarios),
      steps_per_evaluation_(steps_per_evaluation) {}

void ProgressLine::update(const HistoryEntry& h, std::size_t steps_done) {
  if (!enabled_) return;
  const double episodes_per_s =
      h.wall_s > 0.0 ? static_cast<double>(h.evaluations * scenarios_) / h.wall_s : 0.0;
  const double left =
      seconds_left(h.wall_s, steps_done, h.evaluations, total_evaluations_, steps_per_evaluation_);
  std::fprintf(stderr,
               "\r\033[Kiteration %zu/%zu  evaluations %zu/%zu  best %.6g  %.0f episodes/s  "
               "%.0f s left",
               h.iteration, total_iterations_, h.evaluations, total_evaluations_, h.best_cost,
               episodes_per_s, left);
  std::fflush(stderr);
  printed_ = true;
}

void ProgressLine::finish() {
  if (enabled_ && printed_) std::fputc('\n', stderr);
}

}  // namespace tuner::app
