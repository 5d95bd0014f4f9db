# The Google Benchmark suite (docs/benchmarks.md): episode throughput, batch evaluation at 1 and 2
# threads, optimizer overhead, convergence speed, and pagmo2 as a peer on the same problem.
find_package(benchmark REQUIRED)
# pagmo2 is optional: without it the suite is built without its peer benchmarks.
find_package(pagmo CONFIG QUIET)

set(TUNER_BENCH_SOURCES
  bench_main.cpp
  allocation_counter.cpp
  bench_support.cpp
  episode_bench.cpp
  step_cost_bench.cpp
  reference_loop_bench.cpp
  lanes_bench.cpp
  batch_bench.cpp
  overhead_bench.cpp
  thread_scaling_bench.cpp
  convergence_bench.cpp
  fmu_bench.cpp)
if(pagmo_FOUND)
  list(APPEND TUNER_BENCH_SOURCES pagmo_problem.cpp pagmo_bench.cpp)
else()
  message(STATUS "pagmo2 not found: tuner_bench is built without the pagmo peer benchmarks")
endif()

add_executable(tuner_bench ${TUNER_BENCH_SOURCES})
target_link_libraries(tuner_bench PRIVATE tuner::engine tuner::control benchmark::benchmark TBB::tbb)
if(pagmo_FOUND)
  target_link_libraries(tuner_bench PRIVATE Pagmo::pagmo)
endif()
# Recorded in the JSON's context: a benchmark of a Debug build would mean nothing.
target_compile_definitions(tuner_bench PRIVATE TUNER_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  TUNER_BENCH_FMU_DIR="${PROJECT_BINARY_DIR}/tests/fmu")
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(tuner_bench PRIVATE -Wall -Wextra)
endif()
get_property(TUNER_ALL_PLUGINS GLOBAL PROPERTY TUNER_PLUGINS)
if(TUNER_ALL_PLUGINS)
  add_dependencies(tuner_bench ${TUNER_ALL_PLUGINS})
endif()

# The whole suite once, shrunk, through the same driver as the real run (tuner_bench, the Python
# peer, the summary): one iteration of each fixed-time benchmark, 2 seeds and 2 iterations in the
# tuning ones, 0.2 s Python episodes. Checks that every benchmark runs and that the summary can be
# made from its output (it fails on a benchmark that reported an error), not how fast anything is.
if(TUNER_BUILD_TESTS)
  add_test(NAME bench_smoke
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_benchmarks.sh --smoke
                   --build ${CMAKE_BINARY_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/bench-smoke)
  set_tests_properties(bench_smoke PROPERTIES TIMEOUT 120)
  # The round-by-round ratios once, shrunk (two rounds, tiny times): the script runs and finds
  # every rate it divides; a missing benchmark or counter fails it.
  add_test(NAME bench_interleaved_ratio_smoke
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/interleaved_ratio.py
                   --bench $<TARGET_FILE:tuner_bench> --tuner $<TARGET_FILE:tuner>
                   --rounds 2 --min-time 0.01)
  set_tests_properties(bench_interleaved_ratio_smoke PROPERTIES TIMEOUT 120
    PASS_REGULAR_EXPRESSION "tuning run, --lanes off / BM_ReferenceLoop/ismc_lane_sincos: median")
endif()

# The MPI evaluator's per-batch cost against oneTBB's (docs/distributed.md): its own binary, run
# under mpirun -np 2, since every rank runs it.
if(TUNER_MPI_BUILT)
  add_executable(tuner_mpi_bench mpi_batch_bench.cpp bench_support.cpp allocation_counter.cpp)
  target_link_libraries(tuner_mpi_bench PRIVATE tuner::engine tuner::control tuner::mpi
    benchmark::benchmark TBB::tbb)
  if(TUNER_ALL_PLUGINS)
    add_dependencies(tuner_mpi_bench ${TUNER_ALL_PLUGINS})
  endif()
endif()

# fmu_bench.cpp's FMUs are the tests' (tests/fmu): built first when the tests are.
if(TARGET test_fmus)
  add_dependencies(tuner_bench test_fmus)
endif()
# The plain loop's variant with twsb's sin and cos (plugins/shared/scalar_sincos.hpp), built as the
# plant is (no FMA contraction).
target_include_directories(tuner_bench SYSTEM PRIVATE ${xsimd_INCLUDE_DIRS})
target_include_directories(tuner_bench PRIVATE ${PROJECT_SOURCE_DIR}/plugins/shared)
set_source_files_properties(reference_loop_bench.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
