# The engine against independent Python models of the plants (docs/plant.md).
# TUNER_INDEPENDENT_TESTS (AUTO, ON, OFF): AUTO registers them when Debian's python3 with NumPy and
# SymPy is found, with a message otherwise; ON makes their absence a configure error, so a machine
# without them (CI configures with ON) fails instead of dropping the tests; OFF leaves them out.
set(TUNER_INDEPENDENT_TESTS AUTO CACHE STRING
  "Register the independent-plant-model tests: AUTO (when python3 with NumPy and SymPy is found), ON or OFF")
set_property(CACHE TUNER_INDEPENDENT_TESTS PROPERTY STRINGS AUTO ON OFF)
if(TUNER_INDEPENDENT_TESTS STREQUAL "OFF")
  return()
endif()
# Debian's python3 with NumPy and SymPy (tools/setup.sh); a python3 earlier on PATH may lack them.
find_program(TUNER_SYMPY_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(independent_ok OFF)
if(TUNER_SYMPY_PYTHON)
  execute_process(COMMAND ${TUNER_SYMPY_PYTHON} -c "import numpy, sympy"
    RESULT_VARIABLE import_status OUTPUT_QUIET ERROR_QUIET)
  if(import_status EQUAL 0)
    set(independent_ok ON)
  endif()
endif()
if(NOT independent_ok)
  set(why "no /usr/bin/python3 with NumPy and SymPy (tools/setup.sh installs python3-sympy)")
  if(TUNER_INDEPENDENT_TESTS STREQUAL "ON")
    message(FATAL_ERROR "TUNER_INDEPENDENT_TESTS is ON, but ${why}")
  endif()
  message(STATUS "tuner: the independent-plant tests are not registered (${why})")
  return()
endif()

add_test(NAME independent_twsb_check
  COMMAND ${TUNER_SYMPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/independent_twsb.py
          --tuner $<TARGET_FILE:tuner>)
set_tests_properties(independent_twsb_check PROPERTIES TIMEOUT 300)

# The maglev plant under lqr (feedforward of the steady state) against SciPy: Debian's python3.
find_program(TUNER_SCIPY_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(TUNER_SCIPY_PYTHON)
  add_test(NAME independent_maglev_check
    COMMAND ${TUNER_SCIPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/independent_maglev.py
            --tuner $<TARGET_FILE:tuner>)
  set_tests_properties(independent_maglev_check PROPERTIES TIMEOUT 300)
endif()

# The bundled cartpole, dc-motor and double-cartpole plants against independent sympy models
# derived from their Lagrangians (docs/plant.md); plant_probe prints a plugin plant's derivative.
set(plugins ${PROJECT_SOURCE_DIR}/plugins)
add_executable(plant_probe plant_probe.cpp ${plugins}/cartpole/cartpole.cpp
  ${plugins}/dc_motor/dc_motor.cpp ${plugins}/double_cartpole/double_cartpole.cpp)
target_link_libraries(plant_probe PRIVATE tuner::core)
target_include_directories(plant_probe PRIVATE ${plugins}/shared ${plugins}/cartpole
  ${plugins}/dc_motor ${plugins}/double_cartpole)
add_test(NAME independent_plants_check
  COMMAND ${TUNER_SYMPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/independent_plants.py
          --probe $<TARGET_FILE:plant_probe>)
set_tests_properties(independent_plants_check PROPERTIES TIMEOUT 300)
# tools/push_recovery's payload bound (docs/tuning.md) against the independent twsb model: its
# linearization, its eigenvalues, and falls in nonlinear simulation on either side of the bound.
add_test(NAME push_recovery_check
  COMMAND ${TUNER_SYMPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/push_recovery_test.py -v)
set_tests_properties(push_recovery_check PROPERTIES TIMEOUT 120)
