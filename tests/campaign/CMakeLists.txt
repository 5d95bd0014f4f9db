# tuner campaign (issue 13, point 5): reports identical to the runs made alone, an interrupted
# campaign resumed, and (label mpi) the same reports and index under mpirun.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME campaign
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/campaign_test.py -v
          --tuner $<TARGET_FILE:tuner> --work-dir ${CMAKE_CURRENT_BINARY_DIR}/local
          LocalCampaignTest)
set_tests_properties(campaign PROPERTIES TIMEOUT 120)
find_program(TUNER_MPIRUN mpirun)
if(TUNER_MPI_BUILT AND TUNER_MPIRUN)
  add_test(NAME campaign_mpi
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/campaign_test.py -v
            --tuner $<TARGET_FILE:tuner> --work-dir ${CMAKE_CURRENT_BINARY_DIR}/mpi
            --mpirun ${TUNER_MPIRUN} MpiCampaignTest)
  # Three ranks on two cores: counted as two slots, so ctest -j2 runs nothing beside it.
  set_tests_properties(campaign_mpi PROPERTIES TIMEOUT 120 LABELS mpi PROCESSORS 2)
endif()
