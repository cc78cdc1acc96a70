#!/bin/sh
# Issue 5: do the viscosity ratio and the density scale change the outcome near the threshold? (Session 24:
# the density scale does not beyond the band; the ratio 5 does, docs/results.md.)
# At the paper's pore (T 3, w 2.4 µm, κ 2e-19 J) with the coarse SPH table's options (d = 0.3 R0,
# bench/sph_table_options.sh) the table's binary bracketed ΔP_c = 7.86 Pa between a blocked 7.49 Pa
# and a passed 8.239 Pa (data/sweeps/sph_d03_offnode.sqlite; 8.988 Pa passed too). Main's binary
# blocks at 8.239 Pa as well (session 24), inside the ± 5–15 % band where single runs flip, so the
# default pressures are that blocked run and 9.0 Pa on the passing side.
# Each pressure runs three ways, one thing changed at a time:
#   base       μ_in = μ_out = 1.2 mPa·s, density scale 7.5 (the table's)
#   muin6      μ_in = 6 mPa·s (viscosity ratio 5, the scene default)
#   density15  density scale 15 (× 2)
# Two runs at a time, one thread each; a run whose summary exists is not run again. Writes
# OUT/<variant>_dp<P>/ (trajectory, summary, log) and OUT/threshold_invariance.csv.
# Usage: [PCRIT=build/pcrit] [OUT=dir] [DPS="8.239 9.0"] bench/threshold_invariance.sh
set -eu
cd "$(dirname "$0")/.."
PCRIT=${PCRIT:-build/pcrit}
OUT=${OUT:-build/threshold_invariance}
DPS=${DPS:-"8.239 9.0"}
mkdir -p "$OUT"
run() {  # variant dp extra options…
  v=$1 dp=$2
  shift 2
  dir="$OUT/${v}_dp$dp"
  if [ -f "$dir/summary.json" ]; then return 0; fi
  mkdir -p "$dir"
  # t_max 1.2 s: μ_in × 5 slows the deformation in the taper (a blocked run took 0.41 s at 6 Pa).
  OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE "$PCRIT" simulate --config data/scenes/wu2015.toml \
    --d-over-r0 0.3 --t-max-s 1.2 --dp-pa "$dp" "$@" --out "$dir" --json "$dir/summary.json" \
    > "$dir/log.txt" 2>&1 || echo "$v $dp: exit $?" >> "$OUT/failures.txt"
}
# Both pressures of one variant side by side (similar run times, so the cores stay busy).
variant() {  # name options…
  v=$1
  shift
  for dp in $DPS; do run "$v" "$dp" "$@" & done
  wait
}
variant base --mu-in-pa-s 1.2e-3 --density-scale 7.5
variant muin6 --mu-in-pa-s 6e-3 --density-scale 7.5
variant density15 --mu-in-pa-s 1.2e-3 --density-scale 15
python3 bench/summarise_runs.py "$OUT" "$OUT/threshold_invariance.csv" '^(?P<variant>.+)_dp(?P<dp_pa>[^_]+)$'
