#include "progress_line.hpp"

#include <cstdio>
#include <unistd.h>

namespace tuner::app {

ProgressLine::ProgressLine(bool quiet, std::size_t total_iterations,
                           std::size_t total_evaluations, std::size_t scenarios)
    : enabled_(!quiet && ::isatty(STDERR_FILENO)),
      total_iterations_(total_iterations),
      total_evaluations_(total_evaluations),
      scenarios_(scenarios) {}

void ProgressLine::update(const HistoryEntry& h) {
  if (!enabled_) return;
  const double episodes_per_s =
      h.wall_s > 0.0 ? static_cast<double>(h.evaluations * scenarios_) / h.wall_s : 0.0;
  const double left = h.evaluations > 0 && total_evaluations_ > h.evaluations
                          ? h.wall_s / static_cast<double>(h.evaluations) *
                                static_cast<double>(total_evaluations_ - h.evaluations)
                          : 0.0;
  std::fprintf(stderr, "\r\033[Kiteration %zu/%zu  evaluations %zu/%zu  best %.6g  %.0f episodes/s  %.0f s left",
               h.iteration, total_iterations_, h.evaluations, total_evaluations_, h.best_cost,
               episodes_per_s, left);
  std::fflush(stderr);
  printed_ = true;
}

void ProgressLine::finish() {
  if (enabled_ && printed_) std::fputc('\n', stderr);
}

}  // namespace tuner::app
