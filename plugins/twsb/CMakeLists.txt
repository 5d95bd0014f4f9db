tuner_add_plugin(twsb twsb.cpp plugin.cpp)
target_include_directories(twsb PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
