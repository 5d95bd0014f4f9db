// Which twsb lane kernels this process runs: the widest variant this build has and the CPU runs,
// decided once (the variants give the same bits, twsb_lanes.hpp). Which variants are built is
// CMakeLists.txt's choice (TUNER_TWSB_LANES_AVX2, TUNER_TWSB_LANES_AVX512F).
#include "twsb_lanes.hpp"

#include <cstring>
#include <xsimd/xsimd.hpp>

namespace tuner::twsb {

// Defined only where built (twsb_lanes_<isa>.cpp).
TwsbLaneKernels twsb_lane_kernels_avx2();
TwsbLaneKernels twsb_lane_kernels_avx512f();

std::vector<TwsbLaneKernels> runnable_twsb_lane_kernels() {
  std::vector<TwsbLaneKernels> sets = {twsb_lane_kernels_generic()};
  [[maybe_unused]] const auto cpu = xsimd::available_architectures();
#ifdef TUNER_TWSB_LANES_AVX2
  if (cpu.avx2) sets.push_back(twsb_lane_kernels_avx2());
#endif
#ifdef TUNER_TWSB_LANES_AVX512F
  if (cpu.avx512f) sets.push_back(twsb_lane_kernels_avx512f());
#endif
  return sets;
}

namespace {

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"  // the vectors below never cross a call
#endif

// std::clamp(c, -Vmax, Vmax) on all 8 lanes as one GCC vector (the same comparisons, so the same
// bits), compiled for the widest registers the CPU has: the engine's lane runner reads u in one
// 64-byte load, which the narrower stores of a plain loop (GCC prefers 32-byte vectors even for
// AVX-512) could not forward to, and would stall on.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void limit_voltages(const LaneValues& commanded, double Vmax, LaneValues& u) {
  using Lanes = double __attribute__((vector_size(kLaneWidth * sizeof(double))));
  Lanes c;
  std::memcpy(&c, commanded.data(), sizeof c);
  const Lanes lo = Lanes{} - Vmax, hi = Lanes{} + Vmax;
  const Lanes limited = Vmax <= 0.0 ? c : c < lo ? lo : (hi < c ? hi : c);
  std::memcpy(u.data(), &limited, sizeof limited);
}

}  // namespace

void TwsbLanes::limit_input(const LaneValues& commanded, LaneValues& u) const {
  limit_voltages(commanded, Vmax_, u);
}

const TwsbLaneKernels& best_twsb_lane_kernels() {
  static const TwsbLaneKernels best = runnable_twsb_lane_kernels().back();
  return best;
}

}  // namespace tuner::twsb
