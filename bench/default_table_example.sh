#!/usr/bin/env bash
# The calibration worked example on the default table (data/surrogate/static_d02.csv, built into pcrit):
# SYNTHETIC data drawn from it at the moduli of Suresh et al. 2005 (healthy 5.3, ring 16, trophozoite 21,
# schizont 53 µN/m; κ 2e-19 J) over the experimental range T 2.62–3.65 × w 1.7–3.07 µm, their fits beside
# Young–Laplace, designs that separate healthy cells from each stage over the table's whole box, and
# iso-stiffness curves. Each step's wall time is in its log (docs/results.md, "Worked example").
# Usage: [OUT=docs/data/default_table_example] bench/default_table_example.sh [build/pcrit]
set -euo pipefail
cd "$(dirname "$0")/.."
PCRIT=${1:-build/pcrit}
OUT=${OUT:-docs/data/default_table_example}
DATA=data/measured/synthetic_static.csv
T_RANGE="2.6 4.2"
W_RANGE="1.5 3.4"
mkdir -p "$OUT" docs/img
set -x
"$PCRIT" predict --check-table --json "$OUT/holdout.json" > "$OUT/holdout.log"
TABLE=data/surrogate/static_d02.csv CELL_GROUPS="healthy:5.3e-6 ring:16e-6 trophozoite:21e-6 schizont:53e-6" \
  SOURCE="synthetic static" T_RANGE="2.62 3.65" W_RANGE="1.7 3.07" bench/make_synthetic_measurements.sh "$PCRIT" "$DATA" \
  2> "$OUT/synthetic.log"
"$PCRIT" fit --data "$DATA" --method both --json "$OUT/fit.json" --png docs/img/calibration_fit_static.png \
  > "$OUT/fit.log" 2>&1
for stage in ring:16e-6 trophozoite:21e-6 schizont:53e-6; do
  name=${stage%%:*}
  # shellcheck disable=SC2086  # the ranges are two words each
  "$PCRIT" design --healthy-gs 5.3e-6 --stiff-gs "${stage#*:}" --spread-cv 0.1 --t-range $T_RANGE --w-range $W_RANGE \
    --max-dp-pa 30 --json "$OUT/design_$name.json" --png "docs/img/calibration_design_static_$name.png" \
    > "$OUT/design_$name.log" 2>&1
done
for t in 3.0 4.0; do
  # shellcheck disable=SC2086
  "$PCRIT" isostiffness --t-um $t --gs-list 5.3e-6 16e-6 21e-6 53e-6 --w-range $W_RANGE --n-w 39 \
    --csv "$OUT/isostiffness_t$t.csv" --json "$OUT/isostiffness_t$t.json" \
    --png "docs/img/calibration_isostiffness_static_t$t.png" > "$OUT/isostiffness_t$t.log" 2>&1
done
