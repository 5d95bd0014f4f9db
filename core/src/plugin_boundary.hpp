#pragma once
// The plugin boundary: every call the engine makes into a plugin outside an episode goes through
// a factory (and, for an optimizer, an object) that rethrows whatever the plugin throws as the
// engine's own error, on one line naming the plugin:
//     optimizer 'mpso' (/usr/lib/tuner/plugins/tuner-mpso.so), create(): mpso: w_min must not ...
// UsageError stays UsageError (exit 2); RunError, any other std::exception and anything that is
// no std::exception become RunError (exit 3).
//
// Plugin libraries are never unloaded (registry.cpp), so the plugin's exception object, its
// what() and type_info are still mapped while this runs and wherever else one surfaces; this
// layer gives the message its source and the exit status its meaning. Per-episode calls
// (ControllerFactory::create and every Plant and Controller member) are not translated here: the
// plugin's plant and controller objects are handed out as they are, at no cost per step, and the
// episode runner turns an exception there into a failed episode.
#include <memory>

#include "tuner/plugin_base.hpp"
#include "tuner/registry.hpp"

namespace tuner::detail {

// The factory `raw` made by the plugin `info`, typed by the plugin's kind (a PlantFactory,
// ControllerFactory or OptimizerFactory) and guarded as above. Throws RunError naming the file if
// `raw` is a factory of another kind.
std::shared_ptr<const PluginFactory> guard_factory(std::shared_ptr<const PluginFactory> raw,
                                                   const PluginInfo& info);

}  // namespace tuner::detail
