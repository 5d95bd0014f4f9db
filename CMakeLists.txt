cmake_minimum_required(VERSION 3.25)
project(tuner VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TUNER_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TUNER_BUILD_BENCHMARKS "Build the Google Benchmark suite" ON)
# TUNER_WITH_PYTHON (AUTO, ON, OFF): the Python module, cmake/TunerPython.cmake.
# TUNER_WITH_MPI (AUTO, ON, OFF): libtuner-mpi and `--evaluator mpi` (docs/distributed.md);
# AUTO builds them when find_package(MPI) finds an MPI C library.
set(TUNER_WITH_MPI AUTO CACHE STRING "Build the MPI evaluator: AUTO, ON or OFF")

include(GNUInstallDirs)

# The engine API version: a plugin built against another one is refused at load time.
set(TUNER_API_VERSION 7)
# The support libraries' own versions (swarm/, control/): a change in the swarm machinery or
# the control helpers bumps these, not the API version. The SOVERSION is the major version.
set(TUNER_SWARM_VERSION 1.0.0)
set(TUNER_SWARM_SOVERSION 1)
set(TUNER_CONTROL_VERSION 5.1.0)
set(TUNER_CONTROL_SOVERSION 5)

# Build-tree layout mirrors the install tree, so the binary finds its plugins the same way in both:
# <prefix>/bin/tuner and <prefix>/lib/tuner/plugins/*.so.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(TUNER_PLUGIN_SUBDIR ${CMAKE_INSTALL_LIBDIR}/tuner/plugins)
set(TUNER_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/${TUNER_PLUGIN_SUBDIR})
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
if(NOT TUNER_WITH_MPI STREQUAL "OFF")
  enable_language(C)  # FindMPI's C component probes with the C compiler
endif()
if(TUNER_WITH_MPI STREQUAL "ON")
  find_package(MPI REQUIRED COMPONENTS C)
elseif(TUNER_WITH_MPI STREQUAL "AUTO")
  find_package(MPI QUIET COMPONENTS C)
endif()
set(TUNER_MPI_BUILT OFF)
if(NOT TUNER_WITH_MPI STREQUAL "OFF" AND MPI_C_FOUND)
  set(TUNER_MPI_BUILT ON)
endif()
message(STATUS "tuner: MPI evaluator ${TUNER_MPI_BUILT} (TUNER_WITH_MPI=${TUNER_WITH_MPI})")
# SIMD across candidates in the lane kernels of the bundled plants (header-only).
find_package(xsimd 8 REQUIRED)

include(cmake/TunerSubfolders.cmake)
include(cmake/TunerWarnings.cmake)
include(cmake/TunerLibrary.cmake)
include(cmake/TunerPlugin.cmake)
include(cmake/TunerPython.cmake)

add_subdirectory(fmu)
add_subdirectory(core)
add_subdirectory(swarm)
add_subdirectory(control)
if(TUNER_MPI_BUILT)
  add_subdirectory(mpi)
endif()
add_subdirectory(plugins)
add_subdirectory(optimizers)
add_subdirectory(engine)
add_subdirectory(tools)
if(TUNER_PYTHON_MODULE)
  add_subdirectory(python)
endif()
include(cmake/TunerPackage.cmake)

if(TUNER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TUNER_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
