#include "tuner/sliding_mode_lanes.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>

#include "tuner/error.hpp"

namespace tuner {

IntegralSlidingModeLanes::IntegralSlidingModeLanes(const IntegralSlidingModeOptions& options)
    : options_(options) {
  std::string why;
  if (!options_.is_valid(&why)) throw UsageError("integral sliding mode: " + why);
  for (std::size_t l = 0; l < kLaneWidth; ++l) set_lane(l, options_);
}

void IntegralSlidingModeLanes::set_lane(std::size_t lane, const IntegralSlidingModeOptions& o) {
  for (std::size_t q = 0; q < kLoopCount; ++q) {
    const SlidingLoopGains& g = o.loops[q];
    Loop& loop = loops_[q];
    loop.lambda[lane] = g.lambda;
    loop.k[lane] = g.k;
    loop.l1[lane] = g.l1;
    loop.l2[lane] = g.l2;
    // The products IntegralSlidingMode makes once, with the constructor's dt.
    loop.z_rate_gain[lane] = g.l2 - g.lambda;
    loop.z_euler_gain[lane] = options_.dt * g.l1;
    loop.enabled[lane] = o.enabled[q] ? 1.0 : 0.0;
    loop.z[lane] = 0.0;
    loop.previous_error[lane] = 0.0;
  }
  phi_[lane] = o.phi;
  started_[lane] = 0.0;
}

// GCC notes that a 64-byte vector is returned without AVX-512 in the ABI; these helpers are
// internal and inlined, so no call passes one.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace {

// kLaneWidth doubles as one GCC vector: the compiler splits its operations into the widest
// registers the build targets (SSE2 without -march), each IEEE operation the scalar one.
using Lanes = double __attribute__((vector_size(kLaneWidth * sizeof(double))));

inline Lanes load(const LaneValues& v) {
  Lanes r;
  std::memcpy(&r, v.data(), sizeof r);
  return r;
}
inline void store(const Lanes& r, LaneValues& v) { std::memcpy(v.data(), &r, sizeof r); }
inline Lanes broadcast(double x) { return Lanes{} + x; }

// Not 0 in an enabled lane whose |b| is below min_gain, not finite or not a number: the scalar
// test as a sum of two selects, each one ?: on one comparison (AVX-512F keeps those in vector
// registers; it does a select on a combined mask lane by lane).
inline Lanes input_gain_too_small(const Lanes& b, const Lanes& enabled, double min_gain) {
  using Bits = long long __attribute__((vector_size(sizeof(Lanes))));
  const Lanes zero = broadcast(0.0), one = broadcast(1.0);
  const Lanes abs_b = (Lanes)((Bits)b & ~(Bits{} + (1LL << 63)));
  const Lanes low = abs_b >= broadcast(min_gain) ? zero : one;
  const Lanes not_finite = abs_b <= broadcast(DBL_MAX) ? zero : one;
  return (low + not_finite) * enabled;
}

inline bool any_lane(const Lanes& flags) {
  double sum = 0.0;
  for (std::size_t l = 0; l < kLaneWidth; ++l) sum += flags[l];
  return sum != 0.0;
}

}  // namespace

// Compiled for AVX-512F, AVX2 and the baseline, the widest the CPU runs picked at load time; the
// file builds with -ffp-contract=off, so that the three give the same bits (core/CMakeLists.txt).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
const IntegralSlidingModeLanes::Terms&
IntegralSlidingModeLanes::update(const LaneState& s, const LaneReference& ref,
                                 const LaneAffineModel& model, const LaneMask& active) {
  const PositionTiltIndices& at = options_.indices;
  const Lanes zero = broadcast(0.0);
  const Lanes started = load(started_);
  Lanes va = zero;
  for (std::size_t q = 0; q < kLoopCount; ++q) {
    Loop& loop = loops_[q];
    const bool x_loop = q == kLoopX;
    const std::size_t rate_index = x_loop ? at.velocity : at.tilt_rate;
    const Lanes b = load(model.b[rate_index]);
    // |b| checked as the scalar law does (the engine then runs the lanes' candidates again, this
    // one alone and on the scalar path, which says why): lane by lane only where the vector test
    // flags a lane.
    if (any_lane(input_gain_too_small(b, load(loop.enabled), options_.min_input_gain)))
      for (std::size_t l = 0; l < kLaneWidth; ++l)
        if (active[l] && loop.enabled[l] != 0.0 &&
            (!(std::abs(b[l]) >= options_.min_input_gain) || !std::isfinite(b[l])))
          throw RunError("integral sliding mode: the model's input gain is too close to 0");
    // loop_error(): the x loop tracks the reference, the theta loop holds 0.
    const Lanes e = (x_loop ? load(ref.value) : zero) - load(s[x_loop ? at.position : at.tilt]);
    const Lanes e_dot = (x_loop ? load(ref.rate) : zero) - load(s[rate_index]);
    const Lanes lambda = load(loop.lambda);
    const Lanes previous = load(loop.previous_error);
    // A lane's first update starts z so that s = 0; later ones integrate (each lane's own).
    const Lanes z = started != zero ? load(loop.z) + (load(loop.z_rate_gain) * (e - previous) +
                                                      load(loop.z_euler_gain) * previous)
                                    : -(lambda * e + e_dot);
    store(z, loop.z);
    store(e, loop.previous_error);
    // sliding_loop_terms(), operation for operation.
    const Lanes sliding = lambda * e + e_dot + z;
    const Lanes equivalent = ((x_loop ? load(ref.acceleration) : zero) - load(model.f[rate_index]) +
                              load(loop.l1) * e + load(loop.l2) * e_dot) /
                             b;
    const Lanes ratio = sliding / load(phi_);
    const Lanes one = broadcast(1.0), minus_one = broadcast(-1.0);
    const Lanes saturated = ratio < minus_one ? minus_one : (one < ratio ? one : ratio);  // clamp
    const Lanes switching = load(loop.k) / b * saturated;
    va = load(loop.enabled) != broadcast(0.0) ? va + (equivalent + switching) : va;
    LoopTerms& terms = terms_[q];
    store(equivalent, terms.equivalent);
    store(switching, terms.switching);
    store(sliding, terms.s);
    store(b, terms.input_gain);
  }
  store(va, ismc_voltage_);
  store(broadcast(1.0), started_);
  return terms_;
}

}  // namespace tuner
