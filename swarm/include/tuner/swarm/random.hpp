#pragma once
// The one random number generator of the optimizers.
//
// xoshiro256** (Blackman & Vigna), its state filled from the seed by splitmix64. Every
// distribution is computed here rather than by <random>'s distributions, whose algorithms the
// standard leaves to each library: a seed must give the same run with any compiler.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tuner/swarm/export.hpp"

namespace tuner::swarm {

class TUNER_SWARM_EXPORT Rng {
 public:
  explicit Rng(std::uint64_t seed);

  std::uint64_t next_u64();
  // Uniform in [0, 1), 53 random bits.
  double uniform01();
  // Uniform in [low, high).
  double uniform(double low, double high);
  // Standard normal, by Marsaglia's polar method (pairs: every second call uses the spare).
  double normal();
  // Uniform integer in [0, n), without modulo bias; n >= 1.
  std::size_t below(std::size_t n);
  // A uniformly random permutation of 0..n-1 (Fisher-Yates).
  std::vector<std::size_t> permutation(std::size_t n);

 private:
  std::uint64_t state_[4];
  double spare_normal_ = 0.0;
  bool has_spare_normal_ = false;
};

}  // namespace tuner::swarm
