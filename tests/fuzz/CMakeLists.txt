# libFuzzer targets on the input parsers (config files, scenario files, campaign files, problem
# descriptions as checkpoints hold them). clang only; built when TUNER_BUILD_FUZZERS is on, by
# tools/ci/sanitizers.sh fuzz, which also compiles the libraries with
# -fsanitize=fuzzer-no-link,address,undefined so the fuzzer sees their coverage.
option(TUNER_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
if(NOT TUNER_BUILD_FUZZERS)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TUNER_BUILD_FUZZERS needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                      "configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()

foreach(input config scenario campaign problem plant_file)
  add_executable(fuzz_${input} fuzz_${input}.cpp)
  target_link_libraries(fuzz_${input} PRIVATE tuner::engine)
  target_compile_options(fuzz_${input} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${input} PRIVATE -fsanitize=fuzzer)
endforeach()
