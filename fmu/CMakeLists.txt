# Plants from files rather than plugins (docs/fmu.md): FMI 2.0 FMUs (libzip to unpack, pugixml to
# read modelDescription.xml, dlopen for the binary) and linear state-space models (JSON). A
# static library linked into libtuner-core, whose plugin registry hands these factories out for
# a --plant name ending in .fmu or .json, so every command (tune, simulate, campaigns, MPI, the
# Python module) takes them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
find_package(pugixml REQUIRED)

file(GLOB TUNER_FMU_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tuner_file_plants STATIC ${TUNER_FMU_SOURCES})
target_include_directories(tuner_file_plants
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${PROJECT_SOURCE_DIR}/core/include ${PROJECT_BINARY_DIR}/core/include)
# Compiled into libtuner-core: the core's export macro marks what it exports.
target_compile_definitions(tuner_file_plants PRIVATE tuner_core_EXPORTS)
set_target_properties(tuner_file_plants PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON POSITION_INDEPENDENT_CODE ON)
target_link_libraries(tuner_file_plants PRIVATE PkgConfig::LIBZIP pugixml::pugixml
  nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
tuner_warnings(tuner_file_plants)
