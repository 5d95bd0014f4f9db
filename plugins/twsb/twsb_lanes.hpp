#pragma once
// twsb's lane interface (tuner/lanes.hpp): the scalar plant's equations (twsb_equations.hpp)
// over kLaneWidth lanes with xsimd, compiled for xsimd's default architecture on every target
// and, on x86 with a compiler that takes the flags, also for AVX2 and AVX-512F
// (twsb_lanes_<isa>.cpp); the widest the CPU runs is picked once per process. Every variant does
// the scalar plant's IEEE operations in its order (no FMA contraction: the sources build with
// -ffp-contract=off, and the sin and cos, lane_sincos.hpp, use no fused operation), so every lane
// gives the scalar plant's bits.
#include <algorithm>
#include <string>
#include <vector>

#include "tuner/lanes.hpp"
#include "tuner/plant.hpp"
#include "twsb_coefficients.hpp"

namespace tuner::twsb {

// One instruction set's kernels, on the rows of lane states (LaneState::rows()) and on
// LaneValues' doubles: step(c, s, u, disturbance, dt, next) and affine(c, s, disturbance, f, b).
struct TwsbLaneKernels {
  const char* isa;
  void (*step)(const TwsbCoefficients&, const double*, const double*, const double*, double,
               double*);
  void (*affine)(const TwsbCoefficients&, const double*, const double*, double*, double*);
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
  TwsbLanes(const TwsbCoefficients& c, double Vmax, const TwsbLaneKernels& kernels)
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
  TwsbCoefficients c_;
  double Vmax_ = 0.0;
  const TwsbLaneKernels* kernels_ = nullptr;
};

}  // namespace tuner::twsb
