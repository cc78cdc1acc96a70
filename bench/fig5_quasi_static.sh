#!/usr/bin/env bash
# Paper Fig. 5 with the quasi-static membrane model: ΔP_c against the pore width w, as a CSV and a plot.
# w ∈ {1.8 … 3.0} µm for T ∈ {3.0, 3.6} µm at G_s = 5 µN/m, κ = 2e-19 J.
# Usage: bench/fig5_quasi_static.sh [D_OVER_R0]
# Resumable (SQLite in build/); PLOT_ONLY=1 redraws from the CSV; writes
# docs/data/fig5_quasi_static_d<D>.csv and docs/img/fig5_quasi_static_d<D>.png.
set -euo pipefail
cd "$(dirname "$0")/.."
d=${1:-0.15}
mkdir -p docs/data docs/img
csv=docs/data/fig5_quasi_static_d$d.csv
[ -n "${PLOT_ONLY:-}" ] || OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} ./build/pcrit sweep --config data/scenes/wu2015.toml --method quasi-static \
  --d-over-r0 "$d" --dp-step-pa 2 --tol 0.02 --grid "t_um=3.0,3.6 w_um=1.8:3.0:0.3" \
  --db build/fig5_quasi_static.sqlite --csv "$csv" --json "docs/data/fig5_quasi_static_d$d.json"
gnuplot <<GP
set terminal pngcairo size 900,600
set output "docs/img/fig5_quasi_static_d$d.png"
set datafile separator ","
set xlabel "w [µm]"; set ylabel "ΔP_c [Pa]"
set title "ΔP_c (quasi-static membrane model, d = $d R0; G_s = 5 µN/m, κ = 2e-19 J)"
set logscale y; set key right top; set grid
plot "$csv" using (\$1 == 3.0 ? \$2 : 1/0):3:4:5 skip 1 with yerrorlines lw 2 pt 7 title "T = 3.0 µm", \
     "$csv" using (\$1 == 3.6 ? \$2 : 1/0):3:4:5 skip 1 with yerrorlines lw 2 pt 5 title "T = 3.6 µm", \
     "-" using 1:2 with points pt 9 ps 2 title "paper, T = 3, w = 2.4 µm (4.56 Pa)"
2.4,4.56
e
GP
echo "wrote $csv and docs/img/fig5_quasi_static_d$d.png"
