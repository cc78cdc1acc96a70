#!/usr/bin/env bash
# Paper Fig. 5 from the static threshold (L-BFGS, mean of N mesh turns ± its standard error): ΔP_c against the pore width w, as a CSV and a plot.
# w ∈ {1.8 … 3.0} µm for T ∈ {3.0, 3.6} µm at G_s = 5 µN/m, κ = 2e-19 J.
# Usage: bench/fig5_static_threshold.sh [D_OVER_R0] [N]; PLOT_ONLY=1 redraws from the CSV; writes
# docs/data/fig5_static_threshold_d<D>.csv (t_um,w_um,dp_c_pa,low_pa,high_pa,sd_pa,wall_s; low/high = mean ∓ standard error)
# and docs/img/fig5_static_threshold_d<D>.png.
set -euo pipefail
cd "$(dirname "$0")/.."
d=${1:-0.15}
n=${2:-5}
mkdir -p docs/data docs/img build/fig5_static_threshold
csv=docs/data/fig5_static_threshold_d$d.csv
if [ -z "${PLOT_ONLY:-}" ]; then
  echo "t_um,w_um,dp_c_pa,low_pa,high_pa,sd_pa,wall_s" > "$csv"
  for t in 3.0 3.6; do
    for w in 1.8 2.1 2.4 2.7 3.0; do
      json=build/fig5_static_threshold/t${t}_w${w}_d$d.json
      OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} ./build/pcrit critical --config data/scenes/wu2015.toml --method quasi-static \
        --equilibrium-solver lbfgs --d-over-r0 "$d" --dp-step-pa 2 --tol 1e-3 --replicas "$n" --no-cache \
        --t-um "$t" --w-um "$w" --json "$json" 2> /dev/null | tail -1
      python3 -c 'import json, sys
r = json.load(open(sys.argv[1]))
m, e = r["dp_c_pa"], r["dp_c_error_pa"]
print(",".join([sys.argv[2], sys.argv[3]] + [repr(v) for v in (m, m - e, m + e, r["replica_sd_pa"], r["wall_s"])]))' \
        "$json" "$t" "$w" >> "$csv"
    done
  done
fi
gnuplot <<GP
set terminal pngcairo size 900,600
set output "docs/img/fig5_static_threshold_d$d.png"
set datafile separator ","
set xlabel "w [µm]"; set ylabel "ΔP_c [Pa]"
set title "ΔP_c, static threshold (mean of $n mesh turns ± standard error), d = $d R0; G_s = 5 µN/m, κ = 2e-19 J"
set logscale y; set key right top; set grid
plot "$csv" using (\$1 == 3.0 ? \$2 : 1/0):3:4:5 skip 1 with yerrorlines lw 2 pt 7 title "T = 3.0 µm", \
     "$csv" using (\$1 == 3.6 ? \$2 : 1/0):3:4:5 skip 1 with yerrorlines lw 2 pt 5 title "T = 3.6 µm", \
     "-" using 1:2 with points pt 9 ps 2 title "paper, T = 3, w = 2.4 µm (4.56 Pa)"
2.4,4.56
e
GP
echo "wrote $csv and docs/img/fig5_static_threshold_d$d.png"
