#pragma once
// The cuckoo search loop shared by CS and MCS; they differ only in how a new nest is proposed.
//
// Round 0 asks for the initial nests (uniform in the box). Each iteration t = 1..T has two
// rounds, so it spends two evaluations per nest:
//   1. new nests: each nest proposes a candidate (propose_nest), bound handling, and the
//      candidate replaces its nest if its cost is strictly lower (greedy replacement);
//   2. discovery: for two random permutations P and Q of the nests and one fraction f ~ U(0, 1)
//      per nest, each component j of nest i moves by f (nest[P(i)]_j - nest[Q(i)]_j) with
//      probability pa, bound handling, greedy replacement again.
// iteration() increases after the discovery round is told.
#include <cstddef>
#include <span>
#include <vector>

#include "tuner/optimizer.hpp"
#include "tuner/swarm/best.hpp"
#include "tuner/swarm/export.hpp"
#include "tuner/swarm/random.hpp"

namespace tuner::swarm {

class TUNER_SWARM_EXPORT CuckooNests : public Optimizer {
 public:
  // setup must have passed check_setup(); discovery_rate is pa in [0, 1].
  CuckooNests(const OptimizerSetup& setup, double discovery_rate);

  const Batch& ask() override;
  void tell(std::span<const double> costs) override;
  std::size_t iteration() const override { return iteration_; }
  std::size_t total_iterations() const override { return total_iterations_; }

  const BestSoFar& best() const { return best_; }
  std::span<const double> nest(std::size_t i) const { return nests_.row(i); }

 protected:
  // Writes nest i's candidate for iteration t (1..T) into `candidate`, before bound handling.
  // `best` is the best nest so far.
  virtual void propose_nest(std::size_t i, std::size_t t, std::span<const double> nest,
                            std::span<const double> best, Rng& rng,
                            std::span<double> candidate) = 0;

  const Box& box() const { return box_; }

 private:
  enum class Round { initial, new_nests, discovery };
  void fill_new_nests();
  void fill_discovery();
  void replace_greedily(std::span<const double> costs);

  Box box_;
  std::size_t total_iterations_;
  double discovery_rate_;
  Rng rng_;
  Batch nests_;
  std::vector<double> nest_costs_;
  Batch candidates_;
  BestSoFar best_;
  Round round_ = Round::initial;
  std::size_t iteration_ = 0;
  bool awaiting_costs_ = false;
};

}  // namespace tuner::swarm
