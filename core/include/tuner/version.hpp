#pragma once
// The engine API version and the tool version.
//
// Bump kApiVersion whenever a change to an interface in this folder would break a plugin built
// against the previous headers (a virtual function added, removed or reordered, a struct that
// crosses the plugin boundary changed). The registry refuses a plugin whose api_version differs.
#include <cstdint>

namespace tuner {

inline constexpr std::uint32_t kApiVersion = 1;
inline constexpr const char* kToolVersion = "0.1.0";

}  // namespace tuner
