#include <algorithm>
#include <limits>

#include "tuner/swarm/bounds.hpp"
#include "tuner/swarm/cuckoo_nests.hpp"

namespace tuner::swarm {

CuckooNests::CuckooNests(const OptimizerSetup& setup, double discovery_rate)
    : box_(setup.box),
      total_iterations_(setup.iterations),
      discovery_rate_(discovery_rate),
      rng_(setup.seed),
      nests_(setup.population, setup.box.dim()),
      nest_costs_(setup.population, std::numeric_limits<double>::infinity()),
      candidates_(setup.population, setup.box.dim()) {
  initial_population(box_, setup.initial, rng_, candidates_);
}

const Batch& CuckooNests::ask() {
  // A repeated ask() without a tell() asks for the same batch again.
  if (awaiting_costs_) return candidates_;
  awaiting_costs_ = true;
  if (round_ == Round::new_nests) fill_new_nests();
  if (round_ == Round::discovery) fill_discovery();
  return candidates_;
}

void CuckooNests::fill_new_nests() {
  const std::size_t t = iteration_ + 1;
  for (std::size_t i = 0; i < nests_.size(); ++i) {
    propose_nest(i, t, nests_.row(i), best_.position(), rng_, candidates_.row(i));
    clamp_to_box(box_, candidates_.row(i));
  }
}

void CuckooNests::fill_discovery() {
  const std::size_t count = nests_.size();
  const std::vector<std::size_t> first = rng_.permutation(count);
  const std::vector<std::size_t> second = rng_.permutation(count);
  for (std::size_t i = 0; i < count; ++i) {
    std::span<const double> nest = nests_.row(i);
    std::span<const double> a = nests_.row(first[i]);
    std::span<const double> b = nests_.row(second[i]);
    std::span<double> candidate = candidates_.row(i);
    const double fraction = rng_.uniform01();
    for (std::size_t j = 0; j < nest.size(); ++j) {
      const bool moves = rng_.uniform01() < discovery_rate_;
      candidate[j] = moves ? nest[j] + fraction * (a[j] - b[j]) : nest[j];
    }
    clamp_to_box(box_, candidate);
  }
}

void CuckooNests::replace_greedily(std::span<const double> costs) {
  for (std::size_t i = 0; i < nests_.size(); ++i) {
    const double cost =
        i < costs.size() ? comparable_cost(costs[i]) : std::numeric_limits<double>::infinity();
    if (round_ == Round::initial || cost < nest_costs_[i]) {
      std::ranges::copy(candidates_.row(i), nests_.row(i).begin());
      nest_costs_[i] = cost;
    }
    best_.offer(nests_.row(i), nest_costs_[i]);
  }
}

void CuckooNests::tell(std::span<const double> costs) {
  if (!awaiting_costs_) return;  // a tell() without an ask() has nothing to score
  awaiting_costs_ = false;
  replace_greedily(costs);
  switch (round_) {
    case Round::initial:
      round_ = Round::new_nests;
      break;
    case Round::new_nests:
      round_ = Round::discovery;
      break;
    case Round::discovery:
      ++iteration_;
      round_ = Round::new_nests;
      break;
  }
}

}  // namespace tuner::swarm
