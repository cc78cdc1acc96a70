#!/usr/bin/env bash
# What moves the quasi-static ΔP_c at the paper's point: the membrane–wall film r_c, k_d, k_v and κ, one at a time, at d = 0.2 R0.
# The paper's point (Wu et al. 2015; data/scenes/wu2015.toml) with the membrane model of
# docs/model.md: the default run, then one option changed per case: the local-area and volume
# penalty moduli k_d, k_v (Eqs. (4), (5); ×/÷ 10 around their defaults 100 G_s and 1000 G_s/R0), no
# bending (κ = 0, default 2e-19 J) and the largest range r_c of the membrane–wall repulsion, i.e.
# the film between membrane and wall (0.3 and 0.05 µm around the default 0.1 µm). Every run is done
# again (--no-cache), so the wall times are real.
# Usage: bench/quasi_static_sensitivity.sh [D_OVER_R0]   (default 0.2; OMP_NUM_THREADS default 1)
# Writes docs/data/quasi_static_sensitivity.csv (docs/data/quasi_static_sensitivity_d<D>.csv at another
# D_OVER_R0): case,option,value,dp_c_pa,bracket_lo_pa,bracket_hi_pa,wall_s; each run's JSON is in
# build/quasi_static_sensitivity/.
set -euo pipefail
cd "$(dirname "$0")/.."
d=${1:-0.2}
if [ "$d" = 0.2 ]; then csv=docs/data/quasi_static_sensitivity.csv; else csv=docs/data/quasi_static_sensitivity_d$d.csv; fi
out=build/quasi_static_sensitivity
mkdir -p docs/data "$out"
# name:option:value (the default run has neither)
cases="default:: kd10:--kd-over-gs:10 kd1000:--kd-over-gs:1000 kv100:--kv-over-gs-per-r0:100
kv10000:--kv-over-gs-per-r0:10000 kappa0:--kappa-j:0 wallrange0.3:--wall-range-max-um:0.3
wallrange0.05:--wall-range-max-um:0.05"
echo "case,option,value,dp_c_pa,bracket_lo_pa,bracket_hi_pa,wall_s,error_pa" > "$csv"
for c in $cases; do
  IFS=: read -r name option value <<< "$c"
  json=$out/d${d}_$name.json
  extra=()
  [ -n "$option" ] && extra=("$option" "$value")
  rm -f "$json"  # a failed run leaves its row empty rather than an older run's numbers
  OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} ./build/pcrit critical --config data/scenes/wu2015.toml --method quasi-static \
    --dp-step-pa 2 --tol 0.02 --no-cache --d-over-r0 "$d" --json "$json" ${extra[@]+"${extra[@]}"} ||
    echo "quasi_static_sensitivity: case $name: pcrit critical exited with status $?" >&2
  python3 bench/critical_json_row.py "$json" "$name" "$option" "$value" >> "$csv"
done
cat "$csv"
