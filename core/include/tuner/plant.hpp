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
//   mutable members). Per step the runner calls limit_voltage(), disturbance() and step() once;
//   model-based controllers call affine() on their model plant once per step.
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
#include <cstddef>
#include <memory>
#include <span>

#include "tuner/plugin_base.hpp"
#include "tuner/state.hpp"
#include "tuner/export.hpp"

namespace tuner {

// What is held constant over one integration step (zero-order hold).
struct PlantInput {
  double voltage = 0.0;  // V, after the plant's voltage limit
  double force = 0.0;    // N, horizontal disturbance on the body
};

class TUNER_CORE_EXPORT Plant {
 public:
  virtual ~Plant();

  // ds/dt for inputs held over the step.
  virtual State derivative(const State& s, const PlantInput& in) const = 0;

  // The disturbance force at time t (sampled at the start of a step, then held).
  virtual double disturbance(double t) const = 0;

  // The voltage actually applied for a commanded one (the optional actuator limit).
  virtual double limit_voltage(double commanded) const = 0;

  // Accelerations as f + b*Va. The default evaluates derivative() twice: f is the solution at
  // Va = 0, b the solution at Va = 1 minus f, which is exact (up to rounding) for plants affine
  // in the voltage, what model-based controllers assume. A plant with an analytic form
  // overrides it (one evaluation instead of two, and b without the cancellation of f).
  virtual AffineModel affine(const State& s, double force) const;

  // One classic fourth-order Runge-Kutta step of length dt with `in` held over it. The default is
  // rk4_step() over derivative() (four virtual calls); a plant overrides it with the same
  // rk4_step() over a derivative the compiler can inline.
  virtual State step(const State& s, const PlantInput& in, double dt) const;
};

// The classic fourth-order Runge-Kutta step of ds/dt = derivative(s, in), `in` held over the step:
// the one formula behind Plant::step and the plants that override it with an inlined derivative.
template <class Derivative>
State rk4_step(const Derivative& derivative, const State& s, const PlantInput& in, double dt) {
  const auto axpy = [&s](double h, const State& k) {
    State r;
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = s[i] + h * k[i];
    return r;
  };
  const State k1 = derivative(s, in);
  const State k2 = derivative(axpy(0.5 * dt, k1), in);
  const State k3 = derivative(axpy(0.5 * dt, k2), in);
  const State k4 = derivative(axpy(dt, k3), in);
  State next;
  for (std::size_t i = 0; i < next.size(); ++i)
    next[i] = s[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  return next;
}

class TUNER_CORE_EXPORT PlantFactory : public PluginFactory {
 public:
  // A plant with the given parameter values (in parameters() order, already range-checked).
  virtual std::unique_ptr<Plant> create(std::span<const double> values) const = 0;
};

}  // namespace tuner
