#pragma once
// Levy-stable steps by Mantegna's algorithm (R. N. Mantegna, Phys. Rev. E 49, 4677, 1994).
//
// A step is u / |v|^(1/beta) with u ~ N(0, sigma_u^2) and v ~ N(0, 1). sigma_u is chosen so that
// the step's tail matches that of the symmetric stable law of index beta and unit scale:
// P(|step| > k) ~ (2/pi) Gamma(beta) sin(pi beta / 2) k^-beta for large k.
#include "tuner/swarm/export.hpp"
#include "tuner/swarm/random.hpp"

namespace tuner::swarm {

// Mantegna's accepted range of the index (sigma_u vanishes at beta = 2).
inline constexpr double kMantegnaBetaMin = 0.3;
inline constexpr double kMantegnaBetaMax = 1.99;

// [Gamma(1+b) sin(pi b/2) / (Gamma((1+b)/2) b 2^((b-1)/2))]^(1/b); 0.6966 for b = 1.5.
TUNER_SWARM_EXPORT double mantegna_sigma_u(double beta);

// The asymptotic tail constant C of P(|X| > k) ~ C k^-beta of the unit symmetric stable law.
TUNER_SWARM_EXPORT double stable_tail_constant(double beta);

class TUNER_SWARM_EXPORT MantegnaSampler {
 public:
  explicit MantegnaSampler(double beta);
  double beta() const { return beta_; }
  double sigma_u() const { return sigma_u_; }
  // One step; draws two normals (u first, then v).
  double operator()(Rng& rng) const;

 private:
  double beta_;
  double sigma_u_;
};

}  // namespace tuner::swarm
