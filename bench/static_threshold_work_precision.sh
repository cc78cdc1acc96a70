#!/usr/bin/env bash
# Work-precision of the static threshold: |ΔP_c(d) − limit| / limit against wall time, one mesh orientation
# (docs/data/static_threshold_ladder.csv) and the mean of five turns (docs/data/static_threshold_replica_means.csv),
# the limit being each pore's five-turn mean at the finest d both files hold (d = 0.1 R0).
# Usage: bench/static_threshold_work_precision.sh (after bench/static_threshold_ladder.sh and
# bench/static_threshold_replicas.sh) → docs/data/static_threshold_work_precision.csv, docs/img/static_threshold_work_precision.png
set -euo pipefail
cd "$(dirname "$0")/.."
csv=docs/data/static_threshold_work_precision.csv
python3 - "$csv" <<'PY'
import csv, sys
out = sys.argv[1]
means = list(csv.DictReader(open("docs/data/static_threshold_replica_means.csv")))
ladder = list(csv.DictReader(open("docs/data/static_threshold_ladder.csv")))
pore = lambda r: (r["t_um"], r["w_um"])
limit = {}
for r in means:
    if r["d_over_r0"] == "0.1":
        limit[pore(r)] = (float(r["mean_pa"]), float(r["error_pa"]))
with open(out, "w") as f:
    f.write("t_um,w_um,d_over_r0,kind,dp_c_pa,limit_pa,limit_error_pa,relative_error,wall_s\n")
    rows = [(r, "one turn", r["dp_c_pa"]) for r in ladder]
    rows += sorted([(r, "five turns", r["mean_pa"]) for r in means], key=lambda x: list(limit).index(pore(x[0])))
    for r, kind, v in rows:
        if pore(r) not in limit or not v or (kind == "five turns" and r["d_over_r0"] == "0.1"):
            continue
        lim, err = limit[pore(r)]
        f.write(f"{r['t_um']},{r['w_um']},{r['d_over_r0']},{kind},{v},{lim!r},{err!r},{abs(float(v) - lim) / lim!r},{r['wall_s']}\n")
PY
gnuplot <<GP
set terminal pngcairo size 1100,600
set output "docs/img/static_threshold_work_precision.png"
set datafile separator ","
set xlabel "wall time for one ΔP_c [s], one thread"; set ylabel "|ΔP_c(d) − limit| / limit"
set title "Static threshold: error against cost (limit: five turns at d = 0.1 R0; labels d/R0)"
set logscale xy; set grid; set key outside right top
sel(t, w, k) = (stringcolumn(1) eq t && stringcolumn(2) eq w && stringcolumn(4) eq k)
plot for [p in "3.0:2.4 3.0:1.8 3.6:3.0"] "$csv" using (sel(p[1:3], p[5:7], "one turn") ? \$9 : 1/0):(\$8 > 1e-4 ? \$8 : 1e-4) \
       skip 1 with linespoints pt 6 title "one turn, T:w = ".p, \
     for [p in "3.0:2.4 3.0:1.8 3.6:3.0"] "$csv" using (sel(p[1:3], p[5:7], "five turns") ? \$9 : 1/0):(\$8 > 1e-4 ? \$8 : 1e-4) \
       skip 1 with linespoints pt 7 lw 2 title "five turns, T:w = ".p, \
     "$csv" using 9:(\$8 > 1e-4 ? \$8 : 1e-4):3 skip 1 with labels offset 0,0.8 font ",8" notitle, \
     0.02 with lines dt 2 lc rgb "black" title "2 %"
GP
echo "wrote $csv and docs/img/static_threshold_work_precision.png"
