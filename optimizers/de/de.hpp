#pragma once
// Differential evolution: DE/rand/1/bin (R. Storn and K. Price, J. Global Optimization 11,
// 341-359, 1997) and its self-adaptive variant jDE (J. Brest, S. Greiner, B. Boskovic,
// M. Mernik, V. Zumer, IEEE Trans. Evolutionary Computation 10(6), 646-657, 2006).
//
// Round 0 asks for the initial population (the warm start, then uniform in the box). Each
// iteration t = 1..T is one generation, one batch of NP trial vectors: for target i,
//     v = x_r1 + F (x_r2 - x_r3)      r1, r2, r3 distinct, uniform among the others than i
//     u_j = v_j if U(0, 1) < CR or j = j_rand, else x_i,j        (binomial crossover)
// then bound handling, and u replaces x_i if its cost is lower or equal (an equal cost is
// accepted so that the population keeps moving across a plateau).
// jDE (variant 1): each target carries its own F_i and CR_i, both starting at the options F and
// CR. Before its trial is built, F = 0.1 + 0.9 U(0, 1) with probability 0.1 (else F_i) and
// CR = U(0, 1) with probability 0.1 (else CR_i); the target keeps the F and CR of a trial that
// replaces it.
// Bound handling: a trial component below the lower bound becomes the midpoint between the
// bound and the target's component, (lower + x_i,j) / 2, and likewise above (as in SHADE,
// Tanabe and Fukunaga 2013): the trial stays inside the box, keeps some of the step's direction,
// and does not pile up on the wall as clamping would.
#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "tuner/optimizer.hpp"
#include "tuner/option_table.hpp"
#include "tuner/swarm/option_factory.hpp"
#include "tuner/swarm/random.hpp"

namespace tuner::optimizers {

// DE/rand/1 needs the target and three other members.
inline constexpr std::size_t kDeMinPopulation = 4;

// jDE's constants (Brest et al. 2006): tau1, tau2 and F's range [F_l, F_l + F_u].
inline constexpr double kJdeTau1 = 0.1;
inline constexpr double kJdeTau2 = 0.1;
inline constexpr double kJdeFLower = 0.1;
inline constexpr double kJdeFRange = 0.9;

struct DeOptions {
  double variant = 0;    // 0 = DE/rand/1, 1 = jDE, 2 = jDE from random F_i and CR_i
  double F = 0.5;        // differential weight (jDE: every target's initial F_i)
  double CR = 0.9;       // crossover rate (jDE: every target's initial CR_i)
  double crossover = 0;  // 0 = binomial, 1 = exponential
  double bounds = 0;     // 0 = midpoint with the bound, 1 = uniform redraw in the box

  static const OptionTable<DeOptions>& table();  // names, ranges, texts
  bool self_adaptive() const { return variant >= 1; }
  bool exponential() const { return crossover == 1; }
  bool redraw_at_bounds() const { return bounds == 1; }
};

class De : public Optimizer {
 public:
  // setup must have passed swarm::check_setup() and hold at least kDeMinPopulation members.
  De(const OptimizerSetup& setup, const DeOptions& options);

  const Batch& ask() override;
  void tell(std::span<const double> costs) override;
  std::size_t iteration() const override { return iteration_; }
  std::size_t total_iterations() const override { return total_iterations_; }

  std::span<const double> member(std::size_t i) const { return population_.row(i); }
  double member_cost(std::size_t i) const { return costs_[i]; }
  double member_F(std::size_t i) const { return F_[i]; }
  double member_CR(std::size_t i) const { return CR_[i]; }

 private:
  void make_trials();
  void make_trial(std::size_t i, std::span<double> trial);

  Box box_;
  Batch initial_;
  std::size_t total_iterations_;
  DeOptions options_;
  swarm::Rng rng_;
  Batch population_;
  std::vector<double> costs_;
  std::vector<double> F_, CR_;              // per target (constant unless jDE)
  std::vector<double> trial_F_, trial_CR_;  // those the trials were built with
  Batch trials_;
  std::size_t iteration_ = 0;
  bool initial_told_ = false;
  bool awaiting_costs_ = false;  // ask() was called and tell() has not yet been
};

class DeFactory : public swarm::OptionFactory<DeOptions, De> {
 public:
  DeFactory() : OptionFactory({.name = "de", .population = 30, .iterations = 33}) {}
  // And a population of at least kDeMinPopulation.
  std::unique_ptr<Optimizer> create(const OptimizerSetup& setup) const override;
};

}  // namespace tuner::optimizers
