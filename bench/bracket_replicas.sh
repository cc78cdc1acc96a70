#!/usr/bin/env bash
# Replicas of single coupled runs from perturbed starts: each pressure in PRESSURES once per mesh turn in
# TURNS (the same cell with its vertices elsewhere against the walls) and per lateral offset in OFFSETS
# (µm off the chamber's midline: the same mesh, barely moved), one after the other on one thread.
# Resumable: a run whose JSON exists is not run again. One CSV row per run.
# Usage: [PCRIT=build/pcrit] [OUT=build/bracket_replicas] [CSV=OUT/replicas.csv] [TURNS="0 5 10"] [OFFSETS=0] \
#          bench/bracket_replicas.sh "P1 P2 …" [simulate options …]
set -euo pipefail
cd "$(dirname "$0")/.."
PCRIT=${PCRIT:-build/pcrit}
OUT=${OUT:-build/bracket_replicas}
CSV=${CSV:-$OUT/replicas.csv}
TURNS=${TURNS:-0 5 10}
OFFSETS=${OFFSETS:-0}
pressures=$1
shift
mkdir -p "$OUT"
[ -f "$CSV" ] || echo "dp_pa,turn_deg,offset_y_um,outcome,t_s,wall_s,drift_um_per_s,drift_floor_um_per_s,centre_jitter_nm,x_max_um,json" > "$CSV"
for p in $pressures; do
  for turn in $TURNS; do for y in $OFFSETS; do
    name="dp${p}_turn${turn}"
    [ "$y" = 0 ] || name="${name}_y${y}"
    [ -f "$OUT/$name.json" ] && continue
    echo "== $name" >&2
    OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE "$PCRIT" simulate --dp-pa "$p" --cell-turn-deg "$turn" \
      --cell-offset-y-um "$y" "$@" --out "$OUT/$name" --json "$OUT/$name.json" > "$OUT/$name.log" 2>&1 || true
    python3 - "$OUT/$name.json" "$OUT/$name/trajectory.csv" "$p" "$turn" "$y" >> "$CSV" <<'PY'
import csv, json, sys
path, traj, p, turn, y = sys.argv[1:]
try:
    s = json.load(open(path))
except Exception:
    print(f"{p},{turn},{y},no summary,,,,,,,{path}"); sys.exit()
s = s.get("summary", s)
um = lambda v: "" if v is None else f"{v * 1e6:.4g}"
rows = list(csv.DictReader(open(traj)))
x_max = rows[-1]["x_max_um"] if rows else ""
jit = s.get("centre_jitter_m")
print(f'{p},{turn},{y},{s["outcome"]},{s["t_sim_s"]:.4f},{s["wall_s"]:.0f},{um(s.get("drift_m_per_s"))},'
      f'{um(s.get("drift_floor_m_per_s"))},{"" if jit is None else f"{jit * 1e9:.3g}"},{x_max},{path}')
PY
    tail -1 "$CSV" >&2
  done; done
done
