#pragma once
// One closed-loop episode: a plant, a controller, a scenario.
#include <cstddef>
#include <string>

#include "tuner/controller.hpp"
#include "tuner/metrics.hpp"
#include "tuner/plant.hpp"
#include "tuner/scenario.hpp"
#include "tuner/export.hpp"

namespace tuner {

enum class EpisodeStatus {
  completed,  // ran the whole duration upright
  fell,       // |theta| reached the fall angle, or the state stopped being finite
  failed,     // the controller threw or returned a non-finite voltage
};

TUNER_CORE_EXPORT const char* to_string(EpisodeStatus status);

struct EpisodeResult {
  EpisodeStatus status = EpisodeStatus::completed;
  double end_time = 0.0;   // s: the duration, or the time of the fall or failure
  std::size_t steps = 0;   // integration steps taken
  EpisodeMetrics metrics;  // over [0, end_time]
  std::string message;     // why it failed (empty otherwise)
};

// Receives every sample of an episode: row k holds t_k, the state at t_k, the voltage applied
// from t_k to t_{k+1} and the reference at t_k. The last row (t = end) carries the voltage the
// controller would apply next.
class TUNER_CORE_EXPORT TrajectorySink {
 public:
  virtual ~TrajectorySink();
  virtual void record(double t, const State& s, double voltage, const Reference& ref,
                      double force) = 0;
};

// Runs one episode. The controller runs once at the start of each step; its voltage (after the
// plant's limit) and the disturbance are held over the step. Allocates nothing unless it fails.
TUNER_CORE_EXPORT EpisodeResult run_episode(const Plant& plant, Controller& controller, const Scenario& scenario,
                          TrajectorySink* sink = nullptr);

}  // namespace tuner
