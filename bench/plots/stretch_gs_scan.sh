#!/usr/bin/env bash
# RMS distance of `pcrit stretch` from the Mills et al. (2004) optical-tweezers means, for a range of G_s.
# With the initial bending reference; over the small forces (< 70 pN) and over all measured forces.
# Run from the repository root after building build/pcrit. Prints one line per G_s.
set -euo pipefail
csv=data/reference/mills2004_stretch.csv
forces=$(awk -F, '!/^#/ && !/^force/ && $1 > 0 {printf "%s%s", sep, $1; sep=","}' "$csv")
for gs in 4e-6 5e-6 6e-6 7e-6 8e-6 10e-6; do
  ./build/pcrit stretch --config data/scenes/stretch.toml --bending-reference initial --gs-n-per-m "$gs" \
    --forces-pn "$forces" --json /tmp/pcrit_gs_scan.json > /dev/null
  python3 - "$gs" "$csv" <<'PY'
import json, sys, math
gs, csv = float(sys.argv[1]), sys.argv[2]
rows = [l.split(",") for l in open(csv) if l[0].isdigit()]
rows = [list(map(float, r)) for r in rows if float(r[0]) > 0]
pts = json.load(open("/tmp/pcrit_gs_scan.json"))["points"]
lo = [(p["axial_um"] - r[2]) ** 2 + (p["transverse_um"] - r[1]) ** 2 for p, r in zip(pts, rows) if r[0] < 70]
al = [(p["axial_um"] - r[2]) ** 2 + (p["transverse_um"] - r[1]) ** 2 for p, r in zip(pts, rows)]
print(f"G_s = {gs*1e6:4.1f} uN/m  rms(F < 70 pN) = {math.sqrt(sum(lo)/(2*len(lo))):.3f} um  "
      f"rms(all) = {math.sqrt(sum(al)/(2*len(al))):.3f} um  axial(192.7 pN) = {pts[-1]['axial_um']:.2f} um")
PY
done
