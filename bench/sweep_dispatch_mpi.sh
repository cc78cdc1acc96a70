#!/usr/bin/env bash
# The MPI sweep's dispatch cost (docs/results.md, "Sweeps on MPI"), two parts:
# 1. A sleeping stand-in (every evaluation EVAL_MS ms, no CPU) over POINTS points on 1 … 32 ranks,
#    oversubscribed on this machine: wall time against the ideal (the sleeping time shared by the ranks).
# 2. The real model, the same small quasi-static sweep serially (1 and 2 OpenMP threads) and on 2 ranks
#    of one thread (both cores free).
# Writes docs/data/sweep_dispatch_mpi.csv and docs/data/sweep_mpi_two_ranks.csv; PARTS="dispatch real"
# picks the parts (both by default).
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
POINTS=${POINTS:-128}
EVAL_MS=${EVAL_MS:-50}
PARTS=${PARTS:-dispatch real}
out=docs/data/sweep_dispatch_mpi.csv
if [[ $PARTS == *dispatch* ]]; then
echo "ranks,points,evaluations,wall_s,ideal_s,efficiency" > "$out"
for np in 1 2 4 8 16 32; do
  db=$(mktemp -u /tmp/dispatch_XXXX.sqlite)
  mpirun --oversubscribe -np "$np" build/bench/sweep_dispatch_mpi --points "$POINTS" --eval-ms "$EVAL_MS" --db "$db" \
    | tee -a "$out"
  rm -f "$db" "$db-wal" "$db-shm"
done
fi
[[ $PARTS == *real* ]] || exit 0

grid="t_um=3.0,3.6 w_um=2.1:3.0:0.3"
sweep=(sweep --config data/scenes/wu2015.toml --method quasi-static --equilibrium-solver lbfgs --d-over-r0 0.2
       --dp-step-pa 2 --tol 1e-3 --grid "$grid")
two=docs/data/sweep_mpi_two_ranks.csv
echo "how,ranks,threads_per_rank,points,wall_s" > "$two"
for how in serial serial_2_threads mpi; do
  db=$(mktemp -u /tmp/two_ranks_XXXX.sqlite)
  t0=$(date +%s.%N)
  case $how in
    serial) build/pcrit "${sweep[@]}" --db "$db" > /dev/null 2>&1; np=1; th=1 ;;
    serial_2_threads) OMP_NUM_THREADS=2 build/pcrit "${sweep[@]}" --db "$db" > /dev/null 2>&1; np=1; th=2 ;;
    mpi) mpirun --oversubscribe -np 2 build/pcrit "${sweep[@]}" --db "$db" > /dev/null 2>&1; np=2; th=1 ;;
  esac
  t1=$(date +%s.%N)
  awk -v h="$how" -v n="$np" -v t="$th" -v a="$t0" -v b="$t1" 'BEGIN { printf "%s,%d,%d,8,%.1f\n", h, n, t, b - a }' \
    | tee -a "$two"
  rm -f "$db" "$db-wal" "$db-shm"
done
