# Needs the plugin API 3 (plants of any shape); until it lands the plugin is not built.
if(TUNER_API_VERSION LESS 3)
  return()
endif()
tuner_add_plugin(cartpole cartpole.cpp plugin.cpp)
target_include_directories(cartpole PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/../shared)
