#pragma once
// All kLaneWidth lanes as one GCC vector, split by the compiler into the widest registers of the
// variant it compiles (the lane runner's files are built with target_clones for AVX-512F, AVX2
// and the baseline): each operation is the scalar one on every lane. A plain loop over the lanes
// does not vectorize where it branches per lane.
#include <array>
#include <cstddef>
#include <cstring>

#include "tuner/lanes.hpp"

// GCC notes that a 64-byte vector is returned without AVX-512 in the ABI; these helpers are
// internal and inlined, so no call passes one.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace tuner::detail::lane_vectors {

using Lanes = double __attribute__((vector_size(kLaneWidth * sizeof(double))));
// A comparison's result: every bit of a lane set where it holds, else clear.
using LaneBits = long long __attribute__((vector_size(kLaneWidth * sizeof(double))));
// Per-lane bits in memory, as LaneValues holds values.
using LaneBitValues = std::array<long long, kLaneWidth>;

inline Lanes ld(const LaneValues& v) {
  Lanes r;
  std::memcpy(&r, v.data(), sizeof r);
  return r;
}
inline void st(LaneValues& v, const Lanes& r) { std::memcpy(v.data(), &r, sizeof r); }
inline LaneBits ld(const LaneBitValues& v) {
  LaneBits r;
  std::memcpy(&r, v.data(), sizeof r);
  return r;
}

// std::max(a, b) as it is written: b only if a < b (so a NaN b leaves a); std::abs as the sign
// bit cleared.
inline Lanes max_of(Lanes a, Lanes b) { return a < b ? b : a; }
inline Lanes abs_of(Lanes a) { return (Lanes)((LaneBits)a & ~(LaneBits{} + (1LL << 63))); }

// 1 on the lanes whose bits are set, else 0. (A comparison is kept as a select, `a < b ? x : y`:
// AVX-512F alone compares into mask registers, and GCC turns a comparison's -1/0 vector back into
// scalar code.)
inline Lanes ones_where(LaneBits b) { return (Lanes)((LaneBits)(Lanes{} + 1.0) & b); }

// Whether any lane of `v` has a bit set (lanes of 1 and +0, or of bits): an OR, which GCC reduces
// as a tree where a sum of doubles is added in order, lane after lane.
inline bool any(Lanes v) {
  const LaneBits bits = (LaneBits)v;
  long long r = 0;
  for (std::size_t l = 0; l < kLaneWidth; ++l) r |= bits[l];
  return r != 0;
}

}  // namespace tuner::detail::lane_vectors
