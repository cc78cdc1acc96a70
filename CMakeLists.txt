cmake_minimum_required(VERSION 3.18)
project(pcrit VERSION 0.1.0 LANGUAGES CXX)

# Every dependency comes from the system (Debian packages); nothing is downloaded.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# -march=native: the SPH pair loops vectorise over AVX-512 gathers, 1.46 × faster a coupled step
# (docs/results.md). OFF builds a portable x86-64-v2 binary, for packaging.
option(PCRIT_NATIVE "Compile with -march=native; OFF: portable x86-64-v2, for packaging" ON)
option(PCRIT_WITH_MPI "Build the MPI-distributed sweep" OFF)
option(PCRIT_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
set(PCRIT_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined (scripts/sanitizers.sh)")

if(PCRIT_NATIVE)
  # Eigen keeps the layout and the allocator of the distribution's x86-64 Ceres: 16-byte alignment and
  # plain malloc. With AVX-512 Eigen would align to 64 with its own allocator, and memory one side
  # allocates and the other frees corrupts the heap (the FitRecovery tests abort). The SPH loops
  # vectorise over plain arrays and lose nothing.
  set(PCRIT_ARCH_FLAGS -march=native -DEIGEN_MAX_ALIGN_BYTES=16 -DEIGEN_MALLOC_ALREADY_ALIGNED=1)
else()
  set(PCRIT_ARCH_FLAGS -march=x86-64-v2)
endif()
# -fno-math-errno: nothing reads errno, and with it sqrt is an inline instruction, so the SPH
# pair loops (omp simd) vectorise; IEEE results are unchanged.
add_compile_options(-Wall -Wextra $<$<CONFIG:Release>:-O3> ${PCRIT_ARCH_FLAGS} -fno-math-errno)
if(PCRIT_SANITIZE)
  # Every finding stops the test that made it: no report is only a line in a log.
  add_compile_options(-fsanitize=${PCRIT_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${PCRIT_SANITIZE})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(NLopt REQUIRED)
find_package(GSL REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(OpenMP REQUIRED)
if(PCRIT_WITH_MPI)
  find_package(MPI REQUIRED)
endif()

# Code version: part of every cache key, so a changed solver never reuses old results.
# Recomputed at every build (cmake/code_version.cmake), not only when cmake configures.
add_custom_target(pcrit_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DIN=${CMAKE_SOURCE_DIR}/solver/common/version.hpp.in
          -DOUT=${CMAKE_BINARY_DIR}/generated/pcrit_version.hpp -DPROJECT_VERSION=${PROJECT_VERSION}
          -P ${CMAKE_SOURCE_DIR}/cmake/code_version.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/pcrit_version.hpp
  COMMENT "Code version (git describe + source hash)")

enable_testing()
add_subdirectory(solver)
add_subdirectory(calibration)
add_subdirectory(apps)
add_subdirectory(tests)
if(PCRIT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
