# tuner_add_plugin(NAME SOURCES...): a plugin .so that exports only its entry point and links the
# shared core library, so every interface type has one typeinfo across the engine and its plugins.
function(tuner_add_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE tuner::core)
  set_target_properties(${name} PROPERTIES
    PREFIX ""
    OUTPUT_NAME "tuner-${name}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${TUNER_PLUGIN_OUTPUT_DIR}
    INSTALL_RPATH "$ORIGIN/../.."
    BUILD_RPATH "$ORIGIN/../..")
  install(TARGETS ${name} LIBRARY DESTINATION ${TUNER_PLUGIN_SUBDIR})
  set_property(GLOBAL APPEND PROPERTY TUNER_PLUGINS ${name})
endfunction()
