# The engine as a library: a tune run and a simulated episode from a request store (engine.hpp),
# with everything they need (the option table, problem building, checkpoint, report, campaign
# runner). The front ends link it: the tuner command (tools/tuner, which alone knows CLI11), the
# Python module, the tests and benchmarks.
file(GLOB TUNER_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tuner_engine STATIC ${TUNER_ENGINE_SOURCES})
add_library(tuner::engine ALIAS tuner_engine)
target_include_directories(tuner_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tuner_engine PUBLIC tuner::core_internal tuner::control nlohmann_json::nlohmann_json)
if(TUNER_MPI_BUILT)
  # --evaluator mpi (mpi_run.cpp) and a campaign over ranks (campaign_mpi.cpp).
  target_link_libraries(tuner_engine PUBLIC tuner::mpi)
  target_compile_definitions(tuner_engine PRIVATE TUNER_WITH_MPI=1)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(tuner_engine PRIVATE -Wall -Wextra)
endif()
