# The shared core library: interfaces, registry, episode runner, metrics, evaluator, math helpers.
# Plugins link it so every interface type has exactly one typeinfo in the process.
file(GLOB TUNER_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(tuner_core SHARED ${TUNER_CORE_SOURCES})
add_library(tuner::core ALIAS tuner_core)
# The tool version, from the project version: the one place it is written.
configure_file(include/tuner/tool_version.hpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/include/tuner/tool_version.hpp @ONLY)
target_include_directories(tuner_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(tuner_core PUBLIC cxx_std_20)
target_compile_definitions(tuner_core PRIVATE BOOST_DLL_USE_STD_FS)
target_link_libraries(tuner_core
  PUBLIC Boost::headers
  PRIVATE Eigen3::Eigen TBB::tbb Boost::filesystem nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# Exported as tuner::core, the name out-of-tree plugins link (cmake/TunerPackage.cmake).
set_target_properties(tuner_core PROPERTIES OUTPUT_NAME tuner-core EXPORT_NAME core
  VERSION ${PROJECT_VERSION} SOVERSION ${TUNER_API_VERSION})
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(tuner_core PRIVATE -Wall -Wextra -Wpedantic)
endif()
# The library's own calls to its exported functions (the episode loop's metrics, the sliding-mode
# law's pieces) bind inside it, so GCC may inline them; nothing here is meant to be interposed.
# Clang does this by default.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(tuner_core PRIVATE -fno-semantic-interposition)
endif()
install(TARGETS tuner_core EXPORT tunerTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/tuner DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN "*.in" EXCLUDE)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/tuner/tool_version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tuner)
