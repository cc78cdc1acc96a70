#!/usr/bin/env bash
# The default table's interpolation error: the static threshold computed directly at points between its
# nodes, with the table's options and five mesh turns (bench/static_table_sweep.sh), each point a one-point
# sweep into its own store, so that `pcrit table` on the table's store never sees them.
# Usage: PCRIT=<the table's binary> bench/static_table_offnode.sh → data/sweeps/static_table_offnode.sqlite;
# then python3 bench/table_offnode_report.py data/sweeps/static_table_offnode.sqlite data/surrogate/static_d02.csv
# POINTS= "T:w:κ …" picks the points (µm, µm, J at G_s = 5 µN/m).
set -euo pipefail
cd "$(dirname "$0")/.."
points=${POINTS:-"3.0:2.4:2e-19 2.75:1.65:1e-19 2.75:2.55:4e-19 3.05:1.95:0.3e-19 3.35:2.25:2e-19 3.35:3.2:1.2e-19
  3.65:1.65:5e-19 3.65:2.85:0.3e-19 4.0:2.0:2e-19 4.0:3.2:6e-19 2.8:2.9:2e-19 3.3:1.7:2e-19 3.6:2.6:2e-19"}
for p in $points; do
  IFS=: read -r t w k <<< "$p"
  DB=${DB:-data/sweeps/static_table_offnode.sqlite} GRID="cell_turn_deg=0,18,36,54,72 kappa_j=$k t_um=$t w_um=$w" \
    CSV=build/static_table/offnode_T${t}_w${w}_k${k}.csv JSON=build/static_table/offnode_T${t}_w${w}_k${k}.json \
    bench/static_table_sweep.sh 2>&1 | tail -n 1
done
