// The twsb lane kernels for avx512f (twsb_lanes_kernel.hpp), built with that instruction set.
#include "twsb_lanes_kernel.hpp"

namespace tuner::twsb {

TwsbLaneKernels twsb_lane_kernels_avx512f() { return kernels_for<xsimd::avx512f>("avx512f"); }

}  // namespace tuner::twsb
