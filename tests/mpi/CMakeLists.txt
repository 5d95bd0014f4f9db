# The MPI backend under mpirun (label mpi: ctest -L mpi). On 2 cores with oversubscription; every
# test allows root (OMPI_ALLOW_RUN_AS_ROOT*) since CI runs as root.
if(NOT TUNER_MPI_BUILT)
  return()
endif()
set(TUNER_MPIRUN ${MPIEXEC_EXECUTABLE} --oversubscribe --mca orte_abort_on_non_zero_status 0)
set(TUNER_MPI_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  OMPI_MCA_rmaps_base_oversubscribe=1)

add_executable(mpi_work_queue_test work_queue_test.cpp)
target_link_libraries(mpi_work_queue_test PRIVATE tuner::mpi)
foreach(mode queue timeout)
  add_test(NAME mpi_work_queue_${mode}
    COMMAND ${TUNER_MPIRUN} -np 3 $<TARGET_FILE:mpi_work_queue_test> ${mode})
  set_tests_properties(mpi_work_queue_${mode} PROPERTIES LABELS mpi TIMEOUT 60
    ENVIRONMENT "${TUNER_MPI_ENV}")
endforeach()
# The timeout mode ends the job with MPI_Abort (a lost worker cannot finalize): rank 0's verdict.
set_tests_properties(mpi_work_queue_timeout PROPERTIES PASS_REGULAR_EXPRESSION "passed timeout"
  FAIL_REGULAR_EXPRESSION "FAILED")
