#pragma once
// ISMC: the integral sliding-mode controller of Karam & Mjeed 2018 (section III, signs
// corrected: docs/controllers.md). The law itself is in
// tuner/sliding_mode.hpp, shared with mismc.
#include <memory>
#include <span>

#include "tuner/controller.hpp"
#include "tuner/sliding_mode.hpp"

namespace tuner::ismc {

// Va = sum over q in {x, theta} of (q_d_ddot - f_q + l1_q e_q + l2_q e_q_dot) / b_q
//      + (k_q / b_q) sat(s_q / phi), with f, b from the model at the measured state.
class IsmcController : public Controller {
 public:
  // `model` must outlive the controller (the engine's model plant does).
  IsmcController(const IntegralSlidingModeOptions& options, const Plant& model);

  // Throws RunError if the model's b_q is ~0 (see IntegralSlidingMode::update).
  double update(double t, const State& s, const Reference& ref) override;

  // The sliding variables and switching terms of the last update.
  const SlidingTerms& terms() const { return law_.terms(); }

 private:
  IntegralSlidingMode law_;
  const Plant* model_;
};

// lambda_x, lambda_theta, k_x, k_theta, l1_x, l2_x, l1_theta, l2_theta, phi.
ParameterList ismc_parameters();

class IsmcFactory : public ControllerFactory {
 public:
  // Refuses, once at start, a plant without a position-and-tilt structure (require_position_tilt).
  void check_plant(const PlantShape& shape) const override;
  ParameterList parameters() const override;
  // Throws UsageError for a wrong number of gains, phi <= 0, a missing model or dt <= 0.
  std::unique_ptr<Controller> create(std::span<const double> gains,
                                     const ControllerSetup& setup) const override;
  // The law inside its boundary layer (tuner/sliding_mode_linearization.hpp): order 1.
  std::optional<ControllerLinearization> linearization(std::span<const double> gains,
                                                       const ControllerSetup& setup) const override;
  // The law over lanes (tuner/sliding_mode_lanes.hpp) on the model's lanes; nullptr when the
  // model plant offers none (or there is none).
  std::unique_ptr<ControllerLanes> create_lanes(const ControllerSetup& setup) const override;
};

}  // namespace tuner::ismc
