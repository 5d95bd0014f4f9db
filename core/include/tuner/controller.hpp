#pragma once
// The controller interface.
//
// When the engine calls what:
// - ControllerFactory::check_plant(), parameters_for_model(): on the main thread, when a command
//   starts, check_plant() first and once, before anything else is asked of the plant's shape;
//   then parameters_for_model(model) once (by default parameters_for(model.shape())), whose list
//   is used wherever the engine needs the controller's parameters (the search box,
//   --fix/--bounds/--gains/--initial, the report). It must return the same list every time for
//   one model. parameters() is the shape-free default `tuner plugins` lists.
// - ControllerFactory::create(): once per episode, that is once per (candidate, scenario) pair
//   of every batch, so a controller may keep state (integrators, neural weights) and starts
//   fresh every episode. Episodes run in parallel on the evaluator's worker threads, so
//   create() is called concurrently on the one factory: it must be const in fact as in name.
// - Controller::update(): once at the start of every integration step, in time order, on the
//   thread that created the instance; the input is held over the step. The instance is used
//   by that one thread only and destroyed at the end of its episode (on the same thread).
// - setup.model is shared read-only by all episodes at once: call only its const members.
//   A controller must not share mutable state between instances (no mutable statics).
// What may throw, and what happens:
// - create(): an exception of any type (UsageError for gains it refuses, by convention) marks
//   that episode failed with "creating the controller: <message>"; so does returning nullptr
//   (and a factory that returns nullptr for its own default parameters is refused at start). A
//   failed episode costs kFailedCost (objective.hpp), worse than any fall; the run goes on and
//   the report lists the first failure messages. A run in which every episode failed exits 3
//   with the first message (its report says `status: failed`); `tuner simulate` exits 3 on a
//   failed episode.
// - update(): an exception of any type marks the episode failed at that time ("at t = ... s:
//   <message>"); a non-finite input is treated the same way. It runs every step, on the
//   plugin's object directly: allocate nothing there.
// - check_plant(): a UsageError (by convention: one line, what the controller needs and what the
//   plant lacks) ends `tuner` and `tuner simulate` with that line, exit 2.
// - parameters(), parameters_for(), parameters_for_model(): an exception ends `tuner` and
//   `tuner simulate` with one line naming the controller (kind, name, file) and the message,
//   exit 2 for a UsageError and 3 for anything else; `tuner plugins` prints it under the plugin
//   and lists the others.
// Nothing may escape a destructor.
#include <memory>
#include <optional>
#include <span>

#include "tuner/controller_linearization.hpp"
#include "tuner/export.hpp"
#include "tuner/lanes.hpp"
#include "tuner/plant.hpp"
#include "tuner/plugin_base.hpp"
#include "tuner/state.hpp"

namespace tuner {

struct ControllerSetup {
  // The controller's model of the plant: nominal parameters (no payload, no disturbance) unless
  // the user configured it otherwise. Never the plant being simulated.
  const Plant* model = nullptr;
  double dt = 0.0;  // control period = integration step (s)
  // The plant's shape (the same for the model and the simulated plant): state names, the
  // tracked state, position_tilt. Set by the engine for every episode.
  const PlantShape* shape = nullptr;
};

// The plant's shape: setup.shape, or else the model's (nullptr if neither is given).
inline const PlantShape* plant_shape(const ControllerSetup& setup) {
  if (setup.shape) return setup.shape;
  return setup.model ? &setup.model->shape() : nullptr;
}

class TUNER_CORE_EXPORT Controller {
 public:
  virtual ~Controller();
  // The input to apply from t to t + dt, given the measured state and the reference at t.
  virtual double update(double t, const State& s, const Reference& ref) = 0;
};

class TUNER_CORE_EXPORT ControllerFactory : public PluginFactory {
 public:
  // Called once at start: throws UsageError with one line saying what the controller needs and
  // what the plant lacks (ismc: a position-and-tilt plant). The default accepts any plant.
  virtual void check_plant(const PlantShape& shape) const;
  // The controller's parameters for a plant of this shape (state-feedback: one gain per state;
  // lqr: a weight per state and r). The default: parameters().
  virtual ParameterList parameters_for(const PlantShape& shape) const;
  // The parameters for this plant given the controller's model plant (ControllerSetup::model),
  // for a controller whose defaults and box depend on the plant's dynamics, not only its shape
  // (state-feedback: the default gain is the LQR gain of the model's linearization; lqr and
  // state-feedback refuse here, once, a linearization no input can stabilize). The engine calls
  // it once at start, after check_plant, and uses its list wherever parameters_for's would be
  // used. The default: parameters_for(model.shape()).
  virtual ParameterList parameters_for_model(const Plant& model) const;
  // A fresh controller for one episode; gains follow the order of parameters_for_model(model),
  // the list the engine searches (by default parameters_for(shape), by default parameters()).
  virtual std::unique_ptr<Controller> create(std::span<const double> gains,
                                             const ControllerSetup& setup) const = 0;
  // A controller for one lane group (tuner/lanes.hpp), called like create() (once per group and
  // scenario, concurrently), its lanes' gains set afterwards (ControllerLanes::set_gains); or
  // nullptr (the default) when the controller offers no lanes for this setup (a model-based one
  // also returns nullptr when setup.model->lanes() is nullptr). The engine then runs create()
  // per candidate. An exception makes the engine do the same.
  virtual std::unique_ptr<ControllerLanes> create_lanes(const ControllerSetup& setup) const;
  // The linearization at the plant's operating point of the controller create(gains, setup)
  // would make (tuner/controller_linearization.hpp), or nullopt (the default): the controller
  // offers none, and the engine reports no stability margins for it (a margin constraint is
  // refused at start). Called on the main thread, once per result and, when a constraint names a
  // margin, once per candidate. Throws as create() does for gains it refuses.
  virtual std::optional<ControllerLinearization> linearization(std::span<const double> gains,
                                                               const ControllerSetup& setup) const;
};

}  // namespace tuner
