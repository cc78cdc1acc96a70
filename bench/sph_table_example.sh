#!/usr/bin/env bash
# The worked example on the coupled SPH table (issue 7; docs/results.md): the table from the sweep
# database, its hold-out error, SYNTHETIC data drawn from it, the fits with the table's threshold band as
# model error, the Young–Laplace comparison, a design and the iso-stiffness curves.
# Usage: [DB=data/sweeps/sph_d03.sqlite] [TABLE=data/surrogate/sph_d03.csv] [OUT=docs/data/sph_example]
#        [MODEL_CV=0.17] bench/sph_table_example.sh [build/pcrit]
# MODEL_CV: the band of single-run outcomes around ΔP_c at d = 0.3 R0 (± 15–16 %, docs/model.md) and the
# surrogate's error between the nodes (7.9 % rms at 8 off-node points, docs/results.md, session 16), in quadrature.
set -euo pipefail
cd "$(dirname "$0")/.."
PCRIT=${1:-build/pcrit}
DB=${DB:-data/sweeps/sph_d03.sqlite}
TABLE=${TABLE:-data/surrogate/sph_d03.csv}
OUT=${OUT:-docs/data/sph_example}
MODEL_CV=${MODEL_CV:-0.17}
mkdir -p "$OUT"
# The table's own w range (w ≥ 2 d at d = 0.3 R0); T as the grid.
W_RANGE="2.4 3.2"
T_RANGE="2.6 4.0"
set -x
"$PCRIT" table --db "$DB" --out "$TABLE" --json "$OUT/table.json"
"$PCRIT" predict --table "$TABLE" --check-table --json "$OUT/holdout.json"
TABLE="$TABLE" CELL_GROUPS="healthy:5.3e-6 ring:16e-6" SOURCE="synthetic SPH d0.3" T_RANGE="$T_RANGE" \
  W_RANGE="$W_RANGE" bench/make_synthetic_measurements.sh "$PCRIT" "$OUT/synthetic.csv"
"$PCRIT" fit --data "$OUT/synthetic.csv" --model surrogate --table "$TABLE" --method both --model-cv "$MODEL_CV" \
  --json "$OUT/fit.json" --png "$OUT/fit.png"
"$PCRIT" design --model surrogate --table "$TABLE" --healthy-gs 5.3e-6 --stiff-gs 16e-6 --spread-cv 0.1 \
  --t-range $T_RANGE --w-range $W_RANGE --max-dp-pa 30 --json "$OUT/design.json" --png "$OUT/design.png"
"$PCRIT" isostiffness --model surrogate --table "$TABLE" --t-um 3.3 --gs-list 5.3e-6 16e-6 --w-range $W_RANGE --n-w 17 \
  --csv "$OUT/isostiffness_t3.3.csv" --png "$OUT/isostiffness_t3.3.png"
