#!/usr/bin/env bash
# The unit and CLI tests (ctest label unit) under AddressSanitizer (with LeakSanitizer) and
# UndefinedBehaviorSanitizer: CMake preset asan-ubsan, built into build-asan/. Any finding fails its test.
# JOBS sets the build's parallelism (default: all cores).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh --packages-only
cmake --preset asan-ubsan > /dev/null
cmake --build build-asan -j "${JOBS:-$(nproc)}" --target pcrit unit_tests cli_tests
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export OMP_WAIT_POLICY=PASSIVE
ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -L unit
