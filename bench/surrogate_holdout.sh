#!/usr/bin/env bash
# Interpolation error of the shipped quasi-static surrogate table against held-back points, as a CSV.
# ΔP_c computed directly (`pcrit critical --method quasi-static`, same resolution and options as the
# table) at points off the table's nodes, against `pcrit predict --model surrogate` there.
# Usage: bench/surrogate_holdout.sh [TABLE]   Writes docs/data/surrogate_holdout.csv.
set -euo pipefail
cd "$(dirname "$0")/.."
table=${1:-data/surrogate/quasi_static_d02.csv}
out=docs/data/surrogate_holdout.csv
mkdir -p docs/data build/holdout
echo "t_um,w_um,kappa_j,dp_c_direct_pa,dp_c_surrogate_pa,rel_error,wall_s" > $out
# T, w off every node; κ on the middle node and between nodes.
for p in "2.8 1.85 2e-19" "3.2 2.45 2e-19" "3.7 3.05 2e-19" "2.8 2.75 1e-19" "3.2 2.15 4e-19" "3.7 1.95 4e-19"; do
  set -- $p
  j=build/holdout/t$1_w$2_k$3.json
  OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} ./build/pcrit critical --config data/scenes/wu2015.toml --method quasi-static \
    --equilibrium-solver fire --tip-radius-um 0 --replicas 1 --d-over-r0 0.2 --dp-step-pa 2 --tol 0.02 \
    --t-um $1 --w-um $2 --kappa-j $3 \
    --db build/holdout/holdout.sqlite --json $j > /dev/null
  direct=$(python3 -c "import json; print(json.load(open('$j'))['dp_c_pa'])")
  wall=$(python3 -c "import json; print(json.load(open('$j'))['wall_s'])")
  sur=$(./build/pcrit predict --model surrogate --table $table --t-um $1 --w-um $2 --gs-n-per-m 5e-6 --kappa-j $3 \
        --json build/holdout/pred.json > /dev/null && python3 -c "import json; print(json.load(open('build/holdout/pred.json'))['dp_c_pa'])")
  python3 -c "print('$1,$2,$3,%.4f,%.4f,%.4f,%.1f' % ($direct, $sur, ($sur - $direct) / $direct, $wall))" >> $out
  tail -1 $out
done
