#pragma once
// COPY of the API 3 contract's state.hpp (tests/support/api3_contract/README.md).
#include <algorithm>
#include <array>
#include <cstddef>
#include <initializer_list>
#include <stdexcept>

namespace tuner {

inline constexpr std::size_t kMaxStateDim = 12;

class State {
 public:
  State() = default;
  explicit State(std::size_t n) : size_(checked(n)) {}
  State(std::initializer_list<double> values) : size_(checked(values.size())) {
    std::copy(values.begin(), values.end(), v_.begin());
  }
  std::size_t size() const { return size_; }
  double& operator[](std::size_t i) { return v_[i]; }
  const double& operator[](std::size_t i) const { return v_[i]; }
  double* begin() { return v_.data(); }
  double* end() { return v_.data() + size_; }
  const double* begin() const { return v_.data(); }
  const double* end() const { return v_.data() + size_; }
  double* data() { return v_.data(); }
  const double* data() const { return v_.data(); }
  friend bool operator==(const State& a, const State& b) {
    return a.size_ == b.size_ && std::equal(a.begin(), a.end(), b.begin());
  }

 private:
  static std::size_t checked(std::size_t n) {
    if (n > kMaxStateDim) throw std::length_error("state larger than kMaxStateDim");
    return n;
  }
  std::array<double, kMaxStateDim> v_{};
  std::size_t size_ = 0;
};

struct Reference {
  double value = 0.0;
  double rate = 0.0;
  double acceleration = 0.0;
};

struct AffineModel {
  State f;
  State b;
};

}  // namespace tuner
