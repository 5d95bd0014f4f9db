# tuner_control, libtuner-control.so: the control helpers (the sliding-mode law and its lanes and
# linearization, the linear model of a plant and LQR, state-feedback lanes, stability margins).
# Controller plugins that use them link tuner::control. Its own version (TUNER_CONTROL_VERSION):
# a change here bumps neither libtuner-core nor the plugin API version.
file(GLOB TUNER_CONTROL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
tuner_library(tuner_control tuner-control control ${TUNER_CONTROL_VERSION}
  ${TUNER_CONTROL_SOVERSION} TUNER_CONTROL_EXPORT tuner/control_export.hpp
  ${TUNER_CONTROL_SOURCES})
# The lane law is compiled for several instruction sets (target_clones): without contraction into
# FMA, so that each gives the same bits as the others and as the scalar law.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/sliding_mode_lanes.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off")
# Eigen is in linear_model.hpp's signatures: its users compile against it too.
target_link_libraries(tuner_control PUBLIC tuner_core Eigen3::Eigen)
