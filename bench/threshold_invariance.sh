#!/bin/sh
# Issue 5: do the viscosity ratio and the density scale change the outcome near the threshold?
# At the paper's pore (T 3, w 2.4 µm, κ 2e-19 J) with the coarse SPH table's options (d = 0.3 R0,
# bench/sph_table_options.sh), under the 100 τ_cell blocked window (session 25), main's binary blocks at
# 7.1 Pa and passes at 7.49 Pa (docs/results.md), so those are the default pressures: one run on each
# side of the base threshold. (Session 24 used 8.239 and 9.0 Pa, bracketed under the old 20 τ window.)
# Each pressure runs four ways, one thing changed at a time:
#   base       μ_in = μ_out = 1.2 mPa·s, density scale 7.5 (the table's)
#   muin6      μ_in = 6 mPa·s (viscosity ratio 5, the scene default)
#   density15  density scale 15 (× 2)
#   density3.75  density scale 3.75 (÷ 2; session 26: under 100 τ it blocked where the base passes, under 300 τ it passed)
# Two runs at a time, one thread each; a run whose summary exists is not run again. Writes
# OUT/<variant>_dp<P>/ (trajectory, summary, log) and OUT/threshold_invariance.csv.
# WINDOW: the blocked window [τ_cell] (session 27: under 1000 τ density15 passes 6.75 Pa after resting
# 1 s; give T_MAX ≥ 2.5 s with it). VARIANTS: which of the four to run.
# Usage: [PCRIT=build/pcrit] [OUT=dir] [DPS="7.1 7.49"] [WINDOW=100] [T_MAX=1.5]
#        [VARIANTS="base muin6 density15 density3.75"] bench/threshold_invariance.sh
set -eu
cd "$(dirname "$0")/.."
PCRIT=${PCRIT:-build/pcrit}
OUT=${OUT:-build/threshold_invariance}
DPS=${DPS:-"7.1 7.49"}
WINDOW=${WINDOW:-100}
T_MAX=${T_MAX:-1.5}
VARIANTS=${VARIANTS:-"base muin6 density15 density3.75"}
mkdir -p "$OUT"
run() {  # variant dp extra options…
  v=$1 dp=$2
  shift 2
  dir="$OUT/${v}_dp$dp"
  if [ -f "$dir/summary.json" ]; then return 0; fi
  mkdir -p "$dir"
  # t_max 1.5 s: μ_in × 5 slows the deformation in the taper and makes the blocked window 0.47 s.
  OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE "$PCRIT" simulate --config data/scenes/wu2015.toml \
    --d-over-r0 0.3 --t-max-s "$T_MAX" --block-window-over-tau "$WINDOW" --dp-pa "$dp" "$@" \
    --out "$dir" --json "$dir/summary.json" \
    > "$dir/log.txt" 2>&1 || echo "$v $dp: exit $?" >> "$OUT/failures.txt"
}
# Both pressures of one variant side by side (similar run times, so the cores stay busy).
variant() {  # name options…
  v=$1
  shift
  case " $VARIANTS " in *" $v "*) ;; *) return 0 ;; esac
  for dp in $DPS; do run "$v" "$dp" "$@" & done
  wait
}
variant base --mu-in-pa-s 1.2e-3 --density-scale 7.5
variant muin6 --mu-in-pa-s 6e-3 --density-scale 7.5
variant density15 --mu-in-pa-s 1.2e-3 --density-scale 15
variant density3.75 --mu-in-pa-s 1.2e-3 --density-scale 3.75
python3 bench/summarise_runs.py "$OUT" "$OUT/threshold_invariance.csv" '^(?P<variant>.+)_dp(?P<dp_pa>[^_]+)$'
