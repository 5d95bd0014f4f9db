# cmake --install of the already-built tree into a fresh prefix, as a user would install it.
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
