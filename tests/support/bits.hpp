#pragma once
// A double's bit pattern, for tests that compare results bit for bit: equal bits are the same
// double (two NaNs with one payload compare equal here, 0.0 and -0.0 do not), where == on the
// values would let -0.0 pass for 0.0 and fail every NaN.
#include <bit>
#include <cstdint>

namespace tuner::test_support {

inline std::uint64_t bits_of(double v) { return std::bit_cast<std::uint64_t>(v); }

}  // namespace tuner::test_support
