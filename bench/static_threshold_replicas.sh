#!/usr/bin/env bash
# Static threshold (L-BFGS) with the cell's mesh in N orientations (`pcrit critical --replicas N`) against d/R0: the mesh's scatter and the replica mean.
# Usage: bench/static_threshold_replicas.sh ["D1 D2 …"] [N] → docs/data/static_threshold_replicas.csv (one row per replica)
# and docs/data/static_threshold_replica_means.csv (mean, sd, standard error, wall time); one thread, tol 1e-3, 2 Pa loading steps.
# POINTS="T:w …", EXTRA (more options), CSV and MEANS (other files), PCRIT (another binary).
set -euo pipefail
cd "$(dirname "$0")/.."
ds=${1:-"0.2 0.15 0.12 0.1"}
n=${2:-5}
points=${POINTS:-"3.0:2.4 3.0:1.8 3.6:3.0"}
out=build/static_threshold_replicas
csv=${CSV:-docs/data/static_threshold_replicas.csv}
means=${MEANS:-docs/data/static_threshold_replica_means.csv}
mkdir -p "$out" "$(dirname "$csv")" "$(dirname "$means")"
echo "t_um,w_um,d_over_r0,rotation_deg,dp_c_pa,bracket_lo_pa,bracket_hi_pa,status" > "$csv"
echo "t_um,w_um,d_over_r0,replicas,converged,mean_pa,sd_pa,error_pa,wall_s" > "$means"
for d in $ds; do
  for p in $points; do
    t=${p%%:*}; w=${p#*:}
    json=$out/t${t}_w${w}_d$d.json
    rm -f "$json"
    OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} "${PCRIT:-build/pcrit}" critical --config data/scenes/wu2015.toml --method quasi-static \
      --equilibrium-solver lbfgs --dp-step-pa 2 --tol 1e-3 --no-cache --t-um "$t" --w-um "$w" --d-over-r0 "$d" \
      --replicas "$n" ${EXTRA:-} --json "$json" 2> /dev/null | tail -1 ||
      echo "static_threshold_replicas: T $t, w $w, d $d: pcrit exited with status $?" >&2
    python3 - "$json" "$t" "$w" "$d" "$csv" "$means" <<'PY'
import json, sys
path, t, w, d, csv, means = sys.argv[1:]
try:
    r = json.load(open(path))
except (OSError, ValueError):
    sys.exit(0)
with open(csv, "a") as f:
    for k in r.get("replicas", []):
        f.write(f"{t},{w},{d},{k['rotation_deg']},{k['dp_c_pa']!r},{k['bracket_pa'][0]!r},{k['bracket_pa'][1]!r},{k['status']}\n")
with open(means, "a") as f:
    f.write(f"{t},{w},{d},{len(r.get('replicas', []))},{r.get('replicas_converged')},{r['dp_c_pa']!r},"
            f"{r.get('replica_sd_pa')!r},{r.get('dp_c_error_pa')!r},{r['wall_s']!r}\n")
PY
    tail -1 "$means"
  done
done
