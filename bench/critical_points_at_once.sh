#!/usr/bin/env bash
# One ΔP_c with one pressure at a time (one and two OpenMP threads) against two at once
# (`--points-at-once 2`, two processes of one thread): the static threshold with cold ramps, one mesh
# turn, d = 0.15 R0, tol 1e-3, on a machine with two free cores → docs/data/critical_points_at_once.csv.
# PCRIT (another binary), CSV (another file).
set -euo pipefail
cd "$(dirname "$0")/.."
pcrit=${PCRIT:-build/pcrit}
csv=${CSV:-docs/data/critical_points_at_once.csv}
out=build/critical_points_at_once
mkdir -p "$out"
echo "mode,threads,dp_c_pa,lo_pa,hi_pa,evaluations,wall_s" > "$csv"
run() {  # mode threads options…
  local mode=$1 threads=$2; shift 2
  OMP_NUM_THREADS=$threads "$pcrit" critical --config data/scenes/wu2015.toml --method quasi-static --d-over-r0 0.15 \
    --cold-ramp --replicas 1 --dp-step-pa 2 --tol 1e-3 --no-cache "$@" --json "$out/$mode$threads.json" 2> /dev/null | tail -1
  python3 - "$out/$mode$threads.json" "$mode" "$threads" >> "$csv" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
print(f"{sys.argv[2]},{sys.argv[3]},{j['dp_c_pa']!r},{j['bracket_pa'][0]!r},{j['bracket_pa'][1]!r},{len(j['evaluations'])},{j['wall_s']!r}")
PY
}
run one_at_a_time 1
run one_at_a_time 2
run two_at_once 1 --points-at-once 2
cat "$csv"
