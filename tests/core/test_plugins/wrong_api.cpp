// A plugin built against another engine API version.
#include "tuner/plugin.hpp"

extern "C" BOOST_SYMBOL_EXPORT const tuner_plugin_descriptor* tuner_plugin() noexcept {
  static const tuner_plugin_descriptor d{999, 2, "wrong-api", "1.0.0", "stale", nullptr, nullptr};
  return &d;
}
