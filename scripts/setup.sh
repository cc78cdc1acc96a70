#!/usr/bin/env bash
# Idempotent set-up: install the Debian packages that are missing, configure, build.
# --packages-only: the packages, no build (scripts/sanitizers.sh builds its own tree).
set -euo pipefail
cd "$(dirname "$0")/.."
packages=(build-essential cmake git libeigen3-dev libnlopt-cxx-dev libceres-dev libgsl-dev libcli11-dev
          libgtest-dev libbenchmark-dev libsqlite3-dev nlohmann-json3-dev gnuplot-nox libopenmpi-dev openmpi-bin)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
[ "${1:-}" = --packages-only ] && exit 0
# With MPI: `mpirun -np N pcrit sweep` (a serial `pcrit` is unchanged; the MPI tests run on 2 ranks).
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPCRIT_WITH_MPI=ON ${PCRIT_CMAKE_ARGS:-} >/dev/null
cmake --build build -j "$(nproc)"
