#pragma once
// CMA-ES, the covariance matrix adaptation evolution strategy as in N. Hansen, "The CMA
// Evolution Strategy: A Tutorial", arXiv:1604.00772 (2016), with the IPOP restarts of A. Auger
// and N. Hansen, "A Restart CMA Evolution Strategy With Increasing Population Size", CEC 2005.
//
// The search runs in box-normalized coordinates: dimension j is mapped to [0, 1] by
// (x_j - lower_j) / (upper_j - lower_j), so one sigma0 suits every box. Each generation is one
// batch of lambda candidates x_k = m + sigma B D z_k (z_k ~ N(0, I)); the update of m, p_sigma,
// sigma, p_c and C is the tutorial's (Fig. 6, positive recombination weights only, c_m = 1) with
// its default strategy parameters (Table 1), from lambda and the dimension.
//
// Generation 0 is the initial population (iteration 0): the warm-start rows of
// OptimizerSetup::initial first, then samples around the initial mean, which is the first
// warm-start row when there is one, otherwise the box centre. Iteration t is generation t.
// With start = 1 the samples of generation 0 are uniform in the box instead, and the first run
// starts from the best point of generation 0 (warm-start rows included) with sigma0 and C = I,
// as pagmo2's cmaes starts from the best of its initial population: on a box where most points
// are far from any basin (a fallen balancer), the centre can be a poor start.
//
// Active (active = 1): the full weights of the tutorial's Eqs. 49-53. The mean still moves by the
// mu positive weights; the rank-mu update of C also takes ranks mu + 1..lambda with negative
// weights (scaled so that C stays positive definite, Eq. 53), each step rescaled to the
// Mahalanobis length sqrt(n) (Eq. 46's w_i°). C then shrinks along the directions where the
// samples are worst, which on a ridge or a narrow valley learns its shape several times faster
// than the positive update alone (Jastrebski & Arnold, CEC 2006), and a sample of a failed or
// fallen candidate (ranked last) pushes the search away from where it fell.
//
// Bound handling, clamp: a sample outside the unit box is clamped into it and evaluated there (no
// resampling: it biases the samples away from a face, and the optima of the default boxes lie on
// faces, docs/optimizers.md). The step of a clamped sample
// and of a warm-start row does not come from N(0, C), so before it enters the update its
// Mahalanobis length is clipped to sqrt(n) + 2n / (n + 2) (N. Hansen, "Injecting External
// Solutions Into CMA-ES", arXiv:1110.4181, 2011), which keeps one repaired point from inflating
// sigma or C. The mean is a convex combination of points of the box and stays inside it.
//
// IPOP: when a stopping criterion of the current run holds (see CmaesStop) and restarts are on,
// the next generation starts a new run with lambda multiplied by `increase` (2 in the paper, at
// most kCmaesMaxPopulationFactor times the initial lambda), a mean uniform in the box, sigma0,
// C = I. The batch size therefore grows after a restart.
//
// BIPOP (restarts = 2, N. Hansen, "Benchmarking a BI-Population CMA-ES on the BBOB-2009 Function
// Testbed", GECCO 2009): the first run and the IPOP-like restarts form the large regime; a restart
// is small while the small regime has spent fewer evaluations than the large one: with U uniform
// in [0, 1], lambda = floor(lambda0 (lambda_large / (2 lambda0))^(U^2)) (at least 2) and sigma =
// sigma0 10^(-2U), lambda_large the population of the last large run.
//
// Budget: a run spends exactly what the factory announces, lambda0 (T + 1) evaluations (lambda0
// = setup.population). Before any restart that is T + 1 generations; after one, generations are
// larger, so the run ends earlier: the generation that reaches the budget is cut to what
// remains, and total_iterations() then drops to the iteration it completes.
#include <Eigen/Dense>
#include <cstddef>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "tuner/optimizer.hpp"
#include "tuner/option_table.hpp"
#include "tuner/swarm/option_factory.hpp"
#include "tuner/swarm/random.hpp"

namespace tuner::optimizers {

inline constexpr std::size_t kCmaesMaxPopulationFactor = 1024;

// The tutorial's default population, 4 + floor(3 ln n).
std::size_t cmaes_default_population(std::size_t dimension);

struct CmaesOptions {
  double sigma0 = 0.3;  // initial step size, as a fraction of the box width
  double restarts = 1;  // 1 = IPOP restarts, 2 = BIPOP restarts, 0 = one run
  double increase = 2.0;
  double tolfun = 1e-12;
  double tolx = 1e-12;  // times sigma0
  double max_condition = 1e14;
  double tolstall = 1e-5;    // relative improvement of the run's best over the tolfun window
  double start = 0;          // 0 = the box centre (or the first warm-start row), 1 = the best of a
                             // uniform first generation
  double restart_mean = 0;   // 0 = a restart's mean uniform in the box, 1 = the best point so far
  double restart_sigma = 1;  // factor on a restart's sigma
  double active = 0;         // 1 = the active covariance update: the worse half of each generation
                             // enters C with negative weights (the tutorial's Eqs. 50-53)

