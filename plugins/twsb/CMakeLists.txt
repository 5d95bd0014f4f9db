# The lane kernels (twsb_lanes.hpp): one file per instruction set, each built for its set, all
# without FMA contraction so that they give the same bits; a static library that the plugin and
# the programs built on twsb's sources (tests, stability_study) link.
add_library(twsb_lanes STATIC twsb_lanes.cpp twsb_lanes_sse2.cpp twsb_lanes_avx2.cpp
  twsb_lanes_avx512f.cpp)
set_source_files_properties(twsb_lanes_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
# GCC 12 warns about its own avx512fintrin.h (the rounding intrinsic's unused pass-through).
set_source_files_properties(twsb_lanes_avx512f.cpp PROPERTIES COMPILE_OPTIONS
  "-mavx512f;-Wno-maybe-uninitialized")
target_compile_options(twsb_lanes PRIVATE -ffp-contract=off)
target_link_libraries(twsb_lanes PUBLIC tuner::core)
# Debian's xsimd target also links xtl, which it does not need (header-only): headers only.
target_include_directories(twsb_lanes SYSTEM PRIVATE ${xsimd_INCLUDE_DIRS})
target_include_directories(twsb_lanes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(twsb_lanes PROPERTIES CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
tuner_warnings(twsb_lanes)

tuner_add_plugin(twsb twsb.cpp plugin.cpp)
target_include_directories(twsb PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(twsb PRIVATE twsb_lanes)
