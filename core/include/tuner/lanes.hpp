#pragma once
// Lanes: the optional batched interface through which a plant and a controller advance
// kLaneWidth candidates of one scenario in lockstep, one call per step for all of them, so that a
// plugin can compute them with SIMD instructions (one candidate per vector lane).
//
// A plugin offers lanes by overriding Plant::lanes() (plant.hpp) or
// ControllerFactory::create_lanes() (controller.hpp); both default to "no lanes". The engine
// uses lanes for a run only when the simulated plants and the controller all offer them (and,
// for a model-based controller, when its model plant does: the controller's own create_lanes
// decides that), and the scalar interface otherwise: a plugin without lanes works as before.
//
// What the engine guarantees a lane plugin (API version 7):
// - The lanes hold candidates of one scenario (the engine chooses which, and when: those it
//   expects to run longest first). All lanes share the plant and dt; each lane runs its own
//   episode at its own time, so the time, the reference and the plant's disturbance are per lane.
//   When a lane's episode ends, the engine may start the next candidate in it at once (a
//   refill): it calls ControllerLanes::set_gains for that lane again, and that lane's next
//   update() is the first of its episode, at its time 0, while the other lanes go on.
// - Lanes that are not active (a candidate whose episode ended and no candidate left to start, a
//   lane never filled, a lane whose gains the controller refused) carry a finite, harmless state
//   (the plant's operating point) and input 0. Their results are ignored: compute them anyway (it
//   is cheaper than masking), but do not throw because of them.
// - A lane's results depend on its own candidate only: never mix lanes (no reduction across
//   them), so that a candidate's result is the same whichever lane, and beside whichever others,
//   it runs.
// - Per-step functions may throw; the engine then runs each candidate that was in the lanes on
//   the lanes again alone, and one that throws alone on the scalar interface, whose result and
//   message it reports (an exception costs time, never accuracy).
#include <array>
#include <cstddef>
#include <span>

#include "tuner/export.hpp"
#include "tuner/state.hpp"

namespace tuner {

// Candidates per lane group: 8 doubles, one AVX-512 register, two AVX2 or four SSE2 ones. Fixed
// by the API (not by the CPU or the build), so the group a candidate runs in, and hence its
// result, never depends on where it runs.
inline constexpr std::size_t kLaneWidth = 8;

// One double per lane, aligned for the widest vector load (and so with no padding: an array of
// them is one contiguous run of doubles).
struct alignas(64) LaneValues {
  std::array<double, kLaneWidth> v{};

  double& operator[](std::size_t lane) { return v[lane]; }
  const double& operator[](std::size_t lane) const { return v[lane]; }
  double* data() { return v.data(); }
  const double* data() const { return v.data(); }
};
static_assert(sizeof(LaneValues) == kLaneWidth * sizeof(double));

// Which lanes are active (see above).
using LaneMask = std::array<bool, kLaneWidth>;

// The state of every lane, structure of arrays: element i of lane l is s[i][l], so that one
// element of all lanes is one aligned run of kLaneWidth doubles. size() is the plant's n.
class LaneState {
 public:
  LaneState() = default;
  // n rows of zeros; throws std::length_error if n > kMaxStateDim.
  explicit LaneState(std::size_t n) : size_(checked(n)) {}

  std::size_t size() const { return size_; }
  // Sets the size (rows past it keep their values and are never read); throws
  // std::length_error if n > kMaxStateDim.
  void resize(std::size_t n) { size_ = checked(n); }
  LaneValues& operator[](std::size_t i) { return rows_[i]; }
  const LaneValues& operator[](std::size_t i) const { return rows_[i]; }

  // Every row, contiguous: element i of lane l at rows()[i * kLaneWidth + l].
  double* rows() { return rows_[0].data(); }
  const double* rows() const { return rows_[0].data(); }

  // One lane's state as a State, and back.
  State lane(std::size_t l) const {
    State s(size_);
    for (std::size_t i = 0; i < size_; ++i) s[i] = rows_[i][l];
    return s;
  }
  void set_lane(std::size_t l, const State& s) {
    for (std::size_t i = 0; i < size_; ++i) rows_[i][l] = s[i];
  }

 private:
  static std::size_t checked(std::size_t n) {
    if (n > kMaxStateDim) State{State(n)};  // throws State's std::length_error
    return n;
  }
  std::array<LaneValues, kMaxStateDim> rows_{};
  std::size_t size_ = 0;
};

// The reference of every lane at its own time (Reference, lane by lane).
struct LaneReference {
  LaneValues value, rate, acceleration;

  // Lane l's reference as a Reference, and back.
  Reference lane(std::size_t l) const { return {value[l], rate[l], acceleration[l]}; }
  void set_lane(std::size_t l, const Reference& r) {
    value[l] = r.value;
    rate[l] = r.rate;
    acceleration[l] = r.acceleration;
  }
};

// ds/dt = f + b*u for every lane (AffineModel, lane by lane).
struct LaneAffineModel {
  LaneState f;
  LaneState b;
};

// What a plant offers for lanes (Plant::lanes()). Const and safe to call concurrently, as every
// Plant member; allocate nothing.
class TUNER_CORE_EXPORT PlantLanes {
 public:
  virtual ~PlantLanes();
  // Plant::step for every lane: one RK4 step of length dt, lane l's input u[l] and its
  // disturbance disturbance[l] held over it. `next` has the size of `s` on return (it may not
  // alias `s`).
  virtual void step(const LaneState& s, const LaneValues& u, const LaneValues& disturbance,
                    double dt, LaneState& next) const = 0;
  // Plant::affine for every lane, lane l at disturbance[l] (for model-based controllers, which
  // pass 0 as they do to Plant::affine).
  virtual void affine(const LaneState& s, const LaneValues& disturbance,
                      LaneAffineModel& out) const = 0;
  // Plant::limit_input for every lane (API 7): u[l] is limit_input(commanded[l]), to the bit.
  // Every active lane's must be written; the others' is ignored, and their commands may be any
  // value (NaN included), which must not throw. One call per step of the group, where the
  // engine made one virtual call per lane before.
  virtual void limit_input(const LaneValues& commanded, LaneValues& u) const = 0;
};

// A controller for the lanes of one scenario (ControllerFactory::create_lanes): the lane
// counterpart of one Controller per candidate, each lane a candidate's controller from its
// set_gains to the end of its episode. Used by one thread, destroyed on it.
class TUNER_CORE_EXPORT ControllerLanes {
 public:
  virtual ~ControllerLanes();
  // Lane `lane` gets one candidate's gains (parameters_for_model order) and starts afresh: its
  // controller state is what create() would give for those gains (integrators, learned weights,
  // previous samples reset), and its next update() is the first of its episode. Called before
  // the first update() and again whenever the engine starts another candidate in the lane;
  // never touches another lane. Throws, as create() would, for gains it refuses: the engine then
  // fails that candidate's episode with the message ("creating the controller: ...") and the
  // lane stays inactive. A lane whose gains are never set, or were refused, must still compute
  // something finite-or-not harmlessly.
  virtual void set_gains(std::size_t lane, std::span<const double> gains) = 0;
  // Controller::update for every lane: u[l] from lane l's state, at lane l's time t[l], for lane
  // l's reference (ref.lane(l)). Active lanes follow the rules of Controller::update (a
  // non-finite u[l] fails that candidate's episode); an exception makes the engine run the
  // lanes' candidates again (see above).
  virtual void update(const LaneValues& t, const LaneState& s, const LaneReference& ref,
                      const LaneMask& active, LaneValues& u) = 0;
};

}  // namespace tuner
