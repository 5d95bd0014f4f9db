# tuner_core, libtuner-core.so: the plugin contract (the interfaces a plugin implements) and the
# engine that runs plugins (registry, episode runner, metrics, evaluator, tuning loop;
# docs/design.md, Libraries). Its SOVERSION is the plugin API version: it changes only when the
# contract does. Every plugin links it, so every interface type
# has exactly one typeinfo in the process. The support libraries beside it, ../swarm and
# ../control, link it and carry versions of their own.
#
# Two header folders, both included as "tuner/...":
# - include/tuner: what a plugin author compiles against (plant, controller, optimizer,
#   parameter, lanes, plugin, state, error, format, option_table, ...). Installed.
# - internal/tuner: the engine's own interfaces (registry, episode, evaluator, objective, tuning,
#   problem description, ...) for the command, the MPI library, the Python module, the tests and
#   the benchmarks in this tree. Not installed: tuner::core_internal hands them out in the build.
file(GLOB TUNER_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)

tuner_library(tuner_core tuner-core core ${PROJECT_VERSION} ${TUNER_API_VERSION}
  TUNER_CORE_EXPORT tuner/export.hpp ${TUNER_CORE_SOURCES})
target_include_directories(tuner_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
# The tool version, from the project version: the one place it is written.
configure_file(include/tuner/tool_version.hpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/include/tuner/tool_version.hpp @ONLY)
target_compile_definitions(tuner_core PRIVATE BOOST_DLL_USE_STD_FS)
target_link_libraries(tuner_core
  PUBLIC Boost::headers
  PRIVATE Eigen3::Eigen TBB::tbb Boost::filesystem nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS}
  # The plants from files (--plant model.fmu, model.json) that the registry hands out: fmu/.
  tuner_file_plants)
# The lane runner's metrics are compiled for several instruction sets (target_clones): without
# contraction into FMA, so that each gives the same bits as the others and each lane the scalar
# accumulator's.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/lane_metrics.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/lane_evaluation.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off")

install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/tuner/tool_version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tuner)

# The engine's internal headers for the code in this tree that drives a run (never a plugin:
# tests/sdk builds the examples and compiles every installed header without them).
add_library(tuner_core_internal INTERFACE)
add_library(tuner::core_internal ALIAS tuner_core_internal)
target_include_directories(tuner_core_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
target_link_libraries(tuner_core_internal INTERFACE tuner_core)
