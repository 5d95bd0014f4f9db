# The tuner command: its command-line front end as a static library (CLI11 binding, printing,
# the sub-commands that translate argv into the engine's requests; linked by the tests too) and
# main().
file(GLOB TUNER_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tuner/*.cpp)
list(REMOVE_ITEM TUNER_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tuner/main.cpp)
add_library(tuner_cli STATIC ${TUNER_CLI_SOURCES})
target_include_directories(tuner_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tuner)
target_link_libraries(tuner_cli PUBLIC tuner::engine CLI11::CLI11)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(tuner_cli PRIVATE -Wall -Wextra)
endif()

add_executable(tuner tuner/main.cpp)
target_link_libraries(tuner PRIVATE tuner_cli)
set_target_properties(tuner PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS tuner RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Every plugin is built with the binary, so `cmake --build build --target tuner` gives a usable tool.
get_property(TUNER_ALL_PLUGINS GLOBAL PROPERTY TUNER_PLUGINS)
if(TUNER_ALL_PLUGINS)
  add_dependencies(tuner ${TUNER_ALL_PLUGINS})
endif()

tuner_add_subfolders()  # the tools with a CMakeLists.txt of their own
