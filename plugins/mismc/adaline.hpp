#pragma once
// A two-input Adaline (one linear neuron, Widrow-Hoff LMS) for MISMC: inputs X = [u, 1] (the
// ISMC switching term and a bias), output y = W.X (Karam & Mjeed 2018, Eq. 32).
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace tuner::mismc {

struct AdalineOptions {
  double learning_rate = 0.0;                       // gamma, per update, >= 0
  double weight_limit = 10.0;                       // |W_i| <= this after every update, > 0
  std::array<double, 2> initial_weights{1.0, 0.0};  // [1, 0]: y = u, the plain ISMC term

  bool is_valid(std::string* error = nullptr) const;
};

class Adaline {
 public:
  // Throws UsageError if the options are not valid.
  explicit Adaline(const AdalineOptions& options);

  // y = W[0] * input + W[1]. (This and learn() are defined here so that the controller's
  // update, which calls both for each loop every step, inlines them.)
  double output(double input) const { return weights_[0] * input + weights_[1]; }

  // W <- clamp(W + gamma * error * [input, 1], -limit, limit). A non-finite error or input
  // leaves W unchanged (the voltage it came with is non-finite and fails the episode anyway).
  void learn(double input, double error) {
    if (!std::isfinite(input) || !std::isfinite(error)) return;
    const double step = options_.learning_rate * error;
    const double limit = options_.weight_limit;
    weights_[0] = std::clamp(weights_[0] + step * input, -limit, limit);
    weights_[1] = std::clamp(weights_[1] + step, -limit, limit);
  }

  const std::array<double, 2>& weights() const { return weights_; }

 private:
  AdalineOptions options_;
  std::array<double, 2> weights_;
};

}  // namespace tuner::mismc
