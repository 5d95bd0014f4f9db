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
// Mutation current-to-pbest/1 (mutation = 1, JADE: J. Zhang and A. C. Sanderson, IEEE Trans.
// Evolutionary Computation 13(5), 945-958, 2009) instead of rand/1:
//     v = x_i + F (x_pbest - x_i) + F (x_r1 - x_r2)
// x_pbest uniform among the ceil(pbest NP) lowest-cost members (at least 2), r1 among the other
// members, r2 among the other members and the archive: the targets that trials have replaced,
// at most NP of them (a random one overwritten when full). The pull towards the best few
// converges faster than rand/1, and the archive keeps the difference vectors diverse.
// Restarts (restart_tol > 0): after a generation whose population spread, the largest over the
// components of (max - min) / (upper - lower), is below restart_tol, every member but the best
// (the lowest cost, the first of equals) is redrawn uniformly in the box, with F_i and CR_i as
// at the start (variant 2: drawn again), and the next batch is those members, evaluated like
// the initial population: the same NP evaluations as a generation, so the budget holds. A
// population that has collapsed into one basin spends its remaining generations refining a
// point it cannot leave; on a multimodal cost (mismc's step, docs/tuning.md part c) a fresh
// population around the kept best can still reach a better basin.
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
  double variant = 0;      // 0 = DE/rand/1, 1 = jDE, 2 = jDE from random F_i and CR_i
  double F = 0.5;          // differential weight (jDE: every target's initial F_i)
  double CR = 0.9;         // crossover rate (jDE: every target's initial CR_i)
  double crossover = 0;    // 0 = binomial, 1 = exponential
  double bounds = 0;       // 0 = midpoint with the bound, 1 = uniform redraw in the box
  double mutation = 0;     // 0 = rand/1, 1 = current-to-pbest/1 with an archive (JADE)
  double pbest = 0.1;      // current-to-pbest: the fraction of the population x_pbest comes from
  double restart_tol = 0;  // restart below this population spread (fraction of the box); 0 = never

  static const OptionTable<DeOptions>& table();  // names, ranges, texts
  bool self_adaptive() const { return variant >= 1; }
  bool exponential() const { return crossover == 1; }
  bool redraw_at_bounds() const { return bounds == 1; }
  bool restarts() const { return restart_tol > 0; }
  bool to_pbest() const { return mutation == 1; }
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
  // How many restarts have redrawn the population, and the spread after the last generation.
  std::size_t restarts() const { return restarts_; }
  double spread() const;
  std::size_t archive_size() const { return archive_.size(); }

 private:
  void make_trials();
  void make_trial(std::size_t i, std::span<double> trial);
  void draw_control_parameters(std::size_t i);
  void rank_members();
  void archive_replaced(std::size_t i);
  void redraw_all_but_best();
  void accept_redrawn(std::span<const double> costs);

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
  std::vector<std::size_t> ranked_;           // member indices by cost (current-to-pbest)
  std::vector<std::vector<double>> archive_;  // replaced targets (current-to-pbest)
  std::size_t iteration_ = 0;
  bool initial_told_ = false;
  bool awaiting_costs_ = false;   // ask() was called and tell() has not yet been
  bool restart_pending_ = false;  // the next batch is a redrawn population, not trials
  std::size_t restarts_ = 0;
};

class DeFactory : public swarm::OptionFactory<DeOptions, De> {
 public:
  DeFactory() : OptionFactory({.name = "de", .population = 30, .iterations = 33}) {}
  // And a population of at least kDeMinPopulation.
  std::unique_ptr<Optimizer> create(const OptimizerSetup& setup) const override;
};

}  // namespace tuner::optimizers
