#!/usr/bin/env bash
# The unit tests under ThreadSanitizer, with the OpenMP loops at 4 threads: CMake preset tsan
# (clang 14 and LLVM's libomp), built into build-tsan/. GCC's libgomp is not instrumented, so
# TSan would see its barriers as races; LLVM's OpenMP runtime loads the Archer tool
# (OMP_TOOL_LIBRARIES), which reports OpenMP's synchronisation to TSan, so what is left is a race
# in the project's own loops. Any finding fails its test. JOBS sets the build's parallelism.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh --packages-only
missing=()
for p in clang-14 libomp-14-dev libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
cmake --preset tsan > /dev/null
cmake --build build-tsan -j "${JOBS:-$(nproc)}" --target unit_tests
export OMP_TOOL_LIBRARIES=/usr/lib/llvm-14/lib/libarcher.so
export ARCHER_OPTIONS=${ARCHER_OPTIONS:-verbose=1}
# ignore_noninstrumented_modules: libomp itself is not instrumented (Archer's advice).
export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:ignore_noninstrumented_modules=1}
export OMP_NUM_THREADS=4 OMP_WAIT_POLICY=PASSIVE
ctest --test-dir build-tsan --output-on-failure -j "$(nproc)" -R "${TESTS:-.}" -L unit -E "NOT_BUILT" "$@"
