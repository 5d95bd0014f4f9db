#pragma once
// The state of a plant, what a reference asks of its tracked output, and its affine model.
#include <algorithm>
#include <array>
#include <cstddef>
#include <initializer_list>
#include <stdexcept>
#include <string>

namespace tuner {

// The largest state a plant may declare. The state lives inline (no heap), so an episode's step
// loop allocates nothing whatever the plant; 12 holds a double inverted pendulum with room.
inline constexpr std::size_t kMaxStateDim = 12;

// An n-vector, 0 <= n <= kMaxStateDim (a plant's state has 1 <= n). Copies are a fixed-size
// memcpy; elements past size() are zero and never read.
class State {
 public:
  State() = default;  // size 0
  // n zeros; throws std::length_error if n > kMaxStateDim.
  explicit State(std::size_t n) : size_(checked(n)) {}
  // State{1.0, 0.0, 0.2}: the values in order; throws std::length_error for more than kMaxStateDim.
  State(std::initializer_list<double> values) : size_(checked(values.size())) {
    std::copy(values.begin(), values.end(), v_.begin());
  }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  double& operator[](std::size_t i) { return v_[i]; }
  const double& operator[](std::size_t i) const { return v_[i]; }
  double* begin() { return v_.data(); }
  double* end() { return v_.data() + size_; }
  const double* begin() const { return v_.data(); }
  const double* end() const { return v_.data() + size_; }
  double* data() { return v_.data(); }
  const double* data() const { return v_.data(); }

  // Same size and the same elements.
  friend bool operator==(const State& a, const State& b) {
    return a.size_ == b.size_ && std::equal(a.begin(), a.end(), b.begin());
  }

 private:
  static std::size_t checked(std::size_t n) {
    if (n > kMaxStateDim)
      throw std::length_error("a state of " + std::to_string(n) + " elements is more than " +
                              std::to_string(kMaxStateDim) + ", the most a plant may have");
    return n;
  }
  std::array<double, kMaxStateDim> v_{};
  std::size_t size_ = 0;
};

// What a reference asks of the tracked output (PlantShape::tracked_state) at one time: its value
// and first two time derivatives, in the output's unit.
struct Reference {
  double value = 0.0;
  double rate = 0.0;
  double acceleration = 0.0;
};

// ds/dt = f(s) + b(s) * u at one state, both of the state's size: the plant's model for
// model-based control (Plant::affine).
struct AffineModel {
  State f;
  State b;
};

}  // namespace tuner
