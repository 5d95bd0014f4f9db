// The sign study of the summed ISMC law (docs/controllers.md, section 4).
//
// Samples gain vectors uniformly from a box, forms the closed loop of the nominal twsb plant with
// Va = sum over q of (equivalent_q + switching_q) and the exact model, linearizes it at the
// upright at rest on a constant reference (state [x, x_dot, theta, theta_dot, z_x, z_theta]), and
// counts the vectors whose Jacobian has every eigenvalue in the open left half plane.
//
//     stability_study --samples 50000 --seed 1 --phi 0.05 [--top 5]
//
// Two boxes, the same magnitudes: "positive" (every gain >= 0, as the paper states) and
// "signed" (the ismc plugin's default search box, signs free). lambda cancels out of s, so it
// cannot change an eigenvalue; it is sampled anyway so the boxes are the plugin's.
#include <CLI/CLI.hpp>
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "tuner/sliding_mode.hpp"
#include "twsb.hpp"

namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

// d/dt [s, z] of the continuous-time closed loop (reference x_d = 0 at rest: the plant does not
// depend on x, so any constant reference gives the same Jacobian).
Vector6 closed_loop_rate(const tuner::Plant& plant, const tuner::IntegralSlidingModeOptions& o,
                         const Vector6& v) {
  const tuner::State s{v[0], v[1], v[2], v[3]};
  const tuner::Reference ref{};
  const tuner::AffineModel model = plant.affine(s, 0.0);
  double va = 0.0;
  Vector6 rate;
  for (std::size_t q = 0; q < tuner::kLoopCount; ++q) {
    const tuner::LoopError e = tuner::loop_error(q, s, ref);
    const tuner::SlidingLoopTerms t =
        tuner::sliding_loop_terms(o.loops[q], o.phi, e, v[4 + q], model.f[q], model.b[q]);
    va += t.equivalent + t.switching;
    rate[4 + q] = tuner::integral_term_rate(o.loops[q], e);
  }
  const tuner::State ds = plant.derivative(s, {va, 0.0});
  for (int i = 0; i < 4; ++i) rate[i] = ds[i];
  return rate;
}

// The closed loop's eigenvalues at the equilibrium (Jacobian by central differences).
Eigen::VectorXcd closed_loop_eigenvalues(const tuner::Plant& plant,
                                         const tuner::IntegralSlidingModeOptions& o) {
  constexpr double h = 1e-6;
  Matrix6 jacobian;
  for (int j = 0; j < 6; ++j) {
    Vector6 plus = Vector6::Zero(), minus = Vector6::Zero();
    plus[j] = h;
    minus[j] = -h;
    jacobian.col(j) =
        (closed_loop_rate(plant, o, plus) - closed_loop_rate(plant, o, minus)) / (2.0 * h);
  }
  Eigen::EigenSolver<Matrix6> solver(jacobian, /*computeEigenvectors=*/false);
  return solver.eigenvalues();
}

// The closed loop always has one eigenvalue at 0: z_x and z_theta reach Va only through one
// combination (k_x z_x / b_x + k_theta z_theta / b_theta) / phi, so the Jacobian's two z columns
// are parallel and the orthogonal combination is a line of equilibria, a neutral mode that
// neither grows nor feeds back. It is left out; the largest real part of the other five is
// returned (negative: no growing or neutral mode besides the structural one).
// *structural_size receives |eigenvalue| of the mode left out (~1e-10: a check).
double spectral_abscissa(const tuner::Plant& plant, const tuner::IntegralSlidingModeOptions& o,
                         double* structural_size) {
  const Eigen::VectorXcd eig = closed_loop_eigenvalues(plant, o);
  Eigen::Index structural = 0;
  *structural_size = eig.cwiseAbs().minCoeff(&structural);
  double largest = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < eig.size(); ++i)
    if (i != structural) largest = std::max(largest, eig[i].real());
  return largest;
}

// The nonlinear check: ISMC on the nominal plant for `duration` s with dt = 1 ms, the controller
// called at the start of each step, its voltage held over the step. Returns max |theta| (inf on a
// fall at 0.5 rad or a failure) and the ISE of e_x in *ise.
double simulate(const tuner::Plant& plant, const std::vector<double>& gains, bool sine,
                double* ise) {
  constexpr double dt = 1e-3, duration = 10.0, pi = 3.14159265358979323846;
  tuner::IntegralSlidingMode law(tuner::sliding_mode_options(gains, dt));
  tuner::State s(4);
  double max_theta = 0.0;
  *ise = 0.0;
  const long steps = std::lround(duration / dt);
  try {
    for (long k = 0; k < steps; ++k) {
      const double t = k * dt;
      const tuner::Reference ref =
          sine ? tuner::Reference{0.5 * std::sin(pi * t / 2), 0.25 * pi * std::cos(pi * t / 2),
                                  -0.125 * pi * pi * std::sin(pi * t / 2)}
               : tuner::Reference{1.0, 0.0, 0.0};
      law.update(s, ref, plant.affine(s, 0.0));
      const double va = law.ismc_voltage();
      *ise += (ref.value - s[0]) * (ref.value - s[0]) * dt;
      s = plant.step(s, {va, 0.0}, dt);
      max_theta = std::max(max_theta, std::abs(s[2]));
      if (!(max_theta < 0.5)) return std::numeric_limits<double>::infinity();
    }
  } catch (const std::exception&) {
    return std::numeric_limits<double>::infinity();
  }
  return max_theta;
}