  static const OptionTable<CmaesOptions>& table();  // names, ranges, texts
};

// Why a run ended (Auger & Hansen 2005 and the tutorial's Appendix B).
enum class CmaesStop {
  none,
  tolfun,      // the best costs of the last 10 + ceil(30n/lambda) generations and all costs
               // of the current one lie within tolfun
  tolx,        // sigma * max(|p_c,i|, sqrt(C_ii)) < tolx * sigma0 for every i
  stagnation,  // over the last max(120 + 30n/lambda, 20 % of the run) generations, the medians
               // of the newest 30 % of both the best and the median costs are no better than
               // those of the oldest 30 %
  stall,       // over the last 10 + ceil(30n/lambda) generations the run's best cost improved by
               // no more than tolstall times its magnitude
  wider_than_box,  // sigma times the largest principal axis of C exceeds the box's width
  condition,       // the condition number of C exceeds max_condition
  no_effect,       // adding 0.1 sigma along a principal axis, or 0.2 sigma in a coordinate,
                   // leaves the mean unchanged
  numerical,       // C lost positive definiteness or a value is not finite (restarts even with
                   // restarts = 0, at the same lambda: the run cannot go on)
};

const char* to_string(CmaesStop stop);

// Which of BIPOP's two restart regimes a run belongs to; IPOP runs, and the first run, are large.
enum class CmaesRegime { large, small };

class Cmaes : public Optimizer {
 public:
  // setup must have passed swarm::check_setup().
  Cmaes(const OptimizerSetup& setup, const CmaesOptions& options);

  const Batch& ask() override;
  void tell(std::span<const double> costs) override;
  std::size_t iteration() const override { return iteration_; }
  // T, or the last iteration when restarts have spent the evaluation budget earlier.
  std::size_t total_iterations() const override { return total_iterations_; }

  // In box-normalized coordinates.
  const Eigen::VectorXd& mean() const { return mean_; }
  double sigma() const { return sigma_; }
  std::size_t population() const { return lambda_; }
  std::size_t restarts() const { return restarts_; }
  // Why the last run ended (none before the first restart).
  CmaesStop last_stop() const { return last_stop_; }
  CmaesRegime regime() const { return regime_; }
  // Evaluations told so far in runs of the regime.
  std::size_t regime_evaluations(CmaesRegime r) const {
    return regime_evaluations_[r == CmaesRegime::large ? 0 : 1];
  }

 private:
  void start_run(const Eigen::VectorXd& mean, double sigma);
  void sample_generation();
  void update(std::span<const std::size_t> order);
  bool decompose();
  CmaesStop stop_criterion(std::span<const double> costs, std::span<const std::size_t> order);
  double to_unit(std::size_t j, double x) const;
  double to_natural(std::size_t j, double z) const;

  Box box_;
  Batch initial_;
  std::size_t total_iterations_;
  CmaesOptions options_;
  swarm::Rng rng_;
  std::size_t n_;
  std::size_t initial_lambda_;
  std::size_t evaluation_budget_;  // lambda0 (T + 1)
  std::size_t evaluations_ = 0;

  // The strategy parameters of the current lambda (the tutorial's Table 1).
  std::size_t lambda_ = 0, mu_ = 0;
  std::size_t large_lambda_ = 0;      // of the last large-regime run (the first run's, lambda0)
  Eigen::VectorXd weights_;           // the mu positive recombination weights, sum 1
  Eigen::VectorXd negative_weights_;  // of ranks mu + 1..lambda in C (active = 1), else empty
  double mueff_ = 0, cs_ = 0, ds_ = 0, cc_ = 0, c1_ = 0, cmu_ = 0, chi_n_ = 0;

  // The state of the current run.
  Eigen::VectorXd mean_, ps_, pc_, D_;
  Eigen::MatrixXd C_, B_, inv_sqrt_C_;
  double sigma_ = 0;
  std::size_t run_generation_ = 0;
  std::vector<double> best_history_, median_history_;
  // The best candidate of every run so far (comparable cost, box-normalized point).
  Eigen::VectorXd best_point_;
  double best_cost_ = std::numeric_limits<double>::infinity();

  Batch batch_;
  Eigen::MatrixXd steps_;       // column k: (z_k - m) / sigma of candidate k
  std::vector<bool> repaired_;  // candidate k's step is clipped before the update
  std::size_t iteration_ = 0;
  std::size_t restarts_ = 0;
  CmaesStop last_stop_ = CmaesStop::none;
  CmaesRegime regime_ = CmaesRegime::large;
  std::size_t regime_evaluations_[2] = {0, 0};  // large, small
  bool first_told_ = false;
  bool uniform_first() const { return options_.start == 1 && !first_told_; }
  bool restart_pending_ = false;
  bool awaiting_costs_ = false;  // ask() was called and tell() has not yet been
};

// The default population, cmaes_default_population(n) for n = 8..10: ISMC's 9 gains (MISMC's 11
// would get 11); the interface asks for it before the box is known, so pass --population for
// another. The evaluations per iteration hold until the first restart; the population grows by
// `increase` at each one, and the run then has fewer iterations for the same evaluations.
class CmaesFactory : public swarm::OptionFactory<CmaesOptions, Cmaes> {
 public:
  CmaesFactory() : OptionFactory({.name = "cmaes", .population = 10, .iterations = 100}) {}
};

}  // namespace tuner::optimizers
