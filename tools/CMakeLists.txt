# The tuner command: a static library with the command logic (linked by the tests too) and main().
file(GLOB TUNER_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tuner/*.cpp)
list(REMOVE_ITEM TUNER_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tuner/main.cpp)
add_library(tuner_app STATIC ${TUNER_APP_SOURCES})
target_include_directories(tuner_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tuner)
target_link_libraries(tuner_app PUBLIC tuner::core_internal tuner::control nlohmann_json::nlohmann_json CLI11::CLI11)
if(TUNER_MPI_BUILT)
  # --evaluator mpi (tuner/mpi_run.cpp) and tuner campaign over ranks (tuner/campaign_mpi.cpp).
  target_link_libraries(tuner_app PUBLIC tuner::mpi)
  target_compile_definitions(tuner_app PRIVATE TUNER_WITH_MPI=1)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(tuner_app PRIVATE -Wall -Wextra)
endif()

add_executable(tuner tuner/main.cpp)
target_link_libraries(tuner PRIVATE tuner_app)
set_target_properties(tuner PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS tuner RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Every plugin is built with the binary, so `cmake --build build --target tuner` gives a usable tool.
get_property(TUNER_ALL_PLUGINS GLOBAL PROPERTY TUNER_PLUGINS)
if(TUNER_ALL_PLUGINS)
  add_dependencies(tuner ${TUNER_ALL_PLUGINS})
endif()

tuner_add_subfolders()  # the tools with a CMakeLists.txt of their own
