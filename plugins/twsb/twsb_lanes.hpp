#pragma once
// twsb's lane interface (tuner/lanes.hpp): the equations of TwsbPlant::rates over kLaneWidth
// lanes with xsimd, compiled for xsimd's default architecture on every target and, on x86 with a
// compiler that takes the flags, also for AVX2 and AVX-512F (twsb_lanes_<isa>.cpp); the widest
// the CPU runs is picked once per process. Every x86 variant does the same IEEE operations in the
// same order (no FMA contraction: the lane sources build with -ffp-contract=off, and the lane
// sin and cos, lane_sincos.hpp, use no fused operation), so they give the same bits; they differ
// from the scalar plant only by that sin and cos against the C library's (within 2 ulp),
// docs/design.md.
#include <algorithm>
#include <string>
#include <vector>

#include "tuner/lanes.hpp"
#include "tuner/plant.hpp"

namespace tuner::twsb {

// The constant factors of the equations (TwsbPlant's, in its names).
struct TwsbLaneCoefficients {
  double back_emf_rate = 0.0, wheel_force_gain = 0.0, torque_gain = 0.0, m_lg = 0.0,
         gravity_torque = 0.0, a11 = 0.0, a22 = 0.0, a11_a22 = 0.0, Z = 0.0;
};

// One instruction set's kernels, on the rows of lane states (LaneState::rows()) and on
// LaneValues' doubles: step(c, s, u, disturbance, dt, next) and affine(c, s, disturbance, f, b).
struct TwsbLaneKernels {
  const char* isa;
  void (*step)(const TwsbLaneCoefficients&, const double*, const double*, const double*, double,
               double*);
  void (*affine)(const TwsbLaneCoefficients&, const double*, const double*, double*, double*);
};

// The kernels for xsimd's default architecture (SSE2 on baseline x86-64), which every build has.
TwsbLaneKernels twsb_lane_kernels_generic();
// The variants this build has and this CPU runs, narrowest first (the generic one), and the
// widest of them, which TwsbPlant uses.
std::vector<TwsbLaneKernels> runnable_twsb_lane_kernels();
const TwsbLaneKernels& best_twsb_lane_kernels();

// The applied voltage for a commanded one: clamped to [-Vmax, Vmax], not limited for Vmax = 0
// (TwsbPlant::limit_input and its lanes, so that both give the same bits).
inline double limit_voltage(double commanded, double Vmax) {
  return Vmax <= 0.0 ? commanded : std::clamp(commanded, -Vmax, Vmax);
}

class TwsbLanes final : public PlantLanes {
 public:
  TwsbLanes() = default;
  TwsbLanes(const TwsbLaneCoefficients& c, double Vmax, const TwsbLaneKernels& kernels)
      : c_(c), Vmax_(Vmax), kernels_(&kernels) {}
  void step(const LaneState& s, const LaneValues& u, const LaneValues& disturbance, double dt,
            LaneState& next) const override {
    next.resize(4);
    kernels_->step(c_, s.rows(), u.data(), disturbance.data(), dt, next.rows());
  }
  void affine(const LaneState& s, const LaneValues& disturbance,
              LaneAffineModel& out) const override {
    out.f.resize(4);
    out.b.resize(4);
    kernels_->affine(c_, s.rows(), disturbance.data(), out.f.rows(), out.b.rows());
  }
  void limit_input(const LaneValues& commanded, LaneValues& u) const override;
  const char* isa() const { return kernels_->isa; }

 private:
  TwsbLaneCoefficients c_;
  double Vmax_ = 0.0;
  const TwsbLaneKernels* kernels_ = nullptr;
};

}  // namespace tuner::twsb
