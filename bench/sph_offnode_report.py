# Markdown table of the SPH surrogate's interpolation error at off-node coupled SPH points.
# Each converged point of a sweep database (bench/sph_table_offnode.sh) against the table's prediction
# there (`pcrit predict --model surrogate`). The error is against the bisection's midpoint, so it is
# known to ± half the final bracket (≈ ± 5 % at tol 0.1).
# Usage: python3 bench/sph_offnode_report.py data/sweeps/sph_d03_offnode.sqlite data/surrogate/sph_d03.csv [build/pcrit]
import json, sqlite3, subprocess, sys
db = sqlite3.connect(sys.argv[1])
table, pcrit = sys.argv[2], (sys.argv[3] if len(sys.argv) > 3 else "build/pcrit")
keys = {k: json.loads(j) for k, j in db.execute("select key, inputs_json from keys")}
print("| T [µm] | w [µm] | κ [J] | SPH ΔP_c [bracket] [Pa] | runs | wall [s] | surrogate [Pa] | error |")
print("|---|---|---|---|---|---|---|---|")
errs = []
for inp, dpc, lo, hi, st, n, wall in db.execute(
        "select inputs_json, dp_c_pa, lo_pa, hi_pa, status, evaluations, wall_s from critical order by created_utc"):
    s = keys[json.loads(inp)["evaluation_key"]]["scene"]
    if st != "converged":
        print(f"| {s['t-um']} | {s['w-um']} | {s['kappa-j']:.1e} | {st} | {n} | {wall:.0f} | | |")
        continue
    out = subprocess.run([pcrit, "predict", "--model", "surrogate", "--table", table, "--t-um", str(s["t-um"]),
                          "--w-um", str(s["w-um"]), "--gs-n-per-m", str(s["gs-n-per-m"]), "--kappa-j", str(s["kappa-j"])],
                         capture_output=True, text=True, check=True).stdout
    pred = float(out.split()[1])
    errs.append(pred / dpc - 1)
    print(f"| {s['t-um']} | {s['w-um']} | {s['kappa-j']:.1e} | {dpc:.2f} [{lo:.2f}, {hi:.2f}] | {n} | {wall:.0f} | "
          f"{pred:.2f} | {100 * errs[-1]:+.1f} % |")
if errs:
    print(f"\n{len(errs)} off-node points: max |error| {100 * max(abs(e) for e in errs):.1f} %, "
          f"rms {100 * (sum(e * e for e in errs) / len(errs)) ** 0.5:.1f} %")
