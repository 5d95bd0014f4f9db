// The twsb lane kernels for xsimd's default architecture (twsb_lanes_kernel.hpp): the widest set
// the build's own flags allow (SSE2 on baseline x86-64, NEON on arm64), built on every target.
#include "twsb_lanes_kernel.hpp"

namespace tuner::twsb {

TwsbLaneKernels twsb_lane_kernels_generic() {
  return kernels_for<xsimd::default_arch>(xsimd::default_arch::name());
}

}  // namespace tuner::twsb
