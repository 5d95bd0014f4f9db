// A plugin that names a kind the engine does not know.
#include "tuner/plugin.hpp"

namespace {
void* create(char*, std::size_t) noexcept { return nullptr; }
void destroy(void*) noexcept {}
}  // namespace

extern "C" BOOST_SYMBOL_EXPORT const tuner_plugin_descriptor* tuner_plugin() noexcept {
  static const tuner_plugin_descriptor d{tuner::kApiVersion, 42, "unknown-kind", "1.0.0",
                                         "a kind from the future", &create, &destroy};
  return &d;
}
