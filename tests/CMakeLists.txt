# One GoogleTest executable per folder; each TEST becomes a ctest test carrying the folder's label.
include(GoogleTest)
# Sanitizer builds run 5–10 × slower: their preset scales every folder's timeout.
set(PCRIT_TEST_TIMEOUT_SCALE 1 CACHE STRING "Factor on the tests' timeouts")
function(pcrit_test_folder folder label timeout)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${folder}_tests ${sources})
  target_link_libraries(${folder}_tests PRIVATE pcrit_calibration pcrit_solver GTest::gtest GTest::gtest_main)
  target_compile_definitions(${folder}_tests PRIVATE
    PCRIT_EXE="$<TARGET_FILE:pcrit>" PCRIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${folder}_tests pcrit)
  # PASSIVE: threads that wait sleep instead of spinning, as ./test.sh sets it, so a ctest run by
  # hand beside other work (e.g. a sweep) does not starve (docs/results.md).
  math(EXPR scaled "${timeout} * ${PCRIT_TEST_TIMEOUT_SCALE}")
  gtest_discover_tests(${folder}_tests PROPERTIES LABELS ${label} TIMEOUT ${scaled}
    ENVIRONMENT OMP_WAIT_POLICY=PASSIVE
    DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endfunction()
pcrit_test_folder(unit unit 120)
pcrit_test_folder(cli unit 120)
pcrit_test_folder(validation validation 900)
pcrit_test_folder(slow slow 7200)
if(PCRIT_WITH_MPI)
  pcrit_test_folder(mpi validation 900)  # mpirun on 2 ranks against the serial sweep
  target_compile_definitions(mpi_tests PRIVATE PCRIT_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
