# The plant (twsb.cpp) and its lane kernels (twsb_lanes.hpp): one kernel file per instruction set,
# each built for its set, all without FMA contraction so that they give the same bits, and the
# scalar plant built the same way, since its sin and cos are the kernels' (scalar_sincos.hpp); a
# static library that the plugin and the programs built on twsb (tests, stability_study) link. The generic variant (xsimd's
# default architecture for the build's flags) is always built; the AVX2 and AVX-512F ones only
# for an x86 target whose compiler takes the flag, and twsb_lanes.cpp dispatches to those built.
include(CheckCXXCompilerFlag)
add_library(twsb_model STATIC twsb.cpp twsb_lanes.cpp twsb_lanes_generic.cpp)
set_target_properties(twsb_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  check_cxx_compiler_flag(-mavx2 TUNER_CXX_HAS_MAVX2)
  check_cxx_compiler_flag(-mavx512f TUNER_CXX_HAS_MAVX512F)
endif()
if(TUNER_CXX_HAS_MAVX2)
  target_sources(twsb_model PRIVATE twsb_lanes_avx2.cpp)
  set_source_files_properties(twsb_lanes_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
  target_compile_definitions(twsb_model PRIVATE TUNER_TWSB_LANES_AVX2)
endif()
if(TUNER_CXX_HAS_MAVX512F)
  target_sources(twsb_model PRIVATE twsb_lanes_avx512f.cpp)
  # GCC 12 warns about its own avx512fintrin.h (the rounding intrinsic's unused pass-through).
  set_source_files_properties(twsb_lanes_avx512f.cpp PROPERTIES COMPILE_OPTIONS
    "-mavx512f;-Wno-maybe-uninitialized")
  target_compile_definitions(twsb_model PRIVATE TUNER_TWSB_LANES_AVX512F)
endif()
target_compile_options(twsb_model PRIVATE -ffp-contract=off)
# The scalar plant without the compiler's straight-line (SLP) vectorizer. With it GCC packs the
# step's result into two 16-byte stores, (x, x_dot) and (theta, theta_dot), and loads it back in
# pairs; the next step's tilt theta_k+1 is ready after the third RK4 stage, but the store that
# holds it waits for theta_dot_k+1, ready only after the fourth, so the next model's sin and cos,
# the first thing the next step computes, could not overlap the last stage. Stored one by one,
# they do: 1.05 times the plain loop instead of 0.96 (docs/benchmarks.md, "The step's result
# stored value by value"). The same IEEE operations either way (same bits).
check_cxx_compiler_flag(-fno-tree-slp-vectorize TUNER_CXX_HAS_NO_TREE_SLP)
check_cxx_compiler_flag(-fno-slp-vectorize TUNER_CXX_HAS_NO_SLP)
if(TUNER_CXX_HAS_NO_TREE_SLP)
  set_source_files_properties(twsb.cpp PROPERTIES COMPILE_OPTIONS -fno-tree-slp-vectorize)
elseif(TUNER_CXX_HAS_NO_SLP)
  set_source_files_properties(twsb.cpp PROPERTIES COMPILE_OPTIONS -fno-slp-vectorize)
endif()
target_link_libraries(twsb_model PUBLIC tuner::core)
# Debian's xsimd target also links xtl, which it does not need (header-only): headers only.
target_include_directories(twsb_model SYSTEM PRIVATE ${xsimd_INCLUDE_DIRS})
target_include_directories(twsb_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# lane_sincos.hpp and scalar_sincos.hpp, shared with the other plants' lane kernels.
target_include_directories(twsb_model PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../shared)
set_target_properties(twsb_model PROPERTIES CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
tuner_warnings(twsb_model)

tuner_add_plugin(twsb plugin.cpp)
target_include_directories(twsb PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(twsb PRIVATE twsb_model)
