# An out-of-tree optimizer plugin: builds tuner-random-search.so against an installed tuner.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<tuner prefix> && cmake --build build
#   <tuner prefix>/bin/tuner --plugin-dir build --optimizer random-search
cmake_minimum_required(VERSION 3.25)
project(tuner_random_search LANGUAGES CXX)
# Optimized by default, like the engine (pass -DCMAKE_BUILD_TYPE=Debug to debug it).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(tuner 0.1 CONFIG REQUIRED)

tuner_add_plugin(NAME random-search SOURCES random_search.cpp)
target_link_libraries(random-search PRIVATE tuner::swarm)
