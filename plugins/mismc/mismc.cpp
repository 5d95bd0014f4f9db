#include "mismc.hpp"

#include "adaline_lanes.hpp"
#include "tuner/error.hpp"
#include "tuner/sliding_mode_lanes.hpp"
#include "tuner/sliding_mode_linearization.hpp"

namespace tuner::mismc {

MismcController::MismcController(const IntegralSlidingModeOptions& law,
                                 const AdalineOptions& adaline, const Plant& model)
    : law_(law), adalines_{Adaline(adaline), Adaline(adaline)}, model_(&model) {}

double MismcController::update(double /*t*/, const State& s, const Reference& ref) {
  const SlidingTerms& terms = law_.update(s, ref, model_->affine(s, 0.0));
  double va = 0.0;
  for (std::size_t q = 0; q < kLoopCount; ++q) {
    if (!law_.options().enabled[q]) continue;
    const SlidingLoopTerms& t = terms[q];
    outputs_[q] = adalines_[q].output(t.switching);
    va += t.equivalent + outputs_[q];
    // The LMS error: s_q in volt-seconds. In the loop's own dynamics s_q_dot = -b_q y_q (+ the
    // disturbance), so dividing by b_q gives the sign that makes the update descend s_q^2 / 2
    // (docs/controllers.md); the weights move after the output is used (W(n+1) from X(n)).
    adalines_[q].learn(t.switching, t.s / t.input_gain);
  }
  return va;
}

ParameterList mismc_parameters() {
  ParameterList params = sliding_mode_parameters();
  // Log scale over five decades: the rate matters by its order of magnitude (0 would switch the
  // Adaline off, which is ISMC; a log box cannot hold it).
  params.push_back({"gamma", 1e-5, 1e-7, 10.0, "",
                    "Adaline learning rate per control step (LMS error s_q/b_q in V s)",
                    ParameterScale::log});
  params.push_back({"weight_limit", 10.0, 1.0, 1e4, "",
                    "bound on each Adaline weight (|W_i| <= this), keeps the weights finite"});
  return params;
}

void MismcFactory::check_plant(const PlantShape& shape) const {
  require_position_tilt(shape, "mismc");
}

ParameterList MismcFactory::parameters() const { return mismc_parameters(); }

namespace {

// The Adaline's options from the gains after the nine sliding-mode ones.
AdalineOptions adaline_options(std::span<const double> gains) {
  AdalineOptions adaline;
  adaline.learning_rate = gains[kSlidingModeParameterCount];
  adaline.weight_limit = gains[kSlidingModeParameterCount + 1];
  std::string why;
  if (!adaline.is_valid(&why)) throw UsageError("mismc: " + why);
  return adaline;
}

}  // namespace

std::unique_ptr<Controller> MismcFactory::create(std::span<const double> gains,
                                                 const ControllerSetup& setup) const {
  check_values(mismc_parameters(), gains, "mismc");
  if (setup.model == nullptr) throw UsageError("mismc: needs a model plant (none was given)");
  return std::make_unique<MismcController>(
      sliding_mode_options(gains, setup.dt, position_tilt_indices(setup, "mismc")),
      adaline_options(gains), *setup.model);
}

std::optional<ControllerLinearization> MismcFactory::linearization(
    std::span<const double> gains, const ControllerSetup& setup) const {
  check_values(mismc_parameters(), gains, "mismc");
  if (setup.model == nullptr) throw UsageError("mismc: needs a model plant (none was given)");
  // Frozen at their initial values, the weights make y = W0 * switching + W1 (W1 = 0 at rest).
  const AdalineOptions adaline = adaline_options(gains);
  return sliding_mode_linearization(
      sliding_mode_options(gains, setup.dt, position_tilt_indices(setup, "mismc")), *setup.model,
      adaline.initial_weights[0]);
}

namespace {

// MISMC for a lane group: the law per lane on the model's affine form per lane, then each
// lane's Adalines.
class MismcLanes final : public ControllerLanes {
 public:
  MismcLanes(const ControllerSetup& setup, const PlantLanes& model)
      : dt_(setup.dt),
        indices_(position_tilt_indices(setup, "mismc")),
        law_(sliding_mode_options(default_values(mismc_parameters()), dt_, indices_)),
        model_(&model),
        affine_{LaneState(setup.model->shape().size()), LaneState(setup.model->shape().size())} {
    const AdalineOptions defaults = adaline_options(default_values(mismc_parameters()));
    for (std::size_t l = 0; l < kLaneWidth; ++l) adalines_.set_lane(l, defaults);
  }

  void set_gains(std::size_t lane, std::span<const double> gains) override {
    check_values(mismc_parameters(), gains, "mismc");
    const IntegralSlidingModeOptions law = sliding_mode_options(gains, dt_, indices_);
    const AdalineOptions adaline = adaline_options(gains);  // both checked before either is set
    law_.set_lane(lane, law);
    adalines_.set_lane(lane, adaline);
  }
  void update(const LaneValues& /*t*/, const LaneState& s, const LaneReference& ref,
              const LaneMask& active, LaneValues& u) override {
    model_->affine(s, no_disturbance_, affine_);  // the model knows no disturbance
    law_.update(s, ref, affine_, active);
    adalines_.voltage(law_, u);
  }

 private:
  double dt_;
  PositionTiltIndices indices_;
  IntegralSlidingModeLanes law_;
  AdalineLanes adalines_;
  const PlantLanes* model_;
  LaneAffineModel affine_;
  const LaneValues no_disturbance_{};
};

}  // namespace

std::unique_ptr<ControllerLanes> MismcFactory::create_lanes(const ControllerSetup& setup) const {
  if (setup.model == nullptr || setup.model->lanes() == nullptr) return nullptr;
  return std::make_unique<MismcLanes>(setup, *setup.model->lanes());
}

}  // namespace tuner::mismc
