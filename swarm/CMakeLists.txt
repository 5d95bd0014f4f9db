# tuner_swarm, libtuner-swarm.so: the machinery the swarm optimizers share (particle and nest
# loops, bounds, Levy steps, random numbers, schedules, option building; headers tuner/swarm/).
# Optimizer plugins that use it link tuner::swarm. Its own version (TUNER_SWARM_VERSION): a change
# here bumps neither libtuner-core nor the plugin API version.
file(GLOB TUNER_SWARM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
tuner_library(tuner_swarm tuner-swarm swarm ${TUNER_SWARM_VERSION} ${TUNER_SWARM_SOVERSION}
  TUNER_SWARM_EXPORT tuner/swarm/export.hpp ${TUNER_SWARM_SOURCES})
target_link_libraries(tuner_swarm PUBLIC tuner_core)
