#include "tuner/stability_margins.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "tuner/error.hpp"

namespace tuner {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDecadesBeyond = 4.0;
constexpr double kPointsPerDecade = 400.0;
constexpr double kRelativeOmega = 1e-12;

void require_size(const std::vector<double>& v, std::size_t size, const char* name,
                  std::string_view who) {
  if (v.size() != size)
    throw UsageError(std::string(who) + ": the linearization's " + name + " has " +
                     std::to_string(v.size()) + " entries, expected " + std::to_string(size));
}

// The frequencies to scan: four decades beyond the smallest and the largest nonzero eigenvalue
// magnitude of the open and the closed loop, where anything L does happens.
std::vector<double> frequency_grid(const LinearLoop& loop) {
  double lo = kInf, hi = 0.0;
  for (const Eigen::MatrixXd& m : {loop.A, loop.closed()}) {
    const Eigen::VectorXcd eig = Eigen::EigenSolver<Eigen::MatrixXd>(m, false).eigenvalues();
    for (const std::complex<double>& e : eig) {
      const double size = std::abs(e);
      if (size < 1e-9) continue;
      lo = std::min(lo, size);
      hi = std::max(hi, size);
    }
  }
  if (!(hi > 0.0)) lo = hi = 1.0;
  const double first = std::log10(lo) - kDecadesBeyond, last = std::log10(hi) + kDecadesBeyond;
  const auto count = static_cast<std::size_t>(std::ceil((last - first) * kPointsPerDecade)) + 1;
  std::vector<double> grid(count);
  for (std::size_t i = 0; i < count; ++i)
    grid[i] = std::pow(
        10.0, first + (last - first) * static_cast<double>(i) / static_cast<double>(count - 1));
  return grid;
}

// A zero of f between a and b where f changes sign, by bisection.
template <class F>
double bisect(F f, double a, double b) {
  double fa = f(a);
  while (b - a > kRelativeOmega * b) {
    const double mid = 0.5 * (a + b);
    const double fm = f(mid);
    if ((fm < 0.0) == (fa < 0.0)) {
      a = mid;
      fa = fm;
    } else {
      b = mid;
    }
  }
  return 0.5 * (a + b);
}

// f(L) at every omega of the grid, from L on the grid.
template <class F>
std::vector<double> on_grid(F f, const std::vector<std::complex<double>>& loop_on_grid) {
  std::vector<double> values(loop_on_grid.size());
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = f(loop_on_grid[i]);
  return values;
}

// Every omega of the grid's sign changes of f, refined; f_on_grid[i] is f(grid[i]).
template <class F>
std::vector<double> crossings(F f, const std::vector<double>& grid,
                              const std::vector<double>& f_on_grid) {
  std::vector<double> found;
  double previous = f_on_grid[0];
  for (std::size_t i = 1; i < grid.size(); ++i) {
    const double value = f_on_grid[i];
    if ((value < 0.0) != (previous < 0.0)) found.push_back(bisect(f, grid[i - 1], grid[i]));
    previous = value;
  }
  return found;
}

// The maximum of g over the grid, refined by golden-section search between its neighbours;
// g_on_grid[i] is g(grid[i]).
template <class G>
double peak(G g, const std::vector<double>& grid, const std::vector<double>& g_on_grid) {
  std::size_t best = 0;
  double best_value = -kInf;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double value = g_on_grid[i];
    if (value > best_value) {
      best_value = value;
      best = i;
    }
  }
  double a = grid[best == 0 ? 0 : best - 1], b = grid[std::min(best + 1, grid.size() - 1)];
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  while (b - a > kRelativeOmega * b) {
    const double c = b - ratio * (b - a), d = a + ratio * (b - a);
    if (g(c) > g(d))
      b = d;
    else
      a = c;
  }
  return std::max(best_value, g(0.5 * (a + b)));
}

double to_db(double gain) { return 20.0 * std::log10(gain); }

}  // namespace

