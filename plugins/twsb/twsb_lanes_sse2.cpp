// The twsb lane kernels for sse2 (twsb_lanes_kernel.hpp), built with that instruction set.
#include "twsb_lanes_kernel.hpp"

namespace tuner::twsb {

TwsbLaneKernels twsb_lane_kernels_sse2() { return kernels_for<xsimd::sse2>("sse2"); }

}  // namespace tuner::twsb
