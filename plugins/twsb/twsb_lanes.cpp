// Which twsb lane kernels this process runs: the widest instruction set the CPU has, decided
// once (the variants give the same bits, twsb_lanes.hpp).
#include "twsb_lanes.hpp"

#include <xsimd/xsimd.hpp>

namespace tuner::twsb {

const TwsbLaneKernels& best_twsb_lane_kernels() {
  static const TwsbLaneKernels best = [] {
    const auto cpu = xsimd::available_architectures();
    if (cpu.avx512f) return twsb_lane_kernels_avx512f();
    if (cpu.avx2) return twsb_lane_kernels_avx2();
    return twsb_lane_kernels_sse2();
  }();
  return best;
}

}  // namespace tuner::twsb
