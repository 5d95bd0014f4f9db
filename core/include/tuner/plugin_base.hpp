#pragma once
// The common base of every factory a plugin hands to the engine.
#include <string>

#include "tuner/export.hpp"
#include "tuner/parameter.hpp"

namespace tuner {

// A plugin's entry point creates one factory; the engine asks it for objects. The registry keeps
// the plugin's library loaded until the process exits, so a factory may be destroyed before or
// after the objects it made, on any thread. The engine may
// make several factories from one plugin (one per `tuner plugins` listing, one per run): keep
// no state in a factory that one of them would need to see from another.
class TUNER_CORE_EXPORT PluginFactory {
 public:
  virtual ~PluginFactory();
  // Parameters in their fixed order: a gain vector or a value vector follows this order. Called
  // on the main thread, when a command starts; it must return the same list every time.
  virtual ParameterList parameters() const = 0;
};

}  // namespace tuner
