# Markdown table of a surrogate table against ΔP_c computed directly: its interpolation error at points off
# its nodes, or (a store of another model) the ratio of the two models point by point.
# The points are the finished points of a sweep database (bench/static_table_offnode.sh,
# bench/sph_table_offnode.sh); points that differ only in the cell's mesh turn are one point, their
# mean ΔP_c (with its standard error over the turns), as the table's nodes are. Each against the
# table's prediction there (`pcrit predict --model surrogate --table TABLE`). A coupled SPH point is
# one bisection: its error is against the final bracket's midpoint, known to ± half the bracket.
# Usage: python3 bench/table_offnode_report.py DB TABLE [PCRIT]
import json, math, re, sqlite3, subprocess, sys
from collections import defaultdict
db = sqlite3.connect(sys.argv[1])
table, pcrit = sys.argv[2], (sys.argv[3] if len(sys.argv) > 3 else "build/pcrit")
keys = {k: json.loads(j) for k, j in db.execute("select key, inputs_json from keys")}
# (T, w, G_s, κ) → {mesh turn → its latest converged row, else its latest row}: a point rerun after a
# failure is its converged result.
points = defaultdict(dict)
for inp, dpc, lo, hi, st, n, wall in db.execute(
        "select inputs_json, dp_c_pa, lo_pa, hi_pa, status, evaluations, wall_s from critical order by created_utc"):
    s = keys[json.loads(inp)["evaluation_key"]]["scene"]
    turns = points[(s["t-um"], s["w-um"], s["gs-n-per-m"], s["kappa-j"])]
    turn = s.get("cell-turn-deg", 0.0)
    if st == "converged" or turns.get(turn, (0, 0, 0, ""))[3] != "converged":
        turns[turn] = (dpc, lo, hi, st, n, wall)
print("| T [µm] | w [µm] | κ [J] | direct ΔP_c [Pa] | turns | runs | wall [s] | table [Pa] | direct / table | error |")
print("|---|---|---|---|---|---|---|---|---|---|")
errs = []
for (t, w, gs, kappa), by_turn in points.items():
    rows = list(by_turn.values())
    ok = [r for r in rows if r[3] == "converged"]
    runs, wall = sum(r[4] for r in rows), sum(r[5] for r in rows)
    if len(ok) < len(rows):
        # "numerical_failure (…: guard 'membrane_stretch' tripped at …)" → "guard 'membrane_stretch'"
        bad = ", ".join(sorted({re.sub(r".*(guard '[^']+').*", r"\1", r[3]) for r in rows if r[3] != "converged"}))
        print(f"| {t} | {w} | {kappa:.2e} | {len(ok)} of {len(rows)} converged ({bad}) | {len(rows)} | {runs} | {wall:.0f} | | | |")
        continue
    mean = sum(r[0] for r in ok) / len(ok)
    if len(ok) > 1:
        se = math.sqrt(sum((r[0] - mean) ** 2 for r in ok) / (len(ok) - 1) / len(ok))
        direct = f"{mean:.3f} ± {se:.3f}"
    else:
        direct = f"{mean:.2f} [{ok[0][1]:.2f}, {ok[0][2]:.2f}]"
    out = subprocess.run([pcrit, "predict", "--model", "surrogate", "--table", table, "--t-um", str(t), "--w-um", str(w),
                          "--gs-n-per-m", str(gs), "--kappa-j", str(kappa)], capture_output=True, text=True,
                         check=True).stdout.split()
    if out[1] == "≥":
        print(f"| {t} | {w} | {kappa:.2e} | {direct} | {len(ok)} | {runs} | {wall:.0f} | ≥ {out[2]} (censored) | | |")
        continue
    pred = float(out[1])
    errs.append(pred / mean - 1)
    print(f"| {t} | {w} | {kappa:.2e} | {direct} | {len(ok)} | {runs} | {wall:.0f} | {pred:.3f} | "
          f"{mean / pred:.3f} | {100 * errs[-1]:+.1f} % |")
if errs:
    ratios = sorted(1 / (1 + e) for e in errs)
    print(f"\n{len(errs)} points: table against direct, max |error| {100 * max(abs(e) for e in errs):.1f} %, "
          f"rms {100 * (sum(e * e for e in errs) / len(errs)) ** 0.5:.1f} %; direct / table from {ratios[0]:.3f} "
          f"to {ratios[-1]:.3f}, median {ratios[len(ratios) // 2]:.3f}")
