#!/usr/bin/env bash
# Error against run time of the quasi-static ΔP_c at the paper's point (Wu et al. 2015), as a plot.
# d/R0 from 0.3 down to 0.12 at two bisection tolerances, each tolerance in its own database so that
# no run is served from the other's cache (wall times are real). Usage: bench/quasi_static_convergence.sh
# Writes docs/data/quasi_static_convergence_tol<TOL>.csv and docs/img/quasi_static_error_vs_time.png.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p docs/data docs/img
for tol in 0.05 0.02; do
  OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} ./build/pcrit sweep --config data/scenes/wu2015.toml --method quasi-static \
    --dp-step-pa 2 --tol $tol --grid "d_over_r0=0.3,0.25,0.2,0.15,0.12" \
    --db build/quasi_static_convergence_tol$tol.sqlite --csv docs/data/quasi_static_convergence_tol$tol.csv
done
# Error against the finest run at the tighter tolerance.
ref=$(awk -F, 'NR > 1 && $1 == 0.12 {print $2}' docs/data/quasi_static_convergence_tol0.02.csv)
gnuplot <<GP
set terminal pngcairo size 900,600
set output "docs/img/quasi_static_error_vs_time.png"
set datafile separator ","
set xlabel "wall time of one ΔP_c [s] (one thread)"; set ylabel "|ΔP_c − ΔP_c(d = 0.12 R0, tol 0.02)| / ΔP_c(ref)"
set logscale xy; set grid; set key left bottom
set title "Quasi-static ΔP_c at the paper's point: error against run time (labels: d/R0)"
plot "docs/data/quasi_static_convergence_tol0.05.csv" using 8:(abs(\$2 - $ref) / $ref):1 skip 1 with labels offset 1,1 notitle, \
     "" using 8:(abs(\$2 - $ref) / $ref) skip 1 with linespoints pt 7 title "tol 0.05", \
     "docs/data/quasi_static_convergence_tol0.02.csv" using 8:(abs(\$2 - $ref) / $ref) skip 1 with linespoints pt 5 title "tol 0.02"
GP
echo "reference ΔP_c(d = 0.12 R0, tol 0.02) = $ref Pa"
