#pragma once
// One closed-loop episode: a plant, a controller, a scenario.
#include <cstddef>
#include <string>

#include "tuner/controller.hpp"
#include "tuner/export.hpp"
#include "tuner/metrics.hpp"
#include "tuner/plant.hpp"
#include "tuner/scenario.hpp"

namespace tuner {

enum class EpisodeStatus {
  completed,  // ran the whole duration inside the terminal condition
  fell,       // met the terminal condition (PlantShape::terminal: its `what`, e.g. "fell"),
              // or the state stopped being finite
  failed,     // the controller threw or returned a non-finite input
};

TUNER_CORE_EXPORT const char* to_string(EpisodeStatus status);

struct EpisodeResult {
  EpisodeStatus status = EpisodeStatus::completed;
  double end_time = 0.0;   // s: the duration, or the time of the fall or failure
  std::size_t steps = 0;   // integration steps taken
  EpisodeMetrics metrics;  // over [0, end_time]
  std::string message;     // why it failed (empty otherwise)
};

// Receives every sample of an episode: row k holds t_k, the state at t_k, the input applied
// from t_k to t_{k+1}, the reference at t_k and the plant's disturbance. The last row (t = end)
// carries the input the controller would apply next.
class TUNER_CORE_EXPORT TrajectorySink {
 public:
  virtual ~TrajectorySink();
  virtual void record(double t, const State& s, double u, const Reference& ref,
                      double disturbance) = 0;
};

// Runs one episode. The controller runs once at the start of each step; its input (after the
// plant's limit) and the disturbance are held over the step. The reference tracks
// s[shape.tracked_state]; |s[terminal state]| >= scenario.terminal_limit ends the episode as
// `fell`. The scenario's initial state must have the plant's size (fit_to_plant). A plant with a
// PlantEpisode (Plant::start_episode) steps through it; otherwise the plant's step(). Allocates
// nothing unless it fails or the plant's start_episode() does.
TUNER_CORE_EXPORT EpisodeResult run_episode(const Plant& plant, Controller& controller,
                                            const Scenario& scenario,
                                            TrajectorySink* sink = nullptr);

}  // namespace tuner
