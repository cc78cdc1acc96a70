#!/usr/bin/env bash
# The unit and CLI tests (ctest label unit) under AddressSanitizer (with LeakSanitizer) and
# UndefinedBehaviorSanitizer: CMake preset asan-ubsan, built into build-asan/. Any finding fails its test.
# JOBS sets the build's parallelism (default: all cores). The preset defines EIGEN_MALLOC_ALREADY_ALIGNED=1:
# under ASan Eigen stops trusting glibc's 16-byte malloc alignment, and its inlined allocations then no
# longer match the frees inside Debian's uninstrumented Ceres (a bad-free in Ceres' covariance); it also
# scales the tests' timeouts by 10 (PCRIT_TEST_TIMEOUT_SCALE), since instrumented runs are 5–10 × slower.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh --packages-only
cmake --preset asan-ubsan > /dev/null
cmake --build build-asan -j "${JOBS:-$(nproc)}" --target pcrit unit_tests cli_tests
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export OMP_WAIT_POLICY=PASSIVE
ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -L unit
