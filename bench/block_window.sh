#!/bin/sh
# Issue 5, session 25: does the blocked verdict depend on the detector's window? At the paper's pore
# (T 3, w 2.4 µm, κ 2e-19 J), d = 0.3 R0, the SPH table's options (μ_in = μ_out = 1.2 mPa·s, density
# scale 7.5), each pressure runs with --block-window-over-tau W for each W in WINDOWS. Two runs at a
# time, one thread each; a run whose summary exists is not run again (RUN=0: only tabulate and plot).
# Writes OUT/dp<P>_w<W>/ (trajectory, summary, log), OUT/block_window.csv and OUT/block_window.png
# (x_c(t) of every run; runs that pass cross the tip at x = 24 µm).
# Usage: [PCRIT=build/pcrit] [OUT=dir] [DPS="6.0 6.75 7.49 8.239"] [WINDOWS="20 100"] bench/block_window.sh
set -eu
cd "$(dirname "$0")/.."
PCRIT=${PCRIT:-build/pcrit}
OUT=${OUT:-build/block_window}
DPS=${DPS:-"6.0 6.75 7.49 8.239"}
WINDOWS=${WINDOWS:-"20 100"}
mkdir -p "$OUT"
run() {  # dp window
  dir="$OUT/dp$1_w$2"
  if [ -f "$dir/summary.json" ] || [ "${RUN:-1}" = 0 ]; then return 0; fi
  mkdir -p "$dir"
  OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE "$PCRIT" simulate --config data/scenes/wu2015.toml \
    --d-over-r0 0.3 --mu-in-pa-s 1.2e-3 --density-scale 7.5 --t-max-s 2.0 --dp-pa "$1" \
    --block-window-over-tau "$2" --out "$dir" --json "$dir/summary.json" > "$dir/log.txt" 2>&1 ||
    echo "dp $1 window $2: exit $?" >> "$OUT/failures.txt"
}
n=0
for w in $WINDOWS; do
  for dp in $DPS; do
    run "$dp" "$w" &
    n=$((n + 1))
    if [ $((n % 2)) = 0 ]; then wait; fi
  done
done
wait
python3 bench/summarise_runs.py "$OUT" "$OUT/block_window.csv" '^dp(?P<dp_pa>[^_]+)_w(?P<window_over_tau>[0-9.]+)$'
plots=""
for d in "$OUT"/dp*_w*; do
  [ -f "$d/trajectory.csv" ] || continue
  name=$(basename "$d")
  label=$(echo "$name" | sed 's/^dp\(.*\)_w\(.*\)$/\1 Pa, \2 τ/')
  plots="$plots\"$d/trajectory.csv\" using 1:2 skip 1 with lines lw 2 title \"$label\", "
done
gnuplot <<GP
set terminal pngcairo size 900,600
set output "$OUT/block_window.png"
set datafile separator ","
set xlabel "t [s]"; set ylabel "x_c [µm]"
set title "Centre of mass, T = 3 µm, w = 2.4 µm, d = 0.3 R0: ΔP [Pa] and blocked window [τ]"
set key left top
set yrange [15:30]
set arrow from graph 0, first 24 to graph 1, first 24 nohead dt 2
plot $plots 1/0 notitle
GP
