# cmake --install of the already-built tree into a fresh prefix, as a user would install it.
cmake_policy(VERSION 3.25)  # a script (-P) starts with the old policies: if(IN_LIST) is new
include(${CMAKE_CURRENT_LIST_DIR}/sdk_common.cmake)

file(REMOVE_RECURSE ${SDK_WORK})
file(MAKE_DIRECTORY ${SDK_WORK})
sdk_run(COMMAND ${CMAKE_COMMAND} --install ${SDK_BUILD_DIR} --prefix ${SDK_PREFIX})

foreach(file bin/tuner ${SDK_LIBDIR}/cmake/tuner/tunerConfig.cmake ${SDK_LIBDIR}/cmake/tuner/tunerConfigVersion.cmake
        ${SDK_LIBDIR}/cmake/tuner/tunerTargets.cmake ${SDK_LIBDIR}/cmake/tuner/TunerPlugin.cmake
        include/tuner/controller.hpp include/tuner/plugin.hpp include/tuner/version.hpp)
  if(NOT EXISTS ${SDK_PREFIX}/${file})
    message(FATAL_ERROR "the install has no ${file}")
  endif()
endforeach()

# The installed headers are exactly the public folders of the three libraries (core/include,
# swarm/include, control/include) and their generated headers: the engine's internal headers
# (core/internal) are not installed, and nothing a plugin may include is left out.
set(expected tuner/export.hpp tuner/tool_version.hpp tuner/swarm/export.hpp
  tuner/control_export.hpp)
foreach(library core swarm control)
  file(GLOB_RECURSE public RELATIVE ${SDK_SOURCE_DIR}/${library}/include
    ${SDK_SOURCE_DIR}/${library}/include/tuner/*.hpp)
  list(APPEND expected ${public})
endforeach()
file(GLOB_RECURSE internal RELATIVE ${SDK_SOURCE_DIR}/core/internal
  ${SDK_SOURCE_DIR}/core/internal/tuner/*.hpp)
file(GLOB_RECURSE installed RELATIVE ${SDK_PREFIX}/include ${SDK_PREFIX}/include/*)
if(NOT internal)
  message(FATAL_ERROR "no internal header found in ${SDK_SOURCE_DIR}/core/internal/tuner")
endif()
foreach(header IN LISTS internal)
  if(header IN_LIST installed)
    message(FATAL_ERROR "the internal header ${header} (core/internal) is installed")
  endif()
endforeach()
foreach(header IN LISTS installed)
  if(NOT header IN_LIST expected)
    message(FATAL_ERROR "include/${header} is installed, but is no library's public header")
  endif()
endforeach()
foreach(header IN LISTS expected)
  if(NOT header IN_LIST installed)
    message(FATAL_ERROR "the public header ${header} is not installed")
  endif()
endforeach()
