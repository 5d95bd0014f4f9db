#pragma once
// The plant interface: a system of any state size (1 to kMaxStateDim) driven by one input,
// declaring its shape (states, input, tracked output, terminal condition, scenarios).
//
// When the engine calls what:
// - PlantFactory::parameters(), shape(), create(): on the main thread, when a command starts:
//   shape() once to check it (1 <= n <= kMaxStateDim, indices in range, names unique), create()
//   once for the simulated plant of each scenario (its overrides applied) and once for the
//   controller's model plant (ControllerSetup::model). Values come in parameters() order, already
//   checked against each parameter's [lower, upper]. Every created plant's shape() must equal the
//   factory's shape() (the engine checks the dimension).
// - Plant members: from every worker thread at once, for the whole run; the model plant also
//   from controllers (Plant::affine). A Plant is immutable after creation and shared read-only,
//   so every member function is const and must be safe to call concurrently (no caches, no
//   mutable members). Per step the runner calls limit_input(), disturbance() and step() once;
//   model-based controllers call affine() on their model plant once per step.
// What may throw, and what happens:
// - PlantFactory::parameters(), shape(), create(): anything thrown ends the command with one line
//   naming the plant (kind, name, file), the function and the message: exit 2 for a UsageError
//   (values it refuses, by convention, naming the value), 3 for anything else (a RunError for a
//   failure to build, any other std::exception, a type that is no std::exception); returning
//   nullptr is a run-time error too. Nothing is written.
// - The per-step functions (derivative(), step(), affine(), disturbance(), limit_input())
//   should not throw: an exception there, of any type, marks that episode failed with its message
//   ("at t = 0.5 s: ..."); the run goes on. They are called on the plugin's object directly, at
//   no cost per step. A non-finite state is not an error either: the episode runner ends the
//   episode with its own status, EpisodeStatus::non_finite, never as one of the plant's terminal
//   events.
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "tuner/export.hpp"
#include "tuner/lanes.hpp"
#include "tuner/plugin_base.hpp"
#include "tuner/reference_profile.hpp"
#include "tuner/state.hpp"

namespace tuner {

// A named physical quantity: a state, the input. `unit` is "" for a dimensionless one.
struct Quantity {
  std::string name;
  std::string unit;
  std::string description;
};

// Where the four quantities of a cart-and-pendulum structure sit in the state: what the
// position-and-tilt controllers (ismc, mismc) need.
struct PositionTiltIndices {
  std::size_t position = 0, velocity = 1, tilt = 2, tilt_rate = 3;
};

// |s[state]| >= the value of the plant parameter `limit_parameter` ends an episode; `what` is the
// verb the reports and messages use (twsb: "fell").
struct TerminalCondition {
  std::size_t state = 0;
  std::string limit_parameter;
  std::string what = "ended";
};

// One terminal window (API 5): s[state] <= the lower bound or >= the upper bound ends an
// episode, reported with `what` ("hit the magnet"). A bound is the value of a plant parameter
// (so a scenario or --set can move it), or its negative when the name starts with '-'
// ("-theta_fall"); an empty name leaves that side open. TerminalCondition{i, p, w} is the
// window {i, "-p", "p", w}.
struct TerminalWindow {
  std::size_t state = 0;
  std::string lower_parameter;
  std::string upper_parameter;
  std::string what = "ended";
};

// A scenario the plant offers beyond the generic step and sine (twsb: "disturbance").
struct PlantScenario {
  std::string name;
  std::string description;
  // Relative to the operating point and in units of PlantShape::default_step: amplitude 1 (the
  // default, a step at t = 0) is one default step away from the operating point's tracked value.
  ReferenceProfile reference;
  // Plant parameters the scenario sets over the plant's configuration (the model never sees them).
  std::vector<std::pair<std::string, double>> plant_overrides;
  double duration = 10.0;  // s
};

struct PlantShape {
  std::vector<Quantity> states;       // n = states.size(), 1 <= n <= kMaxStateDim
  Quantity input;                     // twsb: {"Va", "V", "motor voltage"}
  std::string input_limit_parameter;  // the parameter limit_input() applies; "" if none
  std::size_t tracked_state = 0;      // a reference tracks s[tracked_state]
  std::optional<TerminalCondition> terminal;
  std::optional<PositionTiltIndices> position_tilt;  // set only by position-and-tilt plants
  State operating_point;  // where LQR linearizes (twsb: upright at rest), of size n
  double operating_input = 0.0;
  std::vector<PlantScenario> scenarios;
  // API 5. Episodes start at operating_point unless a scenario gives an initial state.
  // Any number of terminal windows, checked after `terminal` (which stays for source
  // compatibility): maglev's "hit the magnet" (z <= z_min) and "dropped" (z >= z_max).
  std::vector<TerminalWindow> terminal_windows;
  // The generic step's size in the tracked state's unit, signed (maglev: -0.002 m, 2 mm toward
  // the magnet); the generic sine's amplitude is half of it, and the plant's own scenarios'
  // references are in units of it. Finite and non-zero.
  double default_step = 1.0;

