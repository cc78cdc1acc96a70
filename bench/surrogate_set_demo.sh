#!/bin/sh
# Two tables of different resolution as one model (docs/model.md, "Tables of different resolution"),
# on real model data: the quasi-static tables at d = 0.2 R0 cut to w ≤ 2.3 µm (a "narrow" table,
# as the coupled SPH narrow column will be) beside the full d = 0.3 R0 table. Iso-stiffness curves
# at T = 3.0 µm from the set and from each table alone show where each answers and the step at the
# seam; a fit of the synthetic example data shows the fit's warning and points_per_table.
# Writes into docs/data/session20/ (or OUT). Usage: [PCRIT=build/pcrit] [OUT=dir] bench/surrogate_set_demo.sh
set -eu
cd "$(dirname "$0")/.."
PCRIT=${PCRIT:-build/pcrit}
OUT=${OUT:-docs/data/session20}
mkdir -p "$OUT"
fine=data/surrogate/quasi_static_d02.csv
coarse=data/surrogate/quasi_static_d03.csv
narrow=$OUT/quasi_static_d02_w1.7-2.3.csv
python3 - "$fine" "$narrow" <<'PY'
import sys
src, dst = sys.argv[1], sys.argv[2]
r0_um = 3.9
with open(dst, 'w') as out:
    for l in open(src).read().splitlines():
        if l.startswith('# command:'):
            l += ' ; cut to w <= 2.3 um by bench/surrogate_set_demo.sh'
        if l.startswith('#') or l.startswith('t_over_r0'):
            out.write(l + '\n')
        elif l and float(l.split(',')[1]) * r0_um <= 2.3 + 1e-6:
            out.write(l + '\n')
PY
iso() {  # iso NAME TABLE...
  name=$1
  shift
  tables=""
  for t in "$@"; do tables="$tables --table $t"; done
  # shellcheck disable=SC2086  # a word list of options
  "$PCRIT" isostiffness $tables --t-um 3.0 --kappa-j 2e-19 --gs-list 5.3e-6 --w-range 1.7 3.2 --n-w 16 \
    --csv "$OUT/iso_$name.csv" --json "$OUT/iso_$name.json" > "$OUT/iso_$name.log" 2>&1
}
iso set "$coarse" "$narrow"
iso d02 "$fine"
iso d03 "$coarse"
paste -d, "$OUT/iso_set.csv" "$OUT/iso_d02.csv" "$OUT/iso_d03.csv" | grep -v '^#' |
  awk -F, 'NR == 1 { print "w_um,set_pa,table_used,d02_pa,d03_pa"; next } { printf "%s,%s,%s,%s,%s\n", $1, $2, $3, $5, $7 }' \
  > "$OUT/iso_compare.csv"
gnuplot -e "set terminal pngcairo size 800,520; set output '$OUT/iso_compare.png'; set datafile separator ',';
  set key top right; set xlabel 'w [um]'; set ylabel 'dP_c [Pa] (quasi-static, T 3.0 um, G_s 5.3 uN/m, kappa 2e-19 J)';
  set logscale y; set grid; set arrow from 2.3, graph 0 to 2.3, graph 1 nohead dt 3;
  plot '$OUT/iso_compare.csv' every ::1 using 1:4 with linespoints dt 2 title 'd = 0.2 R0 table alone',
       '' every ::1 using 1:5 with linespoints dt 2 title 'd = 0.3 R0 table alone',
       '' every ::1 using 1:2 with lines lw 3 title 'the set (d = 0.2 R0 to w 2.3 um, then d = 0.3 R0)'"
"$PCRIT" fit --model surrogate --table "$coarse" --table "$narrow" --data data/measured/synthetic_example.csv \
  --method ceres --json "$OUT/fit_set.json" > "$OUT/fit_set.log" 2>&1
cat "$OUT/iso_compare.csv"
python3 -c "
import json; j = json.load(open('$OUT/fit_set.json'))
for g in j['groups']:
    print(g['group'], g['n_points'], 'G_s', g['gs_n_per_m'], g['points_per_table'])
    for w in g['warnings']:
        if 'different tables' in w: print('  warning:', w)
"
