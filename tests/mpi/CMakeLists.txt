# The MPI backend under mpirun (label mpi: ctest -L mpi). On 2 cores with oversubscription; every
# test allows root (OMPI_ALLOW_RUN_AS_ROOT*) since CI runs as root.
if(NOT TUNER_MPI_BUILT)
  return()
endif()
# mpirun exits with rank 0's status only while it aborts the job on a rank's death (its
# default): with orte_abort_on_non_zero_status 0, which the timeout mode needs, it exits 0 whatever
# happened, so every mode also passes by rank 0's verdict line.
set(TUNER_MPIRUN ${MPIEXEC_EXECUTABLE} --oversubscribe)
set(TUNER_MPIRUN_KEEP_GOING ${TUNER_MPIRUN} --mca orte_abort_on_non_zero_status 0)
set(TUNER_MPI_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  OMPI_MCA_rmaps_base_oversubscribe=1)

# The worker rank's supervisor needs no launcher: its cases fork the process pair themselves.
add_executable(mpi_rank_supervisor_test rank_supervisor_test.cpp)
target_link_libraries(mpi_rank_supervisor_test PRIVATE tuner::mpi GTest::gtest_main)
gtest_discover_tests(mpi_rank_supervisor_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS mpi TIMEOUT 60)

# Rank 0's deal of a batch to its slices: arithmetic, no launcher either.
add_executable(mpi_slice_deal_test slice_deal_test.cpp)
target_link_libraries(mpi_slice_deal_test PRIVATE tuner::mpi GTest::gtest_main)
gtest_discover_tests(mpi_slice_deal_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS mpi TIMEOUT 60)

add_executable(mpi_work_queue_test work_queue_test.cpp)
target_include_directories(mpi_work_queue_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(mpi_work_queue_test PRIVATE tuner::mpi)
# Each entry needs both the exit status 0 and rank 0's "passed MODE" line (expect_passed.sh).
set(expect_passed ${CMAKE_CURRENT_SOURCE_DIR}/expect_passed.sh)
add_test(NAME mpi_work_queue_queue COMMAND /bin/sh ${expect_passed} queue ${TUNER_MPIRUN} -np 3
  $<TARGET_FILE:mpi_work_queue_test> queue)
# The timeout mode ends the job with MPI_Abort (a lost worker cannot finalize).
add_test(NAME mpi_work_queue_timeout COMMAND /bin/sh ${expect_passed} timeout ${TUNER_MPIRUN_KEEP_GOING}
  -np 3 $<TARGET_FILE:mpi_work_queue_test> timeout)
foreach(mode queue timeout)
  set_tests_properties(mpi_work_queue_${mode} PROPERTIES LABELS mpi TIMEOUT 60
    ENVIRONMENT "${TUNER_MPI_ENV}" FAIL_REGULAR_EXPRESSION "FAILED")
endforeach()

# The tuner under mpirun against --threads 1 (tests/mpi/mpi_cli_test.py says what each mode does).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(mode identical issue killed stopped survived missing interrupted refused version root_killed
    campaign_root_killed supervisor_stopped config argv)
  add_test(NAME mpi_cli_${mode}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_cli_test.py ${mode}
            --tuner $<TARGET_FILE:tuner> --mpirun ${MPIEXEC_EXECUTABLE}
            --rogue ${PROJECT_BINARY_DIR}/tests/faults/plugins)
  set_tests_properties(mpi_cli_${mode} PROPERTIES LABELS mpi TIMEOUT 120)
endforeach()
