#pragma once
// What the engine checks in what an optimizer hands it, before anything is simulated (tune(), so
// every front end gets it).
//
// An optimizer plugin is trusted for nothing it returns: a batch that is empty, whose rows are not
// as wide as the search box, or that holds a value that is not finite or lies outside the box is
// a RunError naming the optimizer, the iteration, the first bad row and column and the bound it
// broke; no episode runs for it. An optimizer whose iteration() goes back, or stays where it is
// for kMaxAsksPerIteration asks in a row, is stopped the same way, so no run goes on forever.
#include <cstddef>
#include <string>
#include <vector>

#include "tuner/export.hpp"
#include "tuner/optimizer.hpp"

namespace tuner {

// The search as tune() sees it: who searches, and in which box.
struct BatchSpec {
  std::string optimizer;           // the optimizer's name, for messages
  Box box;                         // the box it was set up with (OptimizerSetup::box)
  std::vector<std::string> names;  // of the box's dimensions, for messages; may be empty
};

// Asks in a row that may leave iteration() where it is. The bundled optimizers need one ask per
// iteration (the swarms) or two (cuckoo search); a thousand leaves room for any honest scheme.
inline constexpr std::size_t kMaxAsksPerIteration = 1000;

// iteration() before the first tell of a run: no iteration completed yet.
inline constexpr std::size_t kNoIteration = static_cast<std::size_t>(-1);

// Throws RunError if `batch` is empty, its rows are not space.box.dim() wide, or a value is not
// finite or lies outside the box. `iteration` is the one the batch is for (0: the initial
// population).
TUNER_CORE_EXPORT void check_batch(const Batch& batch, const BatchSpec& space,
                                   std::size_t iteration);

// Throws RunError if an optimizer that had completed iteration `before` (or kNoIteration) reports
// `now` after a tell: a value below `before`.
TUNER_CORE_EXPORT void check_iteration_order(const BatchSpec& space, std::size_t before,
                                             std::size_t now);

// Throws RunError if `asks` batches have been asked for since iteration() last changed (it was
// `iteration`, or kNoIteration) and that reaches kMaxAsksPerIteration.
TUNER_CORE_EXPORT void check_progress(const BatchSpec& space, std::size_t asks,
                                      std::size_t iteration);

}  // namespace tuner
