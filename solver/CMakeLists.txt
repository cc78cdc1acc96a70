# pcrit_solver: geometry, membrane, SPH, coupling, run loop, critical pressure.
# Sources are collected per folder; each folder is one part of the architecture.
file(GLOB_RECURSE PCRIT_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER PCRIT_SOLVER_SOURCES EXCLUDE REGEX "/sweep/mpi/")
add_library(pcrit_solver STATIC ${PCRIT_SOLVER_SOURCES})
target_include_directories(pcrit_solver PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
add_dependencies(pcrit_solver pcrit_version)  # the generated pcrit_version.hpp first
target_link_libraries(pcrit_solver PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json
  SQLite::SQLite3 NLopt::nlopt)

# The MPI sweep (sweep/mpi): only with -DPCRIT_WITH_MPI=ON; everything else needs no MPI.
if(PCRIT_WITH_MPI)
  add_library(pcrit_mpi STATIC sweep/mpi/mpi_sweep.cpp)
  target_link_libraries(pcrit_mpi PUBLIC pcrit_solver MPI::MPI_CXX)
  target_compile_definitions(pcrit_mpi PUBLIC PCRIT_WITH_MPI=1)
endif()
