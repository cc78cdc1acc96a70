#!/usr/bin/env bash
# Steps and wall time of the coupled run on the default scene (data/scenes/wu2015.toml, μ_in 6 mPa·s,
# S 20) at d = 0.3, 0.2 and 0.15 R0, one thread, for: the explicit viscous step with the sound speed of
# Morris et al.'s criteria alone (Ma_p = 0.1), the explicit step at
# the default Ma_p = 0.05, and the default implicit-cell step. A run of T_MAX (default 3 ms, past the
# start-up, long enough for the cell's chamber speed to level off) at ΔP = DP (default 12 Pa).
# Accuracy column: the cell's speed at the last sample against the explicit Ma_p = 0.05 run's.
# Usage: bench/coupled_step_speed.sh [DP] [T_MAX] → docs/data/coupled_step_speed.csv and a table on stdout
set -euo pipefail
cd "$(dirname "$0")/.."
dp=${1:-12}
tmax=${2:-0.003}
out=$(mktemp -d)
csv=docs/data/coupled_step_speed.csv
for d in 0.3 0.2 0.15; do
  for scheme in explicit:0.1 explicit:0.05 implicit-cell:0.05; do
    mkdir -p "$out/$d-$scheme"
    OMP_NUM_THREADS=1 build/pcrit simulate --config data/scenes/wu2015.toml --d-over-r0 "$d" --dp-pa "$dp" \
      --t-max-s "$tmax" --undecided-retries 0 --viscous-step "${scheme%:*}" --pressure-mach "${scheme#*:}" --out "$out/$d-$scheme" \
      --json "$out/$d-$scheme.json" > /dev/null 2>&1
  done
done
python3 - "$out" "$csv" "$dp" <<'PY'
import csv, json, sys
out, path, dp = sys.argv[1], sys.argv[2], sys.argv[3]
def speed(run):
    rows = list(csv.DictReader(open(f"{out}/{run}/trajectory.csv")))
    return float(rows[-1]["u_c_m_per_s"])
with open(path, "w") as f:
    f.write("d_over_r0,viscous_step,pressure_mach,dp_pa,dt_s,dt_limit,sound_speed_m_per_s,steps,t_sim_s,wall_s,"
            "ms_per_step,wall_per_sim_s,implicit_iterations,cell_speed_m_per_s,speed_vs_explicit\n")
    print("| d/R0 | viscous step, Ma_p | dt [µs] (limit) | c [m/s] | steps | ms a step | wall per simulated s | "
          "CG iterations ≤ | cell speed vs explicit at 0.05 |")
    print("|---|---|---|---|---|---|---|---|---|")
    for d in ("0.3", "0.2", "0.15"):
        base = speed(f"{d}-explicit:0.05")
        for scheme in ("explicit:0.1", "explicit:0.05", "implicit-cell:0.05"):
            step, ma = scheme.split(":")
            s = json.load(open(f"{out}/{d}-{scheme}.json"))
            u = speed(f"{d}-{scheme}")
            per, ms = s["wall_s"] / s["t_sim_s"], 1e3 * s["wall_s"] / s["steps"]
            f.write(f"{d},{step},{ma},{dp},{s['dt_s']!r},{s['dt_limit']},{s['sound_speed_m_per_s']!r},{s['steps']},"
                    f"{s['t_sim_s']!r},{s['wall_s']!r},{ms!r},{per!r},{s['implicit_viscosity_iterations']},{u!r},{u / base!r}\n")
            print(f"| {d} | {step}, {ma} | {s['dt_s'] * 1e6:.3f} ({s['dt_limit']}) | {s['sound_speed_m_per_s']:.3f} | "
                  f"{s['steps']} | {ms:.2f} | {per:.0f} s | {s['implicit_viscosity_iterations']} | {u / base:.3f} |")
PY
rm -rf "$out"
