# An out-of-tree controller plugin: builds tuner-pid.so against an installed tuner.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<tuner prefix> && cmake --build build
#   <tuner prefix>/bin/tuner --plugin-dir build --controller pid
cmake_minimum_required(VERSION 3.25)
project(tuner_pid_controller LANGUAGES CXX)
# Optimized by default: the controller runs at every step of every episode.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(tuner 0.1 CONFIG REQUIRED)

tuner_add_plugin(NAME pid SOURCES pid.cpp)