  std::size_t size() const { return states.size(); }
};

// Throws UsageError naming `where` if the shape cannot be simulated: n = 0 or n > kMaxStateDim,
// a tracked, terminal or position-tilt index out of range, an operating point of another size,
// an empty or repeated state name, a terminal window with no bound or its state out of range, a
// default step of 0 or not finite, a watched state whose ise_/max_abs_ metric would take a fixed
// metric's name (check_metric_names, metric_table.hpp: a state u gives max_abs_u).
TUNER_CORE_EXPORT void validate(const PlantShape& shape, const std::string& where);

// A plant's end conditions as windows, in the order EpisodeResult::ended_by counts them:
// PlantShape::terminal (as {state, "-limit", "limit", what}), then the terminal windows.
TUNER_CORE_EXPORT std::vector<TerminalWindow> end_conditions(const PlantShape& shape);

// What is held constant over one integration step (zero-order hold).
struct PlantInput {
  double u = 0.0;            // the input, after the plant's limit (PlantShape::input's unit)
  double disturbance = 0.0;  // the plant's own disturbance (Plant::disturbance) at the step start
};

// One episode's own simulation of a plant whose simulation keeps state outside the engine's State
// (an FMU instance: its discrete states, its event indicators, a co-simulation's internal state).
// Made by Plant::start_episode() at the episode's start and used by that episode's thread only, so
// it may hold and mutate whatever it needs; destroyed when the episode ends.
class TUNER_CORE_EXPORT PlantEpisode {
 public:
  virtual ~PlantEpisode();
  // The state at t + dt from s at t, `in` held over the step (what Plant::step does for a plant
  // without one). May throw: the episode then fails with the message.
  virtual State step(const State& s, const PlantInput& in, double t, double dt) = 0;
};

class TUNER_CORE_EXPORT Plant {
 public:
  virtual ~Plant();

  // The plant's shape: the same as its factory's shape().
  virtual const PlantShape& shape() const = 0;

  // ds/dt for inputs held over the step; of the size of s.
  virtual State derivative(const State& s, const PlantInput& in) const = 0;

  // The plant's disturbance at time t (sampled at the start of a step, then held); 0 for a plant
  // without one.
  virtual double disturbance(double t) const = 0;

  // The input actually applied for a commanded one (the optional actuator limit).
  virtual double limit_input(double commanded) const = 0;

  // ds/dt as f + b*u. The default evaluates derivative() twice: f at u = 0, b at u = 1 minus f,
  // which is exact (up to rounding) for plants affine in the input, what model-based controllers
  // assume. A plant with an analytic form overrides it.
  virtual AffineModel affine(const State& s, double disturbance) const;

  // One classic fourth-order Runge-Kutta step of length dt with `in` held over it. The default is
  // rk4_step() over derivative() (four virtual calls); a plant overrides it with the same
  // rk4_step() over a derivative the compiler can inline.
  virtual State step(const State& s, const PlantInput& in, double dt) const;

  // The plant's lane interface (tuner/lanes.hpp), or nullptr (the default) for a plant that
  // offers none: the engine then runs it one candidate at a time. The object lives as long as
  // the plant (typically the plant itself, or a member).
  virtual const PlantLanes* lanes() const;

  // A simulation of its own for one episode starting at `initial` at t = 0, or nullptr (the
  // default): the episode then steps with step(). A plant returns one when it cannot step from
  // the State alone (an FMU: one FMU instance per episode, so episodes never share one). May
  // throw: the episode fails with the message.
  virtual std::unique_ptr<PlantEpisode> start_episode(const State& initial) const;

  // The exact Jacobians of derivative() at (s0, u0), disturbance 0, written into A (n x n, row
  // major) and B (n), for a plant that knows them (a linear model, a co-simulation FMU whose card
  // gives them); false (the default) to have linearize() differentiate derivative() numerically.
  virtual bool linearization(const State& s0, double u0, std::span<double> A,
                             std::span<double> B) const;
};

// The classic fourth-order Runge-Kutta step of ds/dt = derivative(s, in), `in` held over the step,
// over s.size() elements: the one formula behind Plant::step and the plants that override it.
// Vector is State, or any fixed-size array with size() and [] (a plant's own inlined form).
template <class Derivative, class Vector>
Vector rk4_step(const Derivative& derivative, const Vector& s, const PlantInput& in, double dt) {
  const std::size_t n = s.size();
  const auto axpy = [&s, n](double h, const Vector& k) {
    Vector r = s;
    for (std::size_t i = 0; i < n; ++i) r[i] = s[i] + h * k[i];
    return r;
  };
  const Vector k1 = derivative(s, in);
  const Vector k2 = derivative(axpy(0.5 * dt, k1), in);
  const Vector k3 = derivative(axpy(0.5 * dt, k2), in);
  const Vector k4 = derivative(axpy(dt, k3), in);
  Vector next = s;
  for (std::size_t i = 0; i < n; ++i)
    next[i] = s[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  return next;
}

class TUNER_CORE_EXPORT PlantFactory : public PluginFactory {
 public:
  // The shape of every plant this factory creates.
  virtual PlantShape shape() const = 0;
  // A plant with the given parameter values (in parameters() order, already range-checked).
  virtual std::unique_ptr<Plant> create(std::span<const double> values) const = 0;
};

}  // namespace tuner
