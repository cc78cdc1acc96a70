# The `pcrit` command line: one file per subcommand, each thin (parse, call a library, print).
file(GLOB PCRIT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(pcrit ${PCRIT_APP_SOURCES})
target_link_libraries(pcrit PRIVATE pcrit_calibration pcrit_solver CLI11::CLI11)
set_target_properties(pcrit PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
if(PCRIT_WITH_MPI)
  target_link_libraries(pcrit PRIVATE pcrit_mpi)
endif()
