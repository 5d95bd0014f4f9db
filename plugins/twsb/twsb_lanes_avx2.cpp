// The twsb lane kernels for avx2 (twsb_lanes_kernel.hpp), built with that instruction set.
#include "twsb_lanes_kernel.hpp"

namespace tuner::twsb {

TwsbLaneKernels twsb_lane_kernels_avx2() { return kernels_for<xsimd::avx2>("avx2"); }

}  // namespace tuner::twsb
