// Which twsb lane kernels this process runs: the widest variant this build has and the CPU runs,
// decided once (the variants give the same bits, twsb_lanes.hpp). Which variants are built is
// CMakeLists.txt's choice (TUNER_TWSB_LANES_AVX2, TUNER_TWSB_LANES_AVX512F).
#include "twsb_lanes.hpp"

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

const TwsbLaneKernels& best_twsb_lane_kernels() {
  static const TwsbLaneKernels best = runnable_twsb_lane_kernels().back();
  return best;
}

}  // namespace tuner::twsb
