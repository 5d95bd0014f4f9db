// COPY of the core's PluginFactory destructor (tests/support/api3_contract/README.md).
#include "tuner/plugin_base.hpp"

namespace tuner {

PluginFactory::~PluginFactory() = default;

}  // namespace tuner
