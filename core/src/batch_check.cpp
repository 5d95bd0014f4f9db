#include "tuner/batch_check.hpp"

#include <cmath>

#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner {

namespace {

std::string at(const BatchSpec& space, std::size_t iteration) {
  return "optimizer '" + space.optimizer + "' at iteration " + std::to_string(iteration);
}

std::string cell(const BatchSpec& space, std::size_t row, std::size_t column) {
  std::string where = "row " + std::to_string(row) + ", column " + std::to_string(column);
  if (column < space.names.size()) where += " (" + space.names[column] + ")";
  return where;
}

}  // namespace

void check_batch(const Batch& batch, const BatchSpec& space, std::size_t iteration) {
  const Box& box = space.box;
  if (batch.size() == 0)
    throw RunError("optimizer '" + space.optimizer + "' asked for an empty batch at iteration " +
                   std::to_string(iteration));
  if (batch.dim() != box.dim())
    throw RunError(at(space, iteration) + " gave rows of " + std::to_string(batch.dim()) +
                   " values for a box of " + std::to_string(box.dim()) + " (row 0, column " +
                   std::to_string(std::min(batch.dim(), box.dim())) + ")");
  for (std::size_t i = 0; i < batch.size(); ++i) {
    const auto row = batch.row(i);
    for (std::size_t j = 0; j < row.size(); ++j) {
      const double v = row[j];
      if (!std::isfinite(v))
        throw RunError(at(space, iteration) + ": " + cell(space, i, j) + " is " + format_number(v) +
                       ", not a finite number");
      if (v < box.lower[j])
        throw RunError(at(space, iteration) + ": " + cell(space, i, j) + " = " + format_number(v) +
                       " is below the lower bound " + format_number(box.lower[j]));
      if (v > box.upper[j])
        throw RunError(at(space, iteration) + ": " + cell(space, i, j) + " = " + format_number(v) +
                       " is above the upper bound " + format_number(box.upper[j]));
    }
  }
}

void check_iteration_order(const BatchSpec& space, std::size_t before, std::size_t now) {
  if (before == kNoIteration || now >= before) return;
  throw RunError("optimizer '" + space.optimizer + "': iteration() went back from " +
                 std::to_string(before) + " to " + std::to_string(now));
}

void check_progress(const BatchSpec& space, std::size_t asks, std::size_t iteration) {
  if (asks < kMaxAsksPerIteration) return;
  const std::string stayed = iteration == kNoIteration
                                 ? "no iteration was ever completed"
                                 : "iteration() stayed at " + std::to_string(iteration);
  throw RunError("optimizer '" + space.optimizer + "' asked for " + std::to_string(asks) +
                 " batches without completing an iteration (" + stayed + "; at most " +
                 std::to_string(kMaxAsksPerIteration) + " asks per iteration)");
}

}  // namespace tuner
