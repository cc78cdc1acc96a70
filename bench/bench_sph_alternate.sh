#!/bin/sh
# Runs two bench_sph binaries alternately (ROUNDS rounds; each round 1 and 2 threads, A then B),
# so that the machine's drift in speed (up to ≈ 40 % between quarters of an hour here) falls on
# both alike. One line per case: time (UTC), round, label, threads, case, ms/step,
# fluid particle-steps/s, pair interactions/s.
# Usage: bench/bench_sph_alternate.sh A_LABEL:A_BINARY B_LABEL:B_BINARY
#   e.g. git worktree add /tmp/old <commit> && cmake -S /tmp/old -B /tmp/old/bn -DCMAKE_BUILD_TYPE=Release
#        -DPCRIT_NATIVE=ON && cmake --build /tmp/old/bn --target bench_sph, then
#        bench/bench_sph_alternate.sh old:/tmp/old/bn/bench/bench_sph new:build-native/bench/bench_sph
ROUNDS=${ROUNDS:-4}
r=1
while [ $r -le $ROUNDS ]; do
  for t in 1 2; do
    for b in "$1" "$2"; do
      OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=$t ${b#*:} --benchmark_min_time=1 --benchmark_counters_tabular=true 2>&1 |
        grep "FunnelStep/" | awk -v n=${b%%:*} -v t=$t -v r=$r -v now="$(date -u +%H:%M)" '{print now, r, n, t, $1, $2, $7, $9}'
    done
  done
  r=$((r + 1))
done
