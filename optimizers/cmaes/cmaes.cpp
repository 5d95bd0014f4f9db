#include "cmaes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numeric>

#include "tuner/swarm/best.hpp"
#include "tuner/swarm/options.hpp"

namespace tuner::optimizers {

const OptionTable<CmaesOptions>& CmaesOptions::table() {
  static const OptionTable<CmaesOptions> t{
      {{"sigma0", &CmaesOptions::sigma0, 1e-6, 1.0, "",
        "initial step size, as a fraction of the box width"},
       {"restarts", &CmaesOptions::restarts, 0.0, 2.0, "",
        "1 = IPOP restarts while budget remains, 2 = BIPOP, 0 = one run", OptionKind::integer},
       {"increase", &CmaesOptions::increase, 1.0, 10.0, "",
        "factor on the population at each restart"},
       {"tolfun", &CmaesOptions::tolfun, 0.0, 1e6, "",
        "restart when recent costs lie within this range"},
       {"tolx", &CmaesOptions::tolx, 0.0, 1.0, "",
        "restart when every step is below tolx * sigma0"},
       {"max_condition", &CmaesOptions::max_condition, 1.0, 1e15, "",
        "restart when the condition number of C exceeds this"},
       {"tolstall", &CmaesOptions::tolstall, 0.0, 1.0, "",
        "restart when the run's best improved by less than this fraction over 10 + 30n/lambda "
        "generations (0: never)"},
       {"start", &CmaesOptions::start, 0.0, 1.0, "",
        "0 = from the box centre (or the first warm-start row), 1 = from the best of a uniform "
        "first generation",
        OptionKind::integer},
       {"restart_mean", &CmaesOptions::restart_mean, 0.0, 1.0, "",
        "0 = a restart's mean is uniform in the box, 1 = the best point found so far",
        OptionKind::integer},
       {"restart_sigma", &CmaesOptions::restart_sigma, 1e-6, 1.0, "",
        "factor on a restart's initial step size (IPOP: sigma0; BIPOP's small regime: its own)"},
       {"active", &CmaesOptions::active, 0.0, 1.0, "",
        "1 = active covariance update: the worse half of each generation enters C with "
        "negative weights",
        OptionKind::integer}}};
  return t;
}

std::size_t cmaes_default_population(std::size_t dimension) {
  return 4 + static_cast<std::size_t>(std::floor(3.0 * std::log(static_cast<double>(dimension))));
}

const char* to_string(CmaesStop stop) {
  switch (stop) {
    case CmaesStop::none:
      return "none";
    case CmaesStop::tolfun:
      return "tolfun";
    case CmaesStop::tolx:
      return "tolx";
    case CmaesStop::stagnation:
      return "stagnation";
    case CmaesStop::stall:
      return "stall";
    case CmaesStop::wider_than_box:
      return "wider_than_box";
    case CmaesStop::condition:
      return "condition";
    case CmaesStop::no_effect:
      return "no_effect";
    case CmaesStop::numerical:
      return "numerical";
  }
  return "unknown";
}

namespace {

// The median of `values` (the lower one of an even count).
double median_of(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>((values.size() - 1) / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace

Cmaes::Cmaes(const OptimizerSetup& setup, const CmaesOptions& options)
    : box_(setup.box),
      initial_(setup.initial),
      total_iterations_(setup.iterations),
      options_(options),
      rng_(setup.seed),
      n_(setup.box.dim()),
      initial_lambda_(setup.population),
      evaluation_budget_(setup.population *
                         (std::min(setup.iterations, SIZE_MAX / setup.population - 1) + 1)),
      lambda_(setup.population),
      large_lambda_(setup.population),
      best_point_(Eigen::VectorXd::Constant(static_cast<Eigen::Index>(setup.box.dim()), 0.5)) {
  Eigen::VectorXd mean = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(n_), 0.5);
  if (initial_.size() > 0)
    for (std::size_t j = 0; j < n_; ++j) mean[j] = to_unit(j, initial_.row(0)[j]);
  start_run(mean, options_.sigma0);
}

double Cmaes::to_unit(std::size_t j, double x) const {
  const double width = box_.upper[j] - box_.lower[j];
  return width > 0.0 ? std::clamp((x - box_.lower[j]) / width, 0.0, 1.0) : 0.5;
}

double Cmaes::to_natural(std::size_t j, double z) const {
  // Clamped again: lower + 1 * width can round past upper.
  return std::clamp(box_.lower[j] + z * (box_.upper[j] - box_.lower[j]), box_.lower[j],
                    box_.upper[j]);
}

void Cmaes::start_run(const Eigen::VectorXd& mean, double sigma) {
  const auto n = static_cast<Eigen::Index>(n_);
  const double nd = static_cast<double>(n_);
  // The tutorial's Table 1 (Eqs. 49-58): w'_i = ln((lambda + 1) / 2) - ln i, the mu positive
  // ones normalized to sum 1.
  mu_ = std::max<std::size_t>(1, lambda_ / 2);
  Eigen::VectorXd raw(static_cast<Eigen::Index>(lambda_));
  for (std::size_t i = 0; i < lambda_; ++i)
    raw[static_cast<Eigen::Index>(i)] =
        std::log((static_cast<double>(lambda_) + 1.0) / 2.0) - std::log(static_cast<double>(i + 1));
  const auto mu = static_cast<Eigen::Index>(mu_);
  weights_ = raw.head(mu);
  weights_ /= weights_.sum();
  mueff_ = 1.0 / weights_.squaredNorm();
  cs_ = (mueff_ + 2.0) / (nd + mueff_ + 5.0);
  ds_ = 1.0 + 2.0 * std::max(0.0, std::sqrt((mueff_ - 1.0) / (nd + 1.0)) - 1.0) + cs_;
  cc_ = (4.0 + mueff_ / nd) / (nd + 4.0 + 2.0 * mueff_ / nd);
  c1_ = 2.0 / ((nd + 1.3) * (nd + 1.3) + mueff_);
  cmu_ =
      std::min(1.0 - c1_, 2.0 * (mueff_ - 2.0 + 1.0 / mueff_) / ((nd + 2.0) * (nd + 2.0) + mueff_));
  negative_weights_.resize(0);
  const Eigen::VectorXd tail = raw.tail(static_cast<Eigen::Index>(lambda_) - mu);
  if (options_.active == 1 && cmu_ > 0.0 && tail.size() > 0 && tail.sum() < 0.0) {
    // Eq. 53: the negative weights sum to -min(alpha_mu, alpha_mueff, alpha_posdef).
    const double mueff_minus = tail.sum() * tail.sum() / tail.squaredNorm();
    const double alpha = std::min({1.0 + c1_ / cmu_, 1.0 + 2.0 * mueff_minus / (mueff_ + 2.0),
                                   (1.0 - c1_ - cmu_) / (nd * cmu_)});
    negative_weights_ = alpha * tail / std::abs(tail.sum());
  }
  chi_n_ = std::sqrt(nd) * (1.0 - 1.0 / (4.0 * nd) + 1.0 / (21.0 * nd * nd));

  mean_ = mean;
  sigma_ = sigma;
  ps_ = Eigen::VectorXd::Zero(n);
  pc_ = Eigen::VectorXd::Zero(n);
  C_ = Eigen::MatrixXd::Identity(n, n);
  B_ = Eigen::MatrixXd::Identity(n, n);
  inv_sqrt_C_ = Eigen::MatrixXd::Identity(n, n);
  D_ = Eigen::VectorXd::Ones(n);
  run_generation_ = 0;
  best_history_.clear();
  median_history_.clear();
  batch_.resize(lambda_, n_);
  steps_.resize(n, static_cast<Eigen::Index>(lambda_));
  repaired_.assign(lambda_, false);
}

const Batch& Cmaes::ask() {
  if (awaiting_costs_) return batch_;
  if (restart_pending_) {
    restart_pending_ = false;
    ++restarts_;
    double sigma = options_.sigma0;
    if (options_.restarts == 2 && regime_evaluations_[1] < regime_evaluations_[0]) {
      // BIPOP's small regime: lambda between the default and half the last large one, sigma0
      // times 10^(-2U), both from one uniform U (Hansen 2009, Sec. 2).
      regime_ = CmaesRegime::small;
      const double u = rng_.uniform01();
      const double ratio =
          0.5 * static_cast<double>(large_lambda_) / static_cast<double>(initial_lambda_);
      lambda_ = std::max<std::size_t>(
          2, static_cast<std::size_t>(
                 std::floor(static_cast<double>(initial_lambda_) * std::pow(ratio, u * u))));
      sigma = options_.sigma0 * std::pow(10.0, -2.0 * u);
    } else if (options_.restarts >= 1) {
      // IPOP, or BIPOP's large regime: the next larger population of the large runs.
      regime_ = CmaesRegime::large;
      large_lambda_ = std::min(static_cast<std::size_t>(std::ceil(
                                   static_cast<double>(large_lambda_) * options_.increase)),
                               initial_lambda_ * kCmaesMaxPopulationFactor);
      lambda_ = large_lambda_;
    }
    Eigen::VectorXd mean(static_cast<Eigen::Index>(n_));
    if (options_.restart_mean == 1 && best_cost_ < std::numeric_limits<double>::infinity()) {
      mean = best_point_;  // a local restart around the best point of every run so far
    } else {
      for (std::size_t j = 0; j < n_; ++j) mean[static_cast<Eigen::Index>(j)] = rng_.uniform01();
    }
    start_run(mean, sigma * options_.restart_sigma);
  }
  // The last generation may be cut to the evaluations that remain.
  batch_.resize(std::min(lambda_, evaluation_budget_ - evaluations_), n_);
  sample_generation();
  awaiting_costs_ = true;
  return batch_;
}

void Cmaes::sample_generation() {
  const auto n = static_cast<Eigen::Index>(n_);
  const std::size_t injected = first_told_ ? 0 : initial_.size();
  Eigen::VectorXd normal(n), step(n), point(n);
  for (std::size_t k = 0; k < batch_.size(); ++k) {
    const auto col = static_cast<Eigen::Index>(k);
    std::span<double> row = batch_.row(k);
    if (k < injected) {
      // A warm-start row, evaluated as given.
      std::ranges::copy(initial_.row(k), row.begin());
      for (Eigen::Index j = 0; j < n; ++j)
        steps_(j, col) = (to_unit(static_cast<std::size_t>(j), row[j]) - mean_[j]) / sigma_;
      repaired_[k] = true;
      continue;
    }
    if (uniform_first()) {
      for (std::size_t j = 0; j < n_; ++j) row[j] = to_natural(j, rng_.uniform01());
      repaired_[k] = true;  // not a step from the mean: tell() starts the run from the best
      continue;
    }
    for (Eigen::Index j = 0; j < n; ++j) normal[j] = rng_.normal();
    step = B_ * D_.cwiseProduct(normal);
    point = mean_ + sigma_ * step;
    const bool inside = (point.array() >= 0.0).all() && (point.array() <= 1.0).all();
    if (!inside) {
      point = point.cwiseMax(0.0).cwiseMin(1.0);
      step = (point - mean_) / sigma_;
    }
    steps_.col(col) = step;
    repaired_[k] = !inside;
    for (std::size_t j = 0; j < n_; ++j)
      row[j] = to_natural(j, point[static_cast<Eigen::Index>(j)]);
  }
}

void Cmaes::tell(std::span<const double> costs) {
  awaiting_costs_ = false;
  const bool from_best = uniform_first();
  if (first_told_) ++iteration_;
  first_told_ = true;
  evaluations_ += costs.size();
  regime_evaluations_[regime_ == CmaesRegime::large ? 0 : 1] += costs.size();
  if (evaluations_ >= evaluation_budget_) {
    total_iterations_ = iteration_;  // the budget is spent: finished
    return;
  }
  std::vector<double> ranked(costs.size());
  std::ranges::transform(costs, ranked.begin(), swarm::comparable_cost);
  std::vector<std::size_t> order(lambda_);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::ranges::stable_sort(order,
                           [&](std::size_t a, std::size_t b) { return ranked[a] < ranked[b]; });
  if (ranked[order.front()] < best_cost_) {
    best_cost_ = ranked[order.front()];
    for (std::size_t j = 0; j < n_; ++j)
      best_point_[static_cast<Eigen::Index>(j)] = to_unit(j, batch_.row(order.front())[j]);
  }
  if (from_best) {
    // The run starts here, from generation 0's best point, with sigma0 and C = I.
    for (std::size_t j = 0; j < n_; ++j)
      mean_[static_cast<Eigen::Index>(j)] = to_unit(j, batch_.row(order.front())[j]);
    return;
  }
  update(order);
  const CmaesStop stop = decompose() ? stop_criterion(ranked, order) : CmaesStop::numerical;
  // A numerical failure restarts even without IPOP (at the same lambda): the run cannot go on.
  if (stop != CmaesStop::none && (options_.restarts >= 1 || stop == CmaesStop::numerical)) {
    last_stop_ = stop;
    restart_pending_ = true;
  }
}

void Cmaes::update(std::span<const std::size_t> order) {
  const double nd = static_cast<double>(n_);
  const double clip = std::sqrt(nd) + 2.0 * nd / (nd + 2.0);
  for (std::size_t k = 0; k < lambda_; ++k) {
    if (!repaired_[k]) continue;
    const auto col = static_cast<Eigen::Index>(k);
    const double length = (inv_sqrt_C_ * steps_.col(col)).norm();
    if (length > clip) steps_.col(col) *= clip / length;
  }
  Eigen::VectorXd mean_step = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n_));
  for (std::size_t i = 0; i < mu_; ++i)
    mean_step +=
        weights_[static_cast<Eigen::Index>(i)] * steps_.col(static_cast<Eigen::Index>(order[i]));

