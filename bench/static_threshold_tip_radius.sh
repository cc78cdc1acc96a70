#!/usr/bin/env bash
# Static threshold at the paper's pore against the radius of the tip's rounded corner, mean of N mesh turns at two spacings.
# Usage: bench/static_threshold_tip_radius.sh ["R1 R2 …" (µm)] ["D1 D2 …"] [N] → docs/data/static_threshold_tip_radius.csv
# (columns tip_radius_um, then those of bench/static_threshold_replicas.sh's means; one thread, tol 1e-3).
set -euo pipefail
cd "$(dirname "$0")/.."
radii=${1:-"0 0.25 0.5 1.0 1.5"}
ds=${2:-"0.15 0.1"}
n=${3:-5}
csv=docs/data/static_threshold_tip_radius.csv
tmp=build/static_threshold_tip_radius
mkdir -p "$tmp"
echo "tip_radius_um,t_um,w_um,d_over_r0,replicas,converged,mean_pa,sd_pa,error_pa,wall_s" > "$csv"
for r in $radii; do
  POINTS=3.0:2.4 EXTRA="--tip-radius-um $r" CSV="$tmp/turns_$r.csv" MEANS="$tmp/means_$r.csv" \
    bench/static_threshold_replicas.sh "$ds" "$n" > /dev/null
  tail -n +2 "$tmp/means_$r.csv" | sed "s/^/$r,/" >> "$csv"
  tail -n +2 "$tmp/means_$r.csv" | sed "s/^/tip radius $r µm: /"
done
