# A 6-state plant built out of tree against an installed tuner (tests/sdk: sdk.six_state_plant).
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<tuner prefix> && cmake --build build
#   <tuner prefix>/bin/tuner --plugin-dir build --plant three-mass-chain --controller lqr
cmake_minimum_required(VERSION 3.25)
project(tuner_three_mass_chain LANGUAGES CXX)
# Optimized by default: the plant runs at every step of every episode.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(tuner 0.1 CONFIG REQUIRED)

tuner_add_plugin(NAME three-mass-chain SOURCES three_mass_chain.cpp)
