# Stability margins of a result, checked by physics and against an independent frequency
# response in NumPy/SciPy (issue 24, point 3).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME stability_margins
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/margins_test.py -v
          --tuner $<TARGET_FILE:tuner> --work-dir ${CMAKE_CURRENT_BINARY_DIR}/margins_test)
set_tests_properties(stability_margins PROPERTIES TIMEOUT 300)
