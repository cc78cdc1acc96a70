#!/usr/bin/env bash
# The MPI sweep's dispatch cost (docs/results.md, "Sweeps on MPI"), two parts:
# 1. A sleeping stand-in (every evaluation EVAL_MS ms, no CPU) over POINTS points on 1 … 32 ranks,
#    oversubscribed on this machine: wall time against the ideal (the sleeping time shared by the ranks).
# 2. The real model, the same small quasi-static sweep serially and on 2 ranks (both cores free).
# Writes docs/data/sweep_dispatch_mpi.csv and docs/data/sweep_mpi_two_ranks.csv.
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
POINTS=${POINTS:-128}
EVAL_MS=${EVAL_MS:-50}
out=docs/data/sweep_dispatch_mpi.csv
echo "ranks,points,evaluations,wall_s,ideal_s,efficiency" > "$out"
for np in 1 2 4 8 16 32; do
  db=$(mktemp -u /tmp/dispatch_XXXX.sqlite)
  mpirun --oversubscribe -np "$np" build/bench/sweep_dispatch_mpi --points "$POINTS" --eval-ms "$EVAL_MS" --db "$db" \
    | tee -a "$out"
  rm -f "$db" "$db-wal" "$db-shm"
done

grid="t_um=3.0,3.6 w_um=2.1:3.0:0.3"
sweep=(sweep --config data/scenes/wu2015.toml --method quasi-static --equilibrium-solver lbfgs --d-over-r0 0.2
       --dp-step-pa 2 --tol 1e-3 --grid "$grid")
two=docs/data/sweep_mpi_two_ranks.csv
echo "how,ranks,points,wall_s" > "$two"
for how in serial mpi; do
  db=$(mktemp -u /tmp/two_ranks_XXXX.sqlite)
  t0=$(date +%s.%N)
  if [ "$how" = serial ]; then
    build/pcrit "${sweep[@]}" --db "$db" > /dev/null 2>&1; np=1
  else
    mpirun --oversubscribe -np 2 build/pcrit "${sweep[@]}" --db "$db" > /dev/null 2>&1; np=2
  fi
  t1=$(date +%s.%N)
  awk -v h="$how" -v n="$np" -v a="$t0" -v b="$t1" 'BEGIN { printf "%s,%d,8,%.1f\n", h, n, b - a }' | tee -a "$two"
  rm -f "$db" "$db-wal" "$db-shm"
done
