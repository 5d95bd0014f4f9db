tuner_add_plugin(mismc adaline.cpp mismc.cpp plugin.cpp)
target_include_directories(mismc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mismc PRIVATE tuner::control)
