#pragma once
// twsb's lane interface (tuner/lanes.hpp): the equations of TwsbPlant::rates over kLaneWidth
// lanes with xsimd, compiled for SSE2, AVX2 and AVX-512F (twsb_lanes_<isa>.cpp) and picked once
// per process for the CPU it runs on. Every variant does the same IEEE operations in the same
// order (no FMA contraction: the lane sources build with -ffp-contract=off, and xsimd 8's sin
// and cos use no fused operation on these targets), so the three give the same bits; they
// differ from the scalar plant only by xsimd's sin and cos against the C library's (both
// within 1 ulp), docs/design.md.
#include <string>

#include "tuner/lanes.hpp"
#include "tuner/plant.hpp"

namespace tuner::twsb {

// The constant factors of the equations (TwsbPlant's, in its names).
struct TwsbLaneCoefficients {
  double back_emf_rate = 0.0, wheel_force_gain = 0.0, torque_gain = 0.0, m_lg = 0.0,
         gravity_torque = 0.0, a11 = 0.0, a22 = 0.0, a11_a22 = 0.0, Z = 0.0;
};

// One instruction set's kernels, on the rows of lane states (LaneState::rows()): step(c, s, u,
// disturbance, dt, next) and affine(c, s, disturbance, f, b).
struct TwsbLaneKernels {
  const char* isa;
  void (*step)(const TwsbLaneCoefficients&, const double*, const double*, double, double, double*);
  void (*affine)(const TwsbLaneCoefficients&, const double*, double, double*, double*);
};

// The kernels of each variant (those this build has) and the widest the CPU runs.
TwsbLaneKernels twsb_lane_kernels_sse2();
TwsbLaneKernels twsb_lane_kernels_avx2();
TwsbLaneKernels twsb_lane_kernels_avx512f();
const TwsbLaneKernels& best_twsb_lane_kernels();

class TwsbLanes final : public PlantLanes {
 public:
  TwsbLanes() = default;
  TwsbLanes(const TwsbLaneCoefficients& c, const TwsbLaneKernels& kernels)
      : c_(c), kernels_(&kernels) {}
  void step(const LaneState& s, const LaneValues& u, double disturbance, double dt,
            LaneState& next) const override {
    next.resize(4);
    kernels_->step(c_, s.rows(), u.data(), disturbance, dt, next.rows());
  }
  void affine(const LaneState& s, double disturbance, LaneAffineModel& out) const override {
    out.f.resize(4);
    out.b.resize(4);
    kernels_->affine(c_, s.rows(), disturbance, out.f.rows(), out.b.rows());
  }
  const char* isa() const { return kernels_->isa; }

 private:
  TwsbLaneCoefficients c_;
  const TwsbLaneKernels* kernels_ = nullptr;
};

}  // namespace tuner::twsb
