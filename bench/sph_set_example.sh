#!/usr/bin/env bash
# The calibration worked example on both coupled SPH tables as one model: fits, design, iso-stiffness.
# The d = 0.2 R0 narrow-pore column (w 1.7–2.0 µm) beside the d = 0.3 R0 table (w 2.4–3.2 µm), so
# that the whole box T 2.6–4.0 × w 1.7–3.2 µm is answered (docs/results.md). SYNTHETIC data drawn
# from the set, the fits with model error, the Young–Laplace comparison, a design over the whole
# box and iso-stiffness curves across the seam. Each query is answered by one table, never a blend
# (docs/model.md, "Tables of different resolution"); w 2.0–2.4 µm lies between the tables and is
# answered clamped, with a warning.
# Usage: [OUT=docs/data/sph_set_example] [MODEL_CV=0.17] bench/sph_set_example.sh [build/pcrit]
# MODEL_CV: the band of single-run outcomes around ΔP_c at d = 0.3 R0 (± 15–16 %, docs/model.md) and the
# surrogate's error between the nodes (9.0 % rms at 8 off-node points, docs/results.md), in quadrature.
set -euo pipefail
cd "$(dirname "$0")/.."
PCRIT=${1:-build/pcrit}
OUT=${OUT:-docs/data/sph_set_example}
MODEL_CV=${MODEL_CV:-0.17}
NARROW=data/surrogate/sph_d02_narrow.csv
WIDE=data/surrogate/sph_d03.csv
TABLES=(--table "$WIDE" --table "$NARROW")
T_RANGE="2.6 4.0"
W_RANGE="1.7 3.2"
mkdir -p "$OUT"
set -x
"$PCRIT" predict --table "$NARROW" --check-table --json "$OUT/holdout_narrow.json"
TABLE="$WIDE $NARROW" CELL_GROUPS="healthy:5.3e-6 ring:16e-6" SOURCE="synthetic SPH d0.2+d0.3" T_RANGE="$T_RANGE" \
  W_RANGE="$W_RANGE" bench/make_synthetic_measurements.sh "$PCRIT" "$OUT/synthetic.csv" 2> "$OUT/synthetic.log"
"$PCRIT" fit --data "$OUT/synthetic.csv" --model surrogate "${TABLES[@]}" --method both --model-cv "$MODEL_CV" \
  --json "$OUT/fit.json" --png "$OUT/fit.png" > "$OUT/fit.log" 2>&1
# The design over the whole box, then inside each table's own w range (the whole box's optimum may lie in
# the gap between them, where the model only clamps; `pcrit design` warns then).
for box in "all:$W_RANGE" "narrow:1.7 2.0" "wide:2.4 3.2"; do
  name=${box%%:*}
  # shellcheck disable=SC2086  # the ranges are two words each
  "$PCRIT" design --model surrogate "${TABLES[@]}" --healthy-gs 5.3e-6 --stiff-gs 16e-6 --spread-cv 0.1 \
    --t-range $T_RANGE --w-range ${box#*:} --max-dp-pa 30 --json "$OUT/design_$name.json" --png "$OUT/design_$name.png" \
    > "$OUT/design_$name.log" 2>&1
done
for t in 3.3 4.0; do
  # shellcheck disable=SC2086
  "$PCRIT" isostiffness --model surrogate "${TABLES[@]}" --t-um $t --gs-list 5.3e-6 16e-6 --w-range $W_RANGE --n-w 16 \
    --csv "$OUT/isostiffness_t$t.csv" --json "$OUT/isostiffness_t$t.json" --png "$OUT/isostiffness_t$t.png" \
    > "$OUT/isostiffness_t$t.log" 2>&1
done
