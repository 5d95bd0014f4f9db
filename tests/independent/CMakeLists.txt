# The engine against an independent Python implementation of the plant model (docs/plant.md).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME independent_twsb_check
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/independent_twsb.py
            --tuner $<TARGET_FILE:tuner>)
  set_tests_properties(independent_twsb_check PROPERTIES TIMEOUT 300)
endif()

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
# Debian's python3 with NumPy and SymPy (tools/setup.sh); a python3 earlier on PATH may lack them.
find_program(TUNER_SYMPY_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(TUNER_SYMPY_PYTHON)
  add_test(NAME independent_plants_check
    COMMAND ${TUNER_SYMPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/independent_plants.py
            --probe $<TARGET_FILE:plant_probe>)
  set_tests_properties(independent_plants_check PROPERTIES TIMEOUT 300)
endif()
