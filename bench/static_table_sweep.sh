#!/usr/bin/env bash
# The default ΔP_c table: the static threshold (L-BFGS, the default scene's rounded tip and 5 nm film, d = D R0,
# 0.2 by default, tol 1e-3, 2 Pa loading steps) at every node of T × w × κ, each node with the cell's mesh in five
# turns (0°, 18°, … 72°), two MPI ranks of one thread. Resumable: rerun the same command with the same binary.
# Usage: bench/static_table_sweep.sh → data/sweeps/static_table.sqlite (runs), build/static_table/points.csv;
# then `pcrit table --db data/sweeps/static_table.sqlite --out data/surrogate/static_d02.csv`.
# PCRIT= picks the binary, NP= the ranks, DB= the store, GRID= the grid (the table's by default), D= d/R0.
set -euo pipefail
cd "$(dirname "$0")/.."
PCRIT=${PCRIT:-build/pcrit}
NP=${NP:-2}
db=${DB:-data/sweeps/static_table.sqlite}
grid=${GRID:-"cell_turn_deg=0,18,36,54,72 kappa_j=0.15e-19,0.6e-19,2.4e-19,9.6e-19 t_um=2.6,2.9,3.2,3.5,3.85,4.2 w_um=1.5,1.8,2.1,2.4,2.7,3.0,3.4"}
[[ $EUID -eq 0 ]] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p build/static_table "$(dirname "$db")"
mpirun -np "$NP" "$PCRIT" sweep --config data/scenes/wu2015.toml --method quasi-static --d-over-r0 "${D:-0.2}" --dp-step-pa 2 --tol 1e-3 \
  --threads 1 --grid "$grid" --db "$db" --csv "${CSV:-build/static_table/points.csv}" \
  --json "${JSON:-build/static_table/points.json}"
