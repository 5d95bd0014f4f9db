# FMUs the tests build from C sources in models/ and zip with fmu_pack (libzip): the
# mass-spring-damper and twsb, each for Model Exchange and for Co-Simulation, and the broken
# ones the bad-input table of docs/errors.md refuses. Written to ${CMAKE_CURRENT_BINARY_DIR}.
enable_language(C)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)

add_executable(fmu_pack fmu_pack.cpp)
target_link_libraries(fmu_pack PRIVATE PkgConfig::LIBZIP)

set(TUNER_TEST_FMUS "")
# tuner_test_fmu(NAME MODEL INTERFACE [FMI_VERSION v] [DEFINE d] [NO_XML] [NO_BINARY]): NAME.fmu
# from models/MODEL.c and models/MODEL.xml.in, declaring INTERFACE (ME or CS).
function(tuner_test_fmu name model interface)
  cmake_parse_arguments(F "NO_XML;NO_BINARY" "FMI_VERSION;DEFINE" "" ${ARGN})
  if(NOT F_FMI_VERSION)
    set(F_FMI_VERSION "2.0")
  endif()
  set(lib fmu_${name})
  string(REPLACE "-" "_" ident ${name})
  add_library(${lib} MODULE models/${model}.c)
  set_target_properties(${lib} PROPERTIES PREFIX "" OUTPUT_NAME ${ident} C_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/binaries/${name})
  target_link_libraries(${lib} PRIVATE m)
  if(F_DEFINE)
    target_compile_definitions(${lib} PRIVATE ${F_DEFINE})
  endif()
  set(FMI_VERSION ${F_FMI_VERSION})
  if(interface STREQUAL "ME")
    set(INTERFACE "<ModelExchange modelIdentifier=\"${ident}\"/>")
  else()
    set(INTERFACE "<CoSimulation modelIdentifier=\"${ident}\" canHandleVariableCommunicationStepSize=\"true\"/>")
  endif()
  set(xml ${CMAKE_CURRENT_BINARY_DIR}/xml/${name}/modelDescription.xml)
  configure_file(models/${model}.xml.in ${xml} @ONLY)
  set(parts "")
  if(NOT F_NO_XML)
    list(APPEND parts ${xml})
  endif()
  if(NOT F_NO_BINARY)
    list(APPEND parts $<TARGET_FILE:${lib}> ${ident})
  endif()
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${name}.fmu)
  add_custom_command(OUTPUT ${out} COMMAND fmu_pack ${out} ${parts}
    DEPENDS fmu_pack ${lib} ${xml} COMMENT "Zipping ${name}.fmu" VERBATIM)
  add_custom_target(${lib}_zip ALL DEPENDS ${out})
  set(TUNER_TEST_FMUS ${TUNER_TEST_FMUS} ${lib}_zip PARENT_SCOPE)
endfunction()

tuner_test_fmu(msd-me msd ME)
tuner_test_fmu(msd-cs msd CS)
tuner_test_fmu(twsb-me twsb ME)
tuner_test_fmu(twsb-cs twsb CS)
tuner_test_fmu(msd-no-xml msd ME NO_XML)
tuner_test_fmu(msd-no-binary msd ME NO_BINARY)
tuner_test_fmu(msd-fmi3 msd ME FMI_VERSION 3.0)
tuner_test_fmu(msd-refuses msd ME DEFINE FAIL_INSTANTIATE)
add_custom_target(test_fmus DEPENDS ${TUNER_TEST_FMUS})

tuner_add_gtest(fmu_tests fmu_plant_test.cpp linear_plant_test.cpp)
target_link_libraries(fmu_tests PRIVATE Eigen3::Eigen)
add_dependencies(fmu_tests test_fmus)
target_compile_definitions(fmu_tests PRIVATE TUNER_TEST_FMU_DIR="${CMAKE_CURRENT_BINARY_DIR}")

# The plants through the tuner command against SciPy (Debian's python3: tools/setup.sh).
find_program(TUNER_FMU_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(TUNER_FMU_PYTHON)
  add_test(NAME fmu_cli_check
    COMMAND ${TUNER_FMU_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fmu_cli_check.py
            --tuner $<TARGET_FILE:tuner> --fmus ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(fmu_cli_check PROPERTIES TIMEOUT 300)
endif()
