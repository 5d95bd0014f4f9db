tuner_add_plugin(dc-motor dc_motor.cpp plugin.cpp)
target_include_directories(dc-motor PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/../shared)
