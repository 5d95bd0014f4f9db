#pragma once
// The controller interface.
//
// Lifecycle: the engine creates one Controller per episode with ControllerFactory::create (so a
// controller may keep state: integrators, neural weights), calls update() once at the start of
// every step in time order, and destroys it at the end of the episode. Different episodes run on
// different threads at once, each with its own instance: a controller must not share mutable
// state between instances. The model plant is shared read-only.
// Errors: create() may throw UsageError for gains it refuses; update() may throw, which marks
// that episode failed (the run goes on); a non-finite voltage is treated the same way.
#include <memory>
#include <span>

#include "tuner/plant.hpp"
#include "tuner/plugin_base.hpp"
#include "tuner/state.hpp"

namespace tuner {

struct ControllerSetup {
  // The controller's model of the plant: nominal parameters (no payload, no disturbance) unless
  // the user configured it otherwise. Never the plant being simulated.
  const Plant* model = nullptr;
  double dt = 0.0;  // control period = integration step (s)
};

class Controller {
 public:
  virtual ~Controller();
  // The voltage to apply from t to t + dt, given the measured state and the reference at t.
  virtual double update(double t, const State& s, const Reference& ref) = 0;
};

class ControllerFactory : public PluginFactory {
 public:
  // A fresh controller for one episode; gains follow parameters() order.
  virtual std::unique_ptr<Controller> create(std::span<const double> gains,
                                             const ControllerSetup& setup) const = 0;
};

}  // namespace tuner
