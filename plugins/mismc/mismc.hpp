#pragma once
// MISMC-Adaline: ISMC with each loop's switching term replaced by an Adaline's output
// (Karam & Mjeed 2018, section IV; our reading of Eqs. 33-35 in docs/controllers.md).
#include <array>
#include <memory>
#include <span>

#include "adaline.hpp"
#include "tuner/controller.hpp"
#include "tuner/sliding_mode.hpp"

namespace tuner::mismc {

// For each loop q: u_q = equivalent_q + y_q, y_q = W_q . [switching_q, 1], then
// W_q <- W_q + gamma * (s_q / b_q) * [switching_q, 1] (bounded). Weights start at [1, 0] in
// every episode (a new controller per episode), so the first step is exactly ISMC.
class MismcController : public Controller {
 public:
  // `model` must outlive the controller (the engine's model plant does).
  MismcController(const IntegralSlidingModeOptions& law, const AdalineOptions& adaline,
                  const Plant& model);

  // Throws RunError if the model's b_q is ~0 (see IntegralSlidingMode::update).
  double update(double t, const State& s, const Reference& ref) override;

  // The sliding-mode terms, the Adaline outputs used and the weights after the last update.
  const SlidingTerms& terms() const { return law_.terms(); }
  double adaline_output(std::size_t loop) const { return outputs_[loop]; }
  const std::array<double, 2>& weights(std::size_t loop) const { return adalines_[loop].weights(); }

 private:
  IntegralSlidingMode law_;
  std::array<Adaline, kLoopCount> adalines_;
  std::array<double, kLoopCount> outputs_{};
  const Plant* model_;
};

// The nine ismc parameters, then gamma and weight_limit.
ParameterList mismc_parameters();

class MismcFactory : public ControllerFactory {
 public:
  // Refuses, once at start, a plant without a position-and-tilt structure (require_position_tilt).
  void check_plant(const PlantShape& shape) const override;
  ParameterList parameters() const override;
  // Throws UsageError for a wrong number of gains, phi <= 0, gamma < 0, weight_limit < 1
  // (W = [1, 0] must fit), a missing model or dt <= 0.
  std::unique_ptr<Controller> create(std::span<const double> gains,
                                     const ControllerSetup& setup) const override;
  // The law with the Adaline's weights frozen at their initial [1, 0], inside the boundary
  // layer (tuner/sliding_mode_linearization.hpp): ISMC's linearization.
  std::optional<ControllerLinearization> linearization(std::span<const double> gains,
                                                       const ControllerSetup& setup) const override;
  // The law and its Adalines over lanes (adaline_lanes.hpp) on the model's lanes; nullptr when
  // the model plant offers none (or there is none).
  std::unique_ptr<ControllerLanes> create_lanes(const ControllerSetup& setup) const override;
};

}  // namespace tuner::mismc
