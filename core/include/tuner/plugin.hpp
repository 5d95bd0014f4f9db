#pragma once
// The plugin contract: one C entry point per shared object, returning a static descriptor.
//
// A plugin source ends with
//
//     TUNER_PLUGIN(tuner::PluginKind::controller, "pid", "1.0.0", "PID on tilt and position",
//                  PidFactory)
//
// which defines the exported function `tuner_plugin` and nothing else. No static object registers
// itself; the engine reads the descriptor, checks api_version before anything else, and calls
// create() only for plugins it needs. No exception crosses the C boundary: create() reports
// failure as a null result and a message.
//
// FACTORY is default-constructed by the descriptor's create(), on the main thread, each time the
// engine needs a factory (when a run starts, when `tuner plugins` lists the plugin). If its
// constructor throws (whatever the type: it is given no input, so even a UsageError is a fault of
// the plugin), or a hand-written create() returns null, the registry reports
//     <file>: <kind> plugin '<name>' failed to create its factory: <message, or "no reason given">
// and the command that asked for the plugin exits with status 3; `tuner plugins` prints it
// under the plugin and lists the others. A library, once loaded, is never unloaded.
//
// Build a plugin with tuner_add_plugin (cmake/TunerPlugin.cmake, installed with the tuner CMake
// package): it hides every symbol but the entry point, names the file tuner-<name>.so and
// checks the API version; docs/writing-a-plugin.md walks through it.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>

#include <boost/config.hpp>

#include "tuner/version.hpp"

namespace tuner {

enum class PluginKind : std::uint32_t { plant = 1, controller = 2, optimizer = 3 };

}  // namespace tuner

extern "C" {

struct tuner_plugin_descriptor {
  std::uint32_t api_version;  // first member: readable whatever else changes
  std::uint32_t kind;         // a tuner::PluginKind
  const char* name;
  const char* version;
  const char* description;
  // A new factory (a tuner::PluginFactory*), or null with a message in `error`.
  void* (*create)(char* error, std::size_t error_size);
  void (*destroy)(void* factory);
};

}  // extern "C"

#define TUNER_PLUGIN_ENTRY_NAME "tuner_plugin"

#define TUNER_PLUGIN(KIND, NAME, VERSION, DESCRIPTION, FACTORY)                               \
  namespace {                                                                                 \
  void* tuner_plugin_create(char* error, std::size_t error_size) noexcept {                   \
    try {                                                                                     \
      return static_cast<void*>(static_cast<::tuner::PluginFactory*>(new FACTORY()));         \
    } catch (const std::exception& e) {                                                       \
      std::strncpy(error, e.what(), error_size - 1);                                          \
      error[error_size - 1] = '\0';                                                           \
    } catch (...) {                                                                           \
      std::strncpy(error, "an exception that is not a std::exception", error_size - 1);       \
      error[error_size - 1] = '\0';                                                           \
    }                                                                                         \
    return nullptr;                                                                           \
  }                                                                                           \
  void tuner_plugin_destroy(void* factory) noexcept {                                         \
    delete static_cast<::tuner::PluginFactory*>(factory);                                     \
  }                                                                                           \
  const tuner_plugin_descriptor tuner_plugin_descriptor_instance{                             \
      ::tuner::kApiVersion, static_cast<std::uint32_t>(KIND), NAME, VERSION, DESCRIPTION,     \
      &tuner_plugin_create, &tuner_plugin_destroy};                                           \
  }                                                                                           \
  extern "C" BOOST_SYMBOL_EXPORT const tuner_plugin_descriptor* tuner_plugin() noexcept {     \
    return &tuner_plugin_descriptor_instance;                                                 \
  }