LinearLoop close_loop(const LinearModel& plant, const ControllerLinearization& c,
                      std::string_view who) {
  const auto n = static_cast<Eigen::Index>(plant.A.rows());
  const auto m = static_cast<Eigen::Index>(c.order);
  const auto un = static_cast<std::size_t>(n), um = c.order;
  require_size(c.Ac, um * um, "Ac", who);
  require_size(c.Bc, um * un, "Bc", who);
  require_size(c.Cc, um, "Cc", who);
  require_size(c.Dc, un, "Dc", who);
  LinearLoop loop;
  loop.A = Eigen::MatrixXd::Zero(n + m, n + m);
  loop.A.topLeftCorner(n, n) = plant.A;
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = 0; j < n; ++j)
      loop.A(n + i, j) = c.Bc[static_cast<std::size_t>(i * n + j)];
    for (Eigen::Index j = 0; j < m; ++j)
      loop.A(n + i, n + j) = c.Ac[static_cast<std::size_t>(i * m + j)];
  }
  loop.B = Eigen::VectorXd::Zero(n + m);
  loop.B.head(n) = plant.B;
  loop.C = Eigen::RowVectorXd::Zero(n + m);
  for (Eigen::Index j = 0; j < n; ++j) loop.C(j) = -c.Dc[static_cast<std::size_t>(j)];
  for (Eigen::Index j = 0; j < m; ++j) loop.C(n + j) = -c.Cc[static_cast<std::size_t>(j)];
  return loop;
}

std::complex<double> loop_response(const LinearLoop& loop, double omega) {
  const Eigen::Index size = loop.A.rows();
  const Eigen::MatrixXcd m =
      std::complex<double>(0.0, omega) * Eigen::MatrixXcd::Identity(size, size) -
      loop.A.cast<std::complex<double>>();
  const Eigen::VectorXcd x = m.partialPivLu().solve(loop.B.cast<std::complex<double>>());
  return (loop.C.cast<std::complex<double>>() * x)(0);
}

StabilityMargins stability_margins(const LinearLoop& loop) {
  StabilityMargins margins;
  margins.spectral_abscissa = spectral_abscissa(loop.closed());
  if (!margins.stable()) return margins;
  const std::vector<double> grid = frequency_grid(loop);
  const auto L = [&](double w) { return loop_response(loop, w); };
  // L once per grid point for the three scans below (its solve is their whole cost); the
  // refinements between grid points call L itself.
  std::vector<std::complex<double>> loop_on_grid(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) loop_on_grid[i] = L(grid[i]);
  const auto imag = [](std::complex<double> l) { return l.imag(); };
  const auto gain_minus_one = [](std::complex<double> l) { return std::abs(l) - 1.0; };

  // Gain: 1 + k L(j omega) = 0 where L is real and negative, at k = -1 / L; and at omega = 0
  // when L(0) is finite (no integrator in the loop).
  std::vector<double> critical_gains;
  for (double w :
       crossings([&](double x) { return imag(L(x)); }, grid, on_grid(imag, loop_on_grid)))
    critical_gains.push_back(-1.0 / L(w).real());
  if (Eigen::FullPivLU<Eigen::MatrixXd>(loop.A).isInvertible())
    critical_gains.push_back(-1.0 / L(0.0).real());
  double upper = kInf, lower = 0.0;
  for (double k : critical_gains) {
    if (!std::isfinite(k) || k <= 0.0) continue;
    if (k > 1.0) upper = std::min(upper, k);
    if (k < 1.0) lower = std::max(lower, k);
  }
  margins.gain_margin_upper_db = std::isfinite(upper) ? to_db(upper) : kInf;
  margins.gain_margin_lower_db = lower > 0.0 ? to_db(lower) : -kInf;

  // Phase: e^(j phi) L = -1 where |L| = 1; the smallest |phi|.
  margins.phase_margin_deg = kInf;
  for (double w : crossings([&](double x) { return gain_minus_one(L(x)); }, grid,
                            on_grid(gain_minus_one, loop_on_grid))) {
    const double phi = std::remainder(std::arg(L(w)) + std::numbers::pi, 2.0 * std::numbers::pi);
    margins.phase_margin_deg =
        std::min(margins.phase_margin_deg, std::abs(phi) * 180.0 / std::numbers::pi);
  }

  // Disk: the largest |S - 1/2| = |1 - L| / (2 |1 + L|); 1/2 as omega -> infinity (L -> 0).
  const auto distance_at = [](std::complex<double> l) {
    return std::abs(1.0 - l) / (2.0 * std::abs(1.0 + l));
  };
  const auto distance = [&](double w) { return distance_at(L(w)); };
  double largest = std::max(0.5, peak(distance, grid, on_grid(distance_at, loop_on_grid)));
  if (Eigen::FullPivLU<Eigen::MatrixXd>(loop.A).isInvertible())
    largest = std::max(largest, distance(0.0));
  margins.disk_margin = 1.0 / largest;
  return margins;
}

}  // namespace tuner
