# tests/sdk/installed_headers built out of tree against the installed prefix: every installed
# header compiles alone there.
include(${CMAKE_CURRENT_LIST_DIR}/sdk_common.cmake)

set(build ${SDK_WORK}/installed_headers)
file(REMOVE_RECURSE ${build})
sdk_run(COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_LIST_DIR}/installed_headers -B ${build}
        -G ${SDK_GENERATOR} -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${SDK_CXX_COMPILER}
        -DCMAKE_PREFIX_PATH=${SDK_PREFIX})
sdk_run(COMMAND ${CMAKE_COMMAND} --build ${build} -j2)
