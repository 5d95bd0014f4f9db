# libtuner-mpi: the Open MPI transport (MPI C API) and the MPI evaluator. Built when
# TUNER_WITH_MPI is on (the top-level CMakeLists.txt); libtuner-core never links MPI.
file(GLOB TUNER_MPI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(tuner_mpi SHARED ${TUNER_MPI_SOURCES})
add_library(tuner::mpi ALIAS tuner_mpi)
target_include_directories(tuner_mpi PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(tuner_mpi
  PUBLIC tuner::core_internal
  PRIVATE MPI::MPI_C TBB::tbb nlohmann_json::nlohmann_json)
set_target_properties(tuner_mpi PROPERTIES OUTPUT_NAME tuner-mpi VERSION ${PROJECT_VERSION}
  SOVERSION ${TUNER_API_VERSION})
tuner_warnings(tuner_mpi)
install(TARGETS tuner_mpi LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The C API only: <mpi.h> seen from C++ would pull in the deprecated C++ bindings otherwise.
target_compile_definitions(tuner_mpi PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
