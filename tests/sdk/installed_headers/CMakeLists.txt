# Every header of an installed tuner compiled on its own, against the installed prefix only
# (tests/sdk: sdk.installed_headers): each is self-contained and includes nothing that is not
# installed (the engine's internal headers are not).
cmake_minimum_required(VERSION 3.25)
project(tuner_installed_headers LANGUAGES CXX)

find_package(tuner 0.1 CONFIG REQUIRED)

get_target_property(include_dirs tuner::core INTERFACE_INCLUDE_DIRECTORIES)
list(GET include_dirs 0 include_dir)
file(GLOB_RECURSE headers RELATIVE ${include_dir} ${include_dir}/tuner/*.hpp)
if(NOT headers)
  message(FATAL_ERROR "no header under ${include_dir}/tuner")
endif()
set(sources)
foreach(header IN LISTS headers)
  string(MAKE_C_IDENTIFIER ${header} name)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include \"${header}\"\n")
  list(APPEND sources ${source})
endforeach()
list(LENGTH headers count)
message(STATUS "installed headers: ${count}")
add_library(installed_headers OBJECT ${sources})
target_link_libraries(installed_headers PRIVATE tuner::core tuner::swarm tuner::control)
