#pragma once
// sin and cos of one angle with the lane kernels' bits (lane_sincos.hpp): within pi/4 their
// polynomials on doubles, inlined; beyond, their reduction on one broadcast batch of the build's
// default architecture, out of line. A plant whose scalar equations call this and whose lane
// kernels call lanes::sincos gives the same bits on its scalar path and on every lane, and its
// scalar path pays a polynomial instead of a call into the C library (same accuracy: within 2 ulp
// of it, tests/lanes).
//
// The including translation unit must build with -ffp-contract=off, as the lane kernels do (a
// fused multiply-add would round differently from their separate operations).
#include <cmath>
#include <utility>
#include <xsimd/xsimd.hpp>

#include "lane_sincos.hpp"

namespace tuner::lanes {
// Local to the including file (an unnamed namespace): the batch type is the file's default
// architecture, so a file built for a wider set must not share these with one built for SSE2.
namespace {
namespace detail {
using ScalarBatch = xsimd::batch<double, xsimd::default_arch>;

// Beyond pi/4 the reductions of lanes::sincos, out of line: the inlined path stays the polynomial
// alone, which is what keeps the callers' values in registers.
[[gnu::noinline]] std::pair<double, double> wide_scalar_sincos(double x) {
  const auto [sin_b, cos_b] = sincos(ScalarBatch(x));
  return {sin_b.get(0), cos_b.get(0)};
}
}  // namespace detail

[[gnu::always_inline]] inline std::pair<double, double> scalar_sincos(double x) {
  const double ax = std::abs(x);
  // lanes::sincos's own shortcut within pi/4 (its bits); NaN and the rest go the long way.
  if (!(ax <= xsimd::constants::pio4<double>())) return detail::wide_scalar_sincos(x);
  const auto [sin_r, cos_r] = polynomial_sincos(ax);
  return {std::copysign(sin_r, x), cos_r};
}
}  // namespace

}  // namespace tuner::lanes
