#pragma once
// The engine API version and the tool version.
//
// Bump kApiVersion whenever a change to an interface in this folder would break a plugin built
// against the previous headers (a virtual function added, removed or reordered, a struct that
// crosses the plugin boundary changed, the descriptor of plugin.hpp changed, a meaning of a
// value changed). Adding a free function or a comment does not bump it. TUNER_API_VERSION in the
// top-level CMakeLists.txt must say the same (tuner_add_plugin checks it at build time); it is
// also the SOVERSION of libtuner-core.so.
//
// The registry refuses a plugin whose api_version differs, before calling anything in it:
//     <file>: built against engine API version 4, this engine has API version 5; rebuild the plugin
// as a warning when the plugin was only found in a folder (the others stay usable), as the
// error (exit 3) when it is the one asked for.
//
// kToolVersion is the version of the engine's sources and of its CMake package
// (find_package(tuner 0.1) accepts any 0.1.x), generated from the CMake project version;
// kApiVersion is the one binaries are checked by.
#include <cstdint>

#include "tuner/tool_version.hpp"

namespace tuner {

inline constexpr std::uint32_t kApiVersion = 7;
inline constexpr const char* kToolVersion = TUNER_TOOL_VERSION;

}  // namespace tuner
