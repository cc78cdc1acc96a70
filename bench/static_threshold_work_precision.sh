#!/usr/bin/env bash
# Work-precision of the static threshold: |ΔP_c(d) − limit| / limit against wall time, one mesh orientation
# (docs/data/static_threshold_ladder_film0.005.csv) and the mean of five turns
# (docs/data/static_threshold_replica_means_film0.005.csv), the limit being each pore's five-turn mean at LIMIT_D or, for
# LIMIT_D="D1 D2 …" (default "0.2 0.15 0.12 0.1 0.08"), those five-turn means weighted by their standard errors
# (the plateau in d).
# Usage: bench/static_threshold_work_precision.sh (after bench/static_threshold_ladder.sh and
# bench/static_threshold_replicas.sh) → docs/data/static_threshold_work_precision_film0.005.csv, docs/img/static_threshold_work_precision.png;
# LADDER, MEANS (the inputs), CSV, PNG (the outputs) and TITLE name other files and the figure.
set -euo pipefail
cd "$(dirname "$0")/.."
csv=${CSV:-docs/data/static_threshold_work_precision_film0.005.csv}
png=${PNG:-docs/img/static_threshold_work_precision.png}
limit_d=${LIMIT_D:-"0.2 0.15 0.12 0.1 0.08"}
limit_words="five turns at d = $limit_d R0"
if [[ "$limit_d" == *" "* ]]; then
  ds=($limit_d)
  limit_words="five turns, d/R0 = ${ds[0]}–${ds[-1]}"
fi
python3 - "$csv" "${MEANS:-docs/data/static_threshold_replica_means_film0.005.csv}" \
  "${LADDER:-docs/data/static_threshold_ladder_film0.005.csv}" \
  "$limit_d" <<'PY'
import csv, sys
out, limit_d = sys.argv[1], sys.argv[4]
means = list(csv.DictReader(open(sys.argv[2])))
ladder = list(csv.DictReader(open(sys.argv[3])))
pore = lambda r: (r["t_um"], r["w_um"])
limit_ds = limit_d.split()
weights = {}
for r in means:
    if r["d_over_r0"] in limit_ds:
        w = 1 / float(r["error_pa"]) ** 2
        a = weights.setdefault(pore(r), [0.0, 0.0])
        a[0] += w * float(r["mean_pa"])
        a[1] += w
limit = {p: (a[0] / a[1], a[1] ** -0.5) for p, a in weights.items()}
with open(out, "w") as f:
    f.write("t_um,w_um,d_over_r0,kind,dp_c_pa,limit_pa,limit_error_pa,relative_error,wall_s\n")
    rows = [(r, "one turn", r["dp_c_pa"]) for r in ladder]
    rows += sorted([(r, "five turns", r["mean_pa"]) for r in means], key=lambda x: list(limit).index(pore(x[0])))
    for r, kind, v in rows:
        if pore(r) not in limit or not v or (kind == "five turns" and limit_ds == [r["d_over_r0"]]):
            continue
        lim, err = limit[pore(r)]
        f.write(f"{r['t_um']},{r['w_um']},{r['d_over_r0']},{kind},{v},{lim!r},{err!r},{abs(float(v) - lim) / lim!r},{r['wall_s']}\n")
PY
gnuplot <<GP
set terminal pngcairo size 1100,600
set output "$png"
set datafile separator ","
set xlabel "wall time for one ΔP_c [s], one thread"; set ylabel "|ΔP_c(d) − limit| / limit"
set title "${TITLE:-Static threshold, 5 nm film}" . " (limit: $limit_words; labels: d/R0)"
set logscale xy; set grid; set key outside right top
sel(t, w, k) = (stringcolumn(1) eq t && stringcolumn(2) eq w && stringcolumn(4) eq k)
plot for [p in "3.0:2.4 3.0:1.8 3.6:3.0"] "$csv" using (sel(p[1:3], p[5:7], "one turn") ? \$9 : 1/0):(\$8 > 1e-4 ? \$8 : 1e-4) \
       skip 1 with linespoints pt 6 title "one turn, T:w = ".p, \
     for [p in "3.0:2.4 3.0:1.8 3.6:3.0"] "$csv" using (sel(p[1:3], p[5:7], "five turns") ? \$9 : 1/0):(\$8 > 1e-4 ? \$8 : 1e-4) \
       skip 1 with linespoints pt 7 lw 2 title "five turns, T:w = ".p, \
     "$csv" using 9:(\$8 > 1e-4 ? \$8 : 1e-4):3 skip 1 with labels offset 0,0.8 font ",8" notitle, \
     0.02 with lines dt 2 lc rgb "black" title "2 %"
GP
echo "wrote $csv and $png"
