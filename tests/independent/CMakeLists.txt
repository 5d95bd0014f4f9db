# The engine against an independent Python implementation of the plant model (docs/plant.md).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME independent_twsb_check
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/independent_twsb.py
            --tuner $<TARGET_FILE:tuner>)
  set_tests_properties(independent_twsb_check PROPERTIES TIMEOUT 300)
endif()
