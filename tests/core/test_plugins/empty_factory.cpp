// A plugin whose entry point hands out no factory and gives no reason (a hand-written
// descriptor: the TUNER_PLUGIN macro always makes one or reports the exception).
#include "tuner/plugin.hpp"

namespace {
void* create(char*, std::size_t) noexcept { return nullptr; }
void destroy(void*) noexcept {}
}  // namespace

extern "C" BOOST_SYMBOL_EXPORT const tuner_plugin_descriptor* tuner_plugin() noexcept {
  static const tuner_plugin_descriptor d{tuner::kApiVersion,
                                         static_cast<std::uint32_t>(tuner::PluginKind::controller),
                                         "empty-factory",
                                         "1.0.0",
                                         "no factory",
                                         &create,
                                         &destroy};
  return &d;
}
