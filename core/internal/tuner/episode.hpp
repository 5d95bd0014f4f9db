#pragma once
// One closed-loop episode: a plant, a controller, a scenario.
#include <cstddef>
#include <string>
#include <vector>

#include "tuner/controller.hpp"
#include "tuner/export.hpp"
#include "tuner/metrics.hpp"
#include "tuner/plant.hpp"
#include "tuner/scenario.hpp"

namespace tuner {

enum class EpisodeStatus {
  completed,   // ran the whole duration inside the terminal condition
  fell,        // met a terminal condition (PlantShape::terminal or a terminal window: its
               // `what`, e.g. "fell"; EpisodeResult::ended_by says which)
  failed,      // the controller threw or returned a non-finite input
  non_finite,  // the state stopped being finite (API 5; before, reported as `fell`)
};

TUNER_CORE_EXPORT const char* to_string(EpisodeStatus status);

struct EpisodeResult {
  EpisodeStatus status = EpisodeStatus::completed;
  double end_time = 0.0;   // s: the duration, or the time of the fall or failure
  std::size_t steps = 0;   // integration steps taken
  EpisodeMetrics metrics;  // over [0, end_time]
  std::string message;     // why it failed (empty otherwise)
  // For `fell`: which end condition, in end_conditions() order (0: PlantShape::terminal if
  // the plant has one, then its terminal windows).
  std::size_t ended_by = 0;
};

// The verb of an episode's end: the condition's `what` for `fell`, "became non-finite",
// "failed", "completed".
TUNER_CORE_EXPORT std::string end_verb(const EpisodeResult& result, const PlantShape& shape);

// Receives every sample of an episode: row k holds t_k, the state at t_k, the input applied
// from t_k to t_{k+1}, the reference at t_k and the plant's disturbance. The last row (t = end)
// carries the input the controller would apply next.
class TUNER_CORE_EXPORT TrajectorySink {
 public:
  virtual ~TrajectorySink();
  virtual void record(double t, const State& s, double u, const Reference& ref,
                      double disturbance) = 0;
};

// The tail window of an episode of `scenario` (metrics.hpp): its last kTailFraction, with the
// settling band of 2 % of the step's size (of 1, in the tracked output's unit, for a step of size
// 0); for a sine, 2 % of its amplitude, by which the tail's error may exceed the window's before.
// The step's size is measured from the tracked output's initial value (the scenario's initial
// state, else the plant's operating point), as the step metrics measure it.
TUNER_CORE_EXPORT TailWindow tail_window(const Scenario& scenario, const PlantShape& shape);

// The tracked output's value at the start of an episode of `scenario` on a plant of `shape`.
TUNER_CORE_EXPORT double initial_output(const Scenario& scenario, const PlantShape& shape);

// Runs one episode. The controller runs once at the start of each step; its input (after the
// plant's limit) and the disturbance are held over the step. The reference tracks
// s[shape.tracked_state]; |s[terminal state]| >= scenario.terminal_limit, or a state outside one
// of scenario.terminal_bounds, ends the episode as `fell`; a non-finite state as `non_finite`. The
// scenario's initial state must have the plant's size (fit_to_plant). A plant with a PlantEpisode
// (Plant::start_episode) steps through it; otherwise the plant's step(). Allocates nothing unless
// it fails or the plant's start_episode() does.
TUNER_CORE_EXPORT EpisodeResult run_episode(const Plant& plant, Controller& controller,
                                            const Scenario& scenario,
                                            TrajectorySink* sink = nullptr);

}  // namespace tuner
