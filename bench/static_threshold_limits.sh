#!/usr/bin/env bash
# Static threshold of the sealed-pressure potential (L-BFGS) at the paper's point against the film r_c, k_d, k_v and the wall's stiffness, one at a time.
# Usage: [REPLICAS=N] [CSV=F] bench/static_threshold_limits.sh [D_OVER_R0 (0.15)] → docs/data/static_threshold_limits.csv
# (columns option,value,dp_c_pa,bracket_lo_pa,bracket_hi_pa,wall_s,error_pa; one thread, tol 1e-3, 2 Pa loading steps;
# with N mesh turns, dp_c_pa is their mean and error_pa its standard error). Resumable: a row already in the CSV is
# not run again (remove the CSV to run them all).
set -euo pipefail
cd "$(dirname "$0")/.."
d=${1:-0.15}
out=build/static_threshold_limits
csv=${CSV:-docs/data/static_threshold_limits.csv}
mkdir -p "$out" docs/data
cases="--wall-range-max-um:0.3 --wall-range-max-um:0.2 --wall-range-max-um:0.1 --wall-range-max-um:0.05
--wall-range-max-um:0.03 --wall-range-max-um:0.02 --wall-range-max-um:0.01 --kd-over-gs:10 --kd-over-gs:100 --kd-over-gs:1000 --kd-over-gs:10000 --kd-over-gs:100000
--kv-over-gs-per-r0:100 --kv-over-gs-per-r0:1000 --kv-over-gs-per-r0:10000 --kv-over-gs-per-r0:100000
--wall-load-over-gs-per-r0:50 --wall-load-over-gs-per-r0:200 --wall-load-over-gs-per-r0:800 --wall-load-over-gs-per-r0:3200"
[ -f "$csv" ] || echo "option,value,dp_c_pa,bracket_lo_pa,bracket_hi_pa,wall_s,error_pa" > "$csv"
for c in $cases; do
  IFS=: read -r option value <<< "$c"
  grep -q "^$option,$value," "$csv" && continue
  json=$out/d${d}${option}_$value.json
  rm -f "$json"
  OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} "${PCRIT:-build/pcrit}" critical --config data/scenes/wu2015.toml --method quasi-static \
    --equilibrium-solver lbfgs --dp-step-pa 2 --tol 1e-3 --no-cache --d-over-r0 "$d" --replicas "${REPLICAS:-1}" "$option" "$value" \
    --json "$json" > /dev/null || echo "static_threshold_limits: $option $value: pcrit exited with status $?" >&2
  python3 bench/critical_json_row.py "$json" "$option" "$value" >> "$csv"
  tail -1 "$csv"
done
