#!/bin/sh
# What a censored node (docs/model.md, "Censored nodes") does to the jobs a lab runs, on the
# SYNTHETIC stand-in table with its tight corner node (T 2.6, w 1.7 µm) censored on every κ̂ slice,
# as the coupled SPH column's corner is ("no passage without lysis", docs/results.md, session 18).
# Writes into docs/data/session19/ (or OUT): the censored table, design JSONs with and without the
# censoring, the fit of the synthetic example data and iso-stiffness curves at T = 2.6 µm.
# Usage: [PCRIT=build/pcrit] [OUT=dir] bench/censored_demo.sh
set -eu
cd "$(dirname "$0")/.."
PCRIT=${PCRIT:-build/pcrit}
OUT=${OUT:-docs/data/session19}
mkdir -p "$OUT"
plain=data/surrogate/standin_synthetic.csv
table=$OUT/standin_corner_censored.csv
# The stand-in's nodes, with a censored column: 1 at the smallest T/R0 and w/R0.
python3 - "$plain" "$table" <<'EOF'
import sys
src, dst = sys.argv[1], sys.argv[2]
lines = open(src).read().splitlines()
rows = [l for l in lines if l and not l.startswith('#')][1:]
t_min = min(float(r.split(',')[0]) for r in rows)
w_min = min(float(r.split(',')[1]) for r in rows)
with open(dst, 'w') as out:
    for l in lines:
        if l.startswith('#'):
            if l.startswith('# command:'):
                l = '# command: bench/censored_demo.sh (the stand-in table with its T 2.6, w 1.7 um node censored)'
            out.write(l + '\n')
        elif l.startswith('t_over_r0'):
            out.write(l + ',censored\n')
        elif l:
            t, w = (float(x) for x in l.split(',')[:2])
            out.write(l + (',1' if (t, w) == (t_min, w_min) else ',0') + '\n')
EOF
# A subtle stiffening (6.5 vs 5.3 µN/m, CV 5 %): on the plain stand-in its best design lies in the
# corner cell (docs/results.md, calibration worked example).
for name in plain censored; do
  t=$plain
  [ "$name" = censored ] && t=$table
  "$PCRIT" design --model surrogate --table "$t" --healthy-gs 5.3e-6 --stiff-gs 6.5e-6 --spread-cv 0.05 \
    --t-range 2.6 4.0 --w-range 1.7 3.2 --max-dp-pa 30 --json "$OUT/design_subtle_$name.json" \
    --png "$OUT/design_subtle_$name.png"
done
"$PCRIT" predict --model surrogate --table "$table" --t-um 2.7 --w-um 1.75 --gs-n-per-m 6.5e-6 --kappa-j 2e-19 \
  --json "$OUT/predict_corner.json"
"$PCRIT" fit --data data/measured/synthetic_example.csv --model surrogate --table "$table" --method both \
  --json "$OUT/fit_censored.json" 2> "$OUT/fit_censored.stderr"
"$PCRIT" isostiffness --model surrogate --table "$table" --t-um 2.6 --gs-list 5.3e-6 16e-6 21e-6 --n-w 31 \
  --csv "$OUT/isostiffness_t2.6_censored.csv" --png "$OUT/isostiffness_t2.6_censored.png" --json "$OUT/isostiffness.json"
