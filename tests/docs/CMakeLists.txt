# The docs stand alone: no file refers to the design notes the project grew from or to a path
# outside the repository (tests/docs/check_standalone.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs_standalone
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_standalone.py
          ${PROJECT_SOURCE_DIR})