struct Sample {
  std::vector<double> gains;
  double abscissa = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fraction of ISMC gain vectors whose linearized closed loop is stable"};
  long samples = 50000;
  unsigned long long seed = 1;
  double phi = 0.05;
  int top = 0;
  app.add_option("--samples", samples, "gain vectors per box")->check(CLI::PositiveNumber);
  app.add_option("--seed", seed, "seed of the std::mt19937_64 generator");
  app.add_option("--phi", phi, "boundary layer")->check(CLI::PositiveNumber);
  double k_limit = 0.0, l_limit = 0.0;
  app.add_option("--k-limit", k_limit, "box half-width of k_x, k_theta (default: the plugin's)");
  app.add_option("--l-limit", l_limit,
                 "box half-width of the four l gains (default: the plugin's)");
  app.add_option("--top", top, "also print this many most stable vectors of each box");
  std::vector<double> one;
  app.add_option("--gains", one,
                 "print the eigenvalues of this one vector (the nine ismc values) and stop")
      ->delimiter(',');
  long find_defaults = 0;
  app.add_option("--find-defaults", find_defaults,
                 "instead: draw this many vectors from the signed box with phi from its box too, "
                 "keep the linearly stable ones that stay up on the 1 m step and the sine, and "
                 "print them by step ISE");
  CLI11_PARSE(app, argc, argv);

  const tuner::twsb::TwsbPlant plant{tuner::twsb::TwsbParameters{}};
  tuner::ParameterList params = tuner::sliding_mode_parameters();
  for (std::size_t i = 2; i < 8; ++i) {
    const double limit = i < 4 ? k_limit : l_limit;
    if (limit > 0.0) params[i].lower = -limit, params[i].upper = limit;
  }
  if (!one.empty()) {
    const Eigen::VectorXcd eig =
        closed_loop_eigenvalues(plant, tuner::sliding_mode_options(one, 1e-3));
    for (const auto& lambda : eig) std::printf("%.6g %+.6gi\n", lambda.real(), lambda.imag());
    return 0;
  }
  if (find_defaults > 0) {
    std::mt19937_64 rng(seed);
    std::vector<std::pair<double, std::vector<double>>> survivors;
    long stable = 0;
    for (long n = 0; n < find_defaults; ++n) {
      std::vector<double> gains(tuner::kSlidingModeParameterCount);
      for (std::size_t i = 0; i < gains.size(); ++i)
        gains[i] = std::uniform_real_distribution<double>(params[i].lower, params[i].upper)(rng);
      double structural = 0.0;
      if (!(spectral_abscissa(plant, tuner::sliding_mode_options(gains, 1e-3), &structural) < 0))
        continue;
      ++stable;
      double step_ise = 0.0, sine_ise = 0.0;
      if (!std::isfinite(simulate(plant, gains, false, &step_ise))) continue;
      if (!std::isfinite(simulate(plant, gains, true, &sine_ise))) continue;
      survivors.push_back({step_ise, gains});
    }
    std::sort(survivors.begin(), survivors.end());
    std::printf("%ld drawn, %ld linearly stable, %zu stay up on both\n", find_defaults, stable,
                survivors.size());
    for (int i = 0; i < std::max(top, 1) && i < static_cast<int>(survivors.size()); ++i) {
      std::printf("  step ISE %.4g:", survivors[i].first);
      for (double g : survivors[i].second) std::printf(" %.6g", g);
      std::printf("\n");
    }
    return 0;
  }
  std::printf("samples %ld per box, seed %llu, phi %g, nominal twsb, exact model\n", samples, seed,
              phi);

  for (const bool positive : {true, false}) {
    std::mt19937_64 rng(seed);
    std::vector<Sample> stable;
    long count = 0;
    double largest_structural = 0.0;
    for (long n = 0; n < samples; ++n) {
      std::vector<double> gains(tuner::kSlidingModeParameterCount);
      for (std::size_t i = 0; i + 1 < gains.size(); ++i) {
        const double lower = positive ? std::max(0.0, params[i].lower) : params[i].lower;
        gains[i] = std::uniform_real_distribution<double>(lower, params[i].upper)(rng);
      }
      gains.back() = phi;
      const auto options = tuner::sliding_mode_options(gains, 1e-3);
      double structural = 0.0;
      const double abscissa = spectral_abscissa(plant, options, &structural);
      largest_structural = std::max(largest_structural, structural);
      if (abscissa < 0.0) {
        ++count;
        if (top > 0) stable.push_back({gains, abscissa});
      }
    }
    std::printf("%-8s box:", positive ? "positive" : "signed");
    for (std::size_t i = 0; i + 1 < params.size(); ++i)
      std::printf(" %s [%g, %g]", params[i].name.c_str(),
                  positive ? std::max(0.0, params[i].lower) : params[i].lower, params[i].upper);
    std::printf("\n  stable: %ld of %ld = %.3f %%  (largest |structural eigenvalue| %.2g)\n", count,
                samples, 100.0 * count / samples, largest_structural);
    std::sort(stable.begin(), stable.end(),
              [](const Sample& a, const Sample& b) { return a.abscissa < b.abscissa; });
    for (int i = 0; i < top && i < static_cast<int>(stable.size()); ++i) {
      std::printf("  max Re %.4f:", stable[i].abscissa);
      for (double g : stable[i].gains) std::printf(" %.6g", g);
      double step_ise = 0.0, sine_ise = 0.0;
      const double step_theta = simulate(plant, stable[i].gains, false, &step_ise);
      const double sine_theta = simulate(plant, stable[i].gains, true, &sine_ise);
      std::printf("\n    1 m step: max |theta| %.3g, ISE %.4g; sine: max |theta| %.3g, ISE %.4g\n",
                  step_theta, step_ise, sine_theta, sine_ise);
    }
  }
  return 0;
}
