# pcrit_solver: geometry, membrane, SPH, coupling, run loop, critical pressure.
# Sources are collected per folder; each folder is one part of the architecture.
file(GLOB_RECURSE PCRIT_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pcrit_solver STATIC ${PCRIT_SOLVER_SOURCES})
target_include_directories(pcrit_solver PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
add_dependencies(pcrit_solver pcrit_version)  # the generated pcrit_version.hpp first
target_link_libraries(pcrit_solver PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json
  SQLite::SQLite3 NLopt::nlopt)
