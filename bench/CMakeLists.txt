# The Google Benchmark suite (docs/benchmarks.md): episode throughput, batch evaluation at 1 and 2
# threads, optimizer overhead, convergence speed, and pagmo2 as a peer on the same problem.
find_package(benchmark REQUIRED)
# pagmo2 is optional: without it the suite is built without its peer benchmarks.
find_package(pagmo CONFIG QUIET)

set(TUNER_BENCH_SOURCES
  bench_main.cpp
  bench_support.cpp
  episode_bench.cpp
  batch_bench.cpp
  overhead_bench.cpp
  convergence_bench.cpp)
if(pagmo_FOUND)
  list(APPEND TUNER_BENCH_SOURCES pagmo_problem.cpp pagmo_bench.cpp)
else()
  message(STATUS "pagmo2 not found: tuner_bench is built without the pagmo peer benchmarks")
endif()

add_executable(tuner_bench ${TUNER_BENCH_SOURCES})
target_link_libraries(tuner_bench PRIVATE tuner_app benchmark::benchmark TBB::tbb)
if(pagmo_FOUND)
  target_link_libraries(tuner_bench PRIVATE Pagmo::pagmo)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(tuner_bench PRIVATE -Wall -Wextra)
endif()
get_property(TUNER_ALL_PLUGINS GLOBAL PROPERTY TUNER_PLUGINS)
if(TUNER_ALL_PLUGINS)
  add_dependencies(tuner_bench ${TUNER_ALL_PLUGINS})
endif()

# The whole suite once, shrunk: one iteration of each fixed-time benchmark, 2 seeds and 2
# iterations in the tuning ones. Checks that every benchmark runs, not how fast.
if(TUNER_BUILD_TESTS)
  add_test(NAME bench_smoke
           COMMAND tuner_bench --tuner_smoke --benchmark_min_time=0.001
                   --benchmark_format=console)
  set_tests_properties(bench_smoke PROPERTIES TIMEOUT 120 FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")
endif()
