# Three shared libraries from this folder, each with its own version (docs/design.md, Libraries):
# - tuner_core, libtuner-core.so: the plugin contract (interfaces, registry, episode runner,
#   metrics, evaluator, tuning loop). Its SOVERSION is the plugin API version: it changes only
#   when the contract does. Every plugin links it, so every interface type has exactly one
#   typeinfo in the process.
# - tuner_swarm, libtuner-swarm.so: the machinery the swarm optimizers share (core/src/swarm_*,
#   tuner/swarm/). Optimizer plugins that use it link it.
# - tuner_control, libtuner-control.so: the control helpers (the sliding-mode law, the linear
#   model of a plant). Controller plugins that use them link it.
# The support libraries carry their own versions, so a change in them bumps neither the contract
# nor the API version every plugin is checked against. All three hide every symbol that their
# export macro (tuner/export.hpp, tuner/swarm/export.hpp, tuner/control_export.hpp, generated)
# does not mark.
include(GenerateExportHeader)

file(GLOB TUNER_SWARM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/swarm_*.cpp)
set(TUNER_CONTROL_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sliding_mode.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/linear_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sliding_mode_lanes.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/state_feedback_lanes.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/stability_margins.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sliding_mode_linearization.cpp)
file(GLOB TUNER_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM TUNER_CORE_SOURCES ${TUNER_SWARM_SOURCES} ${TUNER_CONTROL_SOURCES})

# tuner_core_library(target output-name export-name version soversion export-macro export-file
#                    sources...): one of the three, with the settings they share.
function(tuner_core_library target output export version soversion macro header)
  add_library(${target} SHARED ${ARGN})
  add_library(tuner::${export} ALIAS ${target})
  generate_export_header(${target} EXPORT_MACRO_NAME ${macro}
    EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/${header})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${output} EXPORT_NAME ${export}
    VERSION ${version} SOVERSION ${soversion}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  tuner_warnings(${target})
  # The library's own calls to its exported functions (the episode loop's metrics, the
  # sliding-mode law's pieces) bind inside it, so GCC may inline them; nothing here is meant to
  # be interposed. Clang does this by default.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -fno-semantic-interposition)
  endif()
  install(TARGETS ${target} EXPORT tunerTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  get_filename_component(header_dir ${header} DIRECTORY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/${header}
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${header_dir})
endfunction()

tuner_core_library(tuner_core tuner-core core ${PROJECT_VERSION} ${TUNER_API_VERSION}
  TUNER_CORE_EXPORT tuner/export.hpp ${TUNER_CORE_SOURCES})
# The tool version, from the project version: the one place it is written.
configure_file(include/tuner/tool_version.hpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/include/tuner/tool_version.hpp @ONLY)
target_compile_definitions(tuner_core PRIVATE BOOST_DLL_USE_STD_FS)
target_link_libraries(tuner_core
  PUBLIC Boost::headers
  PRIVATE Eigen3::Eigen TBB::tbb Boost::filesystem nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS}
  # The plants from files (--plant model.fmu, model.json) that the registry hands out: fmu/.
  tuner_file_plants)

tuner_core_library(tuner_swarm tuner-swarm swarm ${TUNER_SWARM_VERSION} ${TUNER_SWARM_SOVERSION}
  TUNER_SWARM_EXPORT tuner/swarm/export.hpp ${TUNER_SWARM_SOURCES})
target_link_libraries(tuner_swarm PUBLIC tuner_core)

tuner_core_library(tuner_control tuner-control control ${TUNER_CONTROL_VERSION}
  ${TUNER_CONTROL_SOVERSION} TUNER_CONTROL_EXPORT tuner/control_export.hpp
  ${TUNER_CONTROL_SOURCES})
# The lane law is compiled for several instruction sets (target_clones): without contraction into
# FMA, so that each gives the same bits as the others and as the scalar law.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/sliding_mode_lanes.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off")
# The lane runner's metrics, likewise (target_clones, and a lane's sums the scalar accumulator's).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/lane_metrics.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off")
# Eigen is in linear_model.hpp's signatures: its users compile against it too.
target_link_libraries(tuner_control PUBLIC tuner_core Eigen3::Eigen)

install(DIRECTORY include/tuner DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN "*.in" EXCLUDE)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/tuner/tool_version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tuner)
