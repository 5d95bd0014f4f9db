# Every row of the bad-input table in docs/errors.md, run against the built tuner: the table is
# the only list of bad inputs (tests/errors/run_error_table.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME error_table
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_error_table.py
          --tuner $<TARGET_FILE:tuner> --table ${PROJECT_SOURCE_DIR}/docs/errors.md
          --build ${CMAKE_BINARY_DIR} --jobs 2 --mpi-built ${TUNER_MPI_BUILT})
# Two workers: ctest counts the test as two slots, so it does not oversubscribe the machine.
set_tests_properties(error_table PROPERTIES TIMEOUT 600 PROCESSORS 2)
