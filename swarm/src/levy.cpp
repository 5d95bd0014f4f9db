#include <cmath>
#include <numbers>

#include "tuner/swarm/levy.hpp"

namespace tuner::swarm {

double mantegna_sigma_u(double beta) {
  const double numerator = std::tgamma(1.0 + beta) * std::sin(std::numbers::pi * beta / 2.0);
  const double denominator =
      std::tgamma((1.0 + beta) / 2.0) * beta * std::pow(2.0, (beta - 1.0) / 2.0);
  return std::pow(numerator / denominator, 1.0 / beta);
}

double stable_tail_constant(double beta) {
  return 2.0 / std::numbers::pi * std::tgamma(beta) * std::sin(std::numbers::pi * beta / 2.0);
}

MantegnaSampler::MantegnaSampler(double beta) : beta_(beta), sigma_u_(mantegna_sigma_u(beta)) {}

double MantegnaSampler::operator()(Rng& rng) const {
  const double u = sigma_u_ * rng.normal();
  const double v = rng.normal();
  return u / std::pow(std::abs(v), 1.0 / beta_);
}

}  // namespace tuner::swarm
