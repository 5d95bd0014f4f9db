#pragma once
// Fault injection for the rogue test plugins (rogue_plant.cpp, rogue_controller.cpp,
// rogue_optimizer.cpp): the environment variable
//     TUNER_TEST_FAULT=<kind>.<entry point>.<how>
// makes the rogue plugin of that kind (plant, controller, optimizer) misbehave in that entry point
// ("factory" for its factory's constructor, then "parameters", "create", "ask", "tell", ...).
// For a throw, <how> is the type thrown: usage (tuner::UsageError), run (tuner::RunError), own (a
// std::exception subclass defined in the plugin) or foreign (no std::exception at all). Without
// the variable, or for another kind, the plugin works. Read once per factory, on the main thread.
//
// The types are defined in this header inside an unnamed namespace and the plugins are built with
// hidden visibility, so each plugin has its own copies of their type_info and vtables: exactly
// the exceptions whose what() and type_info the engine can only reach while the library is mapped.
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "tuner/error.hpp"

namespace rogue {
namespace {

class OwnError final : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

struct Foreign {
  int code = 42;
};

struct Fault {
  std::string entry;  // empty: no fault for this kind
  std::string how;
};

Fault fault_for(const std::string& kind) {
  const char* text = std::getenv("TUNER_TEST_FAULT");
  if (text == nullptr) return {};
  const std::string value = text;
  if (!value.starts_with(kind + ".")) return {};
  const std::string rest = value.substr(kind.size() + 1);
  const std::size_t dot = rest.find('.');
  if (dot == std::string::npos) return {rest, ""};
  return {rest.substr(0, dot), rest.substr(dot + 1)};
}

// Whether the fault is a lane kernel's (TUNER_TEST_FAULT=plant.lanes.* or controller.lanes.*):
// then both rogue plugins offer lanes, since the engine uses lanes only when both do.
[[maybe_unused]] bool lanes_wanted() {
  const char* text = std::getenv("TUNER_TEST_FAULT");
  return text != nullptr && std::string(text).find(".lanes.") != std::string::npos;
}

// Throws what `fault` says if it is meant for `entry`.
void maybe_throw(const Fault& fault, const std::string& entry) {
  if (fault.entry != entry) return;
  const std::string message = "rogue " + entry + " fails on purpose (" + fault.how + ")";
  if (fault.how == "usage") throw tuner::UsageError(message);
  if (fault.how == "run") throw tuner::RunError(message);
  if (fault.how == "own") throw OwnError(message);
  if (fault.how == "foreign") throw Foreign{};
}

}  // namespace
}  // namespace rogue
