# The controller (mismc.hpp) and its Adalines, scalar and over lanes: a static library that the
# plugin and the tests built on mismc's classes link. The lane Adalines are compiled for several
# instruction sets (target_clones), without contraction into FMA, so that each gives the same
# bits as the others and as the scalar controller.
add_library(mismc_law STATIC adaline.cpp adaline_lanes.cpp mismc.cpp)
set_source_files_properties(adaline_lanes.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
target_link_libraries(mismc_law PUBLIC tuner::control)
target_include_directories(mismc_law PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(mismc_law PROPERTIES CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
tuner_warnings(mismc_law)

tuner_add_plugin(mismc plugin.cpp)
target_link_libraries(mismc PRIVATE mismc_law)
