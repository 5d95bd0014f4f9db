# lqr's weights and their checks are compiled in once more (lqr.cpp), not copied.
tuner_add_plugin(lqi lqi.cpp plugin.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../lqr/lqr.cpp)
target_include_directories(lqi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../lqr)
target_link_libraries(lqi PRIVATE Eigen3::Eigen)
target_link_libraries(lqi PRIVATE tuner::control)
