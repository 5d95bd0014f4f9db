tuner_add_plugin(double-cartpole double_cartpole.cpp plugin.cpp)
target_include_directories(double-cartpole PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/../shared)
