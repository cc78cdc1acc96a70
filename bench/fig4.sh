#!/usr/bin/env bash
# Paper Fig. 4: the coupled run's centre trajectories x_c(t) and membrane snapshots at two pressures.
# The paper's ΔP = 6 Pa (passes in the paper) and 2.4 Pa (blocks), T = 3 µm, w = 2.4 µm. The
# paper's ΔP is read as half this model's (docs/model.md, "The paper's ΔP and this model's"), so
# the default pressures are 12 and 4.8 Pa. Usage: bench/fig4.sh D_OVER_R0 [extra pcrit options]
# DPS="16 6 2.4" picks the pressures [Pa] of this model (default "12 4.8"); RUN=0 only copies and plots the
# runs already in build/fig4_d<D><TAG>/dp<P>/ (e.g. made by hand with other options); TAG=_muin6
# names the outputs fig4_d<D>_muin6_*.
# Writes docs/data/fig4_d<D>_dp<P>.csv, docs/data/fig4_d<D>_dp<P>.json, docs/img/fig4_d<D>.png,
# docs/img/fig4_snapshots_d<D>.png.
set -euo pipefail
cd "$(dirname "$0")/.."
d=${1:-0.15}; shift || true
tag=${TAG:-}  # suffix of the output names, so a new set does not overwrite an older one
out=build/fig4_d$d$tag
dps=${DPS:-"12 4.8"}
mkdir -p "$out" docs/data docs/img
# gnuplot plot list: FORMAT (printf, %s = the pressure) once per pressure, then an empty series
# that swallows the trailing comma.
series() { for dp in $dps; do printf "$1, " "$dp" "$dp"; done; printf '1/0 notitle'; }
for dp in $dps; do
  if [ "${RUN:-1}" != 0 ]; then
    ./build/pcrit simulate --config data/scenes/wu2015.toml --d-over-r0 "$d" --dp-pa "$dp" "$@" \
      --out "$out/dp$dp" --vtk-every 40 --json "$out/dp$dp/summary.json"
  fi
  cp "$out/dp$dp/trajectory.csv" "docs/data/fig4_d${d}${tag}_dp${dp}.csv"
  # An interrupted run (Ctrl-C) keeps its trajectory but writes no summary.
  if [ -f "$out/dp$dp/summary.json" ]; then cp "$out/dp$dp/summary.json" "docs/data/fig4_d${d}${tag}_dp${dp}.json"; fi
done
gnuplot <<GP
set terminal pngcairo size 900,600
set output "docs/img/fig4_d$d$tag.png"
set datafile separator ","
set xlabel "t [s]"; set ylabel "x_c [µm]"
set title "Centre of mass, T = 3 µm, w = 2.4 µm, d = $d R0 (taper 12–24 µm, tip at 24 µm)"
set key left top
set arrow from graph 0, first 24 to graph 1, first 24 nohead dt 2
set arrow from graph 0, first 12 to graph 1, first 12 nohead dt 3
plot $(series "\"docs/data/fig4_d${d}${tag}_dp%s.csv\" using 1:2 skip 1 with lines lw 2 title \"ΔP = %s Pa\"")
GP
# Snapshots: last membrane frame of each run, seen from above (x, y) and from the side (x, z).
for dp in $dps; do
  last=$(ls "$out/dp$dp"/membrane_*.vtp 2>/dev/null | sort -V | tail -1 || true)
  if [ -n "$last" ]; then python3 bench/vtp_points.py "$last" > "$out/snap_dp$dp.dat"; else : > "$out/snap_dp$dp.dat"; fi
done
gnuplot <<GP
set terminal pngcairo size 1000,700
set output "docs/img/fig4_snapshots_d$d$tag.png"
set multiplot layout 2,1
set size ratio -1
set xrange [0:34]
set xlabel "x [µm]"
w=2.4; W=12.0; t=tan(14*pi/180)
set ylabel "y [µm]"; set title "final membrane, top view (walls: funnel outline)"
set yrange [-7:7]
# The runs first, so that they take the same colours as in the side view below.
plot $(series "\"$out/snap_dp%s.dat\" using 1:2 with points pt 7 ps 0.3 title \"ΔP = %s Pa\""), \
  (x<12 ? W/2 : (x<24 ? w/2+(24-x)*t : W/2)) with lines lc "black" notitle, \
  (x<12 ? -W/2 : (x<24 ? -w/2-(24-x)*t : -W/2)) with lines lc "black" notitle
set ylabel "z [µm]"; set title "side view (T = 3 µm)"
set yrange [-2.5:2.5]
set arrow from graph 0, first 1.5 to graph 1, first 1.5 nohead; set arrow from graph 0, first -1.5 to graph 1, first -1.5 nohead
plot $(series "\"$out/snap_dp%s.dat\" using 1:3 with points pt 7 ps 0.3 title \"ΔP = %s Pa\"")
unset multiplot
GP
echo "fig4: docs/img/fig4_d$d$tag.png docs/img/fig4_snapshots_d$d$tag.png"
