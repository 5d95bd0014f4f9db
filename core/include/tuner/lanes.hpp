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
// What the engine guarantees a lane plugin:
// - A lane group is up to kLaneWidth candidates of a batch (the engine chooses which: those it
//   expects to run about as long) in one scenario. All lanes of a group share the plant, the time,
//   the reference and the plant's disturbance; only the controller's gains, and so the states and
//   inputs, differ.
// - Lanes that are not active (a candidate whose episode ended, a lane past the end of a partial
//   group, a lane whose gains the controller refused) carry a finite, harmless state (the
//   plant's operating point) and input 0. Their results are ignored: compute them anyway (it is
//   cheaper than masking), but do not throw because of them.
// - Per-step functions may throw; the engine then runs the whole group again on the scalar
//   interface, whose results and messages it reports (an exception costs time, never accuracy).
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

// lane_group_size() (tuner/evaluator.hpp) is kLaneWidth: a backend that splits a batch begins
// its slices at multiples of it.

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
  // Plant::step for every lane: one RK4 step of length dt, lane l's input u[l] and the shared
  // disturbance held over it. `next` has the size of `s` on return (it may not alias `s`).
  virtual void step(const LaneState& s, const LaneValues& u, double disturbance, double dt,
                    LaneState& next) const = 0;
  // Plant::affine for every lane (for model-based controllers).
  virtual void affine(const LaneState& s, double disturbance, LaneAffineModel& out) const = 0;
};

// A controller for one lane group in one scenario (ControllerFactory::create_lanes): the lane
// counterpart of one Controller per candidate. Used by one thread, destroyed on it.
class TUNER_CORE_EXPORT ControllerLanes {
 public:
  virtual ~ControllerLanes();
  // Lane `lane` gets one candidate's gains (parameters_for_model order), before the first
  // update(). Throws, as create() would, for gains it refuses: the engine then fails that
  // candidate's episode with the message ("creating the controller: ...") and the lane stays
  // inactive. A lane whose gains are never set must still compute something finite-or-not
  // harmlessly.
  virtual void set_gains(std::size_t lane, std::span<const double> gains) = 0;
  // Controller::update for every lane: u[l] from lane l's state, at time t, for the shared
  // reference. Active lanes follow the rules of Controller::update (a non-finite u[l] fails that
  // candidate's episode); an exception makes the engine run the group on the scalar interface.
  virtual void update(double t, const LaneState& s, const Reference& ref, const LaneMask& active,
                      LaneValues& u) = 0;
};

}  // namespace tuner