  // Tutorial Fig. 6 (c_m = 1). The clamp only removes rounding: the mean is a convex
  // combination of points of the unit box.
  mean_ = (mean_ + sigma_ * mean_step).cwiseMax(0.0).cwiseMin(1.0);
  ++run_generation_;
  ps_ = (1.0 - cs_) * ps_ + std::sqrt(cs_ * (2.0 - cs_) * mueff_) * (inv_sqrt_C_ * mean_step);
  const double ps_norm = ps_.norm();
  const double ps_bias =
      std::sqrt(1.0 - std::pow(1.0 - cs_, 2.0 * static_cast<double>(run_generation_)));
  const bool h_sigma = ps_norm / ps_bias < (1.4 + 2.0 / (nd + 1.0)) * chi_n_;
  pc_ = (1.0 - cc_) * pc_ + (h_sigma ? std::sqrt(cc_ * (2.0 - cc_) * mueff_) : 0.0) * mean_step;
  const double delta = h_sigma ? 0.0 : cc_ * (2.0 - cc_);
  Eigen::MatrixXd rank_mu = Eigen::MatrixXd::Zero(C_.rows(), C_.cols());
  for (std::size_t i = 0; i < mu_; ++i) {
    const auto y = steps_.col(static_cast<Eigen::Index>(order[i]));
    rank_mu += weights_[static_cast<Eigen::Index>(i)] * y * y.transpose();
  }
  // Active: ranks mu + 1..lambda with negative weights, each step rescaled to Mahalanobis length
  // sqrt(n) (Eq. 46), so a long step cannot remove more than its share of C.
  for (Eigen::Index i = 0; i < negative_weights_.size(); ++i) {
    const auto y = steps_.col(static_cast<Eigen::Index>(order[mu_ + static_cast<std::size_t>(i)]));
    const double length2 = (inv_sqrt_C_ * y).squaredNorm();
    if (length2 > 0.0) rank_mu += negative_weights_[i] * (nd / length2) * y * y.transpose();
  }
  const double weight_sum = 1.0 + negative_weights_.sum();
  C_ = (1.0 + c1_ * delta - c1_ - cmu_ * weight_sum) * C_ + c1_ * pc_ * pc_.transpose() +
       cmu_ * rank_mu;
  sigma_ *= std::exp((cs_ / ds_) * (ps_norm / chi_n_ - 1.0));
}

bool Cmaes::decompose() {
  // Symmetric by construction up to rounding; use the upper triangle.
  C_ = C_.triangularView<Eigen::Upper>();
  C_.triangularView<Eigen::StrictlyLower>() = C_.transpose();
  if (!C_.allFinite() || !std::isfinite(sigma_) || sigma_ <= 0.0) return false;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(C_);
  if (eigen.info() != Eigen::Success || !(eigen.eigenvalues().minCoeff() > 0.0)) return false;
  B_ = eigen.eigenvectors();
  D_ = eigen.eigenvalues().cwiseSqrt();
  inv_sqrt_C_ = B_ * D_.cwiseInverse().asDiagonal() * B_.transpose();
  return true;
}

CmaesStop Cmaes::stop_criterion(std::span<const double> costs, std::span<const std::size_t> order) {
  const double nd = static_cast<double>(n_), ld = static_cast<double>(lambda_);
  best_history_.push_back(costs[order.front()]);
  median_history_.push_back(costs[order[(lambda_ - 1) / 2]]);

  const auto fun_window = static_cast<std::size_t>(10.0 + std::ceil(30.0 * nd / ld));
  if (best_history_.size() >= fun_window) {
    const auto recent = std::span(best_history_).last(fun_window);
    const double low = std::min(*std::ranges::min_element(recent), costs[order.front()]);
    const double high = std::max(*std::ranges::max_element(recent), costs[order.back()]);
    if (high - low < options_.tolfun) return CmaesStop::tolfun;
  }

  if (options_.tolstall > 0.0 && best_history_.size() > fun_window) {
    // The run's best before the window against its best now, relative to the best's size.
    const auto before = std::span(best_history_).first(best_history_.size() - fun_window);
    const double best_before = *std::ranges::min_element(before);
    const double best_now =
        std::min(best_before, *std::ranges::min_element(std::span(best_history_).last(fun_window)));
    if (best_before - best_now <= options_.tolstall * std::abs(best_now)) return CmaesStop::stall;
  }

  const Eigen::VectorXd spread = C_.diagonal().cwiseSqrt();
  if (sigma_ * std::max(spread.maxCoeff(), pc_.cwiseAbs().maxCoeff()) <
      options_.tolx * options_.sigma0)
    return CmaesStop::tolx;

  const double max_d = D_.maxCoeff(), min_d = D_.minCoeff();
  // Wider than the box: nearly every sample is clamped to a face or corner, and the run has
  // turned into a search of the faces; a new run does better.
  if (sigma_ * max_d > 1.0) return CmaesStop::wider_than_box;
  if (max_d * max_d > options_.max_condition * min_d * min_d) return CmaesStop::condition;

  const Eigen::Index axis = static_cast<Eigen::Index>(run_generation_ % n_);
  if (mean_ == mean_ + 0.1 * sigma_ * D_[axis] * B_.col(axis)) return CmaesStop::no_effect;
  for (Eigen::Index j = 0; j < mean_.size(); ++j)
    if (mean_[j] == mean_[j] + 0.2 * sigma_ * spread[j]) return CmaesStop::no_effect;

  const auto stagnation_min = static_cast<std::size_t>(120.0 + std::ceil(30.0 * nd / ld));
  if (best_history_.size() >= stagnation_min) {
    const std::size_t window = std::min<std::size_t>(
        best_history_.size(),
        std::max(stagnation_min, std::min<std::size_t>(best_history_.size() / 5, 20000)));
    const auto part = static_cast<std::size_t>(std::max(1.0, std::floor(0.3 * window)));
    auto stalled = [&](const std::vector<double>& history) {
      const auto recent = std::span(history).last(window);
      return median_of({recent.end() - static_cast<std::ptrdiff_t>(part), recent.end()}) >=
             median_of({recent.begin(), recent.begin() + static_cast<std::ptrdiff_t>(part)});
    };
    if (stalled(best_history_) && stalled(median_history_)) return CmaesStop::stagnation;
  }
  return CmaesStop::none;
}

}  // namespace tuner::optimizers
