# An out-of-tree plant plugin: builds tuner-mass-spring-damper.so against an installed tuner.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<tuner prefix> && cmake --build build
#   <tuner prefix>/bin/tuner plugins --plugin-dir build
cmake_minimum_required(VERSION 3.25)
project(tuner_mass_spring_damper LANGUAGES CXX)
# Optimized by default: the plant runs at every step of every episode.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(tuner 0.1 CONFIG REQUIRED)

tuner_add_plugin(NAME mass-spring-damper SOURCES mass_spring_damper.cpp)
