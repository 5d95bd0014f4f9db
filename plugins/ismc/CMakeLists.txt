tuner_add_plugin(ismc ismc.cpp plugin.cpp)
target_include_directories(ismc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ismc PRIVATE tuner::control)
