tuner_add_plugin(maglev maglev.cpp plugin.cpp)
target_include_directories(maglev PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/../shared)
