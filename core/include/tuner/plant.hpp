#pragma once
// The plant interface: a position-and-tilt mechanical system driven by one voltage.
//
// When the engine calls what:
// - PlantFactory::parameters(), create(): on the main thread, when a command starts: once for
//   the simulated plant of each scenario (its overrides applied) and once for the controller's
//   model plant (ControllerSetup::model). Values come in parameters() order, already checked
//   against each parameter's [lower, upper].
// - Plant members: from every worker thread at once, for the whole run; the model plant also
//   from controllers (Plant::affine). A Plant is immutable after creation and shared read-only,
//   so every member function is const and must be safe to call concurrently (no caches, no
//   mutable members). Per step the runner calls limit_voltage() and disturbance() once and
//   derivative() four times (step()).
// What may throw, and what happens:
// - PlantFactory::parameters(), create(): anything thrown ends the command with one line naming
//   the plant (kind, name, file), the function and the message: exit 2 for a UsageError (values
//   it refuses, by convention, naming the value), 3 for anything else (a RunError for a failure
//   to build, any other std::exception, a type that is no std::exception); returning nullptr is
//   a run-time error too. Nothing is written.
// - The per-step functions (derivative(), step(), affine(), disturbance(), limit_voltage())
//   should not throw: an exception there, of any type, marks that episode failed with its message
//   ("at t = 0.5 s: ..."); the run goes on. They are called on the plugin's object directly, at
//   no cost per step. A non-finite state is not an error: the episode runner counts it as a fall.
#include <memory>
#include <span>

#include "tuner/plugin_base.hpp"
#include "tuner/state.hpp"

namespace tuner {

// What is held constant over one integration step (zero-order hold).
struct PlantInput {
  double voltage = 0.0;  // V, after the plant's voltage limit
  double force = 0.0;    // N, horizontal disturbance on the body
};

class Plant {
 public:
  virtual ~Plant();

  // ds/dt for inputs held over the step.
  virtual State derivative(const State& s, const PlantInput& in) const = 0;

  // The disturbance force at time t (sampled at the start of a step, then held).
  virtual double disturbance(double t) const = 0;

  // The voltage actually applied for a commanded one (the optional actuator limit).
  virtual double limit_voltage(double commanded) const = 0;

  // Accelerations as f + b*Va: f is the solution at Va = 0, b the solution at Va = 1 minus f.
  // Exact for plants affine in the voltage, which is what model-based controllers assume.
  AffineModel affine(const State& s, double force) const;

  // One classic fourth-order Runge-Kutta step of length dt with `in` held over it.
  State step(const State& s, const PlantInput& in, double dt) const;
};

class PlantFactory : public PluginFactory {
 public:
  // A plant with the given parameter values (in parameters() order, already range-checked).
  virtual std::unique_ptr<Plant> create(std::span<const double> values) const = 0;
};

}  // namespace tuner
