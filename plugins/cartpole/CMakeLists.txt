tuner_add_plugin(cartpole cartpole.cpp plugin.cpp)
target_include_directories(cartpole PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/../shared)
