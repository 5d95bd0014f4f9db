# tuner_library(target output-name export-name version soversion export-macro export-file
#               sources...): one of the engine's installed shared libraries (libtuner-core,
# libtuner-swarm, libtuner-control; docs/design.md, Libraries), with the settings they share. The
# library's public headers are its folder's include/ (installed), its generated export header is
# the build folder's include/<export-file> (installed too).
include(GenerateExportHeader)

function(tuner_library target output export version soversion macro header)
  add_library(${target} SHARED ${ARGN})
  add_library(tuner::${export} ALIAS ${target})
  generate_export_header(${target} EXPORT_MACRO_NAME ${macro}
    EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/${header})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${output} EXPORT_NAME ${export}
    VERSION ${version} SOVERSION ${soversion}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  tuner_warnings(${target})
  # The library's own calls to its exported functions (the episode loop's metrics, the
  # sliding-mode law's pieces) bind inside it, so GCC may inline them; nothing here is meant to
  # be interposed. Clang does this by default.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -fno-semantic-interposition)
  endif()
  install(TARGETS ${target} EXPORT tunerTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/tuner DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN "*.in" EXCLUDE)
  get_filename_component(header_dir ${header} DIRECTORY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/${header}
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${header_dir})
endfunction()
