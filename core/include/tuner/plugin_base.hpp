#pragma once
// The common base of every factory a plugin hands to the engine.
#include <string>

#include "tuner/parameter.hpp"

namespace tuner {

// A plugin's entry point creates one factory; the engine asks it for objects. The registry keeps
// the plugin's library loaded for as long as the factory or anything it made is alive.
class PluginFactory {
 public:
  virtual ~PluginFactory();
  // Parameters in their fixed order: a gain vector or a value vector follows this order.
  virtual ParameterList parameters() const = 0;
};

}  // namespace tuner
