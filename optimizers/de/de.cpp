#include "de.hpp"

#include <algorithm>
#include <cmath>

#include "tuner/error.hpp"
#include "tuner/swarm/best.hpp"
#include "tuner/swarm/bounds.hpp"
#include "tuner/swarm/options.hpp"

namespace tuner::optimizers {

const OptionTable<DeOptions>& DeOptions::table() {
  static const OptionTable<DeOptions> t{
      {{"variant", &DeOptions::variant, 0.0, 2.0, "",
        "0 = DE/rand/1 (Storn-Price), 1 = jDE (Brest) from F and CR, 2 = jDE from each "
        "member's own random F in [0.1, 1] and CR in [0, 1]",
        OptionKind::integer},
       {"F", &DeOptions::F, 0.0, 2.0, "",
        "differential weight (jDE: the initial F of every member)"},
       {"CR", &DeOptions::CR, 0.0, 1.0, "", "crossover rate (jDE: the initial CR of every member)"},
       {"crossover", &DeOptions::crossover, 0.0, 1.0, "",
        "0 = binomial, 1 = exponential (a run of consecutive components, Storn-Price)",
        OptionKind::integer},
       {"bounds", &DeOptions::bounds, 0.0, 1.0, "",
        "a component past a bound: 0 = midpoint of the bound and the target, 1 = uniform in "
        "the box",
        OptionKind::integer},
       {"restart_tol", &DeOptions::restart_tol, 0.0, 1.0, "",
        "restart when the population's spread (largest (max - min) / box width over the gains) "
        "falls below this: all but the best redrawn uniformly in the box; 0 = never"},
       {"mutation", &DeOptions::mutation, 0.0, 1.0, "",
        "0 = rand/1, 1 = current-to-pbest/1 with an archive of replaced members (JADE)",
        OptionKind::integer},
       {"pbest", &DeOptions::pbest, 0.0, 1.0, "",
        "current-to-pbest: x_pbest is one of the best ceil(pbest * population) members (at "
        "least 2)"}}};
  return t;
}

De::De(const OptimizerSetup& setup, const DeOptions& options)
    : box_(setup.box),
      initial_(setup.initial),
      total_iterations_(setup.iterations),
      options_(options),
      rng_(setup.seed),
      population_(setup.population, setup.box.dim()),
      costs_(setup.population),
      F_(setup.population, options.F),
      CR_(setup.population, options.CR),
      trial_F_(F_),
      trial_CR_(CR_),
      trials_(setup.population, setup.box.dim()) {
  // Drawn before the initial population, as pagmo2's sade does for its jDE.
  for (std::size_t i = 0; i < F_.size(); ++i) draw_control_parameters(i);
}

void De::draw_control_parameters(std::size_t i) {
  if (options_.variant != 2) {
    F_[i] = options_.F;
    CR_[i] = options_.CR;
    return;
  }
  CR_[i] = rng_.uniform01();
  F_[i] = kJdeFLower + rng_.uniform01() * kJdeFRange;
}

double De::spread() const {
  double widest = 0.0;
  for (std::size_t j = 0; j < box_.dim(); ++j) {
    double lo = population_.row(0)[j], hi = lo;
    for (std::size_t i = 1; i < population_.size(); ++i) {
      lo = std::min(lo, population_.row(i)[j]);
      hi = std::max(hi, population_.row(i)[j]);
    }
    widest = std::max(widest, (hi - lo) / (box_.upper[j] - box_.lower[j]));
  }
  return widest;
}

void De::redraw_all_but_best() {
  const auto best = static_cast<std::size_t>(std::ranges::min_element(costs_) - costs_.begin());
  std::ranges::copy(population_.row(best), trials_.row(best).begin());
  for (std::size_t i = 0; i < trials_.size(); ++i) {
    if (i == best) continue;
    for (std::size_t j = 0; j < box_.dim(); ++j)
      trials_.row(i)[j] = rng_.uniform(box_.lower[j], box_.upper[j]);
    draw_control_parameters(i);
  }
  ++restarts_;
}

const Batch& De::ask() {
  if (!awaiting_costs_) {
    if (restart_pending_)
      redraw_all_but_best();
    else if (initial_told_)
      make_trials();
    else
      swarm::initial_population(box_, initial_, rng_, population_);
    awaiting_costs_ = true;
  }
  return initial_told_ ? trials_ : population_;
}

void De::rank_members() {
  ranked_.resize(costs_.size());
  for (std::size_t i = 0; i < ranked_.size(); ++i) ranked_[i] = i;
  std::ranges::stable_sort(ranked_,
                           [&](std::size_t a, std::size_t b) { return costs_[a] < costs_[b]; });
}

void De::archive_replaced(std::size_t i) {
  const std::span<const double> x = population_.row(i);
  if (archive_.size() < population_.size())
    archive_.emplace_back(x.begin(), x.end());
  else
    std::ranges::copy(x, archive_[rng_.below(archive_.size())].begin());
}

void De::make_trials() {
  if (options_.to_pbest()) rank_members();
  for (std::size_t i = 0; i < trials_.size(); ++i) {
    trial_F_[i] = F_[i];
    trial_CR_[i] = CR_[i];
    if (options_.self_adaptive()) {
      // Brest et al. 2006, Eq. 10-11: four draws per target, in this order.
      const double r1 = rng_.uniform01(), r2 = rng_.uniform01();
      const double r3 = rng_.uniform01(), r4 = rng_.uniform01();
      if (r2 < kJdeTau1) trial_F_[i] = kJdeFLower + r1 * kJdeFRange;
      if (r4 < kJdeTau2) trial_CR_[i] = r3;
    }
    make_trial(i, trials_.row(i));
  }
}

void De::make_trial(std::size_t i, std::span<double> trial) {
  const std::size_t n = population_.size();
  // Three distinct members other than i: draw among the n - 1 others, skipping i.
  auto other = [&] {
    const std::size_t k = rng_.below(n - 1);
    return k >= i ? k + 1 : k;
  };
  const std::size_t r1 = other();
  std::size_t r2, r3;
  do r2 = other();
  while (r2 == r1);
  do r3 = other();
  while (r3 == r1 || r3 == r2);

  const std::span<const double> x = population_.row(i);
  std::span<const double> a = population_.row(r1), b = population_.row(r2), c = population_.row(r3);
  // rand/1: v = a + F (b - c); current-to-pbest: v = x + F (a - x) + F (b - c).
  const bool to_pbest = options_.to_pbest();
  if (to_pbest) {
    const auto top = std::max<std::size_t>(
        2, static_cast<std::size_t>(std::ceil(options_.pbest * static_cast<double>(n))));
    a = population_.row(ranked_[rng_.below(std::min(top, n))]);
    const std::size_t pick = rng_.below(n - 1 + archive_.size());
    c = pick < n - 1 ? population_.row(pick >= i ? pick + 1 : pick)
                     : std::span<const double>(archive_[pick - (n - 1)]);
  }
  const std::size_t n_dim = box_.dim();
  std::ranges::copy(x, trial.begin());
  auto mutate = [&](std::size_t j) {
    const double base = to_pbest ? x[j] + trial_F_[i] * (a[j] - x[j]) : a[j];
    const double v = base + trial_F_[i] * (b[j] - c[j]);
    if (v >= box_.lower[j] && v <= box_.upper[j])
      trial[j] = v;
    else if (options_.redraw_at_bounds())
      trial[j] = rng_.uniform(box_.lower[j], box_.upper[j]);
    else
      trial[j] = 0.5 * ((v < box_.lower[j] ? box_.lower[j] : box_.upper[j]) + x[j]);
  };
  if (options_.exponential()) {
    // From a random component, consecutive ones (cyclically) while U(0, 1) < CR, at least one.
    std::size_t j = rng_.below(n_dim);
    std::size_t length = 0;
    do {
      mutate(j);
      j = (j + 1) % n_dim;
      ++length;
    } while (length < n_dim && rng_.uniform01() < trial_CR_[i]);
    return;
  }
  const std::size_t j_rand = rng_.below(n_dim);
  for (std::size_t j = 0; j < n_dim; ++j)
    if (rng_.uniform01() < trial_CR_[i] || j == j_rand) mutate(j);
}

void De::tell(std::span<const double> costs) {
  awaiting_costs_ = false;
  if (!initial_told_) {
    for (std::size_t i = 0; i < costs_.size(); ++i) costs_[i] = swarm::comparable_cost(costs[i]);
    initial_told_ = true;
    return;
  }
  if (restart_pending_) {
    accept_redrawn(costs);
  } else {
    for (std::size_t i = 0; i < costs_.size(); ++i) {
      const double cost = swarm::comparable_cost(costs[i]);
      if (!(cost <= costs_[i])) continue;
      if (options_.to_pbest() && cost < costs_[i]) archive_replaced(i);
      std::ranges::copy(trials_.row(i), population_.row(i).begin());
      costs_[i] = cost;
      F_[i] = trial_F_[i];
      CR_[i] = trial_CR_[i];
    }
  }
  ++iteration_;
  restart_pending_ = options_.restarts() && spread() < options_.restart_tol;
}

void De::accept_redrawn(std::span<const double> costs) {
  // The kept best is evaluated again with the others (one evaluation of NP): it keeps its row,
  // and the run's best, which the engine tracks, is unaffected.
  restart_pending_ = false;
  for (std::size_t i = 0; i < costs_.size(); ++i) {
    std::ranges::copy(trials_.row(i), population_.row(i).begin());
    costs_[i] = swarm::comparable_cost(costs[i]);
  }
}

std::unique_ptr<Optimizer> DeFactory::create(const OptimizerSetup& setup) const {
  swarm::check_setup(setup, "de");
  if (setup.population < kDeMinPopulation)
    throw UsageError("de: population " + std::to_string(setup.population) +
                     " is too small (DE/rand/1 needs at least " + std::to_string(kDeMinPopulation) +
                     ")");
  return OptionFactory::create(setup);
}

}  // namespace tuner::optimizers
