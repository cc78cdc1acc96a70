#!/usr/bin/env bash
# Static threshold of the sealed-pressure potential (L-BFGS) against the mesh spacing d/R0, at the paper's point and a tight and a loose pore.
# Usage: bench/static_threshold_ladder.sh ["D1 D2 …"] → docs/data/static_threshold_ladder_film0.005.csv (the default 5 nm film)
# (columns t_um,w_um,d_over_r0,dp_c_pa,bracket_lo_pa,bracket_hi_pa,wall_s; one thread, tol 1e-3, 2 Pa loading steps).
# POINTS="T:w …", EXTRA (more options), CSV (another file), PCRIT (another binary).
set -euo pipefail
cd "$(dirname "$0")/.."
ds=${1:-"0.3 0.25 0.2 0.15 0.12 0.1 0.08"}
points=${POINTS:-"3.0:2.4 3.0:1.8 3.6:3.0"}
out=build/static_threshold_ladder
csv=${CSV:-docs/data/static_threshold_ladder_film0.005.csv}
mkdir -p "$out" "$(dirname "$csv")"
echo "t_um,w_um,d_over_r0,dp_c_pa,bracket_lo_pa,bracket_hi_pa,wall_s,error_pa" > "$csv"
for p in $points; do
  t=${p%%:*}; w=${p#*:}
  for d in $ds; do
    json=$out/t${t}_w${w}_d$d.json
    rm -f "$json"
    OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} "${PCRIT:-build/pcrit}" critical --config data/scenes/wu2015.toml --method quasi-static \
      --equilibrium-solver lbfgs --replicas 1 --dp-step-pa 2 --tol 1e-3 --no-cache --t-um "$t" --w-um "$w" --d-over-r0 "$d" \
      ${EXTRA:-} --json "$json" > /dev/null || echo "static_threshold_ladder: T $t, w $w, d $d: pcrit exited with status $?" >&2
    python3 bench/critical_json_row.py "$json" "$t" "$w" "$d" >> "$csv"
    tail -1 "$csv"
  done
done
