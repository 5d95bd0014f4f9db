#pragma once
// A plant of any state dimension with linear dynamics ds/dt = A s + B u: the test double of the
// controllers that work for any plant (its linearization is A, B everywhere).
#include <Eigen/Core>
#include <string>
#include <utility>

#include "tuner/plant.hpp"

namespace tuner::testing {

class LinearPlant final : public Plant {
 public:
  // States named s0, s1, ... (unit "u"), input "u" (unit "V"), tracking state `tracked`.
  LinearPlant(Eigen::MatrixXd A, Eigen::VectorXd B, std::size_t tracked = 0)
      : A_(std::move(A)), B_(std::move(B)) {
    const auto n = static_cast<std::size_t>(A_.rows());
    for (std::size_t i = 0; i < n; ++i)
      shape_.states.push_back({"s" + std::to_string(i), "u", "state " + std::to_string(i)});
    shape_.input = {"u", "V", "input"};
    shape_.tracked_state = tracked;
    shape_.operating_point = State(n);
  }
  const PlantShape& shape() const override { return shape_; }
  PlantShape& mutable_shape() { return shape_; }
  State derivative(const State& s, const PlantInput& in) const override {
    const Eigen::Map<const Eigen::VectorXd> x(s.data(), static_cast<Eigen::Index>(s.size()));
    const Eigen::VectorXd dx = A_ * x + B_ * in.u;
    State out(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) out[i] = dx(static_cast<Eigen::Index>(i));
    return out;
  }
  double disturbance(double) const override { return 0.0; }
  double limit_input(double u) const override { return u; }

 private:
  Eigen::MatrixXd A_;
  Eigen::VectorXd B_;
  PlantShape shape_;
};

// A chain of n integrators s_i' = s_{i+1}, s_{n-1}' = u plus `unstable` s_0 (an unstable mode
// when unstable > 0): controllable for any n.
inline LinearPlant integrator_chain(std::size_t n, double unstable = 0.0) {
  Eigen::MatrixXd A =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (Eigen::Index i = 0; i + 1 < A.rows(); ++i) A(i, i + 1) = 1.0;
  A(A.rows() - 1, 0) = unstable;
  Eigen::VectorXd B = Eigen::VectorXd::Zero(A.rows());
  B(B.size() - 1) = 1.0;
  return LinearPlant(A, B);
}

}  // namespace tuner::testing
