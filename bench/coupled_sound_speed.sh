#!/usr/bin/env bash
# The sound speed as a convergence parameter of the coupled run: the cell's drift speed through the
# chamber after T_MAX (default 3 ms) at ΔP = 12 Pa on the default scene (d = 0.15 R0, S 20), for
# Ma_p = 0.1, 0.05, 0.031, 0.025 (c = √(ΔP/ρ)/Ma_p where that is the largest criterion), with the
# cytoplasm at 6 mPa·s and at the plasma's 1.2 mPa·s. Two threads, ≈ 5 min.
# Usage: bench/coupled_sound_speed.sh [T_MAX] → docs/data/coupled_sound_speed.csv and a table on stdout
set -euo pipefail
cd "$(dirname "$0")/.."
tmax=${1:-0.003}
out=$(mktemp -d)
csv=docs/data/coupled_sound_speed.csv
runs=()
for mu in 0.006 0.0012; do
  for m in 0.1 0.05 0.031 0.025; do
    [ "$mu" = 0.0012 ] && [ "$m" != 0.1 ] && [ "$m" != 0.05 ] && continue
    name="$mu-$m"
    mkdir -p "$out/$name"
    OMP_NUM_THREADS=2 build/pcrit simulate --config data/scenes/wu2015.toml --dp-pa 12 --t-max-s "$tmax" --undecided-retries 0 \
      --mu-in-pa-s "$mu" --pressure-mach "$m" --out "$out/$name" --json "$out/$name.json" > /dev/null 2>&1
    runs+=("$name")
  done
done
python3 - "$out" "$csv" "${runs[@]}" <<'PY'
import csv, json, sys
out, path, runs = sys.argv[1], sys.argv[2], sys.argv[3:]
with open(path, "w") as f:
    f.write("mu_in_pa_s,pressure_mach,sound_speed_m_per_s,dt_s,steps,wall_s,t_s,cell_speed_m_per_s,"
            "cell_speed_earlier_m_per_s\n")
    print("| μ_in [mPa·s] | Ma_p | c [m/s] | dt [µs] | steps | cell speed at t [µm/s] | 1 ms earlier [µm/s] |")
    print("|---|---|---|---|---|---|---|")
    for name in runs:
        mu, m = name.split("-")
        s = json.load(open(f"{out}/{name}.json"))
        rows = list(csv.DictReader(open(f"{out}/{name}/trajectory.csv")))
        last = rows[-1]
        earlier = min(rows, key=lambda r: abs(float(r["t_s"]) - (float(last["t_s"]) - 1e-3)))
        u, u0 = float(last["u_c_m_per_s"]), float(earlier["u_c_m_per_s"])
        f.write(f"{mu},{m},{s['sound_speed_m_per_s']!r},{s['dt_s']!r},{s['steps']},{s['wall_s']!r},"
                f"{float(last['t_s'])!r},{u!r},{u0!r}\n")
        print(f"| {float(mu) * 1e3:g} | {m} | {s['sound_speed_m_per_s']:.3f} | {s['dt_s'] * 1e6:.3f} | {s['steps']} | "
              f"{u * 1e6:.1f} | {u0 * 1e6:.1f} |")
PY
rm -rf "$out"
