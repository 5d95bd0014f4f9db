# The Python module's pytest suite (tests/python/test_*.py), against the build tree's module, the
# tuner binary beside it and the faulty test plugin. Registered only when the module is built
# (TUNER_WITH_PYTHON, cmake/TunerPython.cmake).
if(NOT TUNER_PYTHON_MODULE)
  message(STATUS "tuner: the python_module test is not registered (the Python module is not built)")
  return()
endif()
add_test(NAME python_module
  COMMAND ${CMAKE_COMMAND} -E env
          PYTHONPATH=${TUNER_PYTHON_BUILD_DIR} PYTHONDONTWRITEBYTECODE=1
          TUNER_TEST_PYTHON_DIR=${TUNER_PYTHON_BUILD_DIR}
          TUNER_TEST_BIN=$<TARGET_FILE:tuner>
          TUNER_TEST_SOURCE_DIR=${PROJECT_SOURCE_DIR}
          TUNER_TEST_FAULTY_PLUGINS=${CMAKE_BINARY_DIR}/tests/faults/plugins
          ${Python3_EXECUTABLE} -m pytest ${CMAKE_CURRENT_SOURCE_DIR} -q -rs -p no:cacheprovider)
# pytest exits 5 when it collects no test, which fails the entry like any non-zero exit; the
# expression also fails it if that status were ever mapped to success.
set_tests_properties(python_module PROPERTIES TIMEOUT 300 PROCESSORS 2
  FAIL_REGULAR_EXPRESSION "no tests ran")

# docs/python.md's and the README's Python examples as doctests (issue 29): the pages show what
# the module prints.
add_test(NAME python_doc_examples
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${TUNER_PYTHON_BUILD_DIR} PYTHONDONTWRITEBYTECODE=1
          ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/doc_examples.py
          ${PROJECT_SOURCE_DIR}/docs/python.md ${PROJECT_SOURCE_DIR}/README.md)
set_tests_properties(python_doc_examples PROPERTIES TIMEOUT 300)
