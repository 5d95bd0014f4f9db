#pragma once
// sin and cos of every lane of one xsimd batch of doubles, for the plants' lane kernels (and,
// through scalar_sincos.hpp, for their scalar equations, with the same bits): inline,
// with no reduction where every lane is within pi/4 (where a balancing episode stays), xsimd's
// reduction up to 20 pi, xsimd::sincos for a lane beyond (each lane's bits its own). Why not
// xsimd::sincos alone: it is an out-of-line call that tests all() up to three times before its
// polynomials and evaluates them by Horner's rule, a chain of twelve dependent operations each; the
// RK4 stages of a lane step wait on it four times in a row. Here the same minimax polynomials
// (Cephes' / xsimd 8's coefficients on
// [-pi/4, pi/4]) are evaluated by Estrin's scheme, whose dependent chain is half as long, and the
// whole is inlined into the kernel.
//
// Accuracy: the reduction is xsimd's (Cody-Waite, pi/2 in three parts), the polynomials xsimd's;
// Estrin's order rounds differently from Horner's, so a result may differ from xsimd's and from
// the C library's by an ulp or two (tests/lanes/lane_kernels_test.cpp measures it against libm).
// Every operation is an IEEE one without contraction (the kernels build with -ffp-contract=off,
// and no xsimd fma is used), so every instruction set gives the same bits.
//
// Only for a translation unit compiled for its architecture A (a template on A, so that no
// variant compiled for a wider set can stand in for a narrower one at link time).
#include <bit>
#include <cstdint>
#include <utility>
#include <xsimd/xsimd.hpp>

namespace tuner::lanes {

// The rare wide angles, out of line so that the kernels inlining sincos keep no frame for them.
template <class A>
[[gnu::noinline]] std::pair<xsimd::batch<double, A>, xsimd::batch<double, A>> wide_sincos(
    const xsimd::batch<double, A>& x) {
  return xsimd::sincos(x);
}

// sin r and cos r for |r| <= pi/4: r + r z S(z) and 1 - z C(z) with z = r^2, S and C by Estrin's
// scheme (xsimd's sin_eval and cos_eval coefficients, lowest order first). T is a batch or a
// double: the same operations in the same order, so a lane and a scalar give the same bits.
template <class T>
[[gnu::always_inline]] inline std::pair<T, T> polynomial_sincos(const T& r) {
  const auto c = [](std::uint64_t bits) { return T(std::bit_cast<double>(bits)); };
  const T z = r * r, z2 = z * z, z4 = z2 * z2;
  const T s_poly = (c(0xbfc5555555555548) + c(0x3f8111111110f7d0) * z) +
                   z2 * (c(0xbf2a01a019bfdf03) + c(0x3ec71de3567d4896) * z) +
                   z4 * (c(0xbe5ae5e5a9291691) + c(0x3de5d8fd1fcf0ec1) * z);
  const T c_poly =
      (c(0x3fe0000000000000) + c(0xbfa5555555555551) * z) +
      z2 * (c(0x3f56c16c16c15d47) + c(0xbefa01a019ddbcd9) * z) +
      z4 * ((c(0x3e927e4f8e06d9a5) + c(0xbe21eea7c1e514d4) * z) + z2 * c(0x3da8ff831ad9b219));
  return {r + (r * z) * s_poly, T(1.0) - z * c_poly};
}

// xsimd's reduction to [-pi/4, pi/4] and the quadrant's signs, for |x| up to 20 pi (beyond, the
// lane's result is not meaningful and sincos below replaces it).
template <class A>
[[gnu::always_inline]] inline std::pair<xsimd::batch<double, A>, xsimd::batch<double, A>>
reduced_range_sincos(const xsimd::batch<double, A>& x, const xsimd::batch<double, A>& ax) {
  using B = xsimd::batch<double, A>;
  namespace k = xsimd::constants;
  const B sign(-0.0);
  // n = round(|x| 2 / pi) by the 1.5 2^52 shift, which rounds to nearest on every set (SSE2 has
  // no rounding instruction); q = n mod 4 likewise (n / 4 - 3/8 rounds to floor(n / 4)).
  const B shift(6755399441055744.0);
  const B n = (ax * k::twoopi<B>() + shift) - shift;
  const B q = n - B(4.0) * (((n * B(0.25) - B(0.375)) + shift) - shift);
  const B r = ((ax - n * k::pio2_1<B>()) - n * k::pio2_2<B>()) - n * k::pio2_3<B>();
  const auto [sin_r, cos_r] = polynomial_sincos(r);
  // The quadrant: odd swaps sin and cos; sin is negative in 2 and 3 (times x's sign), cos in 1, 2.
  const auto odd = (q == B(1.0)) || (q == B(3.0));
  const B sin_sign = (x & sign) ^ xsimd::select(q >= B(2.0), sign, B(0.0));
  const B cos_sign = xsimd::select((q == B(1.0)) || (q == B(2.0)), sign, B(0.0));
  return {xsimd::select(odd, cos_r, sin_r) ^ sin_sign, xsimd::select(odd, sin_r, cos_r) ^ cos_sign};
}

// Each lane's result depends on that lane's x only, never on which path its neighbours need: a
// lane's episode must not depend on the candidates beside it (tuner/lanes.hpp).
template <class A>
[[gnu::always_inline]] inline std::pair<xsimd::batch<double, A>, xsimd::batch<double, A>> sincos(
    const xsimd::batch<double, A>& x) {
  using B = xsimd::batch<double, A>;
  namespace k = xsimd::constants;
  const B ax = xsimd::abs(x);
  // Within pi/4 (where a balancing episode stays) no reduction: the general path's n is 0 there
  // and r is |x| exactly, so this shortcut gives its bits, twenty-odd cycles sooner.
  if (xsimd::all(ax <= k::pio4<B>())) {
    const auto [sin_r, cos_r] = polynomial_sincos(ax);
    return {sin_r ^ (x & B(-0.0)), cos_r};
  }
  const auto reduced = reduced_range_sincos(x, ax);
  const auto in_range = ax <= k::twentypi<B>();  // false for a NaN too
  if (xsimd::all(in_range)) return reduced;
  // A lane beyond 20 pi (or NaN) takes xsimd's sincos; the others keep the reduced path's bits.
  const auto wide = wide_sincos(x);
  return {xsimd::select(in_range, reduced.first, wide.first),
          xsimd::select(in_range, reduced.second, wide.second)};
}

}  // namespace tuner::lanes
